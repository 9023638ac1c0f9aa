"""The study driver (scripts/study.py): its metrics on synthetic results with known answers (more in
test_study_metrics.py), a two-case study of a quick scene run end to end, resumed, extended by a case, and written
as a Slurm job array, and two mesh realizations of the damage scene against their reference runs."""
import json
import math
import os
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

import harness

SCRIPTS = os.path.join(harness.HERE, "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import study_metrics  # noqa: E402

R0 = 1194.0


def synthetic_results(directory, speed, weakened, broken):
    """faults.h5 of a 24 km straight fault whose rupture runs at `speed` both ways from x = 0, and traces.h5
    listing `weakened` interfaces of which the first `broken` broke."""
    os.makedirs(directory, exist_ok=True)
    x = np.arange(-12000.0, 12000.1, 100.0)
    with h5py.File(os.path.join(directory, "faults.h5"), "w") as f:
        g = f.create_group("fault")
        g["nodes"] = np.column_stack([x, np.zeros_like(x), x + 12000.0])
        g["time"] = np.arange(0.0, 5.0, 0.01)
        g["step"] = np.arange(500)
        g["rupture_time"] = np.abs(x) / speed
        g.attrs["rupture_threshold"] = 1e-3
    with h5py.File(os.path.join(directory, "traces.h5"), "w") as f:
        # Interface k: a 50 m segment across x = 100 k - 5000 at y = (k + 1) x 25 m, alternately above and below
        # the fault; every fourth one tensile.
        y = np.array([(k + 1) * 25.0 * (1 if k % 2 else -1) for k in range(weakened)])
        x = 100.0 * np.arange(weakened) - 5000.0
        f["points"] = np.column_stack([np.repeat(x, 2), np.column_stack([y - 25.0, y + 25.0]).ravel()])
        f["weakening_time"] = np.linspace(0.1, 1.0, weakened).reshape(-1, 1)
        f["break_time"] = np.array([0.5 if k < broken else -1.0 for k in range(weakened)]).reshape(-1, 1)
        f["damage_type"] = np.array([1.0 if k % 4 == 0 else 0.0 for k in range(weakened)]).reshape(-1, 1)


class Metrics(harness.WorkDirTest):
    def test_rupture_time_of_a_front_at_known_speed(self):
        synthetic_results(self.work, 3000.0, 0, 0)
        for n in (5, 10):
            self.assertAlmostEqual(study_metrics.evaluate(f"rupture time at {n} R0", self.work, R0),
                                   n * R0 / 3000.0, places=9)

    def test_traces_per_km_of_fault(self):
        synthetic_results(self.work, 3000.0, 36, 12)  # 24 km of fault
        self.assertAlmostEqual(study_metrics.evaluate("weakened per km", self.work, R0), 1.5, places=12)
        self.assertAlmostEqual(study_metrics.evaluate("broken per km", self.work, R0), 0.5, places=12)
        # Every synthetic trace is 50 m long: 36 x 50 m and 12 x 50 m over 24 km.
        self.assertAlmostEqual(study_metrics.evaluate("weakened length per km", self.work, R0), 75.0, places=9)
        self.assertAlmostEqual(study_metrics.evaluate("broken length per km", self.work, R0), 25.0, places=9)
        # 36 and 12 traces over 24 km of fault: per R0 of fault, 36 / (24000 / R0) and 12 / (24000 / R0).
        self.assertAlmostEqual(study_metrics.evaluate("weakened per R0", self.work, R0), 36 * R0 / 24000.0, places=12)
        self.assertAlmostEqual(study_metrics.evaluate("broken per R0", self.work, R0), 12 * R0 / 24000.0, places=12)

    def test_zone_width_and_tensile_share(self):
        synthetic_results(self.work, 3000.0, 40, 0)  # midpoints 25, 50, ..., 1000 m from the fault
        expected = np.percentile(25.0 * np.arange(1, 41), 90)
        self.assertAlmostEqual(study_metrics.evaluate("zone width", self.work, R0), expected, places=9)
        self.assertAlmostEqual(study_metrics.evaluate("tensile share", self.work, R0), 0.25, places=12)

    def test_a_sub_rayleigh_front_has_no_transition(self):
        synthetic_results(self.work, 2500.0, 0, 0)
        self.assertIsNone(study_metrics.evaluate("front transition", self.work, R0))

    def test_an_unknown_metric_is_refused_by_name(self):
        with self.assertRaisesRegex(study_metrics.MetricError, "'speed of light'"):
            study_metrics.parse("speed of light")


INPUT = os.path.abspath(os.path.join(harness.HERE, "..", "..", "input"))
SHORT = [("Time->End time", 3.0), ("Output->Interval", 3.0)]  # every case 3 s, fields only at the start and end


class Driver(harness.WorkDirTest):
    def study(self, values, extra=""):
        text = harness.study_xml("two_sizes", [("ds", "Mesh->Fine element size", values)],
                                 "rupture time at 2 R0" + extra, base=os.path.join(INPUT, "planar_s1.0_quick.xml"),
                                 sets=SHORT, run={"Parallel cases": 2})
        return harness.write_scene(self.work, "study.xml", text)

    def run_study(self, *args):
        return subprocess.run([sys.executable, os.path.join(SCRIPTS, "study.py"), *args,
                               "--fracas", harness.options().fracas], capture_output=True, text=True, timeout=600)

    def test_two_cases_run_resume_and_extend(self):
        path = self.study([460.0, 345.0])
        first = self.run_study("run", path)
        self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
        directory = os.path.join(self.work, "studies", "two_sizes")
        with open(os.path.join(directory, "table.json")) as f:
            rows = json.load(f)
        self.assertEqual([r["ds"] for r in rows], [460.0, 345.0])
        for r in rows:
            self.assertEqual(r["status"], "finished")
            self.assertGreater(r["steps"], 0)
            self.assertGreater(r["loop_wall_s"], 0.0)
            self.assertTrue(r["commit"])
            # The rupture reaches 2 R0 (2388 m, 840 m past the patch edge) within the 3 s of the cases.
            self.assertIsNotNone(r["rupture time at 2 R0"], r)
            self.assertTrue(0.0 < r["rupture time at 2 R0"] < 3.0, r)  # R0 from the run's summary.json
        self.assertGreater(rows[1]["steps"], rows[0]["steps"], "the finer mesh takes the smaller step")
        self.assertTrue(os.path.isfile(os.path.join(directory, "table.csv")))
        self.assertTrue(os.path.isfile(os.path.join(directory, "table.png")))
        stamps = [os.path.getmtime(os.path.join(directory, f"case_{k}", "case.json")) for k in (0, 1)]

        again = self.run_study("run", path)
        self.assertIn("2 finished, running 0", again.stdout)
        self.assertEqual(stamps, [os.path.getmtime(os.path.join(directory, f"case_{k}", "case.json")) for k in (0, 1)])

        grown = self.run_study("run", self.study([460.0, 345.0, 690.0]))
        self.assertIn("3 cases, 2 finished, running 1", grown.stdout)

        slurm = self.run_study("slurm", path)
        self.assertEqual(slurm.returncode, 0, slurm.stderr)
        with open(os.path.join(directory, "slurm.sh")) as f:
            script = f.read()
        self.assertIn("#SBATCH --array=0-2", script)  # the grown study: three cases
        self.assertIn("run-case", script)

    def test_realizations_against_a_reference_without_damage(self):
        # Two mesh realizations of the quick damage scene for 3 s, each against its own scene without the damage
        # zone (the Reference), and the table over the realizations.
        text = harness.study_xml("two_sizes", [("realization", "Mesh->Realization", [1, 2])],
                                 "rupture time at 2 R0, delay at 2 R0, off-fault friction / fault friction",
                                 base=os.path.join(INPUT, "planar_s1.0_damage_quick.xml"), sets=SHORT,
                                 remove=["Damage Zone"], run={"Parallel cases": 2})
        path = harness.write_scene(self.work, "study.xml", text)
        result = self.run_study("run", path)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        directory = os.path.join(self.work, "studies", "two_sizes")
        references = sorted(d for d in os.listdir(directory) if d.startswith("reference_"))
        self.assertEqual(len(references), 2, "one reference run per realization")
        with open(os.path.join(directory, "table.json")) as f:
            rows = json.load(f)
        delays = [r["delay at 2 R0"] for r in rows]
        for r in rows:
            self.assertEqual(r["status"], "finished", r)
            self.assertIsInstance(r["delay at 2 R0"], float)
            self.assertTrue(-1.0 < r["delay at 2 R0"] < 1.0, r)
            self.assertTrue(0.0 <= r["off-fault friction / fault friction"] < 1.0, r)
        with open(os.path.join(directory, "table_by_group.json")) as f:
            groups = json.load(f)
        self.assertEqual(len(groups), 1)
        self.assertEqual(groups[0]["realizations"], [1, 2])
        self.assertEqual(groups[0]["delay at 2 R0 n"], 2)
        self.assertAlmostEqual(groups[0]["delay at 2 R0 mean"], sum(delays) / 2, places=12)
        self.assertAlmostEqual(groups[0]["delay at 2 R0 std"], abs(delays[0] - delays[1]) / 2 ** 0.5, places=12)
        stamps = [os.path.getmtime(os.path.join(directory, d, "reference.json")) for d in references]
        again = self.run_study("run", path)
        self.assertIn("2 finished, running 0", again.stdout)
        self.assertEqual(stamps, [os.path.getmtime(os.path.join(directory, d, "reference.json")) for d in references])

        # A metric added to the study later is evaluated on the finished cases' results, without running them.
        logs = [os.path.getmtime(os.path.join(directory, f"case_{k}", "fracas.log")) for k in (0, 1)]
        with open(path) as f:
            grown = f.read().replace("off-fault friction / fault friction", "off-fault friction / fault friction, "
                                     "weakened length per km, delay at 3 R0")
        harness.write_scene(self.work, "study.xml", grown)
        table = self.run_study("table", path)
        self.assertEqual(table.returncode, 0, table.stdout + table.stderr)
        self.assertEqual(logs, [os.path.getmtime(os.path.join(directory, f"case_{k}", "fracas.log")) for k in (0, 1)])
        with open(os.path.join(directory, "table.json")) as f:
            rows = json.load(f)
        for k, r in enumerate(rows):
            # The weakened length per km, summed here from the case's own files.
            results = study_metrics.results_directory(os.path.join(directory, f"case_{k}"))
            with h5py.File(os.path.join(results, "traces.h5"), "r") as f:
                ends = np.array(f["points"]).reshape(-1, 2, 2)
                weakened = np.array(f["weakening_time"]).reshape(-1) >= 0
            with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
                nodes = np.array(f["fault/nodes"])
            length = np.sum(np.hypot(*(ends[:, 1] - ends[:, 0]).T)[weakened])
            fault_km = np.sum(np.hypot(np.diff(nodes[:, 0]), np.diff(nodes[:, 1]))) / 1000.0
            self.assertAlmostEqual(r["weakened length per km"], length / fault_km, places=9)
            self.assertIsInstance(r["delay at 3 R0"], float)

    def test_an_unknown_metric_fails_before_any_run(self):
        result = self.run_study("run", self.study([460.0], extra=", speed of light"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("unknown metric 'speed of light'", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.work, "studies")))

def kink_study(alphas=(10.0, -12.5), sweeps=None, **source):
    """Two bend angles x damage on and off x two realizations (8 cases) of the kink that fault_geometry.py
    generates; or, with `sweeps`, those sweeps x the two realizations of the scene `source` names."""
    if sweeps is None:
        sweeps = [("alpha", "Generator->alpha", list(alphas)), ("damage", "Generator->damage", [True, False])]
        source = source or {"generator": "kink -quick -bend 5000"}
    return harness.study_xml("kinks", sweeps + [("realization", "Mesh->Realization", [1, 2])], "passes bend",
                             **source)


def scene_value(root, path):
    """The value of the parameter `A->B->name` of a scene tree: a list for an array, else int or float."""
    *lists, name = path.split("->")
    node = root
    for sub in lists:
        node = next(c for c in node.findall("ParameterList") if c.get("name") == sub)
    p = next(c for c in node.findall("Parameter") if c.get("name") == name)
    if p.get("type").startswith("Array"):
        return [float(x) for x in p.get("value").strip("{}").split(",")]
    return int(p.get("value")) if p.get("type") == "int" else float(p.get("value"))


def scene_text_of(path):
    with open(path) as f:
        return f.read()


class GeneratedGeometry(harness.WorkDirTest):
    """A study whose cases are scenes of scripts/fault_geometry.py, swept over its options (no fracas run)."""

    def scenes(self, text):
        path = harness.write_scene(self.work, "study.xml", text)
        result = subprocess.run([sys.executable, os.path.join(SCRIPTS, "study.py"), "scenes", path],
                                capture_output=True, text=True, timeout=120)
        return result, path

    def test_each_case_gets_the_geometry_it_asks_for(self):
        result, _ = self.scenes(kink_study())
        self.assertEqual(result.returncode, 0, result.stderr)
        paths = result.stdout.split()
        self.assertEqual(len(paths), 8)
        cases = [(alpha, damage, r) for alpha in (10.0, -12.5) for damage in (True, False) for r in (1, 2)]
        for path, (alpha, damage, realization) in zip(paths, cases):
            root = ET.parse(path).getroot()
            points = scene_value(root, "Mesh->Lines->fault->Points")
            # The bend of 5000 m at alpha from the kink at the origin (the generator's convention).
            expected = [5000.0 * math.cos(math.radians(alpha)), 5000.0 * math.sin(math.radians(alpha))]
            self.assertEqual(points[2:4], [0.0, 0.0], path)
            for got, want in zip(points[4:6], expected):
                self.assertAlmostEqual(got, want, delta=1e-3)
            zone = [c for c in root.findall("ParameterList") if c.get("name") == "Damage Zone"]
            self.assertEqual(len(zone), 1 if damage else 0, path)
            self.assertEqual(scene_value(root, "Mesh->Realization"), realization)
        # The same study writes the same scenes again (a case's hash says whether it has run).
        texts = [scene_text_of(p) for p in paths]
        again, _ = self.scenes(kink_study())
        self.assertEqual(texts, [scene_text_of(p) for p in again.stdout.split()])
        # Realizations of one geometry differ only in the realization.
        self.assertNotEqual(texts[0], texts[1])
        self.assertEqual(texts[0].replace('name="Realization" type="int" value="1"', ""),
                         texts[1].replace('name="Realization" type="int" value="2"', ""))

    def test_a_generator_refusal_names_the_case(self):
        # Below -14.95 deg the bend's tau0 / sigma_n reaches f_s: the generator refuses, the study says why.
        result, _ = self.scenes(kink_study(alphas=(10.0, -20.0)))
        self.assertEqual(result.returncode, 2)
        self.assertIn("kink -quick -bend 5000 -alpha -20.0", result.stderr)
        self.assertIn("alpha must stay above", result.stderr)

    def test_a_sweep_over_base_scenes(self):
        # A depth series is one file per depth: the study sweeps its Base scene among files.
        files = [os.path.join(INPUT, "depth_series", f"planar_s1.0_damage_z{z}km.xml") for z in (2, 6)]
        depths = [("depth", "Base scene", files)]
        text = kink_study(sweeps=depths)
        result, path = self.scenes(text)
        self.assertEqual(result.returncode, 0, result.stderr)
        paths = result.stdout.split()
        self.assertEqual(len(paths), 4)  # the two files (outer) x realization 1, 2
        for path, (realization, z) in zip(paths, [(r, z) for z in (2000.0, 6000.0) for r in (1, 2)]):
            root = ET.parse(path).getroot()
            self.assertEqual(scene_value(root, "Initial Stress->Depth"), z)
            self.assertEqual(scene_value(root, "Mesh->Realization"), realization)
        # A Base scene and a sweep of it at once is refused.
        result, _ = self.scenes(kink_study(sweeps=depths, base=files[0]))
        self.assertEqual(result.returncode, 2)
        self.assertIn("one of a 'Base scene', a 'Generator' or a sweep of 'Base scene'", result.stderr)

    def test_a_zipped_group_pairs_its_values(self):
        # Two (bend, angle) cells zipped, times damage on and off, times the two realizations: 8 cases, not 16.
        cell = ("cell", None, [("bend", "Generator->bend", [4000.0, 6000.0]),
                               ("alpha", "Generator->alpha", [10.0, -12.5])])
        text = kink_study(sweeps=[cell, ("damage", "Generator->damage", [True, False])],
                          generator="kink -quick")
        result, _ = self.scenes(text)
        self.assertEqual(result.returncode, 0, result.stderr)
        paths = result.stdout.split()
        self.assertEqual(len(paths), 8)
        cases = [(bend, alpha) for bend, alpha in ((4000.0, 10.0), (6000.0, -12.5)) for _ in range(4)]
        for path, (bend, alpha) in zip(paths, cases):
            points = scene_value(ET.parse(path).getroot(), "Mesh->Lines->fault->Points")
            self.assertAlmostEqual(points[4], bend * math.cos(math.radians(alpha)), delta=1e-3)
            self.assertAlmostEqual(points[5], bend * math.sin(math.radians(alpha)), delta=1e-3)
        # Members of one group must have one length.
        uneven = ("cell", None, [("bend", "Generator->bend", [4000.0, 6000.0]), ("alpha", "Generator->alpha", [10.0])])
        result, _ = self.scenes(kink_study(sweeps=[uneven], generator="kink -quick"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("the zipped group 'cell' has sweeps of different lengths (bend: 2, alpha: 1)", result.stderr)

    def test_a_generator_option_needs_a_generator(self):
        text = kink_study(base=os.path.join(INPUT, "planar_s1.0_quick.xml"))
        result, _ = self.scenes(text)
        self.assertEqual(result.returncode, 2)
        self.assertIn("sets a generator option, but the study has a Base scene", result.stderr)


if __name__ == "__main__":
    harness.main()
