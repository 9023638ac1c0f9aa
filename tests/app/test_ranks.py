"""mpirun -np 2 gives the same fields as -np 1. With the owner-computes gather the fields are bitwise equal;
the requirement is a relative difference of at most 1e-12 in every snapshot."""
import os

import h5py
import numpy as np

import harness


def relative_difference(a, b):
    return np.abs(a - b).max() / max(np.abs(a).max(), 1e-300)


class RankCountIndependence(harness.WorkDirTest):
    def run_both(self, text, name):
        directories = {}
        for ranks in (1, 2):
            directory = os.path.join(self.work, f"{name}-np{ranks}")
            os.makedirs(directory)
            path = harness.write_scene(directory, "s.xml", text)
            harness.run_fracas([path], ranks=ranks, cwd=directory, check=True)
            directories[ranks] = os.path.join(directory, "results", name)
        return directories

    def compare_snapshots(self, directories):
        runs = {n: harness.snapshots(os.path.join(d, "fields.h5")) for n, d in directories.items()}
        self.assertEqual(len(runs[1]), len(runs[2]))
        self.assertGreater(len(runs[1]), 2)
        worst = 0.0
        for (step1, t1, f1), (step2, t2, f2) in zip(runs[1], runs[2]):
            self.assertEqual(step1, step2)
            self.assertEqual(sorted(f1), sorted(f2))
            for name in f1:
                worst = max(worst, relative_difference(f1[name], f2[name]))
        return worst

    def test_two_ranks_match_one(self):
        worst = self.compare_snapshots(self.run_both(harness.scene_text("features.xml"), "features"))
        print(f"largest relative difference between -np 1 and -np 2: {worst:.3e}")
        self.assertLessEqual(worst, 1e-12)

    def test_two_ranks_match_one_with_a_fault(self):
        with open(os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_quick.xml")) as f:
            text = f.read()
        directories = self.run_both(text, "planar_s1.0_quick")
        worst = self.compare_snapshots(directories)
        with h5py.File(os.path.join(directories[1], "faults.h5"), "r") as one, \
                h5py.File(os.path.join(directories[2], "faults.h5"), "r") as two:
            for name in ("slip", "slip_rate", "shear_traction", "normal_traction", "rupture_time"):
                a, b = np.array(one["fault"][name]), np.array(two["fault"][name])
                self.assertEqual(a.shape, b.shape)
                worst = max(worst, relative_difference(a, b))
        print(f"largest relative difference between -np 1 and -np 2 (fault scene): {worst:.3e}")
        self.assertLessEqual(worst, 1e-12)


if __name__ == "__main__":
    harness.main()
