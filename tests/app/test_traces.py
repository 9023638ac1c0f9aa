"""The fracture traces as a time series (packages/interfaces/TraceWriter.hpp): a block pulled apart across a
damage zone (scenes/zone_pull.xml) writes a trace snapshot every Trace interval. Read back from traces.h5 and
traces.xmf, the snapshots must be what the run did:
- one per Trace interval from t = 0 (where nothing has weakened yet: an empty state) to the end time;
- the traces at time t are exactly the interfaces that weakened by t, with the weakening and break times, end
  points and damage type of the final state (an interface, once weakened, stays a trace), damage never falling;
- the root datasets are the final state's; every dataset carries its unit;
- traces.xmf is a temporal collection with one grid per snapshot at its time, naming datasets of traces.h5 of the
  stated shapes, the empty snapshot with zero cells and no heavy data (ParaView's Xdmf2 reader fails on those);
  where ParaView's pvpython exists, its three XDMF readers show every time step with its number of traces;
- a run stopped part-way and restarted writes the same series as one run."""
import os
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

import harness

INTERVAL, END = 0.004, 0.03
DATASETS = {"points": "m", "segments": "1", "interface": "1", "weakening_time": "s", "break_time": "s",
            "damage": "1", "damage_type": "1"}


def read_series(results):
    """[(time, step, {dataset: array})] of traces.h5's snapshots in order, and the root's datasets and attributes."""
    with h5py.File(os.path.join(results, "traces.h5"), "r") as f:
        series = []
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            series.append((float(g.attrs["time"]), int(g.attrs["step"]), {k: np.array(g[k]) for k in DATASETS}))
        root = {k: np.array(f[k]) for k in DATASETS}
        attrs = {"time": float(f.attrs["time"]), "step": int(f.attrs["step"])}
        units = {path: f[path].attrs.get("unit") for path in
                 [k for k in DATASETS] + [f"snapshots/{n}/{k}" for n in f["snapshots"] for k in DATASETS]}
    return series, root, attrs, units


PROBE = """
import sys
from paraview import servermanager as sm
from paraview.simple import XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT
for name, make in (("Xdmf2", lambda p: XDMFReader(FileNames=[p])), ("Xdmf3S", lambda p: Xdmf3ReaderS(FileName=[p])),
                   ("Xdmf3T", lambda p: Xdmf3ReaderT(FileName=[p]))):
    reader = make(sys.argv[1])
    for t in reader.TimestepValues:
        reader.UpdatePipeline(t)
        print(name, repr(float(t)), sm.Fetch(reader).GetNumberOfCells(), flush=True)
"""


class TraceSeries(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="fracas-traces-")
        cls.whole = cls.run_scene("whole")
        cls.series, cls.root, cls.attrs, cls.units = read_series(cls.whole)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    @classmethod
    def run_scene(cls, label, stop_after=None, restart_ranks=None):
        directory = os.path.join(cls.work, label)
        os.makedirs(directory)
        path = harness.write_scene(directory, "scene.xml", harness.scene_text("zone_pull.xml"))
        if stop_after is None:
            harness.run_fracas(["--quiet", path], cwd=directory, check=True)
        else:
            stopped = harness.run_fracas(["--quiet", "--stop-after", str(stop_after), path], cwd=directory)
            assert stopped.returncode == 130, stopped.stdout + stopped.stderr
            harness.run_fracas(["--quiet", "--restart", path], ranks=restart_ranks or 1, cwd=directory, check=True)
        return os.path.join(directory, "results", "zone_pull")

    def test_one_snapshot_per_interval_from_an_empty_start(self):
        times = np.array([t for t, _, _ in self.series])
        expected = np.arange(0.0, END + 0.5 * INTERVAL, INTERVAL)
        if expected[-1] < END - 1e-9:
            expected = np.append(expected, END)
        self.assertEqual(len(times), len(expected), f"snapshot times {times}")
        # Each snapshot at its time exactly (docs/output.md, record times); the last one at the end time.
        step_length = times[-1] / self.series[-1][1]
        self.assertLessEqual(np.abs(times[:-1] - expected[:-1]).max(), 1e-12)
        self.assertAlmostEqual(times[-1], END, delta=step_length)
        self.assertEqual(len(self.series[0][2]["interface"]), 0, "nothing can have weakened at t = 0")
        counts = [len(d["interface"]) for _, _, d in self.series]
        print("traces per snapshot:", counts)
        self.assertGreater(counts[-1], 0, "the pull must weaken the zone")
        self.assertGreater(len(set(counts)), 2, "the trace set must grow over several snapshots")

    def test_each_snapshot_is_the_final_state_seen_at_its_time(self):
        final = self.series[-1][2]
        for time, step, d in self.series:
            weakened = (final["weakening_time"][:, 0] >= 0) & (final["weakening_time"][:, 0] <= time)
            np.testing.assert_array_equal(d["interface"], final["interface"][weakened], f"t = {time}: which traces")
            np.testing.assert_array_equal(d["points"], final["points"].reshape(-1, 2, 2)[weakened].reshape(-1, 2))
            np.testing.assert_array_equal(d["weakening_time"], final["weakening_time"][weakened])
            broke = final["break_time"][weakened]
            np.testing.assert_array_equal(d["break_time"], np.where(broke <= time, broke, -1.0))
            np.testing.assert_array_equal(d["segments"], np.arange(2 * len(d["interface"])).reshape(-1, 2))
        for (t0, _, a), (t1, _, b) in zip(self.series, self.series[1:]):
            later = np.isin(b["interface"][:, 0], a["interface"][:, 0])
            self.assertTrue(np.all(b["damage"][later] >= a["damage"]), f"damage fell between {t0} and {t1}")

    def test_root_is_the_final_state_and_every_dataset_has_its_unit(self):
        time, step, final = self.series[-1]
        self.assertEqual((self.attrs["time"], self.attrs["step"]), (time, step))
        for name in DATASETS:
            np.testing.assert_array_equal(self.root[name], final[name], name)
        for path, unit in self.units.items():
            self.assertEqual(unit, DATASETS[path.split("/")[-1]], f"unit of {path}")

    def test_xdmf_describes_every_snapshot(self):
        grids = ET.parse(os.path.join(self.whole, "traces.xmf")).getroot().find("Domain/Grid")
        self.assertEqual((grids.get("GridType"), grids.get("CollectionType")), ("Collection", "Temporal"))
        grids = grids.findall("Grid")
        self.assertEqual(len(grids), len(self.series))
        with h5py.File(os.path.join(self.whole, "traces.h5"), "r") as f:
            for grid, (time, _, d) in zip(grids, self.series):
                self.assertEqual(float(grid.find("Time").get("Value")), time)
                n = len(d["interface"])
                self.assertEqual(int(grid.find("Topology").get("NumberOfElements")), n)
                items = grid.findall(".//DataItem")
                if n == 0:
                    self.assertEqual([i.get("Format") for i in items], ["XML"], "the empty grid: no heavy data")
                    continue
                self.assertEqual(len(items), 6)  # segments, points and four attributes
                for item in items:
                    file, path = item.text.split(":")
                    self.assertEqual(file, "traces.h5")
                    self.assertEqual([int(v) for v in item.get("Dimensions").split()], list(f[path].shape), path)

    def test_paraview_readers_show_every_time_step(self):
        pvpython = shutil.which("pvpython")
        if pvpython is None:
            self.skipTest("ParaView's pvpython is not installed")
        out = subprocess.run([pvpython, "-c", PROBE, os.path.join(self.whole, "traces.xmf")], capture_output=True,
                             text=True, timeout=600)
        seen = {}
        for line in out.stdout.splitlines():
            reader, time, cells = line.split()
            seen.setdefault(reader, []).append((float(time), int(cells)))
        expected = [(t, len(d["interface"])) for t, _, d in self.series]
        for reader in ("Xdmf2", "Xdmf3S", "Xdmf3T"):
            self.assertEqual(seen.get(reader), expected, f"ParaView's {reader} reader\n{out.stdout}\n{out.stderr}")

    def test_a_restarted_run_writes_the_same_series(self):
        steps = self.series[-1][1]
        restarted, _, _, _ = read_series(self.run_scene("restarted", stop_after=steps // 2 + 3, restart_ranks=2))
        self.assertEqual([(t, s) for t, s, _ in restarted], [(t, s) for t, s, _ in self.series])
        for (time, _, a), (_, _, b) in zip(self.series, restarted):
            for name in DATASETS:
                np.testing.assert_array_equal(a[name], b[name], f"t = {time}: {name}")


if __name__ == "__main__":
    harness.main()
