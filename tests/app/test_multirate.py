"""Multi-rate stepping (Scene->Time->Substeps, docs/multirate.md) against the single-rate step it replaces.

- One substep is the single-rate step bit for bit: every dataset of fields.h5, faults.h5 and traces.h5 and the
  bytes of energy.csv (the two code paths share nothing but the modules).
- With the automatic ratio (31 short steps per long one on the quick damage scene to 2 s) the rupture agrees with
  the single-rate run within what the short step resolves: rupture times within 1 ms (3 short steps), slip within
  1e-3 of its peak, the friction dissipated within 1e-3, and the energy balance closes as tightly.
- Two ranks give the same bits as one (the energy sums to 1e-12), and a stopped run restarted gives the same bits
  as one that ran through.
- What multi-rate stepping cannot take is refused: a split-node fault, a long step above the slow nodes' limit
  or the records' interval, a short step above the springs' limit.
"""
import csv
import json
import os
import re

import numpy as np

import harness

NAME = "planar_s1.0_damage_quick"


def scene(end_time, time_extra="", output_interval=0.5):
    text = harness.input_scene(NAME)
    text = re.sub(r'<Parameter name="End time" type="double" value="[^"]*"/>',
                  f'<Parameter name="End time" type="double" value="{end_time}"/>{time_extra}', text, count=1)
    text = text.replace('<ParameterList name="Output">\n    <Parameter name="Interval" type="double" value="0.5"/>',
                        f'<ParameterList name="Output">\n    <Parameter name="Interval" type="double" '
                        f'value="{output_interval}"/>', 1)
    return text.replace('<ParameterList name="Output">', '<ParameterList name="Run"><Parameter name="Quiet" '
                        'type="bool" value="true"/></ParameterList><ParameterList name="Output">', 1)


def substeps(value):
    return harness.param("Substeps", value, "int")


def energy_rows(results):
    with open(os.path.join(results, "energy.csv")) as f:
        return list(csv.DictReader(f))


def summary(results):
    with open(os.path.join(results, "summary.json")) as f:
        return json.load(f)


class MultiRate(harness.WorkDirTest):
    def run_scene(self, label, text, *args, ranks=1, check=True):
        directory, path, result = self.run_in(label, text, *args, ranks=ranks, check=check)
        return os.path.join(directory, "results", NAME), path, result

    def test_one_substep_is_the_single_rate_step_bit_for_bit(self):
        # A fixed step small enough for the springs, so that the automatic ratio is 1.
        step = '<Parameter name="Time step" type="double" value="0.0003"/>'
        single, _, _ = self.run_scene("single", scene(0.6, step))
        multi, _, _ = self.run_scene("multi", scene(0.6, step + substeps(0)))
        self.assertEqual(summary(multi)["substeps"], 1)
        self.assertEqual(summary(single)["substeps"], 1)
        harness.assert_same_results(self, single, multi, "one substep")

    def test_substeps_follow_the_single_rate_rupture(self):
        single, _, _ = self.run_scene("single", scene(2.0))
        multi, _, _ = self.run_scene("multi", scene(2.0, substeps(0)))
        m = summary(multi)["substeps"]
        # The long step is the energy rows' 0.01 s, the short one 0.7 of the springs' limit.
        self.assertGreater(m, 20)
        short_step = summary(multi)["time_step_s"] / m
        self.assertLess(short_step, summary(single)["stable_time_step_s"])
        a = harness.h5_datasets(os.path.join(single, "faults.h5"))
        b = harness.h5_datasets(os.path.join(multi, "faults.h5"))
        ta, tb = a["fault/rupture_time"], b["fault/rupture_time"]
        self.assertTrue(np.array_equal(ta >= 0, tb >= 0), "other fault points ruptured")
        self.assertGreater((ta >= 0).sum(), 20)
        self.assertLess(np.abs(ta - tb).max(), 1e-3, "rupture times differ by more than 3 short steps")
        slip_a, slip_b = a["fault/slip"][-1], b["fault/slip"][-1]
        self.assertLess(np.abs(slip_a - slip_b).max(), 1e-3 * np.abs(slip_a).max())
        ea, eb = energy_rows(single)[-1], energy_rows(multi)[-1]
        self.assertEqual(float(ea["time"]), 2.0)
        self.assertAlmostEqual(float(eb["time"]), 2.0, places=9)
        friction_a, friction_b = float(ea["fault friction"]), float(eb["fault friction"])
        self.assertLess(abs(friction_a - friction_b), 1e-3 * friction_a)
        self.assertLess(summary(multi)["peak_energy_balance_relative_error"], 1e-3)
        print(f"substeps {m}: rupture times within {np.abs(ta - tb).max():.2e} s, final slip within "
              f"{np.abs(slip_a - slip_b).max():.2e} m of {np.abs(slip_a).max():.3f} m, fault friction "
              f"{friction_b:.6e} against {friction_a:.6e} J/m, peak balance error "
              f"{summary(multi)['peak_energy_balance_relative_error']:.2e} (single rate "
              f"{summary(single)['peak_energy_balance_relative_error']:.2e})")

    def test_two_ranks_give_the_bits_of_one(self):
        text = scene(1.0, substeps(0))
        one, _, _ = self.run_scene("np1", text)
        two, _, _ = self.run_scene("np2", text, ranks=2)
        self.assertGreater(summary(two)["substeps"], 10)
        # The energies are sums over ranks, in another order.
        harness.assert_same_results(self, one, two, "two ranks", energy_tolerance=1e-12)

    def test_stop_and_restart_gives_the_bits_of_one_run(self):
        text = scene(1.0, substeps(0), output_interval=0.25)
        through, _, _ = self.run_scene("through", text)
        stopped, path, result = self.run_scene("stopped", text, "--stop-after", "40", check=False)
        self.assertEqual(result.returncode, 130, result.stdout + result.stderr)
        harness.run_fracas(["--restart", path], cwd=os.path.dirname(path), check=True, timeout=600)
        harness.assert_same_results(self, through, stopped, "restart")

    def test_what_it_cannot_take_is_refused(self):
        fault = harness.quick_planar_fault(0.5, 0.1).replace(
            '<Parameter name="End time" type="double" value="0.5"/>',
            '<Parameter name="End time" type="double" value="0.5"/>' + substeps(0))
        directory = os.path.join(self.work, "split")
        os.makedirs(directory)
        result = harness.run_fracas([harness.write_scene(directory, "s.xml", fault)], cwd=directory)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("multi-rate stepping (Scene->Time->Substeps) cannot take fault", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(directory, "results")))

        long_step = '<Parameter name="Time step" type="double" value="0.05"/>' + substeps(0)
        _, _, result = self.run_scene("long", scene(0.5, long_step), check=False)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("the long step of multi-rate stepping", result.stderr)
        self.assertIn("exceeds the stable limit", result.stderr)

        # 0.002 s / 2: within the elements' limit and the energy rows' 0.0025 s, but not the springs' limit.
        short = '<Parameter name="Time step" type="double" value="0.002"/>' + substeps(2)
        _, _, result = self.run_scene("short", scene(0.5, short), check=False)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("the short step of multi-rate stepping", result.stderr)

        # A long step above the energy rows' interval (End time / 200 = 0.0025 s) would lose rows.
        rows = '<Parameter name="Time step" type="double" value="0.01"/>' + substeps(0)
        _, _, result = self.run_scene("rows", scene(0.5, rows), check=False)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("exceeds the shortest record interval", result.stderr)


if __name__ == "__main__":
    harness.main()
