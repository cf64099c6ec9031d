#!/usr/bin/env python3
"""scripts/attention_stats.py on a hand-built replay (run by CTest)."""
import json
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import attention_stats  # noqa: E402


def write_replay(directory):
    # Step 0: one round, receiver 0 uniform over 2 alive senders, receiver 1 all on sender 0.
    # Step 1: two rounds; the last one has a row over 4 senders and a row with one sender only
    # (skipped). The header and the footer carry no attention.
    rows = [{"schema": "tarmac-replay"},
            {"t": 0, "attention": [[[0.5, 0.5], [1.0, 0.0]]]},
            {"t": 1, "attention": [[[0.9, 0.1], [0.1, 0.9]],
                                   [[0.25, 0.25, 0.25, 0.25], [0.0, 1.0, 0.0, 0.0]]]},
            {"t": 2, "attention": []},
            {"footer": True}]
    path = os.path.join(directory, "episode_0000.jsonl")
    with open(path, "w") as f:
        f.write("".join(json.dumps(r) + "\n" for r in rows))
    return path


class AttentionStatsTest(unittest.TestCase):
    def test_last_round(self):
        with tempfile.TemporaryDirectory() as d:
            s = attention_stats.row_stats([write_replay(d)])
        # Rows kept: [0.5, 0.5] and [0.25 x 4], both uniform; [1, 0] and [0, 1, 0, 0] have one
        # sender.
        self.assertEqual(s["rows"], 2)
        self.assertAlmostEqual(s["norm_entropy"], 2.0)
        self.assertAlmostEqual(s["max_weight"], 0.75)
        self.assertAlmostEqual(s["self_weight"], 0.75)
        self.assertEqual(s["peaked"], 0)

    def test_first_round(self):
        with tempfile.TemporaryDirectory() as d:
            s = attention_stats.row_stats([write_replay(d)], 0)
        # Rows kept: [0.5, 0.5] (step 0), [0.9, 0.1] and [0.1, 0.9] (step 1, round 0).
        self.assertEqual(s["rows"], 3)
        h = -(0.9 * math.log(0.9) + 0.1 * math.log(0.1)) / math.log(2)
        self.assertAlmostEqual(s["norm_entropy"], 1.0 + 2 * h)
        self.assertAlmostEqual(s["max_weight"], 0.5 + 0.9 + 0.9)
        self.assertAlmostEqual(s["self_weight"], 0.5 + 0.9 + 0.9)
        self.assertEqual(s["peaked"], 2)


if __name__ == "__main__":
    unittest.main()
