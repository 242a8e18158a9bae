#!/usr/bin/python3
"""check_goals.failure_kind at its edges: python3 check_goals_kinds.py SCRIPTS_DIR (exit 0: all pass)."""
import sys
import unittest

sys.dont_write_bytecode = True  # the import must leave no __pycache__ in the source tree
sys.path.insert(0, sys.argv.pop(1))
import check_goals  # noqa: E402


def tick(automaton, point, robot="follower"):
    return {"robot": robot, "tick": "1", "automaton": automaton, "state": "S", "action": "gofwd",
            "current_point": str(point)}


class FailureKind(unittest.TestCase):
    def test_lost_before_the_last_record(self):
        rows = [tick("BypassLeft", 0), tick("AroundL", 3), tick("Reflex", 3)]
        self.assertEqual(check_goals.failure_kind(rows, 5), "on the way")

    def test_the_last_record_is_index_records_minus_one(self):
        self.assertEqual(check_goals.failure_kind([tick("MoveTo", 3)], 5), "on the way")
        self.assertEqual(check_goals.failure_kind([tick("MoveTo", 4)], 5), "at the last record")
        # CurrPoint can leave the last record again by backtracking: having been there counts.
        rows = [tick("MoveTo", 4), tick("BypassRight", 1), tick("AroundR", 1)]
        self.assertEqual(check_goals.failure_kind(rows, 5), "at the last record")

    def test_the_target_seen_wins_wherever_it_was(self):
        for automaton in ("EndOfPath", "WallFollowL", "WallFollowR", "LookBack"):
            rows = [tick("BypassLeft", 0), tick(automaton, 1), tick("AroundL", 4)]
            self.assertEqual(check_goals.failure_kind(rows, 5), "target seen", automaton)

    def test_only_the_followers_rows_count(self):
        rows = [tick("EndOfPath", 9, "scout"), tick("EndOfPath", 9, "scout_home"), tick("AroundL", 0)]
        self.assertEqual(check_goals.failure_kind(rows, 5), "on the way")

    def test_the_last_record_counts_only_once_acted_on(self):
        # A one-record route: CurrPoint is 0, the last record, from the first tick.
        self.assertEqual(check_goals.failure_kind([tick("AroundL", 0), tick("Reflex", 0)], 1), "on the way")
        self.assertEqual(check_goals.failure_kind([tick("AroundL", 0), tick("BypassLeft", 0)], 1),
                         "at the last record")
        # CurrPoint at the last record while searching is not acting on it.
        self.assertEqual(check_goals.failure_kind([tick("AroundR", 4), tick("MoveTo", 3)], 5), "on the way")

    def test_an_empty_route(self):
        # No record: the follower searched from the start; CurrPoint 0 is not a last record.
        self.assertEqual(check_goals.failure_kind([tick("AroundL", 0)], 0), "on the way")


if __name__ == "__main__":
    unittest.main(verbosity=2)
