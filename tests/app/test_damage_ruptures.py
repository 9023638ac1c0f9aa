"""The quick planar S = 1.0 scene with off-fault damage (docs/physics.md):
- with very high cohesion (the paper's "without damage") the zone is only a penalty compliance: rupture times at
  +-10 R0 within 2 % of the model without a zone (split nodes, issue 3);
- with the paper's cohesion, more interfaces break on the extensional side of each rupture front than on the
  compressional side, and the rupture reaches x = +-10 R0 later than without damage;
- -np 2 gives the same traces and fault time series as -np 1 (bitwise), and so does a run stopped part-way on
  one rank and restarted on two (the interface state is checkpointed, ghost copies included)."""
import os
import re
import shutil
import tempfile
import unittest

import h5py
import numpy as np

import harness

R0 = 1194.0
INPUT = os.path.join(harness.HERE, "..", "..", "input")
DAMAGE = "planar_s1.0_damage_quick"


def scene(name):
    with open(os.path.join(INPUT, name + ".xml")) as f:
        return f.read()


def final_traces(path):
    """The final state of a traces.h5: its root datasets (the snapshots of the series are in /snapshots)."""
    with h5py.File(path, "r") as f:
        return {k: np.array(f[k]) for k in f if isinstance(f[k], h5py.Dataset)}


def high_cohesion(text):
    """The same scene with cohesion far beyond any stress: the paper's model without damage."""
    text = re.sub(r'(name="Tensile strength" type="double" value=")[^"]*', r"\g<1>1e12", text)
    text = re.sub(r'<Parameter name="Closeness to failure"[^>]*/>',
                  '<Parameter name="Cohesion" type="double" value="1e12"/>', text)
    assert 'value="1e12"' in text
    return text.replace(f'value="{DAMAGE}"', 'value="high_cohesion"')


class DamageRuptures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="fracas-damage-")
        cls.runs = {}
        for label, text, ranks, name in (("no zone", scene("planar_s1.0_quick"), 1, "planar_s1.0_quick"),
                                         ("damage", scene(DAMAGE), 1, DAMAGE),
                                         ("damage np2", scene(DAMAGE), 2, DAMAGE),
                                         ("damage np3", scene(DAMAGE), 3, DAMAGE),
                                         ("high cohesion", high_cohesion(scene(DAMAGE)), 1, "high_cohesion")):
            directory = os.path.join(cls.work, label.replace(" ", "_"))
            os.makedirs(directory)
            path = harness.write_scene(directory, "scene.xml", text)
            harness.run_fracas(["--quiet", path], ranks=ranks, cwd=directory, check=True, timeout=900)
            cls.runs[label] = os.path.join(directory, "results", name)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def fault(self, label):
        with h5py.File(os.path.join(self.runs[label], "faults.h5"), "r") as f:
            return {k: np.array(f["fault"][k]) for k in ("nodes", "rupture_time", "slip", "slip_rate", "time")}

    def traces(self, label):
        return final_traces(os.path.join(self.runs[label], "traces.h5"))

    def arrival(self, label, x):
        g = self.fault(label)
        xs, ts = g["nodes"][:, 0], g["rupture_time"]
        ok = ts >= 0
        self.assertTrue(ok.any(), f"{label}: nothing ruptured")
        order = np.argsort(xs[ok])
        return float(np.interp(x, xs[ok][order], ts[ok][order]))

    def test_high_cohesion_matches_the_model_without_zone(self):
        for x in (-10 * R0, 10 * R0):
            reference, zone = self.arrival("no zone", x), self.arrival("high cohesion", x)
            print(f"x = {x:.0f} m: rupture at {reference:.4f} s without zone, {zone:.4f} s with a high-cohesion zone")
            self.assertLess(abs(zone - reference) / reference, 0.02)
        self.assertEqual(len(self.traces("high cohesion")["damage"]), 0, "a high-cohesion zone must not weaken")

    def test_damage_on_the_extensional_side_and_a_later_arrival(self):
        t = self.traces("damage")
        middle = 0.5 * (t["points"][0::2] + t["points"][1::2])
        g = self.fault("damage")
        # Right-lateral slip (positive: the +y side moves +x): ahead of the front running to +x the -y side is
        # stretched; mirrored for the front running to -x.
        sense = np.sign(np.median(g["slip"][-1]))
        self.assertNotEqual(sense, 0.0)
        x, y = middle[:, 0], middle[:, 1]
        extensional = np.sign(y) == -sense * np.sign(x)
        n_ext, n_comp = int(extensional.sum()), int((~extensional).sum())
        print(f"traces: {len(x)}, extensional side {n_ext}, compressional side {n_comp}, "
              f"broken {(t['break_time'][:, 0] >= 0).sum()}")
        self.assertGreater(n_ext, n_comp)
        for xx in (-10 * R0, 10 * R0):
            reference, damaged = self.arrival("no zone", xx), self.arrival("damage", xx)
            print(f"x = {xx:.0f} m: rupture at {reference:.4f} s without damage, {damaged:.4f} s with damage")
            self.assertGreater(damaged, reference)

    def test_two_and_three_ranks_match_one(self):
        # A rank whose part has no absorbing boundary must update velocities as the others do (it did not, once).
        for ranks in (2, 3):
            a, b = self.traces("damage"), self.traces(f"damage np{ranks}")
            for name in a:
                self.assertTrue(np.array_equal(a[name], b[name]), f"traces {name} differ between 1 and {ranks} ranks")
            fa, fb = self.fault("damage"), self.fault(f"damage np{ranks}")
            for name in fa:
                self.assertTrue(np.array_equal(fa[name], fb[name]), f"fault {name} differs between 1 and {ranks} ranks")

    def test_restart_on_two_ranks_continues_bitwise(self):
        directory = os.path.join(self.work, "restarted")
        os.makedirs(directory)
        path = harness.write_scene(directory, "scene.xml", scene(DAMAGE))
        stopped = harness.run_fracas(["--quiet", "--stop-after", "9000", path], cwd=directory, timeout=900)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--quiet", "--restart", path], ranks=2, cwd=directory, check=True, timeout=900)
        restarted = final_traces(os.path.join(directory, "results", DAMAGE, "traces.h5"))
        reference = self.traces("damage")
        for name in reference:
            self.assertTrue(np.array_equal(reference[name], restarted[name]), f"traces {name} differ after restart")


if __name__ == "__main__":
    harness.main()
