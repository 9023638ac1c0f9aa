"""A run stopped at step N and restarted gives the same final fields as one uninterrupted run, bitwise; also
when the stop is a real SIGTERM, when the restart uses another rank count, and with the contact search's
state (fault pairs handed over to the search inside a damage zone)."""
import os
import signal
import subprocess
import time

import h5py
import numpy as np

import harness


def long_scene():
    # The features scene, run longer so that a signal can arrive mid-run.
    return harness.scene_text("features.xml").replace(
        '<Parameter name="End time" type="double" value="0.6"/>',
        '<Parameter name="End time" type="double" value="60"/>').replace(
        '<Parameter name="Interval" type="double" value="0.1"/>',
        '<Parameter name="Interval" type="double" value="10"/>')


class Restart(harness.WorkDirTest):
    def final_fields(self, directory):
        return harness.snapshots(os.path.join(directory, "results", "features", "fields.h5"))

    def assert_same_snapshots(self, a, b):
        self.assertEqual([s for s, _, _ in a], [s for s, _, _ in b])
        for (_, ta, fa), (_, tb, fb) in zip(a, b):
            self.assertEqual(ta, tb)
            for name in fa:
                self.assertTrue(np.array_equal(fa[name], fb[name]), f"{name} differs")

    def test_stop_and_restart_is_bitwise_identical(self):
        text = harness.scene_text("features.xml")
        reference, _, _ = self.run_in("reference", text)
        directory, path, stopped = self.run_in("stopped", text, "--stop-after", "77", check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        self.assertFalse(os.path.exists(os.path.join(directory, "results", "features")))
        harness.run_fracas(["--restart", path], cwd=directory, check=True)
        self.assert_same_snapshots(self.final_fields(reference), self.final_fields(directory))

    def test_restart_on_another_rank_count(self):
        text = harness.scene_text("features.xml")
        reference, _, _ = self.run_in("reference", text)
        directory, path, stopped = self.run_in("stopped", text, "--stop-after", "50", ranks=2, check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--restart", path], ranks=1, cwd=directory, check=True)
        self.assert_same_snapshots(self.final_fields(reference), self.final_fields(directory))

    def test_contact_search_restart_on_two_ranks(self):
        # Stopped after the pairs handed over (contact springs act), continued on 2 ranks.
        text = harness.scene_text("zone_slide.xml")
        reference, _, _ = self.run_in("reference", text)
        directory, path, stopped = self.run_in("stopped", text, "--stop-after", "65000", check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--restart", path], ranks=2, cwd=directory, check=True)
        results = [os.path.join(d, "results", "zone_slide") for d in (reference, directory)]
        with open(os.path.join(results[0], "energy.csv")) as f:
            rows = [line.split(",") for line in f.read().splitlines()]
        column = rows[0].index("contact springs")
        at_stop = [r for r in rows[1:] if int(r[1]) <= 65000][-1]
        self.assertGreater(float(at_stop[column]), 0.0, "the search should carry contacts before the stop")
        fields = [h5py.File(os.path.join(r, "faults.h5"), "r")["fault"] for r in results]
        for name in ("slip", "slip_rate", "shear_traction", "normal_traction"):
            self.assertTrue(np.array_equal(np.array(fields[0][name]), np.array(fields[1][name])), f"{name} differs")
        self.assert_same_snapshots(*[harness.snapshots(os.path.join(r, "fields.h5")) for r in results])

    def test_sigterm_checkpoints_and_restart_completes(self):
        text = long_scene()
        reference, _, _ = self.run_in("reference", text)
        directory = os.path.join(self.work, "signalled")
        os.makedirs(directory)
        path = harness.write_scene(directory, "s.xml", text)
        o = harness.options()
        process = subprocess.Popen([o.fracas, path], cwd=directory, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                   text=True)
        # Signal once the run is stepping (its first snapshot exists), however slow the machine is.
        first_snapshot = os.path.join(directory, "results", "features.running", "fields.h5")
        deadline = time.time() + 60
        while not os.path.exists(first_snapshot) and process.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.2)
        process.send_signal(signal.SIGTERM)
        out, err = process.communicate(timeout=120)
        if process.returncode == 0:
            self.skipTest("the run finished before the signal arrived")
        self.assertEqual(process.returncode, 130, out + err)
        self.assertIn("--restart", out)
        harness.run_fracas(["--restart", path], cwd=directory, check=True)
        self.assert_same_snapshots(self.final_fields(reference), self.final_fields(directory))

    def test_fault_scene_restart_continues_the_fault_time_series_bitwise(self):
        with open(os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_quick.xml")) as f:
            text = f.read()
        reference, _, _ = self.run_in("reference", text, "--quiet")
        directory, path, stopped = self.run_in("stopped", text, "--quiet", "--stop-after", "200", check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--quiet", "--restart", path], cwd=directory, check=True)
        series = []
        for d in (reference, directory):
            with h5py.File(os.path.join(d, "results", "planar_s1.0_quick", "faults.h5"), "r") as f:
                series.append({k: np.array(f["fault"][k]) for k in
                               ("time", "slip", "slip_rate", "shear_traction", "normal_traction", "rupture_time")})
        for name in series[0]:
            self.assertTrue(np.array_equal(series[0][name], series[1][name]), f"fault {name} differs")
        a = harness.snapshots(os.path.join(reference, "results", "planar_s1.0_quick", "fields.h5"))
        b = harness.snapshots(os.path.join(directory, "results", "planar_s1.0_quick", "fields.h5"))
        self.assert_same_snapshots(a, b)

    def test_restart_without_checkpoint_is_refused(self):
        _, path, result = self.run_in("nothing", harness.scene_text("features.xml"), "--restart", check=False)
        self.assertEqual(result.returncode, 2)
        self.assertIn("restart", (result.stdout + result.stderr).lower())


if __name__ == "__main__":
    harness.main()
