#!/usr/bin/env python3
"""scripts/shapes_table.py on a hand-built run tree (run by CTest)."""
import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import shapes_table  # noqa: E402
PAPER = os.path.join(HERE, "..", "..", "experiments", "paper_shapes.yaml")


def write_eval(root, group, seed, success):
    d = os.path.join(root, group, "seed_%d" % seed)
    os.makedirs(d)
    with open(os.path.join(d, "final_eval.json"), "w") as f:
        json.dump({"episodes": 1000, "success_rate": success}, f)


class ShapesTableTest(unittest.TestCase):
    def test_runs_on_disk_replace_lost_values(self):
        with tempfile.TemporaryDirectory() as root:
            write_eval(root, "s30_red_none", 1, 0.5)
            write_eval(root, "s30_red_none", 4, 0.3)
            os.makedirs(os.path.join(root, "s30_red_none", "seed_5"))  # unfinished: no eval
            lost = os.path.join(root, "lost.json")
            with open(lost, "w") as f:
                json.dump({"runs": {"s30_red_none": {"1": 0.9, "2": 0.4}}}, f)
            text = shapes_table.table(root, lost, PAPER)
        # Seeds 1 (disk, not the lost 0.9), 2 (lost) and 4: mean 40, SD 10, SE 10 / sqrt(3).
        self.assertIn("| No communication | 40.0 ± 5.8 (n=3) | 95.3 | - | 83.6 | - | 69.1 |", text)
        self.assertIn("- 30x30 find[red], none: s1 50.0, s2 40.0*, s4 30.0", text)
        self.assertIn("| TarMAC | - | 99.8 |", text)


if __name__ == "__main__":
    unittest.main()
