#!/usr/bin/env python3
"""Unit tests of the study metrics (scripts/study_metrics.py) and of the study table's reference runs and
realization groups (scripts/study.py) on synthetic results with known answers (no fracas needed).
Run: /usr/bin/python3 tests/app/test_study_metrics.py"""
import csv
import json
import math
import os
import sys
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(REPO, "scripts"))
import study  # noqa: E402
import accuracy_map  # noqa: E402
import harness  # noqa: E402
import study_metrics as sm  # noqa: E402

ENERGY_COLUMNS = ["time", "step", "kinetic", "strain", "stiffness damping", "boundary load work",
                  "absorbed at boundaries", "off-fault cohesion tensile", "off-fault cohesion shear",
                  "off-fault friction", "off-fault quadrature residual", "interface springs", "fault friction",
                  "fault quadrature residual", "fault penalty springs", "balance", "relative balance error"]


def polyline(points, ds=100.0):
    """Nodes every `ds` along the polyline through `points` (each corner a node): (x, y, along) rows."""
    rows, s0 = [], 0.0
    for a, b in zip(points[:-1], points[1:]):
        a, b = np.asarray(a, float), np.asarray(b, float)
        length = float(np.hypot(*(b - a)))
        n = int(round(length / ds))
        for k in range(n):
            rows.append([*(a + (b - a) * k / n), s0 + length * k / n])
        s0 += length
    rows.append([*np.asarray(points[-1], float), s0])
    return np.array(rows)


def write_fault(directory, nodes, rupture_time, final_slip=1.0, name="fault", mode="w"):
    """faults.h5 with one fault group: `nodes` (x, y, along), `rupture_time` (N, -1 where never) and a slip that
    grows linearly in time to `final_slip` at every node."""
    os.makedirs(directory, exist_ok=True)
    time = np.arange(0.0, 10.0, 0.01)
    with h5py.File(os.path.join(directory, "faults.h5"), mode) as f:
        g = f.create_group(name)
        g["nodes"] = nodes
        g["time"] = time
        g["step"] = np.arange(len(time))
        g["rupture_time"] = np.asarray(rupture_time, float)
        g["slip"] = np.outer(time / time[-1], np.full(len(nodes), final_slip))
        g.attrs["rupture_threshold"] = 1e-3


def straight_fault(directory, x_min, x_max, arrival, final_slip=1.0, reverse=False):
    """A fault along x (walked towards -x with `reverse`) whose rupture time at x is arrival(x) (< 0: never)."""
    nodes = polyline([(x_min, 0.0), (x_max, 0.0)] if not reverse else [(x_max, 0.0), (x_min, 0.0)])
    write_fault(directory, nodes, [arrival(x) for x in nodes[:, 0]], final_slip)
    return nodes


def write_traces(directory, midpoints, damage_type=None, weakened=None):
    """traces.h5 of 20 m interfaces across the given midpoints (all weakened unless `weakened` says)."""
    m = np.asarray(midpoints, float).reshape(-1, 2)
    n = len(m)
    with h5py.File(os.path.join(directory, "traces.h5"), "w") as f:
        f["points"] = np.column_stack([np.repeat(m[:, 0], 2), (m[:, 1][:, None] + [-10.0, 10.0]).ravel()])
        times = np.full(n, 0.5) if weakened is None else np.where(weakened, 0.5, -1.0)
        f["weakening_time"] = times.reshape(-1, 1)
        f["break_time"] = np.full((n, 1), -1.0)
        f["damage_type"] = (np.zeros(n) if damage_type is None else np.asarray(damage_type, float)).reshape(-1, 1)


class Work(harness.WorkDirTest):
    def folder(self, name):
        path = os.path.join(self.work, name)
        os.makedirs(path, exist_ok=True)
        return path


class RuptureArrival(Work):
    R0 = 1000.0

    def test_arrival_on_each_side_and_their_mean(self):
        # 3000 m/s to +x, 2000 m/s to -x from x = 0: at N R0 the + side arrives at N R0 / 3000.
        run = self.folder("case")
        straight_fault(run, -25000.0, 25000.0, lambda x: x / 3000.0 if x >= 0 else -x / 2000.0)
        for n in (5, 10, 20):
            plus, minus = n * self.R0 / 3000.0, n * self.R0 / 2000.0
            self.assertAlmostEqual(sm.evaluate(f"rupture time at +{n} R0", run, self.R0), plus, places=9)
            self.assertAlmostEqual(sm.evaluate(f"rupture time at -{n} R0", run, self.R0), minus, places=9)
            self.assertAlmostEqual(sm.evaluate(f"rupture time at {n} R0", run, self.R0), (plus + minus) / 2,
                                   places=9)

    def test_no_arrival_beyond_the_ruptured_part(self):
        run = self.folder("case")  # the + side stops at 8 km
        straight_fault(run, -25000.0, 25000.0, lambda x: abs(x) / 3000.0 if x <= 8000.0 else -1.0)
        self.assertIsNone(sm.evaluate("rupture time at +10 R0", run, self.R0))
        self.assertAlmostEqual(sm.evaluate("rupture time at 10 R0", run, self.R0), 10000.0 / 3000.0, places=9)

    def test_delay_against_the_reference(self):
        # The case at 2500 m/s, the reference without damage at 3000 m/s, both ways, the reference's + side
        # arrested at 15 km: delay = N R0 (1/2500 - 1/3000); at +20 R0 the reference never got there.
        case, reference = self.folder("case"), self.folder("reference")
        straight_fault(case, -25000.0, 25000.0, lambda x: abs(x) / 2500.0)
        straight_fault(reference, -25000.0, 25000.0, lambda x: abs(x) / 3000.0 if x <= 15000.0 else -1.0)
        for n in (5, 10):
            expected = n * self.R0 * (1 / 2500.0 - 1 / 3000.0)
            for name in (f"delay at {n} R0", f"delay at +{n} R0", f"delay at -{n} R0"):
                self.assertAlmostEqual(sm.evaluate(name, case, self.R0, reference), expected, places=9)
        self.assertIsNone(sm.evaluate("delay at +20 R0", case, self.R0, reference))
        # Without a side: only the side both runs reached counts.
        self.assertAlmostEqual(sm.evaluate("delay at 20 R0", case, self.R0, reference),
                               20 * self.R0 * (1 / 2500.0 - 1 / 3000.0), places=9)

    def test_a_delay_without_a_reference_is_refused(self):
        run = self.folder("case")
        straight_fault(run, -25000.0, 25000.0, lambda x: abs(x) / 3000.0)
        with self.assertRaisesRegex(sm.MetricError, "needs a reference run"):
            sm.evaluate("delay at 5 R0", run, self.R0)


class ZoneWidth(Work):
    R0 = 500.0  # windows of 1000 m

    def expected_profile(self):
        # Window [0, 1 km): distances 10, 20, ..., 100 m, whose 90th percentile (linear) is 90 + 0.1 x 10 = 91 m;
        # window [-2, -1 km): all at 300 m; window [-1, 0 km) empty.
        return [[-3.0, 300.0], [-1.0, None], [1.0, 91.0]]

    def check(self, run):
        profile = sm.evaluate("zone width profile", run, self.R0)
        self.assertEqual([c for c, _ in profile], [c for c, _ in self.expected_profile()])
        for (_, got), (_, want) in zip(profile, self.expected_profile()):
            if want is None:
                self.assertIsNone(got)
            else:
                self.assertAlmostEqual(got, want, places=6)
        self.assertAlmostEqual(sm.evaluate("mean zone width", run, self.R0), (300.0 + 91.0) / 2, places=6)
        self.assertAlmostEqual(sm.evaluate("mean zone width in R0", run, self.R0), (300.0 + 91.0) / 2 / self.R0,
                               places=9)
        in_R0 = sm.evaluate("zone width profile in R0", run, self.R0)
        self.assertAlmostEqual(in_R0[2][1], 91.0 / self.R0, places=9)

    def test_planar_fault_windows_of_2_R0_from_the_hypocentre(self):
        run = self.folder("case")
        straight_fault(run, -10000.0, 10000.0, lambda x: abs(x - 1000.0) / 3000.0)  # hypocentre at x = 1 km
        d = 10.0 * np.arange(1, 11)
        near = [(1500.0, (-1) ** k * dk) for k, dk in enumerate(d)]  # r = 500 m, both sides of the fault
        far = [(-500.0, 300.0), (-400.0, -300.0)]  # r = -1500 and -1400 m
        ignored = [(5000.0, 4000.0)]  # never weakened
        write_traces(run, near + far + ignored, weakened=[True] * 12 + [False])
        self.check(run)

    def test_bent_fault_distance_to_the_polyline(self):
        # Main fault along x to the kink at the origin, then a bend at 30 deg; the hypocentre at the kink.  The
        # traces 500 m along the bend lie at 10 ... 100 m from it (|y| would be about 250 m), on both sides.
        run = self.folder("case")
        a = math.radians(30.0)
        nodes = polyline([(-10000.0, 0.0), (0.0, 0.0), (10000.0 * math.cos(a), 10000.0 * math.sin(a))])
        write_fault(run, nodes, np.abs(nodes[:, 2] - 10000.0) / 3000.0)
        t, n = np.array([math.cos(a), math.sin(a)]), np.array([-math.sin(a), math.cos(a)])
        near = [tuple(500.0 * t + (-1) ** k * dk * n) for k, dk in enumerate(10.0 * np.arange(1, 11))]
        far = [(-1500.0, 300.0), (-1400.0, -300.0)]
        write_traces(run, near + far)
        self.check(run)

    def test_a_run_without_a_damage_zone_is_named(self):
        run = self.folder("case")
        straight_fault(run, -10000.0, 10000.0, lambda x: abs(x) / 3000.0)
        with self.assertRaisesRegex(sm.MetricError, "'mean zone width'.*no traces.h5"):
            sm.evaluate("mean zone width", run, self.R0)

    def test_two_faults_are_refused(self):
        run = self.folder("case")
        straight_fault(run, -10000.0, 10000.0, lambda x: abs(x) / 3000.0)
        write_fault(run, polyline([(-5000.0, 2000.0), (5000.0, 2000.0)]), np.zeros(101), name="second", mode="a")
        write_traces(run, [(0.0, 100.0)])
        with self.assertRaisesRegex(sm.MetricError, "one fault.*'fault', 'second'"):
            sm.evaluate("zone width profile", run, self.R0)


class ExtensionalSide(Work):
    def layout(self, run, slip, reverse=False):
        # Hypocentre at x = 2 km.  Ahead of the front to +x: 6 traces below, 2 above; to -x: 3 above, 1 below.
        straight_fault(run, -10000.0, 10000.0, lambda x: abs(x - 2000.0) / 3000.0, final_slip=slip,
                       reverse=reverse)
        points = [(2500.0 + 100 * k, -50.0) for k in range(6)] + [(3000.0, 80.0), (4000.0, 90.0)] + \
                 [(1500.0 - 100 * k, 60.0) for k in range(3)] + [(-3000.0, -70.0)]
        write_traces(run, points)

    def test_right_lateral(self):
        run = self.folder("case")
        self.layout(run, +1.0)
        self.assertAlmostEqual(sm.evaluate("extensional share", run, 500.0), 9 / 12, places=12)

    def test_left_lateral_swaps_the_sides(self):
        run = self.folder("case")
        self.layout(run, -1.0)
        self.assertAlmostEqual(sm.evaluate("extensional share", run, 500.0), 3 / 12, places=12)

    def test_the_direction_the_fault_is_walked_does_not_matter(self):
        # Walked towards -x, the plus side (left) is y < 0; right-lateral slip (y > 0 moving +x) moves it towards
        # +s, so the slip is positive again and the answer the same.
        run = self.folder("case")
        self.layout(run, +1.0, reverse=True)
        self.assertAlmostEqual(sm.evaluate("extensional share", run, 500.0), 9 / 12, places=12)

    def test_a_fault_that_never_slipped_has_no_sense(self):
        run = self.folder("case")
        self.layout(run, 0.0)
        with self.assertRaisesRegex(sm.MetricError, "slip sense"):
            sm.evaluate("extensional share", run, 500.0)


class Energy(Work):
    def write(self, run, rows):
        with open(os.path.join(run, "energy.csv"), "w") as f:
            f.write(",".join(ENERGY_COLUMNS) + "\n")
            for row in rows:
                f.write(",".join(str(row.get(c, 0.0)) for c in ENERGY_COLUMNS) + "\n")

    def test_fractions_of_the_fault_friction_from_the_last_row(self):
        run = self.folder("case")
        self.write(run, [{"fault friction": 1e9, "off-fault friction": 9e8, "off-fault cohesion tensile": 1e8},
                         {"fault friction": 1e11, "off-fault friction": 2e10, "off-fault cohesion tensile": 1e9,
                          "off-fault cohesion shear": 3e9}])
        self.assertAlmostEqual(sm.evaluate("off-fault friction / fault friction", run, 1.0), 0.2, places=12)
        self.assertAlmostEqual(sm.evaluate("off-fault cohesion / fault friction", run, 1.0), 0.04, places=12)

    def test_no_fault_friction_gives_none_and_a_missing_column_is_named(self):
        run = self.folder("case")
        self.write(run, [{"off-fault friction": 1.0}])
        self.assertIsNone(sm.evaluate("off-fault friction / fault friction", run, 1.0))
        with open(os.path.join(run, "energy.csv"), "w") as f:
            f.write("time,fault friction\n1,5\n")
        with self.assertRaisesRegex(sm.MetricError, "off-fault cohesion tensile"):
            sm.evaluate("off-fault cohesion / fault friction", run, 1.0)


class KinkArrest(Work):
    R0 = 552.0

    def kink(self, run, ruptured):
        """The kink scene's fault (12.5 km along x, then 7.5 km at 10 deg), nodes every 100 m; ruptured(s) says
        which nodes ruptured, at times 1 + s / 3000."""
        a = math.radians(10.0)
        nodes = polyline([(-12500.0, 0.0), (0.0, 0.0), (7500.0 * math.cos(a), 7500.0 * math.sin(a))])
        write_fault(run, nodes, [abs(s - 2000.0) / 3000.0 if ruptured(s) else -1.0 for s in nodes[:, 2]])

    def test_arrested_3_km_along_the_bend_despite_a_patch_beyond(self):
        run = self.folder("case")
        self.kink(run, lambda s: s <= 15500.0 + 1e-6 or 17500.0 <= s <= 17700.0)
        self.assertAlmostEqual(sm.evaluate("arrest along bend", run, self.R0), 3000.0, places=6)
        self.assertAlmostEqual(sm.evaluate("arrest along bend in R0", run, self.R0), 3000.0 / self.R0, places=9)
        self.assertIs(sm.evaluate("passes bend", run, self.R0), False)

    def test_passes_to_the_end(self):
        run = self.folder("case")
        self.kink(run, lambda s: True)
        self.assertAlmostEqual(sm.evaluate("arrest along bend", run, self.R0), 7500.0, places=6)
        self.assertIs(sm.evaluate("passes bend", run, self.R0), True)

    def test_arrested_before_the_bend(self):
        run = self.folder("case")
        self.kink(run, lambda s: s <= 11000.0)
        self.assertEqual(sm.evaluate("arrest along bend", run, self.R0), 0.0)
        self.assertIs(sm.evaluate("passes bend", run, self.R0), False)

    def test_a_rupture_coming_from_the_bend_side_measures_towards_the_other_end(self):
        run = self.folder("case")
        a = math.radians(10.0)
        nodes = polyline([(-12500.0, 0.0), (0.0, 0.0), (7500.0 * math.cos(a), 7500.0 * math.sin(a))])
        # Hypocentre 1 km from the bend's tip; ruptured back to 4 km before the kink, on the main fault.
        write_fault(run, nodes, [abs(s - 19000.0) / 3000.0 if s >= 8500.0 - 1e-6 else -1.0 for s in nodes[:, 2]])
        self.assertAlmostEqual(sm.evaluate("arrest along bend", run, self.R0), 4000.0, places=6)

    def test_a_straight_fault_has_no_bend(self):
        run = self.folder("case")
        straight_fault(run, -10000.0, 10000.0, lambda x: abs(x) / 3000.0)
        with self.assertRaisesRegex(sm.MetricError, "no bend"):
            sm.evaluate("arrest along bend", run, self.R0)


class StudyTable(Work):
    def study(self, metrics="tensile share, zone width profile, passes bend", remove=()):
        # The realization's path with spaces around the arrow: paths compare by their parts.
        sweeps = [("strength", "Damage Zone->Interface Law->Tensile strength", [8e6, 1e7]),
                  ("realization", "Mesh -> Realization", [1, 2, 3])]
        text = harness.study_xml("groups", sweeps, metrics, base=os.path.join(REPO, "input",
                                 "planar_s1.0_damage_quick.xml"), remove=remove, run={"Directory": "studies"})
        return study.Study(harness.write_scene(self.work, "study.xml", text))

    def record(self, s, k, status="finished", **metrics):
        directory = s.case_directory(k)
        os.makedirs(directory, exist_ok=True)
        with open(os.path.join(directory, "case.json"), "w") as f:
            json.dump({"case": k, "values": s.cases()[k], "status": status, "steps": 100 + k, "loop_wall_s": 1.0,
                       "metrics": metrics}, f)

    def test_mean_and_spread_over_realizations(self):
        s = self.study()
        self.assertEqual(s.realization_sweeps(), ["realization"])
        shares = [0.1, 0.2, 0.4, 0.5, 0.7, 0.3]  # cases 0-2: strength 8e6; 3-5: 1e7 (case 5 failed)
        for k, share in enumerate(shares):
            self.record(s, k, "failed" if k == 5 else "finished", **{
                "tensile share": share, "zone width profile": [[1.0, 2.0], [3.0, None]], "passes bend": k % 2 == 0})
        study.table(s)
        with open(os.path.join(s.directory, "table_by_group.json")) as f:
            groups = json.load(f)
        self.assertEqual([g["strength"] for g in groups], [8e6, 1e7])
        self.assertEqual([g["cases"] for g in groups], [[0, 1, 2], [3, 4, 5]])
        self.assertEqual([g["realizations"] for g in groups], [[1, 2, 3], [1, 2]])
        first, second = groups
        self.assertAlmostEqual(first["tensile share mean"], 0.7 / 3, places=12)
        self.assertAlmostEqual(first["tensile share std"], math.sqrt(((0.1 - 0.7 / 3) ** 2 + (0.2 - 0.7 / 3) ** 2
                                                                       + (0.4 - 0.7 / 3) ** 2) / 2), places=12)
        self.assertEqual(first["tensile share n"], 3)
        self.assertAlmostEqual(second["tensile share mean"], 0.6, places=12)  # the failed case left out
        self.assertAlmostEqual(second["tensile share std"], math.sqrt(0.02), places=12)
        self.assertAlmostEqual(first["passes bend mean"], 2 / 3, places=12)  # cases 0 and 2 pass
        self.assertEqual(first["zone width profile n"], 0)  # lists have no mean
        self.assertAlmostEqual(first["steps mean"], 101.0, places=12)
        with open(os.path.join(s.directory, "table_by_group.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertAlmostEqual(float(rows[1]["tensile share mean"]), 0.6, places=12)
        with open(os.path.join(s.directory, "table.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(json.loads(rows[0]["zone width profile"]), [[1.0, 2.0], [3.0, None]])

    def test_one_reference_run_per_distinct_reference_scene(self):
        s = self.study(metrics="delay at 5 R0", remove=["Damage Zone"])
        cases = s.cases()
        references = [s.reference_directory(c) for c in cases]
        # The references drop the damage zone, so the swept strength no longer differs: one per realization.
        self.assertEqual(len(set(references)), 3)
        self.assertEqual(references[0], references[3])
        text = s.scene_text(cases[0], reference=True)
        self.assertNotIn("Damage Zone", text)
        self.assertIn('name="Realization"', text)
        self.assertIn("Damage Zone", s.scene_text(cases[0]))

    def test_a_delay_needs_a_reference_and_a_removal_needs_its_target(self):
        with self.assertRaisesRegex(study.StudyError, "'delay at 5 R0'.*Reference"):
            self.study(metrics="delay at 5 R0")
        s = self.study(metrics="delay at 5 R0", remove=["Faults->none"])
        with self.assertRaisesRegex(study.StudyError, "'Faults->none'"):
            s.reference_directory(s.cases()[0])


class AccuracyMap(unittest.TestCase):
    def test_error_against_the_finest_group(self):
        groups = [{"ds": 100.0, "loop_wall_s mean": 10.0, "width mean": 410.0, "width std": 5.0, "width n": 3},
                  {"ds": 400.0, "loop_wall_s mean": 1.0, "width mean": 470.0, "width std": 9.0, "width n": 3},
                  {"ds": 200.0, "loop_wall_s mean": 3.0, "width mean": 430.0, "width std": 6.0, "width n": 3},
                  {"ds": None, "loop_wall_s mean": 3.0, "width mean": 1.0}]
        rows = accuracy_map.map_rows(groups, "ds", ["width"])
        self.assertEqual([r[0] for r in rows], [400.0, 200.0, 100.0])  # coarse to fine
        self.assertEqual([r[2]["width"][3] for r in rows], [60.0, 20.0, 0.0])
        self.assertEqual(rows[0][1], 1.0)
        table = accuracy_map.markdown(rows, "ds", ["width"], r0=1200.0)
        self.assertIn("| 400 | 3 | 1 | 470 ± 9 (3) |", table)

def write_scene_beside(run, stress="", zone=""):
    """The case's scene.xml beside its results folder (what the branch metric reads for Psi and f_s)."""
    with open(os.path.join(os.path.dirname(run), "scene.xml"), "w") as f:
        f.write('<ParameterList name="Scene"><ParameterList name="Initial Stress">' + stress +
                '</ParameterList><ParameterList name="Damage Zone"><ParameterList name="Interface Law">' + zone +
                "</ParameterList></ParameterList></ParameterList>")


def write_trace_segments(directory, segments, broken):
    """traces.h5 of the given segments ((x0, y0, x1, y1) rows), all weakened, broken where `broken` says."""
    seg = np.asarray(segments, float).reshape(-1, 4)
    with h5py.File(os.path.join(directory, "traces.h5"), "w") as f:
        f["points"] = seg.reshape(-1, 2)
        f["weakening_time"] = np.full((len(seg), 1), 0.5)
        f["break_time"] = np.where(np.asarray(broken, bool), 0.7, -1.0).reshape(-1, 1)
        f["damage_type"] = np.zeros((len(seg), 1))


class KinkBranch(Work):
    R0 = 500.0

    def case(self, psi=None):
        run = self.folder("case/output")
        alpha = math.radians(10.0)
        nodes = polyline([(-5000.0, 0.0), (0.0, 0.0), (5000.0 * math.cos(alpha), 5000.0 * math.sin(alpha))])
        write_fault(run, nodes, np.where(nodes[:, 0] <= 0.0, (nodes[:, 0] + 5000.0) / 3000.0, -1.0))
        write_scene_beside(run, "" if psi is None else f'<Parameter name="Psi" type="double" value="{psi}"/>')
        return run

    def test_a_straight_branch_from_the_kink(self):
        # 50 broken traces of 20 m in a chain from (10, -5) at -30 deg: 1000 m; others away from the kink.
        run = self.case()
        d = np.array([math.cos(math.radians(-30.0)), math.sin(math.radians(-30.0))])
        start = np.array([10.0, -5.0])
        chain = [np.concatenate([start + 20.0 * k * d, start + 20.0 * (k + 1) * d]) for k in range(50)]
        loose = [[-3000.0, 200.0, -2990.0, 210.0], [-2000.0, -300.0, -1990.0, -310.0]]
        write_trace_segments(run, chain + loose, [True] * 50 + [True, False])
        # From the kink straight to a chain vertex within reach (0.5 R0), then along the chain: the shortest such
        # route to the tip.
        routes = [np.hypot(*(start + 20.0 * j * d)) + 20.0 * (50 - j) for j in range(51)
                  if np.hypot(*(start + 20.0 * j * d)) <= 0.5 * self.R0]
        self.assertAlmostEqual(sm.evaluate("branch length in R0", run, self.R0), min(routes) / self.R0, places=6)
        tip = start + 1000.0 * d
        angle = math.degrees(math.atan2(tip[1], tip[0]))  # from the kink to the tip: -29.96 deg
        self.assertAlmostEqual(sm.evaluate("branch angle", run, self.R0), angle, places=9)
        # Coulomb planes at -60 +- (45 - atan(0.6) / 2) deg: the nearer is -60 + 29.52 = -30.48 deg.
        expected = abs(angle - (-60.0 + 45.0 - 0.5 * math.degrees(math.atan(0.6))))
        self.assertAlmostEqual(sm.evaluate("branch angle to conjugate planes", run, self.R0), expected, places=9)
        # With sigma_1 at -40 deg (Psi = 40) the nearer plane is -40 + 29.52 = -10.48 deg.
        run = self.case(psi=40.0)
        write_trace_segments(run, chain, [True] * 50)
        self.assertAlmostEqual(sm.evaluate("branch angle to conjugate planes", run, self.R0),
                               abs(angle - (-40.0 + 45.0 - 0.5 * math.degrees(math.atan(0.6)))), places=9)

    def test_no_branch_without_broken_traces_near_the_kink(self):
        run = self.case()
        write_trace_segments(run, [[-3000.0, 200.0, -2990.0, 210.0]], [True])
        self.assertEqual(sm.evaluate("branch length in R0", run, self.R0), 0.0)
        self.assertIsNone(sm.evaluate("branch angle", run, self.R0))


class StepJump(Work):
    DC = 0.25

    def case(self, second_arrival, final_slip=None):
        """The main fault ruptures from x = 0 at 3000 m/s; the step's slip grows at 1 m/s from its arrival time
        (or stays below `final_slip`), and its rupture_time is the arrival (the 1 mm/s threshold) either way."""
        run = self.folder("case/output")
        main = polyline([(-5000.0, 0.0), (5000.0, 0.0)])
        step = polyline([(2500.0, -600.0), (12500.0, -600.0)])
        write_fault(run, main, np.abs(main[:, 0]) / 3000.0, name="main")
        arrival = np.array([second_arrival(x) for x in step[:, 0]])
        write_fault(run, step, arrival, name="step", mode="a")
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            time = np.array(f["main/time"])
            f["main/slip"][...] = np.maximum(time[:, None] - np.abs(main[:, 0])[None] / 3000.0, 0.0)
            slip = np.maximum(time[:, None] - arrival[None], 0.0)
            del f["step/slip"]
            f["step/slip"] = slip if final_slip is None else np.minimum(slip, final_slip)
        faults = "".join(f'<ParameterList name="{n}"><Parameter name="Dc" type="double" value="{self.DC}"/>'
                         "</ParameterList>" for n in ("main", "step"))
        with open(os.path.join(self.work, "case", "scene.xml"), "w") as f:
            f.write(f'<ParameterList name="Scene"><ParameterList name="Faults">{faults}</ParameterList>'
                    "</ParameterList>")
        return run

    def test_a_jump_and_its_delay(self):
        # The main fault's rupture reaches its +x end (5000 m) at 5/3 s; the step starts slipping at x = 4000 m
        # 0.4 s later at 1 m/s, so it passes D_c = 0.25 m another 0.25 s later.
        run = self.case(lambda x: 5000.0 / 3000.0 + 0.4 + abs(x - 4000.0) / 3000.0)
        self.assertIs(sm.evaluate("jumps step", run, 1000.0), True)
        self.assertAlmostEqual(sm.evaluate("jump delay", run, 1000.0), 0.4 + self.DC, places=9)

    def test_waves_that_cross_the_threshold_are_no_jump(self):
        # The step's slip rate crosses 1 mm/s (its rupture_time is set) but it slips 5 cm at most: no rupture.
        run = self.case(lambda x: 5000.0 / 3000.0 + 0.4, final_slip=0.05)
        self.assertIs(sm.evaluate("jumps step", run, 1000.0), False)
        self.assertIsNone(sm.evaluate("jump delay", run, 1000.0))

    def test_no_jump(self):
        run = self.case(lambda x: -1.0)
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            f["step/slip"][...] = 0.0
        self.assertIs(sm.evaluate("jumps step", run, 1000.0), False)
        # Before either fault has ruptured (a run cut short): no jump, no delay.
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            f["main/slip"][...] = 0.0
        self.assertIs(sm.evaluate("jumps step", run, 1000.0), False)
        self.assertIsNone(sm.evaluate("jump delay", run, 1000.0))


    def test_tip_damage_towards_the_step(self):
        # The step lies at y = -600 beyond the main fault's +x tip (5000, 0). Within 4 R0 = 4000 m of the tip: 3
        # traces below the main fault's line (towards the step), 1 above; the ones far from the tip (around x =
        # -4000, and at 12000) do not count, nor does an interface that never weakened.
        run = self.case(lambda x: 5000.0 / 3000.0 + 0.4 + abs(x - 4000.0) / 3000.0)
        near = [(5500.0, -300.0), (4000.0, -1000.0), (7000.0, -2500.0), (6000.0, 800.0)]
        far = [(-4000.0, -200.0), (-4000.0, 300.0), (-4500.0, 300.0), (12000.0, 200.0)]
        write_traces(run, near + far + [(5200.0, 400.0)], weakened=[True] * 8 + [False])
        self.assertAlmostEqual(sm.evaluate("tip damage towards step", run, 1000.0), 0.75, places=12)
        # the same traces mirrored to the other side: the share of the other side
        write_traces(run, [(x, -y) for x, y in near + far])
        self.assertAlmostEqual(sm.evaluate("tip damage towards step", run, 1000.0), 0.25, places=12)
        # nothing weakened near the tip: no share, with a reason
        write_traces(run, far)
        with self.assertRaisesRegex(sm.MetricError, "within 4.0 R0 of the first fault's tip"):
            sm.evaluate("tip damage towards step", run, 1000.0)


class RoughFault(Work):
    R0 = 1000.0
    A, WAVELENGTH = 50.0, 4000.0  # y = A sin(2 pi x / wavelength): slopes up to 4.5 deg

    def case(self, stop=None, sliding=None):
        run = self.folder("case")
        k = 2.0 * math.pi / self.WAVELENGTH
        x = np.linspace(-10000.0, 10000.0, 801)
        y = self.A * np.sin(k * x)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
        nodes = np.column_stack([x, y, s])
        arrival = np.abs(x) / 3000.0
        if stop is not None:
            arrival[x > stop] = -1.0
        write_fault(run, nodes, arrival)
        slope = np.degrees(np.arctan(self.A * k * np.cos(k * x)))
        normal = np.full(len(x), -40e6)
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            f["fault/shear_traction"] = np.vstack([np.zeros(len(x)), (0.3 + 0.01 * slope) * 40e6])
            f["fault/normal_traction"] = np.vstack([normal, normal])
            # Stopped everywhere at the last record, except where `sliding` says (1 m/s, above the threshold).
            rate = np.where(sliding(x), 1.0, 0.0) if sliding else np.zeros(len(x))
            f["fault/slip_rate"] = np.vstack([np.ones(len(x)), rate])
        return run, slope

    def test_arrest_and_extent(self):
        run, _ = self.case(stop=6000.0)
        self.assertIs(sm.evaluate("ruptures whole fault", run, self.R0), False)
        self.assertAlmostEqual(sm.evaluate("rupture extent in R0", run, self.R0), 16.0, delta=0.06)
        run, _ = self.case()
        self.assertIs(sm.evaluate("ruptures whole fault", run, self.R0), True)

    def test_residual_ratio_follows_the_slope(self):
        # tau / -sigma_n = 0.3 + 0.01 x slope (deg): mean 0.3 over whole wavelengths, spread 0.01 x the slope's.
        run, slope = self.case()
        self.assertAlmostEqual(sm.evaluate("residual ratio mean", run, self.R0), 0.3, delta=1e-4)
        self.assertAlmostEqual(sm.evaluate("residual ratio std", run, self.R0), 0.01 * np.std(slope, ddof=1),
                               delta=1e-4)
        self.assertGreater(sm.evaluate("residual ratio slope correlation", run, self.R0), 0.999)

    def test_residual_ratio_counts_only_the_stopped_points(self):
        # Still sliding on x > 0 at the end: only the points on x <= 0 count.
        run, slope = self.case(sliding=lambda x: x > 0.0)
        x = np.linspace(-10000.0, 10000.0, 801)
        expected = np.mean(0.3 + 0.01 * slope[x <= 0.0])
        self.assertAlmostEqual(sm.evaluate("residual ratio mean", run, self.R0), expected, places=9)
        run, _ = self.case(sliding=lambda x: x > -1e9)
        with self.assertRaisesRegex(sm.MetricError, "have stopped sliding at the end of the run"):
            sm.evaluate("residual ratio mean", run, self.R0)

    def test_residual_stresses_count_every_ruptured_point(self):
        # Still sliding on x > 0: the stresses count every ruptured point, the stopped share only those on x <= 0.
        run, slope = self.case(sliding=lambda x: x > 0.0)
        x = np.linspace(-10000.0, 10000.0, 801)
        shear = (0.3 + 0.01 * slope) * 40.0  # MPa
        self.assertAlmostEqual(sm.evaluate("residual shear mean", run, self.R0), shear.mean(), places=9)
        self.assertAlmostEqual(sm.evaluate("residual shear std", run, self.R0), shear.std(ddof=1), places=9)
        self.assertGreater(sm.evaluate("residual shear slope correlation", run, self.R0), 0.999)
        self.assertAlmostEqual(sm.evaluate("residual normal mean", run, self.R0), 40.0, places=9)
        self.assertAlmostEqual(sm.evaluate("residual normal std", run, self.R0), 0.0, places=9)
        self.assertIsNone(sm.evaluate("residual normal slope correlation", run, self.R0))  # no spread: none
        self.assertAlmostEqual(sm.evaluate("stopped share", run, self.R0), np.mean(x <= 0.0), places=12)
        self.assertEqual(sm.evaluate("opened share", run, self.R0), 0.0)  # compressed everywhere
        # 1 m/s on x > 0 (400 of the 801 points), 0 elsewhere: the median of the ruptured points' rates is 0;
        # sliding on x > -5000 (600 of them) it is 1 m/s
        self.assertEqual(sm.evaluate("median slip rate at end", run, self.R0), 0.0)
        run, _ = self.case(sliding=lambda x: x > -5000.0)
        self.assertEqual(sm.evaluate("median slip rate at end", run, self.R0), 1.0)
        # only the first half ruptured (x > 6000 never did): the share is of the ruptured points
        run, _ = self.case(stop=6000.0, sliding=lambda x: x > 0.0)
        self.assertAlmostEqual(sm.evaluate("stopped share", run, self.R0),
                               np.sum(x <= 0.0) / np.sum(x <= 6000.0), places=12)

    def test_prestress_statistics_read_the_first_record(self):
        # At t = 0: -sigma_n = 40 + 0.5 x slope (deg) MPa and tau = 16 - 0.2 x slope; the last record as in case().
        run, slope = self.case()
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            normal, shear = np.array(f["fault/normal_traction"]), np.array(f["fault/shear_traction"])
            normal[0], shear[0] = -(40.0 + 0.5 * slope) * 1e6, (16.0 - 0.2 * slope) * 1e6
            del f["fault/normal_traction"], f["fault/shear_traction"]
            f["fault/normal_traction"], f["fault/shear_traction"] = normal, shear
        self.assertAlmostEqual(sm.evaluate("prestress normal std", run, self.R0), 0.5 * np.std(slope, ddof=1),
                               places=9)
        self.assertAlmostEqual(sm.evaluate("prestress normal slope correlation", run, self.R0), 1.0, places=9)
        self.assertAlmostEqual(sm.evaluate("prestress shear std", run, self.R0), 0.2 * np.std(slope, ddof=1),
                               places=9)
        self.assertAlmostEqual(sm.evaluate("prestress shear slope correlation", run, self.R0), -1.0, places=9)
        # the residual ones still read the last record: a uniform compression there
        self.assertAlmostEqual(sm.evaluate("residual normal std", run, self.R0), 0.0, places=9)

    def test_open_points_count_in_the_stresses_not_in_the_ratio(self):
        # At the end the points with x > 5000 have opened (sigma_n = +1 MPa): a quarter of the fault.
        run, slope = self.case()
        x = np.linspace(-10000.0, 10000.0, 801)
        with h5py.File(os.path.join(run, "faults.h5"), "a") as f:
            normal = np.array(f["fault/normal_traction"])
            normal[-1][x > 5000.0] = 1e6
            del f["fault/normal_traction"]
            f["fault/normal_traction"] = normal
        opened = x > 5000.0
        self.assertAlmostEqual(sm.evaluate("opened share", run, self.R0), opened.mean(), places=12)
        self.assertAlmostEqual(sm.evaluate("residual normal mean", run, self.R0),
                               np.mean(np.where(opened, -1.0, 40.0)), places=9)
        self.assertAlmostEqual(sm.evaluate("residual ratio mean", run, self.R0),
                               np.mean(0.3 + 0.01 * slope[~opened]), places=9)

    def test_damage_in_bins_of_slope(self):
        # Weakened traces 100 m off the fault only where the slope is between 2 and 4 deg.
        run, slope = self.case()
        x = np.linspace(-10000.0, 10000.0, 801)
        k = 2.0 * math.pi / self.WAVELENGTH
        chosen = x[(slope > 2.3) & (slope < 3.7)]
        mid = np.column_stack([chosen, self.A * np.sin(k * chosen) + 100.0])
        write_traces(run, mid)
        density = dict((c, v) for c, v in sm.evaluate("weakened per km against slope", run, self.R0))
        width = dict((c, v) for c, v in sm.evaluate("zone width against slope", run, self.R0))
        self.assertGreater(density[3.0], 0.0)
        for centre in (-6.0, -3.0, -1.5, -0.5, 0.5, 1.5, 6.0):
            self.assertIn(density[centre], (0.0, None), centre)
        self.assertAlmostEqual(width[3.0], 100.0, delta=2.0)

    def test_damage_in_bins_of_curvature(self):
        # y = A sin(k x) turns at A k^2 sin(k x) (1/m, small slopes): up to 0.123 per km. Traces 100 m off the
        # fault only where it turns counter-clockwise by more than 0.105 per km: all in the bin 0.1-0.2 per km.
        run, _ = self.case()
        x = np.linspace(-10000.0, 10000.0, 801)
        k = 2.0 * math.pi / self.WAVELENGTH
        turn = -self.A * k * k * np.sin(k * x) * 1e3
        chosen = x[turn > 0.105]
        mid = np.column_stack([chosen, self.A * np.sin(k * chosen) - 100.0])
        write_traces(run, mid)
        density = dict((c, v) for c, v in sm.evaluate("weakened per km against curvature", run, self.R0))
        width = dict((c, v) for c, v in sm.evaluate("zone width against curvature", run, self.R0))
        self.assertEqual(sorted(density), [-0.3, -0.15, -0.075, -0.025, 0.025, 0.075, 0.15, 0.3])
        self.assertGreater(density[0.15], 0.0)
        for centre in (-0.15, -0.075, -0.025, 0.025, 0.075):
            self.assertEqual(density[centre], 0.0, centre)
        self.assertAlmostEqual(width[0.15], 100.0, delta=2.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
