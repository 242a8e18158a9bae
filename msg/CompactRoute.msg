# A packed route in the compact binary format of doc/route_format.md (version 1): the records and
# the target colour, CRC-checked. The homing plan is derived from it, not sent.
Header header
uint8[] data
