"""mpirun -np 2 gives the same fields as -np 1. With the owner-computes gather the fields are bitwise equal;
the requirement is a relative difference of at most 1e-12 in every snapshot."""
import os

import numpy as np

import harness


class RankCountIndependence(harness.WorkDirTest):
    def test_two_ranks_match_one(self):
        runs = {}
        for ranks in (1, 2):
            directory = os.path.join(self.work, f"np{ranks}")
            os.makedirs(directory)
            path = harness.write_scene(directory, "s.xml", harness.scene_text("features.xml"))
            harness.run_fracas([path], ranks=ranks, cwd=directory, check=True)
            runs[ranks] = harness.snapshots(os.path.join(directory, "results", "features", "fields.h5"))
        self.assertEqual(len(runs[1]), len(runs[2]))
        self.assertGreater(len(runs[1]), 2)
        worst = 0.0
        for (step1, t1, f1), (step2, t2, f2) in zip(runs[1], runs[2]):
            self.assertEqual(step1, step2)
            self.assertEqual(sorted(f1), sorted(f2))
            for name in f1:
                scale = max(np.abs(f1[name]).max(), 1e-300)
                worst = max(worst, np.abs(f1[name] - f2[name]).max() / scale)
        print(f"largest relative difference between -np 1 and -np 2: {worst:.3e}")
        self.assertLessEqual(worst, 1e-12)


if __name__ == "__main__":
    harness.main()
