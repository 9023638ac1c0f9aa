#!/usr/bin/env python3
"""Unit tests of scripts/open_questions.py (the answers from the open-question studies' tables) on synthetic
rows with known answers (no fracas run).  Run: /usr/bin/python3 tests/app/test_open_questions.py"""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import open_questions as oq  # noqa: E402


def kink_rows(outcomes):
    """Rows of a kink study: outcomes = {(damage, alpha): [passes of each realization]}."""
    rows = []
    for (damage, alpha), passes in outcomes.items():
        for k, p in enumerate(passes):
            rows.append({"alpha": alpha, "damage": "true" if damage else "false", "realization": k + 1,
                         "status": "finished", "passes bend": p, "arrest along bend in R0": 13.4 if p else 2.0 + k,
                         "branch length in R0": None if p else 1.0, "branch angle": None,
                         "branch angle to conjugate planes": None})
    return rows


class CriticalAngle(unittest.TestCase):
    def test_one_change_with_a_disagreeing_realization(self):
        rows = kink_rows({(True, -10.0): [True] * 3, (True, -5.0): [True] * 3, (True, 5.0): [True, True, False],
                          (True, 10.0): [False] * 3, (True, 15.0): [False] * 3,
                          (False, -10.0): [True] * 3, (False, 10.0): [True] * 3})
        fractions = oq.pass_fractions(rows)
        self.assertEqual(fractions[(True, 5.0)], (2, 3))
        # The majority passes at 5 and not at 10; one realization at 5 disagrees: the error is the whole gap.
        self.assertEqual(oq.critical_angles(fractions, True), [(5.0, 10.0, 7.5, 5.0)])
        self.assertEqual(oq.critical_angles(fractions, False), [])
        table = oq.kink_table(rows)
        self.assertIn("| 5 | yes | 2 of 3 |", table)
        self.assertIn("7.5 ± 5 deg (between 5 and 10)", table)
        self.assertIn("without damage: none in the range", table)

    def test_a_unanimous_change_has_half_the_gap(self):
        rows = kink_rows({(True, 0.0): [True] * 2, (True, 4.0): [False] * 2, (True, 8.0): [True] * 2})
        # Two changes: 0 -> 4 and 4 -> 8, each unanimous.
        self.assertEqual(oq.critical_angles(oq.pass_fractions(rows), True), [(0.0, 4.0, 2.0, 2.0),
                                                                             (4.0, 8.0, 6.0, 2.0)])


class StepoverAndRough(unittest.TestCase):
    def test_the_jump_map(self):
        rows = [{"width": w, "overlap": o, "compressional": "false", "damage": "true", "status": "finished",
                 "jumps step": w < 1000, "jump delay": 0.25 if w < 1000 else None}
                for w in (600.0, 1200.0) for o in (0.0, 2500.0)]
        table = oq.stepover_table(rows)
        self.assertIn("Dilational step, with damage", table)
        self.assertIn("| 600 | jump (0.25) | jump (0.25) |", table)
        self.assertIn("| 1200 | - | - |", table)
        self.assertNotIn("Compressional", table)

    def test_the_jump_figure_takes_jumps_without_a_delay(self):
        # A jump whose first fault stopped short of its tip has no delay: it is still drawn, not an error.
        import tempfile
        rows = [{"width": 600.0, "overlap": 0.0, "compressional": c, "damage": d, "status": "finished",
                 "jumps step": True, "jump delay": None if c == "true" else 1.5}
                for c in ("false", "true") for d in ("true", "false")]
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "jumps.png")
            oq.stepover_figure(rows, path, R0=552.0)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_the_rough_summary_averages_over_seeds(self):
        rows = [{"beta": 0.002, "seed": s, "status": "finished", "ruptures whole fault": s == 1,
                 "rupture extent in R0": 10.0 * s, "residual ratio mean": 0.2 + 0.1 * s, "residual ratio std": 0.05,
                 "residual ratio slope correlation": -0.5, "zone width": 100.0,
                 "weakened per km against slope": [[-1.0, 2.0 * s], [1.0, None]]} for s in (1, 2)]
        table = oq.rough_table(rows)
        def cells(table):  # metric -> cell of the table's one row
            row = [c.strip() for c in table.splitlines()[2].strip("|").split("|")]
            self.assertEqual(row[:3], ["0.002", "2", "1 of 2"])
            return dict(zip([m for m, _ in oq.ROUGH_COLUMNS], row[3:]))
        row = cells(table)
        self.assertEqual((row["rupture extent in R0"], row["residual ratio mean"], row["residual ratio std"],
                          row["zone width"]), ("15 ± 7.1", "0.35 ± 0.071", "0.05 ± 0", "100 ± 0"))
        self.assertEqual(row["residual shear std"], "-")  # a metric the rows lack
        rows[1]["residual ratio mean"] = None  # a seed without a value: the cell says how many gave one
        self.assertEqual(cells(oq.rough_table(rows))["residual ratio mean"], "0.3 (n = 1)")
        profile = oq.binned_profile(rows, "weakened per km against slope")[0.002]
        self.assertEqual(profile[0][:2], (-1.0, 3.0))
        self.assertEqual(profile[1][1:], (None, None, 0))


if __name__ == "__main__":
    unittest.main(verbosity=2)
