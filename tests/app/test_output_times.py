"""Snapshots, energy rows and fault records are written at the times asked for, not at the nearest step: an interval that is
not a whole number of steps gives records at k * interval whose values are the linear interpolation between the
two steps around them (checked against a run that records every step), also across a restart stopped just
before such a record time."""
import os

import h5py
import numpy as np

import harness



def features(interval, energy_interval=None):
    text = harness.scene_text("features.xml").replace(
        '<Parameter name="Interval" type="double" value="0.1"/>',
        f'<Parameter name="Interval" type="double" value="{interval}"/>'
        + (f'<Parameter name="Energy interval" type="double" value="{energy_interval}"/>' if energy_interval else ""), 1)
    return text


def energy_rows(path):
    """energy.csv as (header, rows): time, step, the ledger entries, balance, relative balance error."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def interpolated(times, values, t):
    """Linear interpolation in time of a series recorded every step (rows of `values` at `times`)."""
    k = int(np.searchsorted(times, t))
    if np.isclose(times[k], t, rtol=0, atol=1e-12):
        return values[k]
    w = (t - times[k - 1]) / (times[k] - times[k - 1])
    return (1 - w) * values[k - 1] + w * values[k]


class OutputTimes(harness.WorkDirTest):
    def run_scene(self, name, text, *args, check=True):
        directory = os.path.join(self.work, name)
        os.makedirs(directory, exist_ok=True)
        path = harness.write_scene(directory, "s.xml", text)
        result = harness.run_fracas(list(args) + [path], cwd=directory, check=check)
        return directory, path, result

    def test_snapshots_at_exact_times_are_interpolated_between_steps(self):
        # features.xml: 172 steps of 0.6/172 s, so 0.1 s is 28.67 steps.
        every, _, _ = self.run_scene("every", features(1e-6))
        asked, _, _ = self.run_scene("asked", features(0.1))
        reference = harness.snapshots(os.path.join(every, "results", "features", "fields.h5"))
        snapshots = harness.snapshots(os.path.join(asked, "results", "features", "fields.h5"))
        times = np.array([t for _, t, _ in reference])
        self.assertEqual(len(times), 173)
        np.testing.assert_allclose([t for _, t, _ in snapshots], [0.1 * k for k in range(7)], rtol=0, atol=1e-12)
        for step, t, fields in snapshots[1:-1]:
            self.assertGreater(step * 0.6 / 172, t - 1e-12, "the step after the record time")
            for name, value in fields.items():
                expected = interpolated(times, np.array([f[name] for _, _, f in reference]), t)
                scale = np.max(np.abs(expected)) + 1e-300
                self.assertLess(np.max(np.abs(value - expected)) / scale, 1e-12, f"{name} at t = {t}")
        # The record at 0.1 s truly lies between steps: it differs from both steps around it.
        step = snapshots[1][0]
        u = snapshots[1][2]["displacement"]
        self.assertFalse(np.array_equal(u, reference[step][2]["displacement"]))
        self.assertFalse(np.array_equal(u, reference[step - 1][2]["displacement"]))

    def test_energy_rows_at_exact_times(self):
        every, _, _ = self.run_scene("every", features(10.0, 1e-6))
        asked, _, _ = self.run_scene("asked", features(10.0, 0.05))
        header, reference = energy_rows(os.path.join(every, "results", "features", "energy.csv"))
        _, rows = energy_rows(os.path.join(asked, "results", "features", "energy.csv"))
        self.assertEqual(len(reference), 173)
        np.testing.assert_allclose(rows[:-1, 0], 0.05 * np.arange(len(rows) - 1), rtol=0, atol=1e-12)
        entries = slice(2, len(header) - 2)  # the ledger's entries; the balance error is not linear in them
        for row in rows[1:-1]:
            expected = interpolated(reference[:, 0], reference[:, entries], row[0])
            scale = np.max(np.abs(reference[:, entries]), axis=0) + 1e-300
            self.assertLess(np.max(np.abs(row[entries] - expected) / scale), 1e-12, f"t = {row[0]}")

    def test_restart_just_before_a_record_time_is_bitwise_identical(self):
        # Step 28 ends at 0.0977 s, just before the snapshot and the energy row at 0.1 s: the restart must keep its
        # state again.
        reference, _, _ = self.run_scene("reference", features(0.1, 0.01))
        directory, path, stopped = self.run_scene("stopped", features(0.1, 0.01), "--stop-after", "28", check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--restart", path], cwd=directory, check=True)
        a = harness.snapshots(os.path.join(reference, "results", "features", "fields.h5"))
        b = harness.snapshots(os.path.join(directory, "results", "features", "fields.h5"))
        self.assertEqual([(s, t) for s, t, _ in a], [(s, t) for s, t, _ in b])
        for (_, _, fa), (_, _, fb) in zip(a, b):
            for name in fa:
                self.assertTrue(np.array_equal(fa[name], fb[name]), name)
        with open(os.path.join(reference, "results", "features", "energy.csv")) as f, \
                open(os.path.join(directory, "results", "features", "energy.csv")) as g:
            self.assertEqual(f.read(), g.read())

    def test_fault_records_at_exact_times(self):
        every, _, _ = self.run_scene("every", harness.quick_planar_fault(1.5, 1e-9))
        asked, _, _ = self.run_scene("asked", harness.quick_planar_fault(1.5, 0.0173))
        with h5py.File(os.path.join(every, "results", "planar_s1.0_quick", "faults.h5")) as f:
            ref_time = np.array(f["fault/time"])
            ref = {k: np.array(f["fault/" + k]) for k in ("slip", "slip_rate", "shear_traction", "normal_traction")}
        with h5py.File(os.path.join(asked, "results", "planar_s1.0_quick", "faults.h5")) as f:
            time = np.array(f["fault/time"])
            series = {k: np.array(f["fault/" + k]) for k in ref}
            rupture = np.array(f["fault/rupture_time"])
        dt = ref_time[2] - ref_time[1]
        self.assertNotAlmostEqual((0.0173 / dt) % 1.0, 0.0, places=3)  # truly not a whole number of steps
        np.testing.assert_allclose(time[:-1], 0.0173 * np.arange(len(time) - 1), rtol=0, atol=1e-12)
        self.assertAlmostEqual(time[-1], 1.5, places=9)
        for k, t in enumerate(time[:-1]):
            for name, values in ref.items():
                expected = interpolated(ref_time, values, t)
                scale = np.max(np.abs(values)) + 1e-300
                self.assertLess(np.max(np.abs(series[name][k] - expected)) / scale, 1e-12, f"{name} at t = {t}")
        self.assertGreater(np.count_nonzero(rupture > 0), 10)  # the rupture ran


if __name__ == "__main__":
    harness.main()
