"""The metrics of the paper's open questions (scripts/fault_metrics.py) on synthetic traces and fault profiles with
known answers: the branch at a kink, the conjugate planes, the step-over jump, the residual stress ratio and its
correlation with slope, the damage binned by the fault's geometry, and where a rupture arrested."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import fault_metrics as fm  # noqa: E402


def chain(start, angle_deg, count, length=10.0):
    """`count` traces end to end from `start` in direction `angle_deg`: points 2 count x 2."""
    d = length * np.array([math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))])
    ends = [np.asarray(start, float) + k * d for k in range(count + 1)]
    return np.array([p for k in range(count) for p in (ends[k], ends[k + 1])])


class Branch(unittest.TestCase):
    def test_longest_path_from_the_kink(self):
        branch = chain((0.0, 0.0), 30.0, 5)            # 50 m from the kink at 30 degrees
        side = chain(branch[3], -60.0, 2)               # a 20 m spur from the second vertex
        far = chain((500.0, 500.0), 0.0, 20)            # 200 m long, but nowhere near the kink
        weak = chain((0.0, -5.0), -90.0, 10)            # touches the kink, but only weakened
        points = np.vstack([branch, side, far, weak])
        broken = np.array([True] * 5 + [True] * 2 + [True] * 20 + [False] * 10)
        b = fm.branch_measure(points, broken, start=(0.0, 0.0), reach=1.0)
        self.assertAlmostEqual(b["length_m"], 50.0, places=9)
        self.assertAlmostEqual(b["angle_deg"], 30.0, places=9)
        self.assertEqual(b["traces"], 7)
        np.testing.assert_allclose(b["tip"], branch[-1])

    def test_no_branch(self):
        points = chain((100.0, 0.0), 0.0, 3)
        self.assertEqual(fm.branch_measure(points, [True] * 3, start=(0.0, 0.0), reach=10.0)["length_m"], 0.0)
        self.assertEqual(fm.branch_measure(points, [False] * 3, start=(100.0, 0.0), reach=10.0)["traces"], 0)

    def test_a_path_around_a_corner_is_measured_along_the_traces(self):
        # An L: 30 m along x then 40 m along y; the tip is 70 m away along the traces (50 m straight).
        points = np.vstack([chain((0.0, 0.0), 0.0, 3), chain((30.0, 0.0), 90.0, 4)])
        b = fm.branch_measure(points, [True] * 7, start=(0.0, 0.0), reach=1.0)
        self.assertAlmostEqual(b["length_m"], 70.0, places=9)
        self.assertAlmostEqual(b["angle_deg"], math.degrees(math.atan2(40.0, 30.0)), places=9)


class ConjugatePlanes(unittest.TestCase):
    def test_planes_at_45_minus_half_phi_from_sigma1(self):
        # f = 0.6: phi = 30.96 deg, planes at +-29.52 deg from sigma_1.
        planes = fm.conjugate_plane_angles(-60.0, 0.6)
        half = 45.0 - 0.5 * math.degrees(math.atan(0.6))
        self.assertAlmostEqual(planes[0], -60.0 + half, places=9)
        self.assertAlmostEqual(planes[1], _fold(-60.0 - half), places=9)
        self.assertAlmostEqual(fm.angle_to_conjugate_planes(-60.0 + half + 180.0, -60.0, 0.6), 0.0, places=9)
        self.assertAlmostEqual(fm.angle_to_conjugate_planes(-60.0, -60.0, 0.6), half, places=9)


def _fold(deg):
    return (deg + 90.0) % 180.0 - 90.0


class Jump(unittest.TestCase):
    def test_jump_and_its_delay(self):
        along = np.linspace(0.0, 10000.0, 101)
        first = along / 3000.0                 # reaches its end at 10000 m at 3.333 s
        second = np.full(50, -1.0)
        second[20:] = 4.0 + np.arange(30) * 0.01
        jumped, delay = fm.jump_measure(along, first, second, end_of_first=10000.0)
        self.assertTrue(jumped)
        self.assertAlmostEqual(delay, 4.0 - 10000.0 / 3000.0, places=9)

    def test_no_jump(self):
        along = np.linspace(0.0, 10000.0, 101)
        jumped, delay = fm.jump_measure(along, along / 3000.0, np.full(50, -1.0), end_of_first=10000.0)
        self.assertFalse(jumped)
        self.assertTrue(math.isnan(delay))

    def test_first_fault_arrested_gives_no_delay(self):
        along = np.linspace(0.0, 10000.0, 101)
        first = np.where(along < 6000.0, along / 3000.0, -1.0)
        jumped, delay = fm.jump_measure(along, first, np.full(10, 5.0), end_of_first=10000.0)
        self.assertTrue(jumped)
        self.assertTrue(math.isnan(delay))


    def test_tip_side_share(self):
        # A fault along +x ending at (0, 0); the other fault's middle below it. Points within 100 m of the tip:
        # two below, one above (and one beyond the radius, below): 2/3 towards it.
        points = [(10.0, -50.0), (-60.0, -20.0), (30.0, 40.0), (150.0, -10.0)]
        share, count = fm.tip_side_share(points, (0.0, 0.0), (1.0, 0.0), (500.0, -300.0), 100.0)
        self.assertEqual(count, 3)
        self.assertAlmostEqual(share, 2.0 / 3.0, places=12)
        # the fault's direction reversed (its tip the other end of a fault along -x): the sides are the same
        share, _ = fm.tip_side_share(points, (0.0, 0.0), (-1.0, 0.0), (500.0, -300.0), 100.0)
        self.assertAlmostEqual(share, 2.0 / 3.0, places=12)
        # a tilted fault: the same geometry rotated by 30 degrees
        c, s = math.cos(math.radians(30.0)), math.sin(math.radians(30.0))
        turn = lambda p: (c * p[0] - s * p[1], s * p[0] + c * p[1])  # noqa: E731
        share, _ = fm.tip_side_share([turn(p) for p in points], (0.0, 0.0), turn((1.0, 0.0)), turn((500.0, -300.0)),
                                     100.0)
        self.assertAlmostEqual(share, 2.0 / 3.0, places=12)
        share, count = fm.tip_side_share(points, (0.0, 0.0), (1.0, 0.0), (500.0, -300.0), 1.0)
        self.assertEqual(count, 0)
        self.assertTrue(math.isnan(share))
        with self.assertRaises(ValueError):
            fm.tip_side_share(points, (0.0, 0.0), (1.0, 0.0), (500.0, 0.0), 100.0)


class RoughFault(unittest.TestCase):
    def profile(self):
        s = np.linspace(0.0, 10000.0, 1001)
        y = 20.0 * np.sin(2 * math.pi * s / 2000.0)
        return np.column_stack([s, y, s]), s, y

    def test_local_slope_and_curvature(self):
        nodes, s, y = self.profile()
        slope, curvature = fm.local_geometry(nodes)
        k = 2 * math.pi / 2000.0
        expected_slope = np.degrees(np.arctan(20.0 * k * np.cos(k * s)))
        inner = slice(5, -5)
        np.testing.assert_allclose(slope[inner], expected_slope[inner], atol=0.02)
        # kappa = y'' / (1 + y'^2)^(3/2) for a profile y(x), here with x = along.
        yp, ypp = 20.0 * k * np.cos(k * s), -20.0 * k * k * np.sin(k * s)
        expected_curvature = ypp / (1 + yp ** 2) ** 1.5
        np.testing.assert_allclose(curvature[inner], expected_curvature[inner], atol=2e-6)

    def test_residual_ratio_and_its_correlation_with_slope(self):
        rng = np.random.default_rng(3)
        slope = rng.uniform(-5, 5, 400)
        normal = -rng.uniform(20e6, 60e6, 400)
        ratio = 0.3 - 0.01 * slope            # falls with the slope exactly
        shear = ratio * -normal
        ruptured = np.ones(400, bool)
        ruptured[:50] = False
        normal[60] = 1e6                      # in tension: no ratio
        r = fm.residual_stress(shear, normal, slope, ruptured)
        use = ruptured & (normal < 0)
        self.assertEqual((r["points"], r["compressed"]), (350, 349))
        self.assertAlmostEqual(r["ratio_mean"], ratio[use].mean(), places=12)
        self.assertAlmostEqual(r["ratio_std"], ratio[use].std(ddof=1), places=12)
        self.assertAlmostEqual(r["ratio_slope_correlation"], -1.0, places=12)
        # the stresses on every ruptured point, the open one included (its compression is -1 MPa)
        self.assertAlmostEqual(r["shear_mean"], shear[ruptured].mean(), delta=1e-6)
        self.assertAlmostEqual(r["shear_std"], shear[ruptured].std(ddof=1), delta=1e-6)
        self.assertAlmostEqual(r["normal_mean"], -normal[ruptured].mean(), delta=1e-6)
        self.assertAlmostEqual(r["normal_std"], normal[ruptured].std(ddof=1), delta=1e-6)
        self.assertAlmostEqual(r["normal_slope_correlation"],
                               np.corrcoef(-normal[ruptured], slope[ruptured])[0, 1], places=12)

    def test_damage_binned_by_slope(self):
        # A straight fault along x (slope 0 left of x = 5000, "slope" 1 right of it by construction); 10 traces
        # per km on the left at 100 m from the fault, 30 per km on the right at 300 m.
        s = np.linspace(0.0, 10000.0, 101)
        nodes = np.column_stack([s, np.zeros_like(s), s])
        quantity = np.where(s < 5000.0, 0.0, 1.0)
        left = np.column_stack([np.linspace(25, 4925, 50), np.full(50, 100.0)])
        right = np.column_stack([np.linspace(5025, 9975, 150), np.full(150, -300.0)])
        density, width = fm.damage_against_geometry(np.vstack([left, right]), nodes, quantity, [-0.5, 0.5, 1.5])
        # Fault length per bin: left 50 points x 100 m (the first one 50 m) = 4950 m, right 51 points = 5050 m.
        self.assertAlmostEqual(density[0], 50 / 4950.0, places=12)
        self.assertAlmostEqual(density[1], 150 / 5050.0, places=12)
        self.assertAlmostEqual(width[0], 100.0, places=6)
        self.assertAlmostEqual(width[1], 300.0, places=6)

    def test_arrest_position(self):
        along = np.linspace(0.0, 10000.0, 101)
        t = np.where((along >= 2000) & (along <= 7300), 1.0, -1.0)
        self.assertEqual(fm.arrest_position(along, t), (2000.0, 7300.0, False))
        self.assertEqual(fm.arrest_position(along, np.ones(101)), (0.0, 10000.0, True))
        lo, hi, whole = fm.arrest_position(along, -np.ones(101))
        self.assertTrue(math.isnan(lo) and math.isnan(hi) and not whole)


if __name__ == "__main__":
    unittest.main(verbosity=2)
