"""The quick planar scenes of the paper without damage (docs/physics.md): the sub-Rayleigh one
(S = 1.0) is bilateral and symmetric and stays below c_R; the supershear one (S = 0.7) goes beyond c_s and stays
below c_p, and its peak slip rate hands over to the supershear front within 25 % of L_trans (Andrews' estimate;
the handover is converged with the mesh, docs/accuracy.md); both close their energy budget within 1%."""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

import harness

R0 = 1194.0  # m, docs/physics.md
CS, CR, CP = 3333.3, 3064.7, 5773.5
L_TRANS_S07 = 9320.0
INPUT = os.path.join(harness.HERE, "..", "..", "input")


def friction_work(g):
    """Work of friction from the fault time series alone: the integral over time of the sum over fault nodes of
    shear traction x slip rate x the node's share of the fault length (trapezoidal in time)."""
    along = np.array(g["nodes"][:, 2])
    share = np.gradient(along) if len(along) > 1 else np.ones(1)
    power = (np.array(g["shear_traction"]) * np.array(g["slip_rate"]) * share).sum(axis=1)
    return float(np.trapz(power, np.array(g["time"])))


def run_scene(work, name):
    shutil.copy(os.path.join(INPUT, name + ".xml"), work)
    harness.run_fracas(["--quiet", os.path.join(work, name + ".xml")], cwd=work, check=True, timeout=600)
    results = os.path.join(work, "results", name)
    with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
        g = f["fault"]
        fault = {"x": np.array(g["nodes"][:, 0]), "rupture": np.array(g["rupture_time"]),
                 "interval": float(np.diff(np.array(g["time"]))[:5].max()), "dt": None,
                 "friction work": friction_work(g)}
    with open(os.path.join(results, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(results, "energy.csv")) as f:
        rows = list(csv.DictReader(f))
    summary["fault friction"] = float(rows[-1]["fault friction"])
    fault["dt"] = summary["time_step_s"]
    return fault, summary


def rupture_time_at(fault, x):
    ruptured = fault["rupture"] >= 0
    xs, ts = fault["x"][ruptured], fault["rupture"][ruptured]
    order = np.argsort(xs)
    return float(np.interp(x, xs[order], ts[order]))


def velocity(fault, start, end):
    """Mean rupture velocity between two distances (m) on the +x side, with its error bar: the rupture time of
    each end is known to a time step."""
    t0, t1 = rupture_time_at(fault, start), rupture_time_at(fault, end)
    v = (end - start) / (t1 - t0)
    return v, v * 2.0 * fault["dt"] / (t1 - t0)


class PlanarRuptures(harness.WorkDirTest):
    def test_sub_rayleigh_bilateral_symmetric_below_rayleigh_speed(self):
        fault, summary = run_scene(self.work, "planar_s1.0_quick")
        for distance in (4 * R0, 7 * R0, 10 * R0):
            plus, minus = rupture_time_at(fault, distance), rupture_time_at(fault, -distance)
            self.assertGreater(plus, 0.0, f"no rupture at +{distance} m")
            self.assertLessEqual(abs(plus - minus), fault["interval"], f"asymmetric at {distance / R0} R0")
        speeds = []
        for start, end in ((3 * R0, 6 * R0), (6 * R0, 10 * R0)):
            v, error = velocity(fault, start, end)
            print(f"v_r between {start / R0:.0f} and {end / R0:.0f} R0: {v:.0f} +- {error:.0f} m/s")
            self.assertLess(v - error, CR, "faster than c_R before any transition")
            # A sub-Rayleigh rupture this far from the patch runs close to its limit c_R (measured 0.88 and 0.94).
            self.assertGreater(v + error, 0.8 * CR)
            speeds.append(v)
        self.assertGreater(speeds[1], speeds[0], "the rupture should still accelerate towards c_R")
        self.assertLess(abs(summary["energy_balance_relative_error"]), 0.01)
        # The energy budget's friction entry is the integral of traction times slip rate.
        print(f"friction work: ledger {summary['fault friction']:.4e}, from the time series "
              f"{fault['friction work']:.4e} J/m")
        self.assertLess(abs(fault["friction work"] / summary["fault friction"] - 1.0), 0.02)

    def test_supershear_transition(self):
        fault, summary = run_scene(self.work, "planar_s0.7_quick")
        v, error = velocity(fault, 16000.0, 24000.0)
        print(f"v_r between 16 and 24 km: {v:.0f} +- {error:.0f} m/s")
        self.assertGreater(v - error, CS)
        self.assertLess(v + error, CP)
        # Transition: the first distance beyond which the rupture stays faster than c_s, over 1 km windows.
        edges = np.arange(1000.0, 24001.0, 1000.0)
        speeds = [velocity(fault, a, a + 1000.0)[0] for a in edges]
        supershear = [s > CS for s in speeds]
        transition = next(edges[i] for i in range(len(edges)) if all(supershear[i:]))
        print(f"supershear transition at {transition:.0f} m (L_trans = {L_TRANS_S07:.0f} m)")
        self.assertGreaterEqual(transition, 0.5 * L_TRANS_S07)
        self.assertLessEqual(transition, 2.0 * L_TRANS_S07)
        # Where the peak slip rate moves to the leading front (scripts/transition_measures.py): 7.6 R0 on this
        # mesh, 8.8 R0 at 12 x finer (docs/accuracy.md), against L_trans = 7.8 R0.
        analysis = subprocess.run(
            [sys.executable, os.path.join(harness.HERE, "..", "..", "scripts", "rupture_analysis.py"),
             os.path.join(self.work, "results", "planar_s0.7_quick"), "--R0", str(R0)],
            capture_output=True, text=True, check=True).stdout
        handovers = [float(x) * R0 for x in re.findall(r"peak slip rate hands over .*: ([0-9.]+) R0", analysis)]
        print(f"peak slip rate hands over at {handovers} m")
        self.assertEqual(len(handovers), 2, analysis)
        for handover in handovers:
            self.assertLess(abs(handover / L_TRANS_S07 - 1.0), 0.25)
        self.assertLess(abs(summary["energy_balance_relative_error"]), 0.01)


if __name__ == "__main__":
    harness.main()
