"""Hostile scenes, as a user (or a typo) would write them: a run never deletes what Fracas did not write, never
accepts a number that is not one, never finishes a wrong run with exit 0, and never restarts from a damaged
checkpoint or into another scene."""
import json
import os
import re
import subprocess
import time

import h5py
import numpy as np

import harness

QUICK_DAMAGE = os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_damage_quick.xml")
PULSE = os.path.join(harness.HERE, "..", "..", "input", "elastic_pulse.xml")


def read(path):
    with open(path) as f:
        return f.read()


def with_name(text, name):
    return text.replace('<Parameter name="Name" type="string" value="features"/>',
                        f'<Parameter name="Name" type="string" value="{name}"/>')


def with_parameter(text, sublist, xml):
    """`text` with one more parameter at the start of the top-level sublist `sublist`."""
    opening = f'<ParameterList name="{sublist}">'
    assert opening in text, sublist
    return text.replace(opening, opening + xml, 1)


def forced_step(text, dt):
    return with_parameter(text, "Time", f'<Parameter name="Time step" type="double" value="{dt}"/>'
                                        '<Parameter name="Force time step" type="bool" value="true"/>')


class HostileRun(harness.WorkDirTest):
    def fracas(self, text, *args, ranks=1, name="s.xml"):
        path = harness.write_scene(self.work, name, text)
        result = harness.run_fracas(list(args) + [path], ranks=ranks, cwd=self.work)
        return result, result.stdout + result.stderr

    def user_file(self, relative, content="years of work"):
        path = os.path.join(self.work, relative)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(content)
        return path


class OutputLocation(HostileRun):
    def test_a_name_with_a_path_is_refused_at_check_time_and_touches_nothing(self):
        thesis = self.user_file("userdata/thesis.txt")
        for name in ("../userdata", "../../userdata", "", ".", "..", "a/b"):
            for args in (["--check"], []):
                result, message = self.fracas(with_name(harness.scene_text("features.xml"), name), *args)
                self.assertEqual(result.returncode, 2, f"Name '{name}' {args}: {message}")
                self.assertIn("is not a plain name", message)
        self.assertEqual(read(thesis), "years of work")
        self.assertFalse(os.path.exists(os.path.join(self.work, "results")))

    def test_an_existing_directory_that_fracas_did_not_write_is_refused_and_kept(self):
        scenes = os.path.join(self.work, "scenes")
        thesis = self.user_file("scenes/thesis.txt")
        text = with_parameter(harness.scene_text("features.xml"), "Output",
                              f'<Parameter name="Directory" type="string" value="{scenes}"/>')
        scene = harness.write_scene(scenes, "s.xml", text)
        for args in (["--check"], []):
            result = harness.run_fracas(args + [scene], cwd=self.work)
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertIn(f"the output path {scenes} is a directory that Fracas did not write", result.stderr)
        self.assertEqual(read(thesis), "years of work")
        self.assertEqual(read(scene), text)

    def test_the_results_folder_itself_is_not_an_output_directory(self):
        # Output->Directory = results would replace every scene's results.
        harness.run_fracas([harness.write_scene(self.work, "good.xml", harness.scene_text("features.xml"))],
                           cwd=self.work, check=True)
        before = harness.tree_digest(os.path.join(self.work, "results"))
        text = with_parameter(harness.scene_text("features.xml"), "Output",
                              '<Parameter name="Directory" type="string" value="results"/>')
        result, message = self.fracas(text)
        self.assertEqual(result.returncode, 2, message)
        self.assertEqual(harness.tree_digest(os.path.join(self.work, "results")), before)

    def test_a_second_run_of_one_output_is_refused_while_the_first_runs(self):
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="End time" type="double" value="0.6"/>',
            '<Parameter name="End time" type="double" value="3000"/>').replace(
            '<Parameter name="Interval" type="double" value="0.1"/>',
            '<Parameter name="Interval" type="double" value="1000"/>')
        path = harness.write_scene(self.work, "long.xml", text)
        o = harness.options()
        first = subprocess.Popen([o.fracas, path], cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)
        try:
            started = os.path.join(self.work, "results", "features.running", "fields.h5")
            deadline = time.time() + 60
            while not os.path.exists(started) and first.poll() is None and time.time() < deadline:
                time.sleep(0.05)
            second = harness.run_fracas([path], cwd=self.work)
            if first.poll() is not None:
                self.skipTest("the first run finished before the second started")
            self.assertEqual(second.returncode, 2, second.stdout + second.stderr)
            self.assertIn("another fracas run is writing to", second.stderr)
        finally:
            first.terminate()
            first.communicate(timeout=120)
        self.assertEqual(first.returncode, 130, "the first run was disturbed by the second")


class Numbers(HostileRun):
    def refused(self, text, *words):
        result, message = self.fracas(text, "--check")
        self.assertEqual(result.returncode, 2, message)
        for word in words:
            self.assertIn(word, message)

    def test_a_number_that_is_not_one_is_refused_naming_it(self):
        features = harness.scene_text("features.xml")
        self.refused(features.replace('name="y max" type="double" value="1500"', 'name="y max" type="double" value="abc"'),
                     "parameter 'y max' in Scene->Mesh = 'abc' is not a number")
        self.refused(features.replace('value="{-1200, 0, 0, 100, 1200, 0}"', 'value="{-1200, 0, 0, 1OO, 1200, 0}"'),
                     "parameter 'Points' in Scene->Mesh->Lines->fault = '1OO'", "is not a number")
        self.refused(features.replace('name="Width" type="double" value="250"', 'name="Width" type="double" value="250m"'),
                     "parameter 'Width' in Scene->Initial Pulse = '250m' is not a number")

    def test_a_number_that_is_not_finite_is_refused_naming_it(self):
        for value in ("1e400", "inf", "-inf", "nan"):
            text = harness.scene_text("features.xml").replace("<ParameterList name=\"Elasticity\">",
                                f'<ParameterList name="Material"><Parameter name="Density" type="double" '
                                f'value="{value}"/></ParameterList><ParameterList name="Elasticity">')
            self.refused(text, f"parameter 'Density' in Scene->Material = '{value}' is not")

    def test_a_step_count_that_does_not_fit_is_refused(self):
        features = harness.scene_text("features.xml")
        self.refused(features.replace('"End time" type="double" value="0.6"', '"End time" type="double" value="1e30"'),
                     "'End time' in Scene->Time", "steps, more than")
        stiff = features.replace("<ParameterList name=\"Elasticity\">",
                                 '<ParameterList name="Material"><Parameter name="Young\'s modulus" type="double" '
                                 'value="1e300"/></ParameterList><ParameterList name="Elasticity">')
        result, message = self.fracas(stiff, "--check")
        self.assertEqual(result.returncode, 2, message)
        self.assertNotIn("-9223372036854775808", message)

    def test_a_range_error_shows_the_value_as_given(self):
        text = with_parameter(harness.scene_text("features.xml"), "Time",
                              '<Parameter name="Safety factor" type="double" value="1.0000001"/>')
        self.refused(text, "'Safety factor' in Scene->Time = 1.0000001 is out of range [1e-06, 1]")

class BlowUp(HostileRun):
    """A forced step above the stable limit may stay finite (interfaces break, contact holds the pieces): the
    energy balance, or a fault slipping before any wave reached it, still gives it away, and the run fails with
    exit 3 keeping the earlier results."""

    def earlier_results(self, text, name):
        """Runs `text` to completion; returns its results directory, their digest and the run."""
        good = harness.run_fracas([harness.write_scene(self.work, "good.xml", text)], cwd=self.work, check=True)
        results = os.path.join(self.work, "results", name)
        before = harness.tree_digest(results)
        summary = json.loads(read(os.path.join(results, "summary.json")))
        self.assertLess(summary["peak_energy_balance_relative_error"], summary["energy_balance_tolerance"])
        return results, before, good

    def test_a_forced_unstable_step_on_the_damage_scene_fails(self):
        text = read(QUICK_DAMAGE).replace('"End time" type="double" value="7.0"', '"End time" type="double" value="0.3"')
        results, before, _ = self.earlier_results(text, "planar_s1.0_damage_quick")
        result, message = self.fracas(forced_step(text, 0.0009))  # 1.95 x the stable step
        self.assertEqual(result.returncode, 3, message)
        # The blow-up sets the whole fault slipping within 20 steps: the causality guard (nothing ruptures before
        # the P wave from the patch) sees it first, the energy balance soon after (the elastic pulse below has
        # no fault, so it tests the balance alone).
        self.assertRegex(message, r"energy balance error.*'Balance tolerance'|before the P wave from the nucleation")
        self.assertEqual(harness.tree_digest(results), before, "earlier results were touched")
        self.assertTrue(os.path.isdir(results + ".failed"))

    def test_a_forced_unstable_step_on_the_elastic_pulse_fails(self):
        results, before, _ = self.earlier_results(read(PULSE), "elastic_pulse")
        result, message = self.fracas(forced_step(read(PULSE), 0.0045))  # 1.53 x the stable step
        self.assertEqual(result.returncode, 3, message)
        self.assertIn("energy balance error", message)
        self.assertEqual(harness.tree_digest(results), before, "earlier results were touched")


class Checkpoints(HostileRun):
    def stopped_run(self, text, steps):
        result, message = self.fracas(text, "--stop-after", str(steps))
        self.assertEqual(result.returncode, 130, message)
        directory = os.path.join(self.work, "results", "features.running", "checkpoints")
        return sorted(os.path.join(directory, n) for n in os.listdir(directory) if n.endswith(".h5"))

    @staticmethod
    def flip_a_bit(path, dataset):
        with h5py.File(path, "r") as f:
            offset = f[dataset].id.get_offset()
        with open(path, "r+b") as f:
            f.seek(offset + 3)
            byte = f.read(1)
            f.seek(offset + 3)
            f.write(bytes([byte[0] ^ 0x04]))

    def final_fields(self):
        return harness.snapshots(os.path.join(self.work, "results", "features", "fields.h5"))

    def test_a_flipped_bit_falls_back_to_the_older_checkpoint_and_gives_the_same_result(self):
        text = harness.scene_text("features.xml")
        harness.run_fracas([harness.write_scene(self.work, "ref.xml", text)], cwd=self.work, check=True)
        reference = self.final_fields()
        checkpoints = self.stopped_run(text, 77)  # checkpoints every 0.25 s and at the stop: two kept
        self.assertEqual(len(checkpoints), 2, checkpoints)
        self.flip_a_bit(checkpoints[-1], "/fields/displacement")
        result, message = self.fracas(text, "--restart")
        self.assertEqual(result.returncode, 0, message)
        newest, older = (os.path.relpath(c, self.work) for c in (checkpoints[-1], checkpoints[0]))
        self.assertIn(f"skipped the damaged checkpoint {newest}: the values of 'displacement' do not match their "
                      "checksum", message)
        self.assertIn(f"restarting from the older {older}", message)
        restarted = self.final_fields()
        for (_, _, a), (_, _, b) in zip(reference, restarted):
            for name in a:
                self.assertTrue(np.array_equal(a[name], b[name]), f"{name} differs")

    def test_when_no_checkpoint_verifies_the_interrupted_run_is_kept(self):
        text = harness.scene_text("features.xml")
        checkpoints = self.stopped_run(text, 77)
        for c in checkpoints:
            self.flip_a_bit(c, "/fields/velocity")
        result, message = self.fracas(text, "--restart")
        self.assertEqual(result.returncode, 2, message)
        self.assertIn("is intact", message)
        for c in checkpoints:
            self.assertTrue(os.path.exists(c), "an interrupted run's checkpoint was removed")
        self.assertFalse(os.path.exists(os.path.join(self.work, "results", "features.failed")))

    def test_a_restart_after_the_scene_changed_is_refused_naming_the_change(self):
        text = harness.scene_text("features.xml")
        self.stopped_run(text, 40)
        changed = with_parameter(text, "Time", '<Parameter name="Safety factor" type="double" value="0.5"/>')
        result, message = self.fracas(changed, "--restart")
        self.assertEqual(result.returncode, 2, message)
        self.assertIn("Scene->Time->Safety factor = 0.5 (the checkpoint's run had 0.7)", message)
        # Progress and checkpoint settings may change between the parts of a run.
        quiet = text.replace('<Parameter name="Quiet" type="bool" value="true"/>',
                             '<Parameter name="Quiet" type="bool" value="false"/>')
        result, message = self.fracas(quiet, "--restart")
        self.assertEqual(result.returncode, 0, message)

    def test_a_fresh_run_says_it_discards_an_interrupted_one(self):
        text = harness.scene_text("features.xml")
        self.stopped_run(text, 40)
        result, message = self.fracas(text)
        self.assertEqual(result.returncode, 0, message)
        self.assertRegex(message, r"warning: starting afresh discards the interrupted run in .*features\.running")


class FullDisk(HostileRun):
    def setUp(self):
        super().setUp()
        self.disk = os.path.join(self.work, "tiny")
        os.makedirs(self.disk)
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=600k", "tmpfs", self.disk], capture_output=True)
        if mounted.returncode != 0:
            self.skipTest("cannot mount a small tmpfs here (needs root): " + mounted.stderr.decode().strip())

    def tearDown(self):
        subprocess.run(["umount", self.disk], capture_output=True)
        super().tearDown()

    def test_a_full_disk_fails_with_exit_3_on_one_rank(self):
        text = with_parameter(read(os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_quick.xml")),
                              "Output", f'<Parameter name="Directory" type="string" value="{self.disk}/out"/>')
        result, message = self.fracas(text, "--quiet")
        self.assertEqual(result.returncode, 3, message)
        self.assertIn("No space left on device", message)
        self.assertNotIn("Segmentation fault", message)


class Summary(HostileRun):
    def test_the_summary_carries_the_peaks_of_the_run(self):
        result, message = self.fracas(read(PULSE))
        self.assertEqual(result.returncode, 0, message)
        summary = json.loads(read(os.path.join(self.work, "results", "elastic_pulse", "summary.json")))
        # The pulse starts at rest and radiates out through absorbing sides: its speed peaks early, and the
        # final value alone would hide it.
        self.assertGreater(summary["peak_max_speed_m_per_s"], 2 * summary["max_speed_m_per_s"])


if __name__ == "__main__":
    harness.main()
