"""The acceleration and the damage variable as output fields:
- acceleration: velocity Verlet advances v by dt/2 (a_n + a_n+1), so the acceleration written at every step must
  close that update at every node without a dashpot (interior nodes of the elastic pulse) to round-off;
- damage: per element the mean over its three sides of the interface damage D, so it lies in [0, 1] and its sum
  over the elements is 2/3 of the sum of D over the interfaces (each interface has two elements), read from
  traces.h5; outside the damage zone it is 0; bitwise the same on 2 ranks;
- every dataset of fields.h5 and faults.h5 carries its unit."""
import os
import re

import h5py
import numpy as np

import harness

INPUT = os.path.join(harness.HERE, "..", "..", "input")


def scene(name):
    with open(os.path.join(INPUT, name + ".xml")) as f:
        return f.read()


def with_output(text, fields, interval):
    text = re.sub(r'<ParameterList name="Output">.*?</ParameterList>',
                  '<ParameterList name="Output">'
                  f'<Parameter name="Interval" type="double" value="{interval}"/>'
                  f'<Parameter name="Fields" type="string" value="{fields}"/></ParameterList>'
                  '<ParameterList name="Run"><Parameter name="Quiet" type="bool" value="true"/></ParameterList>',
                  text, flags=re.S)
    assert fields in text
    return text


class OutputFields(harness.WorkDirTest):
    def run_scene(self, name, text, ranks=1):
        directory = os.path.join(self.work, name)
        os.makedirs(directory, exist_ok=True)
        path = harness.write_scene(directory, "s.xml", text)
        harness.run_fracas([path], ranks=ranks, cwd=directory, check=True, timeout=600)
        return directory

    def test_acceleration_closes_the_velocity_update(self):
        text = with_output(scene("elastic_pulse"), "velocity, acceleration", 1e-9)
        text = text.replace('<Parameter name="End time" type="double" value="2.0"/>',
                            '<Parameter name="End time" type="double" value="0.03"/>')
        directory = self.run_scene("pulse", text)
        snaps = harness.snapshots(os.path.join(directory, "results", "elastic_pulse", "fields.h5"))
        with h5py.File(os.path.join(directory, "results", "elastic_pulse", "fields.h5")) as f:
            xy = np.array(f["mesh/coordinates"])
        interior = (np.abs(xy[:, 0]) < 5900) & (np.abs(xy[:, 1]) < 3900)
        self.assertGreater(len(snaps), 10)
        moving = 0
        for (_, t0, a), (_, t1, b) in zip(snaps[:-1], snaps[1:]):
            dt = t1 - t0
            change = b["velocity"] - a["velocity"]
            predicted = 0.5 * dt * (a["acceleration"] + b["acceleration"])
            scale = np.max(np.abs(change[interior])) + 1e-300
            self.assertLess(np.max(np.abs(change - predicted)[interior]) / scale, 1e-9, f"at t = {t1}")
            moving += scale > 0
        self.assertGreater(moving, 5, "the pulse moved nothing")

    def test_damage_per_element_from_its_interfaces(self):
        text = with_output(scene("planar_s1.0_damage_quick"), "damage", 10.0)
        text = text.replace('<Parameter name="End time" type="double" value="7.0"/>',
                            '<Parameter name="End time" type="double" value="4.0"/>')
        results = {}
        for ranks in (1, 2):
            directory = self.run_scene(f"np{ranks}", text, ranks)
            results[ranks] = os.path.join(directory, "results", "planar_s1.0_damage_quick")
        snaps = harness.snapshots(os.path.join(results[1], "fields.h5"))
        damage = snaps[-1][2]["damage"][:, 0]
        self.assertGreaterEqual(damage.min(), 0.0)
        self.assertLessEqual(damage.max(), 1.0)
        with h5py.File(os.path.join(results[1], "traces.h5")) as f:
            interface_damage = np.array(f["damage"]).ravel()
        self.assertGreater(len(interface_damage), 10, "nothing weakened")
        self.assertAlmostEqual(damage.sum(), 2.0 / 3.0 * interface_damage.sum(), delta=1e-9 * damage.sum())
        # Outside the zone (|y| beyond its half width plus an element) nothing is damaged.
        with h5py.File(os.path.join(results[1], "fields.h5")) as f:
            xy, triangles = np.array(f["mesh/coordinates"]), np.array(f["mesh/triangles"])
        centroid_y = xy[triangles, 1].mean(axis=1)
        half_width = float(re.search(r'name="Half width" type="double" value="([^"]+)"', text).group(1))
        self.assertEqual(np.count_nonzero(damage[np.abs(centroid_y) > half_width + 500]), 0)
        for name in ("fields.h5", "faults.h5"):
            self.assertEqual(harness.datasets_without_unit(os.path.join(results[1], name)), [], name)
        two = harness.snapshots(os.path.join(results[2], "fields.h5"))[-1][2]["damage"]
        self.assertTrue(np.array_equal(snaps[-1][2]["damage"], two))


if __name__ == "__main__":
    harness.main()
