#!/usr/bin/env python3
"""scripts/compare-runs on hand-made trees: one cell per verdict, the setting tally, and the
usage and input errors (exit 2, one line naming the file)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(__file__), "..", "..", "scripts", "compare-runs")


def summary(coverage, ape, losses=0, reacquisitions=0, first_loss_s=None):
    return {"ape": {"mean": ape},
            "quality": {"loss_events": losses, "time_to_first_loss_s": first_loss_s,
                        "observable": {"coverage": coverage, "reacquisitions": reacquisitions}}}


# run -> (before, now, the verdict compare-runs must give)
CELLS = {
    "a/kf-2-tumbling": (summary(0.90, 0.10), summary(0.95, 0.10), "better"),
    "b/kf-2-tumbling": (summary(0.95, 0.10), summary(0.90, 0.10), "worse"),
    "c/kf-2-tumbling": (summary(1.00, 0.100), summary(0.998, 0.104), "same"),
    "d/kf-2-tumbling": (summary(1.00, 0.10), summary(1.00, 0.13), "worse (APE)"),
    "e/kf-2-tumbling": (summary(1.00, 0.13), summary(1.00, 0.10), "better (APE)"),
    "f/kf-2-tumbling": (summary(1.00, 0.010), summary(1.00, 0.015), "same"),  # +50 %, 5 mm
    "g/kf-2-tumbling": (summary(0.10, 5.0, 1, 0, 2.0), summary(0.05, 50.0, 1, 0, 1.0), "both lost"),
    "h/kf-2-tumbling": (summary(0.50, 2.0, 1, 0, 15.0), summary(0.08, 2.0, 1, 0, 1.5),
                        "worse, lost for good"),
    "h/kf-10-sliding": (summary(0.50, 2.0, 1, 1, 15.0), summary(0.30, 2.0, 1, 1, 1.5), "worse"),
}


def write_tree(root, side):
    for run, cell in CELLS.items():
        os.makedirs(os.path.join(root, run))
        with open(os.path.join(root, run, "summary.json"), "w") as f:
            json.dump(cell[side], f)


def compare(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class CompareRuns(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.before = os.path.join(self.tmp.name, "before")
        self.now = os.path.join(self.tmp.name, "now")
        write_tree(self.before, 0)
        write_tree(self.now, 1)

    def tearDown(self):
        self.tmp.cleanup()

    def test_each_cell_gets_its_verdict(self):
        result = compare("--all", self.before, self.now)
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = {line.split(" | ")[0].lstrip("| "): line.rstrip(" |").split(" | ")[-1]
                for line in result.stdout.splitlines() if "-tumbling |" in line or "-sliding |" in line}
        for run, (_, _, expected) in CELLS.items():
            self.assertEqual(rows.get(run), expected, run)

    def test_counts_and_setting_tally(self):
        out = compare(self.before, self.now).stdout
        self.assertIn("9 cells: 1 better, 1 better (APE), 2 same, 1 both lost, 3 worse, "
                      "1 worse (APE)", out)
        # kf-2-tumbling: better a e, same c f, both lost g, worse b d h; means over 8 recordings
        self.assertIn("| kf-2-tumbling | 8 | 0.806 | 0.747 | 2 / 2 / 1 / 3 |", out)
        self.assertIn("| kf-10-sliding | 1 | 0.500 | 0.300 | 0 / 0 / 0 / 1 |", out)
        self.assertNotIn("| c/kf-2-tumbling |", out)  # same cells only with --all

    def test_a_run_missing_from_one_tree_is_an_error(self):
        os.remove(os.path.join(self.before, "a/kf-2-tumbling/summary.json"))
        result = compare(self.before, self.now)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(result.stdout, "")
        self.assertRegex(result.stderr, r"^compare-runs: .*before: no run a/kf-2-tumbling \(1 runs missing\)\n$")

    def test_a_summary_without_its_fields_is_an_error_naming_the_file(self):
        with open(os.path.join(self.now, "b/kf-2-tumbling/summary.json"), "w") as f:
            json.dump({"ape": {"mean": 1.0}}, f)
        result = compare(self.before, self.now)
        self.assertEqual(result.returncode, 2)
        self.assertIn("now/b/kf-2-tumbling/summary.json: KeyError", result.stderr)

    def test_usage(self):
        self.assertEqual(compare(self.before).returncode, 2)
        self.assertEqual(compare("--bogus", self.before, self.now).returncode, 2)
        self.assertEqual(compare(self.before, os.path.join(self.tmp.name, "none")).returncode, 2)


if __name__ == "__main__":
    unittest.main()
