"""Stations (Scene->Stations, stations.h5):
- plane P and S waves in a strip (exact plane waves: the top and bottom hold the other component), recorded at
  two body stations: each arrives at distance / c_p (c_s) with half the pulse's amplitude (d'Alembert), its peak
  velocity is half the amplitude times c max|g'|, and the stress it carries is the impedance relation
  sigma = -rho c v of a wave running to +x;
- a station on a node records that node's snapshot values and its element's stress (two code paths);
- fault stations interpolate the fault's own series of faults.h5 along the fault; the same records on 2 ranks
  and after a restart stopped just before a record time, bitwise;
- bad stations are input errors (exit 2) that name them; the SCEC-layout text export holds the same numbers."""
import os
import re
import subprocess

import h5py
import numpy as np

import harness

ROOT = os.path.dirname(os.path.dirname(harness.HERE))
RHO, CP, CS = 2700.0, 5773.5, 3333.33  # the default material (fracas --check prints c_p, c_s)
A, W, X0 = 1e-3, 400.0, 3000.0


def strip_scene(component, extra_stations=""):
    """A plane pulse along x with its amplitude along `component` ('x': P wave, 'y': S wave)."""
    fixed = "y" if component == "x" else "x"
    side = ('<ParameterList name="{}"><Parameter name="Type" type="string" value="fixed"/>'
            f'<Parameter name="Fixed components" type="string" value="{fixed}"/></ParameterList>')
    return f"""<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="strip"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="structured"/>
    <Parameter name="x min" type="double" value="0"/><Parameter name="x max" type="double" value="12000"/>
    <Parameter name="y min" type="double" value="0"/><Parameter name="y max" type="double" value="400"/>
    <Parameter name="Element size" type="double" value="20"/>
  </ParameterList>
  <ParameterList name="Initial Pulse">
    <Parameter name="Shape" type="string" value="plane x"/>
    <Parameter name="Center x" type="double" value="{X0}"/>
    <Parameter name="Width" type="double" value="{W}"/>
    <Parameter name="Amplitude {component}" type="double" value="{A}"/>
  </ParameterList>
  <ParameterList name="Boundaries">
    {side.format("top")}{side.format("bottom")}
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time"><Parameter name="End time" type="double" value="{1.25 if component == 'x' else 2.0}"/>
    <Parameter name="Safety factor" type="double" value="0.5"/></ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="double" value="0.1"/></ParameterList>
  <ParameterList name="Stations">
    <Parameter name="Interval" type="double" value="0.002"/>
    <ParameterList name="Points">
      <Parameter name="near" type="Array(double)" value="{{5000, 210}}"/>
      <Parameter name="far" type="Array(double)" value="{{9000, 190}}"/>
      {extra_stations}
    </ParameterList>
  </ParameterList>
  <ParameterList name="Run"><Parameter name="Quiet" type="bool" value="true"/></ParameterList>
</ParameterList>
"""


def planar_with_fault_stations(interval):
    text = harness.quick_planar_fault(1.5, interval)
    stations = f"""<ParameterList name="Stations">
    <Parameter name="Interval" type="double" value="{interval}"/>
    <ParameterList name="Fault points"><ParameterList name="fault">
      <Parameter name="faultst000" type="Array(double)" value="{{0, 0}}"/>
      <Parameter name="faultst015" type="Array(double)" value="{{1537, 3}}"/>
      <Parameter name="faultst-040" type="Array(double)" value="{{-4000, 0}}"/>
    </ParameterList></ParameterList>
    <ParameterList name="Points"><Parameter name="body030" type="Array(double)" value="{{1000, 3000}}"/></ParameterList>
  </ParameterList>
  <ParameterList name="Output">"""
    return text.replace('<ParameterList name="Output">', stations)


def read_stations(path):
    with h5py.File(path, "r") as f:
        return {name: {k: np.array(f[name][k]) for k in f[name]} | {"attrs": dict(f[name].attrs)} for name in f}


def peak(times, values):
    """Time and value of the largest |value|, refined by a parabola through the samples around it."""
    k = int(np.argmax(np.abs(values)))
    y0, y1, y2 = np.abs(values[k - 1:k + 2])
    shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    return times[k] + shift * (times[1] - times[0]), y1 - 0.25 * (y0 - y2) * shift


class Stations(harness.WorkDirTest):
    def check_plane_wave(self, component, speed, column):
        directory, _, _ = self.run_in(f"plane_{component}", strip_scene(
            component, '<Parameter name="node" type="Array(double)" value="{6000, 200}"/>'))
        results = os.path.join(directory, "results", "strip")
        stations = read_stations(os.path.join(results, "stations.h5"))
        self.assertEqual(harness.datasets_without_unit(os.path.join(results, "stations.h5")), [])
        g_prime = np.sqrt(2.0) / W * np.exp(-0.5)  # max |d/dx exp(-(x/W)^2)|
        for name, x in (("near", 5000.0), ("far", 9000.0)):
            s = stations[name]
            t_u, u = peak(s["time"], s["displacement"][:, column])
            _, v = peak(s["time"], s["velocity"][:, column])
            print(f"{name}: u peak {u:.4e} m at {t_u:.4f} s (expected {A / 2:.4e} at {(x - X0) / speed:.4f} s), "
                  f"v peak {v:.4e} m/s (expected {A / 2 * speed * g_prime:.4e})")
            self.assertAlmostEqual(t_u, (x - X0) / speed, delta=0.002 * (x - X0) / speed)
            self.assertAlmostEqual(u, A / 2, delta=0.01 * A / 2)
            self.assertAlmostEqual(v, A / 2 * speed * g_prime, delta=0.02 * A / 2 * speed * g_prime)
            # A wave running to +x carries sigma = -rho c v (xx for P, xy for S): the peaks, with opposite signs.
            stress = s["stress"][:, 0 if component == "x" else 2]
            velocity = s["velocity"][:, column]
            k = int(np.argmax(np.abs(velocity)))
            self.assertAlmostEqual(-stress[k] / (RHO * speed * velocity[k]), 1.0, delta=0.05)
            self.assertAlmostEqual(np.max(np.abs(stress)) / (RHO * speed * np.max(np.abs(velocity))), 1.0, delta=0.05)

        # A station on a node holds that node's snapshot values and its element's stress.
        node = stations["node"]
        with h5py.File(os.path.join(results, "fields.h5"), "r") as f:
            xy = np.array(f["mesh/coordinates"])
            k = int(np.argmin(np.hypot(xy[:, 0] - 6000, xy[:, 1] - 200)))
            element = int(node["attrs"]["element"])
            for key in sorted(f["snapshots"]):
                g = f["snapshots"][key]
                row = int(np.argmin(np.abs(node["time"] - g.attrs["time"])))
                self.assertAlmostEqual(node["time"][row], g.attrs["time"], delta=1e-12)
                for field in ("displacement", "velocity"):
                    np.testing.assert_allclose(node[field][row], np.array(g[field])[k], rtol=1e-12, atol=1e-18)
                np.testing.assert_allclose(node["stress"][row], np.array(g["stress"])[element], rtol=1e-12, atol=1e-6)
        return results

    def test_plane_p_wave_at_two_stations(self):
        results = self.check_plane_wave("x", CP, 0)
        # The SCEC-layout export: headers, then the same numbers.
        out = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "stations_to_text.py"), results],
                             capture_output=True, text=True, check=True).stdout.split()
        self.assertEqual(sorted(os.path.basename(p) for p in out), ["far.txt", "near.txt", "node.txt"])
        with open(os.path.join(results, "stations", "near.txt")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[-len(read_stations(os.path.join(results, "stations.h5"))["near"]["time"]) - 1],
                         "# t h-disp h-vel n-disp n-vel sxx syy sxy")
        table = np.loadtxt(os.path.join(results, "stations", "near.txt"))
        near = read_stations(os.path.join(results, "stations.h5"))["near"]
        np.testing.assert_allclose(table[:, 0], near["time"], rtol=1e-8, atol=1e-15)
        np.testing.assert_allclose(table[:, 1], near["displacement"][:, 0], rtol=1e-8, atol=1e-15)
        np.testing.assert_allclose(table[:, 7], near["stress"][:, 2], rtol=1e-8, atol=1e-3)

    def test_plane_s_wave_at_two_stations(self):
        self.check_plane_wave("y", CS, 1)

    def test_fault_stations_follow_the_fault_series_on_any_rank_count_and_restart(self):
        text = planar_with_fault_stations(0.0173)
        one, path, _ = self.run_in("np1", text)
        two, _, _ = self.run_in("np2", text, ranks=2)
        results = os.path.join(one, "results", "planar_s1.0_quick")
        stations = read_stations(os.path.join(results, "stations.h5"))
        with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
            along, time = np.array(f["fault/nodes"])[:, 2], np.array(f["fault/time"])
            series = {k: np.array(f["fault/" + k]) for k in ("slip", "slip_rate", "shear_traction", "normal_traction")}
            self.assertEqual(f["fault/slip"].attrs["unit"], b"m")
        order = np.argsort(along)
        for name in ("faultst000", "faultst015", "faultst-040"):
            s = stations[name]
            np.testing.assert_allclose(s["time"], time, rtol=0, atol=1e-12)
            self.assertLess(float(s["attrs"]["offset"]), 5.0)
            for key, values in series.items():
                expected = [np.interp(s["attrs"]["along"], along[order], row[order]) for row in values]
                scale = np.max(np.abs(values)) + 1e-300
                self.assertLess(np.max(np.abs(s[key] - expected)) / scale, 1e-12, f"{name} {key}")
        self.assertGreater(np.max(stations["faultst000"]["slip_rate"]), 0.1, "the rupture did not start")
        two_stations = read_stations(os.path.join(two, "results", "planar_s1.0_quick", "stations.h5"))
        for name, s in stations.items():
            for key in s:
                if key != "attrs":
                    self.assertTrue(np.array_equal(s[key], two_stations[name][key]), f"{name} {key} on 2 ranks")

        # Stopped at step 40 and restarted: the same records, bitwise.
        directory, restarted, stopped = self.run_in("stopped", text, "--stop-after", "40", check=False)
        self.assertEqual(stopped.returncode, 130, stopped.stdout + stopped.stderr)
        harness.run_fracas(["--restart", restarted], cwd=directory, check=True)
        again = read_stations(os.path.join(directory, "results", "planar_s1.0_quick", "stations.h5"))
        for name, s in stations.items():
            for key in s:
                if key != "attrs":
                    self.assertTrue(np.array_equal(s[key], again[name][key]), f"{name} {key} after the restart")

    def test_bad_stations_are_input_errors(self):
        base = strip_scene("x")
        cases = {
            "outside": (base.replace("{9000, 190}", "{13000, 190}"), r"station 'far' at \(13000, 190\).*outside the mesh"),
            "one value": (base.replace("{9000, 190}", "{9000}"), r"station 'far'.*two finite numbers"),
            "slash": (base.replace('name="far"', 'name="a/b"'), r"station name 'a/b'.*HDF5 group"),
            "no fault": (base.replace('<ParameterList name="Points">',
                                      '<ParameterList name="Fault points"><ParameterList name="main">'
                                      '<Parameter name="f1" type="Array(double)" value="{0, 0}"/></ParameterList>'
                                      '</ParameterList><ParameterList name="Points">'),
                         r"the scene has no fault 'main' \(faults: none\)"),
        }
        for label, (text, message) in cases.items():
            directory, _, result = self.run_in(label.replace(" ", "_"), text, check=False)
            self.assertEqual(result.returncode, 2, f"{label}: {result.stdout}{result.stderr}")
            self.assertRegex(result.stderr, message, label)
            self.assertFalse(os.path.exists(os.path.join(directory, "results")), label)
        far_off = planar_with_fault_stations(0.0173).replace("{1537, 3}", "{1537, 900}")
        _, _, result = self.run_in("far_off", far_off, check=False)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertRegex(result.stderr, r"fault station 'faultst015'.*lies 9\d\d\.?\d* m from fault 'fault'")


if __name__ == "__main__":
    harness.main()
