"""Shared helpers for the tests that run the fracas executable (ctest passes --fracas and --mpirun)."""
import argparse
import csv
import hashlib
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")
_options = None


def options():
    global _options
    if _options is None:
        parser = argparse.ArgumentParser()
        parser.add_argument("--fracas", required=True)
        parser.add_argument("--mpirun", default="mpirun")
        parser.add_argument("unittest_args", nargs="*")
        _options = parser.parse_args()
        _options.fracas = os.path.abspath(_options.fracas)
    return _options


def run_fracas(args, ranks=1, cwd=None, timeout=300, check=False, fracas=None):
    """Runs fracas (`fracas`: another executable than --fracas) and returns the CompletedProcess with text output.
    One rank runs as a plain process, the way a user runs fracas (mpirun -np 1 would add 2-3 s to every run); more
    ranks run under mpirun."""
    o = options()
    command = [fracas or o.fracas] + list(args)
    if ranks != 1:
        command = [o.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
    result = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if check and result.returncode != 0:
        raise AssertionError(f"{' '.join(command)} failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result


def scene_text(name):
    with open(os.path.join(SCENES, name)) as f:
        return f.read()


def input_scene(name):
    """The text of input/<name>.xml, the project's own scenes."""
    with open(os.path.join(HERE, "..", "..", "input", name + ".xml")) as f:
        return f.read()


def quick_planar_fault(end_time, fault_interval):
    """input/planar_s1.0_quick.xml shortened to `end_time`, its fault recorded every `fault_interval` s, quiet."""
    text = input_scene("planar_s1.0_quick")
    for old, new in (('name="End time" type="double" value="7.0"', f'name="End time" type="double" value="{end_time}"'),
                     ('name="Output interval" type="double" value="0.02"',
                      f'name="Output interval" type="double" value="{fault_interval}"'),
                     ('<ParameterList name="Output">', '<ParameterList name="Run"><Parameter name="Quiet" type="bool" '
                      'value="true"/></ParameterList><ParameterList name="Output">')):
        assert old in text, old
        text = text.replace(old, new)
    return text


def param(name, value, kind="double"):
    """One scene parameter as XML."""
    return f'<Parameter name="{name}" type="{kind}" value="{value}"/>'


def scene_add(text, sublist, xml):
    """`text` with `xml` at the start of its first sublist named `sublist` (created at the top if absent)."""
    opening = f'<ParameterList name="{sublist}">'
    if opening not in text:
        return text.replace('<ParameterList name="Scene">', f'<ParameterList name="Scene">{opening}{xml}</ParameterList>', 1)
    return text.replace(opening, opening + xml, 1)


def write_scene(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def _xml_value(value):
    """(Teuchos type, text) of a study-file value: bool as true/false, int, float, else string."""
    if isinstance(value, bool):
        return "bool", "true" if value else "false"
    if isinstance(value, int):
        return "int", str(value)
    if isinstance(value, float):
        return "double", repr(value)
    return "string", str(value)


def _sweep_xml(name, path, values, indent):
    """One sweep's sublist; with `path` None, `values` are the (name, path, values) of a zipped group."""
    if path is None:
        inner = [line for member in values for line in _sweep_xml(*member, indent=indent + "  ")]
        return [f'{indent}<ParameterList name="{name}">'] + inner + [f"{indent}</ParameterList>"]
    kind = _xml_value(values[0])[0]
    array = {"int": "Array(int)", "double": "Array(double)"}.get(kind, "Array(string)")
    text = ", ".join(_xml_value(v)[1] for v in values)
    return [f'{indent}<ParameterList name="{name}">',
            f'{indent}  <Parameter name="Path" type="string" value="{path}"/>',
            f'{indent}  <Parameter name="Values" type="{array}" value="{{{text}}}"/>', f"{indent}</ParameterList>"]


def study_xml(name, sweeps, metrics, base=None, generator=None, sets=(), remove=(), run=None):
    """The text of a study file (docs/studies.md): `sweeps` as (name, path, values) with the Array type from the
    values (strings and bools: Array(string)), or (name, None, [(name, path, values), ...]) for a zipped group,
    `metrics` one comma-separated string, the scene from `base` (a path) or `generator` (fault_geometry.py's
    arguments) or neither (a sweep of Base scene), `sets` as (path, value), `remove` the Reference's removals,
    `run` the Run list's {parameter: value}."""
    lines = ['<ParameterList name="Study">', f'  <Parameter name="Name" type="string" value="{name}"/>']
    if base is not None:
        lines.append(f'  <Parameter name="Base scene" type="string" value="{base}"/>')
    if generator is not None:
        lines += ['  <ParameterList name="Generator">',
                  f'    <Parameter name="Arguments" type="string" value="{generator}"/>', "  </ParameterList>"]
    lines.append('  <ParameterList name="Sweeps">')
    for sweep in sweeps:
        lines += _sweep_xml(*sweep, indent="    ")
    lines.append("  </ParameterList>")
    if sets:
        lines.append('  <ParameterList name="Set">')
        lines += [f'    <Parameter name="{p}" type="{_xml_value(v)[0]}" value="{_xml_value(v)[1]}"/>' for p, v in sets]
        lines.append("  </ParameterList>")
    lines.append(f'  <Parameter name="Metrics" type="string" value="{metrics}"/>')
    if remove:
        lines += ['  <ParameterList name="Reference">',
                  f'    <Parameter name="Remove" type="Array(string)" value="{{{", ".join(remove)}}}"/>',
                  "  </ParameterList>"]
    if run:
        lines.append('  <ParameterList name="Run">')
        lines += [f'    <Parameter name="{p}" type="{_xml_value(v)[0]}" value="{_xml_value(v)[1]}"/>'
                  for p, v in run.items()]
        lines.append("  </ParameterList>")
    return "\n".join(lines + ["</ParameterList>", ""])


def write_gmsh22(path, nodes, triangles, lines=None):
    """A gmsh 2.2 ASCII mesh: nodes [(x, y)], triangles [(a, b, c)] (0-based, counter-clockwise) and named lines
    {name: [(a, b), ...]} as 1-D physical groups (boundaries or fault lines)."""
    lines = lines or {}
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        if lines:
            f.write("$PhysicalNames\n%d\n" % len(lines))
            for tag, name in enumerate(lines, start=1):
                f.write(f'1 {tag} "{name}"\n')
            f.write("$EndPhysicalNames\n")
        f.write("$Nodes\n%d\n" % len(nodes))
        for k, (x, y) in enumerate(nodes):
            f.write(f"{k + 1} {x!r} {y!r} 0\n")
        elements = [(1, tag, edge) for tag, name in enumerate(lines, start=1) for edge in lines[name]]
        elements += [(2, len(lines) + 1, t) for t in triangles]
        f.write("$EndNodes\n$Elements\n%d\n" % len(elements))
        for k, (kind, tag, ids) in enumerate(elements):
            f.write(f"{k + 1} {kind} 2 {tag} {tag} " + " ".join(str(i + 1) for i in ids) + "\n")
        f.write("$EndElements\n")


def snapshots(h5_path):
    """All snapshots of a results file: a list of (step, time, {field: array})."""
    out = []
    with h5py.File(h5_path, "r") as f:
        for key in sorted(f["snapshots"].keys()):
            g = f["snapshots"][key]
            fields = {k: np.array(g[k]) for k in g if isinstance(g[k], h5py.Dataset)}
            out.append((int(g.attrs["step"]), float(g.attrs["time"]), fields))
    return out


def h5_datasets(h5_path):
    """Every dataset of an HDF5 file, by path, as an array."""
    out = {}
    with h5py.File(h5_path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, np.array(obj)) if isinstance(obj, h5py.Dataset) else None)
    return out


def assert_same_results(test, a, b, what, energy_tolerance=None):
    """Two results directories hold the same run: every dataset of fields.h5, faults.h5 and traces.h5 bit for
    bit, and energy.csv byte for byte, or (energy_tolerance, when the energies are sums in another order: other
    ranks, threads) every entry within that fraction of its own largest value. A quadrature residual is a small
    difference of large sums whose round-off is theirs, so it is judged against the ledger's largest entry."""
    for name in ("fields.h5", "faults.h5", "traces.h5"):
        da, db = h5_datasets(os.path.join(a, name)), h5_datasets(os.path.join(b, name))
        test.assertEqual(sorted(da), sorted(db), f"{what}: {name} holds other datasets")
        for key in da:
            test.assertTrue(np.array_equal(da[key], db[key]), f"{what}: {name}/{key} differs")
    if energy_tolerance is None:
        with open(os.path.join(a, "energy.csv"), "rb") as fa, open(os.path.join(b, "energy.csv"), "rb") as fb:
            test.assertEqual(fa.read(), fb.read(), f"{what}: energy.csv differs")
        return
    with open(os.path.join(a, "energy.csv")) as fa, open(os.path.join(b, "energy.csv")) as fb:
        ra, rb = list(csv.DictReader(fa)), list(csv.DictReader(fb))
    test.assertEqual(len(ra), len(rb))
    columns = [c for c in ra[0] if c not in ("time", "step", "balance", "relative balance error")]
    largest = max(abs(float(r[c])) for r in ra for c in columns)
    for column in columns:
        x, y = np.array([float(r[column]) for r in ra]), np.array([float(r[column]) for r in rb])
        scale = largest if "residual" in column else max(np.abs(x).max(), 1e-300)
        test.assertLessEqual(np.abs(x - y).max() / scale, energy_tolerance, f"{what}: energy '{column}'")


def datasets_without_unit(h5_path):
    """The datasets of an HDF5 file that carry no "unit" attribute."""
    missing = []
    with h5py.File(h5_path, "r") as f:
        f.visititems(lambda name, item: missing.append(name)
                     if isinstance(item, h5py.Dataset) and "unit" not in item.attrs else None)
    return missing


def tree_digest(directory):
    """sha256 of every file under a directory, to show it was left untouched."""
    digest = {}
    for root, _, files in os.walk(directory):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                digest[os.path.relpath(path, directory)] = hashlib.sha256(f.read()).hexdigest()
    return digest


def main():
    o = options()
    unittest.main(argv=[sys.argv[0]] + o.unittest_args, verbosity=2)


class WorkDirTest(unittest.TestCase):
    """Each test runs in a fresh temporary directory (results go to results/<scene name> below it)."""

    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="fracas-app-")
        self.work = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def run_in(self, name, text, *args, ranks=1, check=True, timeout=600):
        """Writes `text` as s.xml in a fresh directory `name` and runs fracas on it there (args before the scene):
        (directory, scene path, CompletedProcess)."""
        directory = os.path.join(self.work, name)
        os.makedirs(directory, exist_ok=True)
        path = write_scene(directory, "s.xml", text)
        result = run_fracas(list(args) + [path], ranks=ranks, cwd=directory, check=check, timeout=timeout)
        return directory, path, result
