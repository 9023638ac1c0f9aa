#!/usr/bin/env python3
"""Unit test of scripts/rupture_analysis.py on synthetic rupture times with known answers (no fracas needed).
Run: /usr/bin/python3 tests/app/test_rupture_analysis.py"""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import rupture_analysis as ra  # noqa: E402
import transition_measures as tm  # noqa: E402

DS = 100.0  # grid spacing of the synthetic faults [m]
DT = 0.005  # time step = sampling interval of the rupture time [s]


def synthetic_fault(arrival, x_min=-12000.0, x_max=12000.0, ds=DS, dt=DT, quantise=True, end_time=10.0):
    """A straight fault along x with nodes every ds; arrival(x) gives the rupture time (< 0: never).  With
    quantise, the times are rounded up to the next time step, as fracas records them."""
    x = np.arange(x_min, x_max + 0.5 * ds, ds)
    nodes = np.column_stack([x, np.zeros_like(x), x - x_min])
    t = np.array([arrival(xi) for xi in x], dtype=float)
    if quantise:
        ok = t >= 0
        t[ok] = np.ceil(t[ok] / dt - 1e-9) * dt
    steps = np.arange(int(round(end_time / dt)) + 1)
    return ra.Fault("fault", nodes, steps * dt, steps, t, 1e-3)


def piecewise(v1, v2, d, x0=0.0):
    return lambda x: (abs(x - x0) / v1 if abs(x - x0) <= d else d / v1 + (abs(x - x0) - d) / v2)


class ConstantVelocity(unittest.TestCase):
    def check(self, v, regime, quantise=True):
        fault = synthetic_fault(lambda x: abs(x) / v, quantise=quantise)
        res = ra.analyse(fault, R0=1194.0, hypo=12000.0)
        self.assertAlmostEqual(res["dt_s"], DT, places=12)
        for sign in (+1, -1):
            side = res["sides"][sign]
            self.assertEqual(len(side["r"]), 121 if sign > 0 else 120)
            ok = np.isfinite(side["v"])
            self.assertTrue(ok.all())
            # v back within the error bar, everywhere on both sides
            miss = np.abs(side["v"] - v) > side["error"]
            self.assertFalse(miss.any(), f"side {sign}: v = {side['v'][miss]} +- {side['error'][miss]}, true {v}")
            if not quantise:
                np.testing.assert_allclose(side["v"], v, rtol=1e-9)
            self.assertTrue(all(g == regime for g in side["regime"]), set(side["regime"]))
        return res

    def test_sub_rayleigh(self):
        res = self.check(0.8 * ra.C_S, ra.SUB_RAYLEIGH)
        self.assertIsNone(res["sides"][+1]["transition"])
        self.assertIsNone(res["sides"][-1]["transition"])
        # the error bar is the sampling bound plus scatter, a few per cent here, not a blanket
        self.assertLess(np.nanmax(res["sides"][+1]["error"]) / (0.8 * ra.C_S), 0.08)

    def test_exact_times(self):
        res = self.check(0.8 * ra.C_S, ra.SUB_RAYLEIGH, quantise=False)
        self.assertLess(np.nanmax(res["sides"][+1]["error_smoothing"]), 1e-6)

    def test_supershear(self):
        res = self.check(1.5 * ra.C_S, ra.SUPERSHEAR)
        # supershear from the hypocentre on: the transition is at the first node
        self.assertEqual(res["sides"][+1]["transition"], 0.0)
        self.assertEqual(res["sides"][-1]["transition"], DS)

    def test_forbidden_zone_bar_reaches_cR_and_cs(self):
        v = 0.96 * ra.C_S
        fault = synthetic_fault(lambda x: abs(x) / v)
        side = ra.analyse(fault, hypo=12000.0)["sides"][+1]
        self.assertTrue(all(g == ra.FORBIDDEN for g in side["regime"]))
        self.assertTrue(np.all(side["v"] - side["error"] <= ra.C_R + 1e-9))
        self.assertTrue(np.all(side["v"] + side["error"] >= ra.C_S - 1e-9))

    def test_hypocentre_detected_from_a_nucleation_patch(self):
        x0, half = 700.0, 1500.0
        fault = synthetic_fault(lambda x: 0.0 if abs(x - x0) <= half else (abs(x - x0) - half) / 2500.0 + DT)
        self.assertAlmostEqual(ra.hypocentre(fault.s, fault.rupture_time), 12000.0 + x0)
        side = ra.analyse(fault)["sides"][-1]
        self.assertEqual(side["regime"][0], ra.NUCLEATION)  # simultaneous failure inside the patch
        self.assertTrue(all(g == ra.NUCLEATION for g, r in zip(side["regime"], side["r"]) if r <= half))
        self.assertTrue(all(g == ra.SUB_RAYLEIGH for g, r in zip(side["regime"], side["r"]) if r > half))
        far = side["r"] > half + 5 * DS
        self.assertTrue(np.all(np.abs(side["v"][far] - 2500.0) <= side["error"][far]))


class SupershearTransition(unittest.TestCase):
    def test_piecewise(self):
        for d in (3000.0, 3050.0, 6420.0):
            fault = synthetic_fault(piecewise(0.8 * ra.C_S, 1.5 * ra.C_S, d))
            res = ra.analyse(fault, hypo=12000.0)
            for sign in (+1, -1):
                side = res["sides"][sign]
                self.assertIsNotNone(side["transition"], (d, sign))
                self.assertLessEqual(abs(side["transition"] - d), 2 * DS, (d, sign, side["transition"]))
                before, after = side["r"] < d - 3 * DS, side["r"] > d + 3 * DS
                self.assertTrue(all(side["regime"][i] == ra.SUB_RAYLEIGH for i in np.where(before)[0]))
                self.assertTrue(all(side["regime"][i] == ra.SUPERSHEAR for i in np.where(after)[0]))
                # far from the kink both velocities come back within their bars
                self.assertTrue(np.all(np.abs(side["v"][before] - 0.8 * ra.C_S) <= side["error"][before]))
                self.assertTrue(np.all(np.abs(side["v"][after] - 1.5 * ra.C_S) <= side["error"][after]))
                # at the kink the smoothing error is large: the bar spans the forbidden zone c_R..c_s
                k = int(np.argmin(np.abs(side["r"] - d)))
                lo, hi = side["v"][k] - side["error"][k], side["v"][k] + side["error"][k]
                self.assertLessEqual(lo, ra.C_R, (d, sign))
                self.assertGreaterEqual(hi, ra.C_S, (d, sign))

    def test_transient_supershear_is_not_a_transition(self):
        # supershear between 3 and 5 km, sub-Rayleigh again beyond: it does not stay supershear
        def arrival(x):
            r = abs(x)
            t = min(r, 3000.0) / 2600.0
            t += max(0.0, min(r, 5000.0) - 3000.0) / 5000.0
            return t + max(0.0, r - 5000.0) / 2600.0
        res = ra.analyse(synthetic_fault(arrival), hypo=12000.0)
        self.assertIsNone(res["sides"][+1]["transition"])
        self.assertIsNone(res["sides"][-1]["transition"])

    def test_daughter_crack(self):
        # a daughter crack born at 4 km ahead of the sub-Rayleigh front runs backwards and forwards at 1.6 c_s
        d, v1, v2 = 4000.0, 0.75 * ra.C_S, 1.6 * ra.C_S
        born = 3300.0 / v1

        def arrival(x):
            r = abs(x)
            return min(r / v1, born + abs(r - d) / v2)
        res = ra.analyse(synthetic_fault(arrival), hypo=12000.0)
        for sign in (+1, -1):
            side = res["sides"][sign]
            self.assertIsNotNone(side["transition"])
            self.assertLessEqual(abs(side["transition"] - d), 2 * DS, side["transition"])


class Unruptured(unittest.TestCase):
    def test_arrested_and_gaps(self):
        v = 0.7 * ra.C_S

        def arrival(x):
            if x > 6000.0:
                return -1.0  # arrested at 6 km on the + side
            if -4000.0 - 0.5 * DS < x < -4000.0 + 0.5 * DS:
                return -1.0  # one node that never ruptured on the - side
            return abs(x) / v
        fault = synthetic_fault(arrival)
        res = ra.analyse(fault, hypo=12000.0)
        plus, minus = res["sides"][+1], res["sides"][-1]
        self.assertAlmostEqual(plus["r"][-1], 6000.0)
        self.assertLess(minus["r"][-1], 4000.0)  # the side stops before the unruptured node
        for side in (plus, minus):
            self.assertTrue(np.all(side["t"] >= 0))
            self.assertTrue(np.all(np.abs(side["v"] - v) <= side["error"]))
            self.assertIsNone(side["transition"])
        tp, tm = ra.rupture_time_at(fault, 7000.0, hypo=12000.0)
        self.assertTrue(math.isnan(tp) and math.isnan(tm))
        tp, tm = ra.rupture_time_at(fault, 3000.0, hypo=12000.0)
        self.assertAlmostEqual(tp, 3000.0 / v, delta=DT)
        self.assertAlmostEqual(tm, 3000.0 / v, delta=DT)

    def test_nothing_ruptured(self):
        fault = synthetic_fault(lambda x: -1.0)
        self.assertTrue(math.isnan(ra.hypocentre(fault.s, fault.rupture_time)))
        res = ra.analyse(fault)
        for side in res["sides"].values():
            self.assertEqual(len(side["r"]), 0)
            self.assertIsNone(side["transition"])

    def test_first_arrival_from_slip_rate(self):
        time = np.arange(5) * 0.1
        rate = np.array([[0, 0, 0], [2e-3, 0, 0], [1, 1e-4, 0], [1, 5e-3, 0], [0, 0, 0]], dtype=float)
        np.testing.assert_allclose(ra.first_arrival_from_slip_rate(time, rate, 1e-3), [0.1, 0.3, -1.0])


class Symmetry(unittest.TestCase):
    def test_interpolated_times(self):
        v = 2500.0
        fault = synthetic_fault(lambda x: abs(x - 50.0) / v, quantise=False)  # hypocentre between nodes
        rows = ra.symmetry(fault, [0.0, 1234.0, 5555.0], hypo=12050.0)
        for d, tp, tm, diff in rows[1:]:
            self.assertAlmostEqual(tp, d / v, places=9)
            self.assertAlmostEqual(tm, d / v, places=9)
            self.assertAlmostEqual(diff, 0.0, places=9)
        # an asymmetric rupture shows up as a time difference
        fault = synthetic_fault(lambda x: x / 2000.0 if x > 0 else -x / 2500.0, quantise=False)
        d, tp, tm, diff = ra.symmetry(fault, 4000.0, hypo=12000.0)[0]
        self.assertAlmostEqual(diff, 4000.0 / 2000.0 - 4000.0 / 2500.0, places=9)


class Files(unittest.TestCase):
    def test_load_fault_from_h5(self):
        import h5py
        fault = synthetic_fault(lambda x: abs(x) / 2000.0)
        with tempfile.TemporaryDirectory() as tmp:
            with h5py.File(os.path.join(tmp, "faults.h5"), "w") as f:
                g = f.create_group("main")
                g["nodes"] = np.column_stack([fault.x, fault.y, fault.s])
                g["time"], g["step"], g["rupture_time"] = fault.time, fault.step, fault.rupture_time
                g.attrs["rupture_threshold"] = 1e-3
            loaded = ra.load_fault(tmp)
            self.assertEqual(loaded.name, "main")
            self.assertAlmostEqual(loaded.dt, DT)
            np.testing.assert_array_equal(loaded.rupture_time, fault.rupture_time)


class TransitionMeasures(unittest.TestCase):
    """The two transition measures and the stress ratio on synthetic fronts whose answers are known."""
    C_S = 3333.3

    def kinked_front(self, r0, v1, v2, ds=DS):
        r = np.arange(0.0, 20000.0, ds)
        return r, np.where(r < r0, r / v1, r0 / v1 + (r - r0) / v2)

    def test_front_transition_of_a_kinked_front(self):
        for r0, v1, v2 in ((6000.0, 2800.0, 5000.0), (9100.0, 3000.0, 5500.0), (4000.0, 2500.0, 3600.0)):
            r, t = self.kinked_front(r0, v1, v2)
            f = (1 / v1 - 1 / self.C_S) / (1 / v1 - 1 / v2)
            expected = r0 - (1 - f) * 1000.0
            found = tm.front_transition(r, t, self.C_S)
            self.assertIsNotNone(found)
            self.assertLessEqual(abs(found - expected), DS, (r0, v1, v2, found, expected))

    def test_no_transition_below_cs(self):
        r, t = self.kinked_front(6000.0, 2500.0, 3200.0)
        self.assertIsNone(tm.front_transition(r, t, self.C_S))

    def test_peak_rate_hands_over_where_the_daughter_front_takes_the_peak(self):
        # A sub-Rayleigh front (v1) and, from r_d on, a supershear daughter ahead of it (v2) whose slip-rate peak
        # grows linearly and overtakes the mother's (amplitude 1) at r_h.
        v1, v2, r_d, r_h = 2800.0, 5200.0, 5000.0, 9000.0
        r = np.arange(0.0, 20000.0, DS)
        time = np.arange(0.0, 8.0, 0.002)
        mother = r / v1
        daughter = np.where(r < r_d, mother, r_d / v1 + (r - r_d) / v2)
        amplitude = np.clip((r - r_d) / (r_h - r_d), 0.0, 2.0)
        pulse = lambda centre: np.exp(-(((time[:, None] - centre[None, :]) / 0.05) ** 2))
        rate = pulse(mother) + amplitude[None, :] * pulse(daughter) * (r > r_d)[None, :]
        rupture = daughter - 0.05  # the leading front crosses the threshold just before its peak
        found = tm.peak_rate_handover(r, rupture, tm.peak_times(time, rate), min_drop=0.2)
        self.assertIsNotNone(found)
        self.assertLessEqual(abs(found - r_h), 2 * DS, found)
        # Without a daughter the peak never lags the front: no handover.
        self.assertIsNone(tm.peak_rate_handover(r, mother - 0.05, tm.peak_times(time, pulse(mother)), 0.2))

    def test_peak_stress_ratio_counts_only_before_the_rupture(self):
        time = np.linspace(0.0, 2.0, 201)
        normal = -30e6 * np.ones((len(time), 2))
        shear = np.column_stack([np.minimum(10e6 + 4e6 * time, 17.4e6), 12e6 + 0 * time])
        shear[time > 1.5, 0] = 6e6  # after the rupture at 1.5 s it drops: not counted
        ratio = tm.peak_stress_ratio(time, shear, normal, np.array([1.5, -1.0]), 0.6)
        self.assertAlmostEqual(ratio[0], (10e6 + 4e6 * time[time < 1.5][-1]) / 18e6, places=12)
        self.assertAlmostEqual(ratio[1], 12e6 / 18e6, places=12)

    def test_wave_peak_ratio_leaves_out_the_tip_and_needs_a_dip(self):
        time = np.linspace(0.0, 3.0, 301)
        normal = -30e6 * np.ones((len(time), 3))
        wave = 12e6 + 5e6 * np.exp(-((time - 1.0) / 0.2) ** 2)  # peak 17 MPa at 1 s, then back towards 12
        tip = 12e6 + 5.9e6 * np.exp(-(2.5 - time) / 0.1)  # the crack tip's rise to 17.9 MPa at 2.5 s
        shear = np.column_stack([wave + tip - 12e6, 12e6 + 5e6 * time / 3.0, wave + tip - 12e6])
        ratio = tm.wave_peak_ratio(time, shear, normal, np.array([2.5, 2.5, -1.0]), 0.6)
        self.assertAlmostEqual(ratio[0], shear[np.argmin(np.abs(time - 1.0)), 0] / 18e6, places=3)
        self.assertTrue(np.isnan(ratio[1]))  # one monotonic rise: no wave-borne peak apart from the tip
        self.assertTrue(np.isnan(ratio[2]))  # never ruptured
        # peak_stress_ratio takes the tip's last record instead, which is higher.
        self.assertGreater(tm.peak_stress_ratio(time, shear, normal, np.array([2.5, 2.5, -1.0]), 0.6)[0], ratio[0])


class ScalesFromTheRun(unittest.TestCase):
    def test_r0_and_speeds_come_from_summary_json_without_an_executable(self):
        with tempfile.TemporaryDirectory() as work:
            with open(os.path.join(work, "summary.json"), "w") as f:
                f.write('{"faults": {"main": {"R0_m": 777.5, "c_s_m_per_s": 3000, "c_R_m_per_s": 2760, '
                        '"c_p_m_per_s": 5200}}}')
            scales = ra.find_scales(work, fracas="/nonexistent/fracas")
            self.assertEqual((scales["R0"], scales["c_s"], scales["c_R"], scales["c_p"]), (777.5, 3000, 2760, 5200))
            self.assertEqual(ra.find_scales(work, R0=1000.0, fracas="/nonexistent/fracas")["R0"], 1000.0)


if __name__ == "__main__":
    unittest.main()
