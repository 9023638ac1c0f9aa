"""The paper's geometric cases without damage (docs/physics.md; scenes from scripts/fault_geometry.py):
- kink of +10 degrees (bend towards the compressional side): the rupture runs through the bend to the tip;
- dilational step-over (600 m wide, 2.5 km overlap): the rupture does not jump, the second fault never weakens
  (slip below D_c) within the paper's window, 6.8 s, twice the time the main rupture takes to reach its tips;
- -np 2 gives bitwise the same fault time series as -np 1 on the quick kink."""
import os
import shutil
import tempfile
import unittest

import h5py
import numpy as np

import harness

INPUT = os.path.join(harness.HERE, "..", "..", "input")


class ComplexFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="fracas-complex-")
        cls.runs = {}
        for label, name, ranks in (("kink", "kink_p10_quick", 1), ("kink np2", "kink_p10_quick", 2),
                                   ("step-over", "stepover_dilational_quick", 1)):
            directory = os.path.join(cls.work, label.replace(" ", "_"))
            os.makedirs(directory)
            harness.run_fracas(["--quiet", os.path.join(INPUT, name + ".xml")], ranks=ranks, cwd=directory,
                               check=True, timeout=600)
            cls.runs[label] = os.path.join(directory, "results", name, "faults.h5")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def series(self, label, fault):
        with h5py.File(self.runs[label], "r") as f:
            return {k: np.array(f[fault][k]) for k in f[fault]}

    def test_rupture_runs_through_the_bend(self):
        g = self.series("kink", "fault")
        x, y, rupture = g["nodes"][:, 0], g["nodes"][:, 1], g["rupture_time"]
        bend = x > 0.0
        print(f"kink +10: {int((rupture[bend] >= 0).sum())} of {int(bend.sum())} points of the bend ruptured; "
              f"the kink at {rupture[np.argmin(np.abs(x))]:.3f} s, the tip at {rupture[np.argmax(x)]:.3f} s")
        self.assertTrue(np.all(rupture[bend] >= 0.0), "the rupture stopped on the bend")
        tip = np.argmax(x)
        self.assertGreater(rupture[tip], rupture[np.argmin(np.abs(x))], "the bend ruptured before the kink")

    def test_no_jump_across_the_dilational_step_over(self):
        main, step = self.series("step-over", "main"), self.series("step-over", "step")
        tips = main["rupture_time"][[np.argmin(main["nodes"][:, 0]), np.argmax(main["nodes"][:, 0])]]
        self.assertTrue(np.all(tips >= 0.0), "the main fault did not rupture to its tips")
        window = 6.8  # s, the paper's last snapshot of the step-over; > 2 x the main rupture's duration
        self.assertGreater(window, 2.0 * tips.max())
        inside = step["time"] <= window
        slip = np.abs(step["slip"][inside]).max()
        dc = 0.25  # m, the kink-table D_c of both faults
        print(f"step-over: main fault tips ruptured at {tips.max():.3f} s; largest slip on the second fault up to "
              f"{window} s: {slip:.4f} m (D_c {dc} m)")
        self.assertLess(slip, dc)

    def test_two_ranks_match_one(self):
        a, b = self.series("kink", "fault"), self.series("kink np2", "fault")
        for name in a:
            self.assertTrue(np.array_equal(a[name], b[name]), f"{name} differs between 1 and 2 ranks")


if __name__ == "__main__":
    harness.main()
