# One bad trial parameter, for the test that a failed node ends the launch.
cut: sideways
