#!/usr/bin/env python3
"""One tiny case of each study of the paper's open questions (input/studies/kink_angle*.xml, stepover_jump*.xml,
rough_ensemble*.xml: STUDY_NAMES; docs/open-questions.md), run end to end through scripts/study.py: the study's
first case (the first value of every sweep) on a coarse mesh for a short time, so that what the full study will do
(generate the scene, run it, evaluate every metric, write the table) is exercised in seconds. A metric that does not
apply to so short a run (no bend reached yet) must be None with its reason in case.json, never an error.
Run: /usr/bin/python3 tests/app/test_open_question_studies.py [--fracas PATH]"""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import harness

STUDIES = os.path.join(harness.HERE, "..", "..", "input", "studies")
SCRIPTS = os.path.join(harness.HERE, "..", "..", "scripts")
TINY = " -ds 250 -end-time 1"  # appended to the Generator's arguments: the later option wins


def tiny_study(path, work):
    """The study at `path` cut to its first case, coarse and short, with its folder in `work`."""
    root = ET.parse(path).getroot()
    for p in root.iter("Parameter"):
        if p.get("name") == "Arguments":
            p.set("value", p.get("value") + TINY)
        elif p.get("name") == "Values":
            p.set("value", "{" + p.get("value").strip("{}").split(",")[0].strip() + "}")
        elif p.get("name") == "Directory":
            p.set("value", os.path.join(work, "studies"))
    tiny = os.path.join(work, os.path.basename(path))
    ET.ElementTree(root).write(tiny)
    return tiny, [m.strip() for m in next(p for p in root.iter("Parameter") if p.get("name") == "Metrics")
                  .get("value").split(",")]


class OpenQuestionStudies(harness.WorkDirTest):
    def run_tiny(self, name):
        tiny, metrics = tiny_study(os.path.join(STUDIES, name + ".xml"), self.work)
        result = subprocess.run([sys.executable, os.path.join(SCRIPTS, "study.py"), "run", tiny,
                                 "--fracas", harness.options().fracas], capture_output=True, text=True, timeout=600)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        directory = os.path.join(self.work, "studies", name)
        with open(os.path.join(directory, "table.json")) as f:
            rows = json.load(f)
        self.assertEqual(len(rows), 1)
        self.assertEqual(rows[0]["status"], "finished", rows[0])
        with open(os.path.join(directory, "case_0", "case.json")) as f:
            record = json.load(f)
        for m in metrics:
            self.assertIn(m, rows[0])
            if record["metrics"][m] is None and m not in NONE_WITHOUT_ERROR:
                self.assertIn(m, record.get("metric_errors", {}), f"{m} is None without a reason")
        return rows[0], record

    def test_kink_angle(self):
        row, _ = self.run_tiny("kink_angle")
        # 1 s is far too short to reach the bend 10.5 km from the patch: the rupture has not passed it.
        self.assertIs(row["passes bend"], False)

    def test_kink_angle_at_a_second_depth(self):
        row, _ = self.run_tiny("kink_angle_depth")
        self.assertIs(row["passes bend"], False)
        # the generator moved the scene to 1200.48 m: half the kink table's sigma_n, so twice its R0 (552 m)
        case = os.path.join(self.work, "studies", "kink_angle_depth", "case_0")
        with open(os.path.join(case, "scene.xml")) as f:
            self.assertIn('name="Depth" type="double" value="1200.48"', f.read())
        with open(os.path.join(case, "output", "summary.json")) as f:
            r0 = json.load(f)["faults"]["fault"]["R0_m"]
        self.assertAlmostEqual(r0 / 552.2, 2.0, delta=0.01)

    def test_stepover_jump(self):
        row, _ = self.run_tiny("stepover_jump")
        self.assertIs(row["jumps step"], False)  # 1 s: the front is still far from the tips

    def test_rough_ensemble(self):
        row, _ = self.run_tiny("rough_ensemble")
        self.assertIs(row["ruptures whole fault"], False)
        self.assertIsInstance(row["rupture extent in R0"], float)

    def test_every_other_study(self):
        # The finer sweeps, realizations, resolved and longer runs of the same questions: each study file's
        # first case runs and gives every metric or a reason (the stepover_jump_resolved one through its zipped
        # group of sweeps).
        files = [f[:-4] for f in os.listdir(STUDIES) if f.endswith(".xml") and is_open_question_study(f)]
        self.assertEqual(sorted(files), sorted(STUDY_NAMES))
        for name in sorted(set(STUDY_NAMES) - {"kink_angle", "kink_angle_depth", "stepover_jump", "rough_ensemble"}):
            with self.subTest(study=name):
                self.run_tiny(name)


def is_open_question_study(name):
    """Whether input/studies/<name>'s header comment says it belongs to docs/open-questions.md."""
    with open(os.path.join(STUDIES, name)) as f:
        return "Open question" in f.read(400)


# Every study file of docs/open-questions.md.
STUDY_NAMES = ["kink_angle", "kink_angle_fine_elastic", "kink_angle_fine_damage", "kink_angle_critical_realizations",
               "kink_angle_resolution", "kink_angle_depth", "kink_angle_depth_scaled", "kink_angle_depth_scaled_fine",
               "stepover_jump", "stepover_jump_realizations", "stepover_jump_resolved", "rough_ensemble",
               "rough_ensemble_resolved", "rough_ensemble_long", "rough_ensemble_rest"]

# Metrics that are None by definition where the run gives them nothing to measure (no jump: no delay; no
# broken trace at the kink: no branch angle), without a MetricError.
NONE_WITHOUT_ERROR = {"jump delay", "branch angle", "branch angle to conjugate planes", "rupture time at 5 R0",
                      "residual ratio slope correlation", "residual shear slope correlation",
                      "residual normal slope correlation", "prestress shear slope correlation",
                      "prestress normal slope correlation", "zone width"}

if __name__ == "__main__":
    harness.main()
