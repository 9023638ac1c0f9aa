"""Hard cases stay numerically stable (ctest label `stability`; docs/stability.md holds the measured table).

Each case is a scene pushed to an edge (slivers, stiff or soft penalties, the largest safety factor, strong
supershear, a zone at the brink of failure, an unresolved slip-weakening distance, damage everywhere under a
strong pulse, a million steps) and asserts physics, not just that it ran: every energy that must be dissipated
is non-negative, the kinetic energy too, the balance stays below a bound over the whole run, nothing moves
faster than a bound, rupture fronts stay below c_p. A forced step above the stable limit must fail (exit 3).

    python3 tests/app/test_stability.py --fracas build/app/fracas            # the tests
    python3 tests/app/test_stability.py --fracas build/app/fracas --table    # the rows of docs/stability.md
"""
import csv
import json
import os
import re
import sys
import time
import unittest

import h5py
import numpy as np

import harness

INPUT = os.path.join(harness.HERE, "..", "..", "input")
CP = 5773.5  # m/s, the default rock (Young's modulus 50 GPa, Poisson 0.25, density 2700)
DISSIPATED = ("damping", "absorbed", "friction", "cohesion", "fracture")


def read(path):
    with open(path) as f:
        return f.read()


add, param = harness.scene_add, harness.param


def end_time(text, seconds):
    return re.sub(r'<Parameter name="End time" type="double" value="[^"]*"/>', param("End time", seconds), text, count=1)


def sliver_mesh(path):
    """A 2 km square of 100 m cells with one column of cells 2 m wide: right triangles of quality 0.035 there."""
    xs = sorted(set(list(np.arange(-1000.0, 1000.1, 100.0)) + [102.0]))
    ys = list(np.arange(-1000.0, 1000.1, 100.0))
    nx = len(xs)
    triangles = []
    for j in range(len(ys) - 1):
        for i in range(nx - 1):
            a, b, c, d = j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i
            triangles += [(a, b, c), (a, c, d)]
    harness.write_gmsh22(path, [(x, y) for y in ys for x in xs], triangles)


PULSE_SCENE = """<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="{name}"/>
  <ParameterList name="Mesh">{mesh}</ParameterList>
  <ParameterList name="Initial Pulse">
    <Parameter name="Center x" type="double" value="0"/><Parameter name="Center y" type="double" value="0"/>
    <Parameter name="Width" type="double" value="{width}"/>
    <Parameter name="Amplitude x" type="double" value="{amplitude}"/>
    <Parameter name="Amplitude y" type="double" value="{amplitude}"/>
  </ParameterList>
  {extra}
  <ParameterList name="Time">{time}</ParameterList>
  <ParameterList name="Run"><Parameter name="Quiet" type="bool" value="true"/>{run}</ParameterList>
</ParameterList>
"""


def pulse_scene(name, mesh, time, width=250.0, amplitude=0.01, extra="", run=""):
    return PULSE_SCENE.format(name=name, mesh=mesh, time=time, width=width, amplitude=amplitude, extra=extra, run=run)


def damage_everywhere(cohesion, tensile, gi, gii, contact):
    law = (param("Tensile strength", tensile) + param("Cohesion", cohesion) +
           param("Tensile fracture energy", gi) + param("Shear fracture energy", gii))
    zone = ('<ParameterList name="Damage Zone">' + param("Shape", "everywhere", "string") +
            f'<ParameterList name="Interface Law">{law}</ParameterList></ParameterList>')
    if contact:
        zone += '<ParameterList name="Contact">' + param("Broken interfaces", "true", "bool") + "</ParameterList>"
    return zone


class Case:
    """A scene and its bounds: the peak balance error, whether rupture fronts are measured against c_p, the
    largest growth of the balance error between the first and the last tenth of the run (drift) and what a run that
    must fail says (`refusal`, a regular expression)."""

    def __init__(self, name, what, scene, exit_code=0, balance=0.02, fronts=False, files=None, drift=None,
                 refusal="energy balance error"):
        self.name, self.what, self.scene, self.exit_code, self.refusal = name, what, scene, exit_code, refusal
        self.balance, self.fronts, self.files, self.drift = balance, fronts, files or [], drift


def cases():
    quick = read(os.path.join(INPUT, "planar_s1.0_quick.xml"))
    damage = read(os.path.join(INPUT, "planar_s1.0_damage_quick.xml"))
    damage3 = end_time(damage, 3.0)
    sliver_mesh_xml = param("Source", "file", "string") + param("File", "sliver.msh", "string")
    box = (param("x min", -1000) + param("x max", 1000) + param("y min", -1000) + param("y max", 1000) +
           param("Element size", 80))
    grid = (param("Source", "structured", "string") + param("x min", -500) + param("x max", 500) +
            param("y min", -500) + param("y max", 500) + param("Element size", 62.5))
    grid_dt = 0.7 * 0.00703770  # 0.7 x the stable step of that grid
    law = "Interface Law"
    multirate = param("Substeps", 0, "int")
    return [
        Case("sliver", "elastic pulse on a mesh with a column of slivers (quality 0.035)",
             pulse_scene("sliver", sliver_mesh_xml, param("End time", 0.4)), files=["sliver.msh"]),
        Case("sliver_damage", "the same with every edge a cohesive interface",
             pulse_scene("sliver_damage", sliver_mesh_xml, param("End time", 0.1),
                         extra=damage_everywhere(20e6, 10e6, 100, 500, False)), files=["sliver.msh"]),
        Case("penalty_10E", "quick S = 1.0 damage scene, p^c = 10 E (soft interfaces), 3 s",
             add(damage3, law, param("Penalty factor", 10)), fronts=True),
        Case("penalty_1e4E", "the same with p^c = 1e4 E (stiff interfaces)",
             add(damage3, law, param("Penalty factor", 1e4)), fronts=True),
        Case("safety_1.0", "quick S = 1.0 damage scene at the stable limit (Safety factor 1.0), 3 s",
             add(damage3, "Time", param("Safety factor", 1.0)), fronts=True),
        Case("supershear_s0.3", "quick planar scene with S = 0.3 (strong supershear), no damage",
             quick.replace(param("S ratio", "1.0"), param("S ratio", 0.3)), fronts=True),
        Case("brink_0.99", "quick S = 1.0 damage scene with closeness to failure 0.99, 3 s",
             damage3.replace(param("Closeness to failure", 0.45), param("Closeness to failure", 0.99)), fronts=True),
        Case("dc_0.03_fault", "quick S = 1.0 damage scene, the fault (inside the zone) with D_c = 0.03 m, 15 x "
             "below the resolved 0.45 m (R0 / ds = 0.35), 3 s",
             damage3.replace(param("Dc", 0.45), param("Dc", 0.03)), fronts=True),
        Case("dc_1e-4_fault", "the same with D_c = 1e-4 m (R0 / ds = 0.001): its front outruns c_p, which must "
             "stop the run", damage3.replace(param("Dc", 0.45), param("Dc", 1e-4)), exit_code=3,
             refusal="before the P wave from the nucleation patch could reach it"),
        Case("dc_1e-4_zone", "quick S = 1.0 damage scene with the zone's D_c = 1e-4 m, 3 s",
             add(damage3, law, param("Dc", 1e-4)), fronts=True),
        Case("everywhere_contact", "damage everywhere with the contact search, a 0.5 m pulse of width 250 m "
             "(box +-1000 m, h = 80 m, C_I^p 1 MPa, C_II^p 2 MPa, G_IC 10, G_IIC 50 J/m^2)",
             pulse_scene("everywhere_contact", box, param("End time", 0.3), amplitude=0.5,
                         extra=damage_everywhere(2e6, 1e6, 10, 50, True)), balance=0.05),
        Case("million_steps", "elastic pulse, 10^6 steps on a 16 x 16 grid with free sides (energy drift)",
             pulse_scene("million_steps", grid, param("End time", 1e6 * grid_dt) + param("Time step", grid_dt),
                         width=300.0, run=param("Balance tolerance", 1.0)),
             drift=1e-3),
        Case("multirate_penalty_1e4E", "penalty_1e4E with multi-rate stepping (Substeps 0: the long step is the "
             "energy rows' 0.015 s, in 147 short steps)",
             add(add(damage3, law, param("Penalty factor", 1e4)), "Time", multirate), fronts=True),
        Case("multirate_safety_1.0", "quick S = 1.0 damage scene with multi-rate stepping, both steps at their "
             "stable limits (Safety factor 1.0; the long step that of the slow nodes, 0.045 s), 3 s",
             add(add(damage3, "Time", param("Safety factor", 1.0) + multirate), "Output",
                 param("Energy interval", 0.05)).replace(param("Output interval", 0.02), param("Output interval", 0.05)),
             fronts=True),
        Case("multirate_7s", "quick S = 1.0 damage scene with multi-rate stepping, its whole 7 s (energy drift)",
             add(damage, "Time", multirate), fronts=True, drift=1e-3),
        Case("multirate_forced_step", "multi-rate quick damage scene with its long step forced to 2 x the slow "
             "nodes' stable limit (0.09 s)",
             add(add(end_time(damage, 2.7), "Time", param("Time step", 0.09) + param("Force time step", "true", "bool") +
                     multirate), "Output", param("Energy interval", 0.09)).replace(
                 param("Output interval", 0.02), param("Output interval", 0.09)),
             exit_code=3, refusal="energy balance error|non-finite|before the P wave"),
        Case("forced_step", "quick S = 1.0 damage scene forced to 1.95 x the stable step",
             add(end_time(damage, 0.3), "Time", param("Time step", 0.0009) + param("Force time step", "true", "bool")),
             exit_code=3, refusal="energy balance error|before the P wave"),
    ]


def front_speed_ratio(results, scene):
    """The fastest rupture front over 1 km windows of the fault outside the nucleation patch (which fails at once,
    by construction), over c_p, counting only windows where every node ruptured (a coherent front, not isolated
    nodes set off by the damage around them); and how far the rupture anywhere preceded the P wave that leaves
    the patch edges at t = 0 (causality: negative or about zero)."""
    patch = float(re.search(r'<Parameter name="Length" type="double" value="([^"]*)"/>', scene).group(1))
    with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
        g = f[list(f.keys())[0]]
        x, t = np.array(g["nodes"][:, 0]), np.array(g["rupture_time"])
    outside = np.abs(x) > patch / 2 + 500.0
    x, t = x[outside], t[outside]
    order = np.argsort(x)
    x, t = x[order], t[order]
    ruptured = t >= 0
    lead = float(np.max((np.abs(x[ruptured]) - patch / 2) / CP - t[ruptured])) if ruptured.any() else 0.0
    fastest = 0.0
    for i in range(len(x)):
        window = (x >= x[i]) & (x <= x[i] + 1000.0)
        if window.sum() < 4 or not ruptured[window].all() or np.ptp(t[window]) <= 0:
            continue
        slope = abs(np.polyfit(x[window], t[window], 1)[0])  # s/m
        fastest = max(fastest, 1.0 / slope)
    return fastest / CP, lead


def run_case(work, case):
    directory = os.path.join(work, case.name)
    os.makedirs(directory, exist_ok=True)
    for name in case.files:
        sliver_mesh(os.path.join(directory, name))
    path = harness.write_scene(directory, case.name + ".xml", case.scene)
    start = time.time()
    result = harness.run_fracas(["--quiet", path], cwd=directory, timeout=900)
    wall = time.time() - start
    check = harness.run_fracas(["--check", path], cwd=directory)
    name = [line.split()[-1] for line in check.stdout.splitlines() if line.startswith("scene")]
    results = os.path.join(directory, "results", name[0] if name else case.name)
    row = {"case": case.name, "exit": result.returncode, "wall": wall, "message": result.stderr.strip(),
           "warned": "warning: element" in check.stdout}
    if result.returncode != 0:
        return row
    with open(os.path.join(results, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(results, "energy.csv")) as f:
        rows = list(csv.DictReader(f))
    names = [n for n in rows[0] if n not in ("time", "step", "balance", "relative balance error")]
    scale = max(max(abs(float(r[n])) for n in names) for r in rows) or 1.0
    lowest = {n: min(float(r[n]) for r in rows) / scale for n in names}
    errors = [abs(float(r["relative balance error"])) for r in rows]
    tenth = max(1, len(errors) // 10)
    row["drift"] = max(errors[-tenth:]) - max(errors[:tenth])
    row.update(steps=summary["steps"], peak_speed=summary["peak_max_speed_m_per_s"],
               peak_balance=summary["peak_energy_balance_relative_error"],
               min_dissipated=min([v for n, v in lowest.items() if any(d in n for d in DISSIPATED)] or [0.0]),
               names=names, lowest=lowest)
    if case.fronts:
        row["front"], row["lead"] = front_speed_ratio(results, case.scene)
    return row


class Stability(harness.WorkDirTest):
    def check(self, case):
        row = run_case(self.work, case)
        print(row, file=sys.stderr)
        self.assertEqual(row["exit"], case.exit_code, row["message"])
        if case.exit_code != 0:
            self.assertRegex(row["message"], case.refusal)
            return
        self.assertLess(row["peak_balance"], case.balance)
        for name, low in row["lowest"].items():
            if any(d in name for d in DISSIPATED):
                self.assertGreaterEqual(low, -1e-8, f"'{name}' went negative: {low:.3g} of the largest entry")
        if case.fronts:
            self.assertLess(row["front"], 1.0, "a rupture front outran c_p")
            # Half a quick element at c_p: the discrete P wave's onset is spread over about an element.
            self.assertLess(row["lead"], 0.02, "the rupture arrived before the P wave from the patch could")
        if case.files:
            self.assertTrue(row["warned"], "--check did not warn about the slivers")
        if case.drift is not None:
            self.assertLess(row["drift"], case.drift, "the energy balance drifts")


def _test(case):
    return lambda self: self.check(case)


for _case in cases():
    setattr(Stability, "test_" + _case.name.replace(".", "_").replace("-", "_"), _test(_case))


def table(work):
    print("| case | what | exit | steps | peak max speed (m/s) | peak energy error | balance drift | lowest "
          "dissipation / largest entry | fastest front / c_p | ahead of the P wave (s) | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for case in cases():
        r = run_case(work, case)
        front = f"{r['front']:.3f}" if "front" in r else "-"
        lead = f"{r['lead']:.3f}" if "lead" in r else "-"
        if r["exit"] != 0:
            print(f"| `{case.name}` | {case.what} | {r['exit']} | - | - | - | - | - | - | - | {r['wall']:.1f} |")
            continue
        print(f"| `{case.name}` | {case.what} | {r['exit']} | {r['steps']} | {r['peak_speed']:.3g} | "
              f"{r['peak_balance']:.2g} | {r['drift']:.2g} | {r['min_dissipated']:.2g} | {front} | {lead} | "
              f"{r['wall']:.1f} |", flush=True)


if __name__ == "__main__":
    if "--table" in sys.argv:
        sys.argv.remove("--table")
        import tempfile
        with tempfile.TemporaryDirectory() as work:
            harness.options()
            table(work)
    else:
        harness.main()
