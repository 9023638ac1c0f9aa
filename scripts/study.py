#!/usr/bin/env python3
"""Parametric studies: one base scene, swept parameters, one run per case, one table.

A study file is Teuchos XML like a scene (docs/studies.md has the reference):

    <ParameterList name="Study">
      <Parameter name="Name" type="string" value="resolution"/>
      <Parameter name="Base scene" type="string" value="../input/planar_s1.0_quick.xml"/>  (relative to the file)
      (or, for a scene that scripts/fault_geometry.py generates, instead of the Base scene:
      <ParameterList name="Generator">
        <Parameter name="Arguments" type="string" value="kink -damage -quick"/>
      </ParameterList>
      and sweeps of `Generator->NAME` add `-NAME VALUE` to its arguments, e.g. Generator->alpha; a bool value
      adds the flag `-NAME` where true; or a sweep whose Path is `Base scene` and whose Values (Array(string))
      are scene files, e.g. the files of a depth series)
      <ParameterList name="Sweeps">            (every combination of the sweeps' values is a case)
        <ParameterList name="ds">
          <Parameter name="Path" type="string" value="Mesh->Fine element size"/>
          <Parameter name="Values" type="Array(double)" value="{230, 115}"/>
        </ParameterList>
        <ParameterList name="penalty">       (a zipped group: its sweeps, of one length, change together,
          <ParameterList name="factor">        so it adds the 2 pairs (100, 0.7) and (1000, 0.5), not 4)
            <Parameter name="Path" type="string" value="Damage Zone->Interface Law->Penalty factor"/>
            <Parameter name="Values" type="Array(double)" value="{100, 1000}"/>
          </ParameterList>
          <ParameterList name="safety">
            <Parameter name="Path" type="string" value="Time->Safety factor"/>
            <Parameter name="Values" type="Array(double)" value="{0.7, 0.5}"/>
          </ParameterList>
        </ParameterList>
      </ParameterList>
      <ParameterList name="Set">               (optional: the same change in every case)
        <Parameter name="Time->End time" type="double" value="3"/>
      </ParameterList>
      <Parameter name="Metrics" type="string" value="rupture time at 5 R0, front transition, handover"/>
      <Parameter name="R0" type="double" value="1194"/>   (m, for the metrics in R0; default: from fracas --check)
      <ParameterList name="Reference">         (optional, for the delays: each case's scene, changed so)
        <Parameter name="Remove" type="Array(string)" value="{Damage Zone}"/>   (sublists or parameters)
        <ParameterList name="Set"/>           (optional: changes like the study's Set)
      </ParameterList>
      <ParameterList name="Run">
        <Parameter name="Parallel cases" type="int" value="2"/>   (how many run at once here)
        <Parameter name="Ranks" type="int" value="1"/>            (per case, through mpirun)
        <Parameter name="Threads" type="int" value="1"/>          (per rank, --kokkos-threads)
        <Parameter name="Directory" type="string" value="studies"/>   (relative to the study file)
      </ParameterList>
    </ParameterList>

Usage:
    study.py run STUDY.xml [--fracas PATH]       runs the cases not yet finished (finished ones are kept), then
                                                 writes the table (table.csv, table.json) and plot (table.png)
    study.py slurm STUDY.xml [--fracas PATH]     writes slurm.sh, a job array of the cases (the batch system runs
                                                 them: `sbatch slurm.sh`, then `study.py table STUDY.xml`)
    study.py run-case STUDY.xml K [--fracas P]   runs case K alone (what each array task does)
    study.py table STUDY.xml                     the table and plot from the finished cases
    study.py scenes STUDY.xml                    writes every case's scene to <Directory>/<Name>/scenes/ and runs
                                                 nothing (to look at what a study will run)

Each case lives in <Directory>/<Name>/case_K/: its scene.xml, its results, and case.json (the swept values,
the commit, the wall time of the process and of the time loop, steps, throughput, exit code and metrics). A case
is finished when case.json says so for the same scene text; a changed study reruns only the cases it changed.
A case's reference run (the study's Reference) lives in <Directory>/<Name>/reference_<hash>/, one per distinct
reference scene, so cases whose references are the same scene share one run.  When the study sweeps
Mesh->Realization, table_by_group.csv/json give per group of cases that differ only in the realization the mean
and standard deviation of each numeric column.
"""
import argparse
import concurrent.futures
import csv
import datetime
import fcntl
import hashlib
import itertools
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_metrics  # noqa: E402

REALIZATION = "Mesh->Realization"
GENERATOR = "Generator"
BASE_SCENE = "Base scene"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRACAS = os.path.join(REPO, "build", "app", "fracas")
FAULT_GEOMETRY = os.path.join(REPO, "scripts", "fault_geometry.py")


class StudyError(Exception):
    pass


def _child(parent, tag, name):
    for element in parent.findall(tag):
        if element.get("name") == name:
            return element
    return None


def _value(parent, name, default=None):
    p = _child(parent, "Parameter", name)
    if p is None:
        if default is None:
            raise StudyError(f"the study has no '{name}'")
        return default
    text, kind = p.get("value"), p.get("type")
    if kind == "double":
        return float(text)
    if kind == "int":
        return int(text)
    if kind == "bool":
        return text.lower() == "true"
    if kind.startswith("Array"):
        items = [x.strip() for x in text.strip().strip("{}").split(",") if x.strip()]
        convert = {"Array(double)": float, "Array(int)": int}.get(kind, str)
        return [convert(x) for x in items]
    return text


def set_parameter(scene_root, path, value, kind=None):
    """Sets `A->B->name` in a scene tree to `value`, creating the sublists and the parameter where absent (with
    type `kind`, or one guessed from the value)."""
    *lists, name = [part.strip() for part in path.split("->")]
    node = scene_root
    for sub in lists:
        child = _child(node, "ParameterList", sub)
        if child is None:
            child = ET.SubElement(node, "ParameterList", name=sub)
        node = child
    p = _child(node, "Parameter", name)
    if p is None:
        guess = kind or ("double" if isinstance(value, float) else "int" if isinstance(value, int) else "string")
        p = ET.SubElement(node, "Parameter", name=name, type=guess)
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, float):
        text = repr(value)
    else:
        text = str(value)
    p.set("value", text)


def remove_parameter(scene_root, path):
    """Removes the sublist or parameter `A->B->name` from a scene tree; StudyError where there is none."""
    *lists, name = [part.strip() for part in path.split("->")]
    node = scene_root
    for sub in lists:
        node = _child(node, "ParameterList", sub)
        if node is None:
            raise StudyError(f"the Reference removes '{path}', which the scene does not have")
    target = _child(node, "ParameterList", name)
    target = target if target is not None else _child(node, "Parameter", name)
    if target is None:
        raise StudyError(f"the Reference removes '{path}', which the scene does not have")
    node.remove(target)


def _set_list(parent, name):
    """The (path, value, type) entries of the sublist `name` of `parent` (a study's Set)."""
    entries = _child(parent, "ParameterList", name)
    return [(p.get("name"), _value(entries, p.get("name")), p.get("type"))
            for p in (entries.findall("Parameter") if entries is not None else [])]


def _same_path(a, b):
    return [x.strip() for x in a.split("->")] == [x.strip() for x in b.split("->")]


def generator_option(path):
    """NAME of a sweep path `Generator->NAME` (an argument of the scene generator), else None."""
    parts = [x.strip() for x in path.split("->")]
    return parts[1] if len(parts) == 2 and parts[0] == GENERATOR else None


def generator_arguments(fixed, options):
    """The generator's command-line arguments: the fixed ones, then `-NAME VALUE` for each (NAME, value) of
    `options` (a flag `-NAME` for a true bool, nothing for a false one)."""
    args = shlex.split(fixed)
    for name, value in options:
        if isinstance(value, bool) or value in ("true", "false"):
            args += [f"-{name}"] if value in (True, "true") else []
        else:
            args += [f"-{name}", repr(value) if isinstance(value, float) else str(value)]
    return args


def generate_scene(args):
    """The scene text scripts/fault_geometry.py writes for `args`; StudyError with its message if it fails."""
    with tempfile.TemporaryDirectory() as tmp:
        # The header comment the generator writes (with its -out) is dropped when the scene is parsed, so only the
        # parameters reach a case's scene and its hash.
        out = os.path.join(tmp, "scene.xml")
        run = subprocess.run([sys.executable, FAULT_GEOMETRY] + list(args) + ["-out", "scene.xml"], cwd=tmp,
                             capture_output=True, text=True)
        if run.returncode != 0 or not os.path.isfile(out):
            message = (run.stderr.strip().splitlines() or ["(no message)"])[-1]
            raise StudyError(f"the generator failed for '{' '.join(args)}': {message}")
        with open(out) as f:
            return f.read()


class Study:
    def __init__(self, path):
        self.path = os.path.abspath(path)
        here = os.path.dirname(self.path)
        root = ET.parse(self.path).getroot()
        self.name = _value(root, "Name")
        if not self.name or "/" in self.name or self.name in (".", ".."):
            raise StudyError(f"the study's Name '{self.name}' must be a plain name")
        generator = _child(root, "ParameterList", GENERATOR)
        has_base = _child(root, "Parameter", BASE_SCENE) is not None
        sweeps = _child(root, "ParameterList", "Sweeps")
        groups = sweeps.findall("ParameterList") if sweeps is not None else []
        base_sweeps = [s for g in groups for s in ([g] + g.findall("ParameterList"))
                       if _same_path(_value(s, "Path", ""), BASE_SCENE)]
        if [generator is not None, has_base, bool(base_sweeps)].count(True) != 1 or len(base_sweeps) > 1:
            raise StudyError("the study needs one of a 'Base scene', a 'Generator' or a sweep of 'Base scene'")
        self.base, self.generator, self._generated = None, None, {}
        self.here = here
        if generator is not None:
            self.generator = _value(generator, "Arguments")
        elif has_base:
            self.base = self.scene_file(_value(root, BASE_SCENE))
        else:
            for value in _value(base_sweeps[0], "Values"):
                self.scene_file(value)  # each must exist
        # self.sweeps: every swept parameter, flat; self.factors: the indices into it of each factor of the
        # product (one sweep, or a zipped group whose members change together).
        self.sweeps, self.factors = [], []
        for sweep in groups:
            members = [sweep] if _child(sweep, "Parameter", "Path") is not None else sweep.findall("ParameterList")
            if not members:
                raise StudyError(f"the sweep '{sweep.get('name')}' needs a Path and Values, or sublists that do "
                                 "(a zipped group)")
            self.factors.append(list(range(len(self.sweeps), len(self.sweeps) + len(members))))
            for member in members:
                self.sweeps.append(self._sweep(member))
            lengths = [f"{self.sweeps[i][0]}: {len(self.sweeps[i][2])}" for i in self.factors[-1]]
            if len({len(self.sweeps[i][2]) for i in self.factors[-1]}) > 1:
                raise StudyError(f"the zipped group '{sweep.get('name')}' has sweeps of different lengths "
                                 f"({', '.join(lengths)})")
        self.fixed = _set_list(root, "Set")
        metrics = _value(root, "Metrics", "")
        self.metrics = [m.strip() for m in metrics.split(",") if m.strip()]
        for m in self.metrics:
            study_metrics.parse(m)  # refuses an unknown metric now, not after the runs
        self.R0 = _value(root, "R0", 0.0) or None
        reference = _child(root, "ParameterList", "Reference")
        self.reference = None
        if reference is not None:
            remove = _value(reference, "Remove", [])
            self.reference = {"remove": [remove] if isinstance(remove, str) else remove,
                              "set": _set_list(reference, "Set")}
        needing = [m for m in self.metrics if study_metrics.needs_reference(m)]
        if needing and self.reference is None:
            raise StudyError(f"metric '{needing[0]}' compares each case with a reference run: give the study a "
                             "Reference (docs/studies.md)")
        run = _child(root, "ParameterList", "Run")
        run = run if run is not None else ET.Element("ParameterList")
        self.parallel = _value(run, "Parallel cases", 1)
        self.ranks = _value(run, "Ranks", 1)
        self.threads = _value(run, "Threads", 1)
        self.directory = os.path.join(here, _value(run, "Directory", "studies"), self.name)

    def _sweep(self, sweep):
        """(name, path, values, kind) of one sweep sublist."""
        if _child(sweep, "Parameter", "Path") is None or _child(sweep, "Parameter", "Values") is None:
            raise StudyError(f"the sweep '{sweep.get('name')}' needs a Path and Values")
        values = _value(sweep, "Values")
        kind = _child(sweep, "Parameter", "Values").get("type")
        entry = (sweep.get("name"), _value(sweep, "Path"), values if isinstance(values, list) else [values],
                 {"Array(double)": "double", "Array(int)": "int"}.get(kind, "string"))
        if generator_option(entry[1]) and self.generator is None:
            raise StudyError(f"the sweep '{entry[0]}' sets a generator option, but the study has a Base scene, "
                             "not a Generator")
        return entry

    def scene_file(self, name):
        """A scene file named in the study, relative to it; StudyError where it does not exist."""
        path = os.path.normpath(os.path.join(self.here, name))
        if not os.path.isfile(path):
            raise StudyError(f"the base scene {path} does not exist")
        return path

    def base_root(self, case):
        """The tree of the case's base scene: generated, swept among files, or the study's one Base scene."""
        if self.generator is not None:
            return ET.fromstring(self.base_text(case))
        for name, path, _, _ in self.sweeps:
            if _same_path(path, BASE_SCENE):
                return ET.parse(self.scene_file(case[name])).getroot()
        return ET.parse(self.base).getroot()

    def cases(self):
        """Every combination of the factors' values (a zipped group's members take their k-th values together):
        a list of {sweep name: value}, the first factor outermost."""
        cases = []
        for combo in itertools.product(*[range(len(self.sweeps[f[0]][2])) for f in self.factors]):
            cases.append({self.sweeps[i][0]: self.sweeps[i][2][k] for f, k in zip(self.factors, combo) for i in f})
        return cases

    def scene_text(self, case, reference=False):
        """The case's scene; with `reference`, the scene of its reference run (the Reference's removals and
        Set applied after the sweeps)."""
        root = self.base_root(case)
        for path, value, kind in self.fixed:
            set_parameter(root, path, value, kind)
        for name, path, _, kind in self.sweeps:
            if not generator_option(path) and not _same_path(path, BASE_SCENE):
                set_parameter(root, path, case[name], kind)
        if reference:
            for path in self.reference["remove"]:
                remove_parameter(root, path)
            for path, value, kind in self.reference["set"]:
                set_parameter(root, path, value, kind)
        # Every case's results in its own folder (study_metrics.results_directory), and quiet.
        set_parameter(root, "Output->Directory", "output", "string")
        set_parameter(root, "Run->Quiet", True, "bool")
        return ET.tostring(root, encoding="unicode")

    def base_text(self, case):
        """The generated scene of the case (the generator runs once per distinct set of arguments)."""
        options = [(generator_option(path), case[name]) for name, path, _, _ in self.sweeps
                   if generator_option(path)]
        args = tuple(generator_arguments(self.generator, options))
        if args not in self._generated:
            self._generated[args] = generate_scene(args)
        return self._generated[args]

    def needs_reference(self):
        return any(study_metrics.needs_reference(m) for m in self.metrics)

    def reference_sha256(self, case):
        """The SHA-256 of the case's reference scene, or None where the study needs no reference run."""
        if not self.needs_reference():
            return None
        return hashlib.sha256(self.scene_text(case, reference=True).encode()).hexdigest()

    def case_directory(self, k):
        return os.path.join(self.directory, f"case_{k}")

    def reference_directory(self, case):
        return os.path.join(self.directory, f"reference_{self.reference_sha256(case)[:12]}")

    def realization_sweeps(self):
        """Names of the sweeps of Mesh->Realization."""
        return [name for name, path, _, _ in self.sweeps if _same_path(path, REALIZATION)]


def commit():
    try:
        return subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def read_record(directory):
    try:
        with open(os.path.join(directory, "case.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def finished(study, k):
    record = read_record(study.case_directory(k))
    text = study.scene_text(study.cases()[k])
    return record is not None and record.get("status") == "finished" and \
        record.get("scene_sha256") == hashlib.sha256(text.encode()).hexdigest() and \
        record.get("reference_sha256") == study.reference_sha256(study.cases()[k])


def run_scene(study, directory, text, fracas):
    """Writes `text` to directory/scene.xml and runs it there (fracas.log: its output); returns (the completed
    process, its wall time in s)."""
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "scene.xml"), "w") as f:
        f.write(text)
    command = [fracas, "--quiet", f"--kokkos-threads={study.threads}", "scene.xml"]
    if study.ranks > 1:
        root = ["--allow-run-as-root"] if os.geteuid() == 0 else []  # Open MPI refuses root without it
        command = ["mpirun"] + root + ["--oversubscribe", "-np", str(study.ranks)] + command
    start = time.time()
    run = subprocess.run(command, cwd=directory, capture_output=True, text=True)
    wall = time.time() - start
    with open(os.path.join(directory, "fracas.log"), "w") as f:
        f.write(run.stdout + run.stderr)
    return run, wall


def _last_error(run):
    return (run.stderr.strip().splitlines() or ["(no message)"])[-1]


def run_reference(study, case, fracas):
    """The results folder of the case's reference run, run first if it has not finished for the same scene (a
    lock file keeps two cases that share it from running it twice); StudyError if the run fails."""
    directory = study.reference_directory(case)
    text = study.scene_text(case, reference=True)
    sha = hashlib.sha256(text.encode()).hexdigest()
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            with open(os.path.join(directory, "reference.json")) as f:
                record = json.load(f)
        except (OSError, ValueError):
            record = {}
        if record.get("status") != "finished" or record.get("scene_sha256") != sha:
            run, wall = run_scene(study, directory, text, fracas)
            record = {"scene_sha256": sha, "exit": run.returncode, "process_wall_s": wall, "commit": commit(),
                      "status": "finished" if run.returncode == 0 else "failed"}
            if run.returncode != 0:
                record["error"] = _last_error(run)
            with open(os.path.join(directory, "reference.json"), "w") as f:
                json.dump(record, f, indent=1)
    if record["status"] != "finished":
        raise StudyError(f"the reference run {directory} failed ({record.get('error')})")
    return study_metrics.results_directory(directory)


def run_case(study, k, fracas):
    """Runs case k (whatever its state; its reference run first, where a metric needs one) and writes its
    case.json; returns the record."""
    case = study.cases()[k]
    directory = study.case_directory(k)
    os.makedirs(directory, exist_ok=True)
    text = study.scene_text(case)
    scene = os.path.join(directory, "scene.xml")
    record = {"case": k, "values": case, "commit": commit(), "ranks": study.ranks, "threads": study.threads,
              "scene_sha256": hashlib.sha256(text.encode()).hexdigest(),
              "reference_sha256": study.reference_sha256(case),
              "date": datetime.datetime.now().isoformat(timespec="seconds")}
    reference = None
    if study.needs_reference():
        try:
            reference = run_reference(study, case, fracas)
            record["reference"] = os.path.basename(os.path.dirname(reference))
        except (StudyError, study_metrics.MetricError) as e:
            record.update(status="failed", exit=None, error=str(e))
            with open(os.path.join(directory, "case.json"), "w") as f:
                json.dump(record, f, indent=1)
            return record
    run, wall = run_scene(study, directory, text, fracas)
    record.update(exit=run.returncode, process_wall_s=wall, status="finished" if run.returncode == 0 else "failed")
    if run.returncode == 0:
        results = study_metrics.results_directory(directory)
        with open(os.path.join(results, "summary.json")) as f:
            summary = json.load(f)
        record.update(steps=summary["steps"], loop_wall_s=summary["wall_time_s"],
                      updates_per_s=summary["element_updates_per_s"],
                      balance_error=summary["energy_balance_relative_error"])
        R0 = study.R0 or study_metrics.process_zone(fracas, scene, results)
        record["metrics"], errors = evaluate_metrics(study.metrics, results, R0, reference)
        if errors:
            record["metric_errors"] = errors
    else:
        record["error"] = _last_error(run)
    with open(os.path.join(directory, "case.json"), "w") as f:
        json.dump(record, f, indent=1)
    return record


def evaluate_metrics(metrics, results, R0, reference):
    """({metric: value}, {metric: why it has none}) for a finished run: a metric that does not apply to this
    case (no bend reached, no rupture at that distance) is None, with its reason, and the study goes on."""
    values, errors = {}, {}
    for m in metrics:
        try:
            values[m] = study_metrics.evaluate(m, results, R0, reference)
        except study_metrics.MetricError as e:
            values[m], errors[m] = None, str(e)
    return values, errors


def complete_metrics(study, k, record, fracas):
    """Evaluates the study's metrics that a finished case's record lacks (the study's Metrics grew after the case
    ran: the results are still there, so the case need not run again) and rewrites its case.json."""
    missing = [m for m in study.metrics if m not in (record.get("metrics") or {})]
    if record.get("status") != "finished" or not missing:
        return record
    directory = study.case_directory(k)
    results = study_metrics.results_directory(directory)
    reference = None
    if record.get("reference"):
        reference = study_metrics.results_directory(os.path.join(study.directory, record["reference"]))
    R0 = study.R0 or study_metrics.process_zone(fracas, os.path.join(directory, "scene.xml"), results)
    metrics = dict(record.get("metrics") or {})
    values, errors = evaluate_metrics(missing, results, R0, reference)
    metrics.update(values)
    record["metrics"] = metrics
    if errors:
        record["metric_errors"] = {**record.get("metric_errors", {}), **errors}
    with open(os.path.join(directory, "case.json"), "w") as f:
        json.dump(record, f, indent=1)
    return record


def table(study, fracas=None):
    """table.csv and table.json from the cases' records, and table.png (each metric against loop wall time)."""
    records = [read_record(study.case_directory(k)) for k in range(len(study.cases()))]
    records = [complete_metrics(study, k, r, fracas) for k, r in enumerate(records) if r is not None]
    columns = ["case"] + [s[0] for s in study.sweeps] + ["status", "exit", "commit", "ranks", "threads", "steps",
                                                        "loop_wall_s", "process_wall_s", "updates_per_s",
                                                        "balance_error"] + study.metrics
    rows = []
    for r in records:
        row = {"case": r["case"], **r["values"], **{c: r.get(c) for c in columns[1 + len(study.sweeps):]
                                                    if c not in study.metrics}}
        row.update({m: (r.get("metrics") or {}).get(m) for m in study.metrics})
        rows.append(row)
    write_table(study.directory, "table", columns, rows)
    if study.realization_sweeps():
        groups, group_columns = realization_groups(study, rows, columns)
        write_table(study.directory, "table_by_group", group_columns, groups)
    plot(study, rows)
    return rows


def _cell(value):
    """A table cell: empty for None, JSON for a list (a profile), the value otherwise."""
    if value is None:
        return ""
    return json.dumps(value) if isinstance(value, (list, dict)) else str(value)


def write_table(directory, name, columns, rows):
    """<name>.json (the rows) and <name>.csv (the columns, quoted where a cell holds a comma)."""
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, f"{name}.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(directory, f"{name}.csv"), "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_cell(row.get(c)) for c in columns])


NUMERIC = ["steps", "loop_wall_s", "process_wall_s", "updates_per_s", "balance_error"]


def mean_and_spread(values):
    """(mean, standard deviation with ddof = 1, n) of the finite numbers among `values` (True/False count as
    1/0; lists and None are left out); the deviation is None with fewer than two, the mean with none."""
    numbers = [float(v) for v in values if isinstance(v, (int, float)) and math.isfinite(v)]
    n = len(numbers)
    mean = sum(numbers) / n if n else None
    std = math.sqrt(sum((v - mean) ** 2 for v in numbers) / (n - 1)) if n > 1 else None
    return mean, std, n


def realization_groups(study, rows, columns):
    """Rows of table_by_group: one per group of cases with the same values of every sweep but the
    realization's, in the order of their first case: those values, the cases, the finished cases' realizations,
    and for each numeric column C and metric of the table, `C mean`, `C std` and `C n` over the finished
    cases."""
    realization = study.realization_sweeps()
    others = [name for name, _, _, _ in study.sweeps if name not in realization]
    quantities = NUMERIC + study.metrics
    groups = {}
    for row in rows:
        groups.setdefault(tuple(json.dumps(row.get(name)) for name in others), []).append(row)
    out = []
    for number, members in enumerate(groups.values()):
        done = [r for r in members if r["status"] == "finished"]
        entry = {"group": number, **{name: members[0].get(name) for name in others},
                 "cases": [r["case"] for r in members], "finished": len(done),
                 "realizations": [[r.get(name) for name in realization] if len(realization) > 1
                                  else r.get(realization[0]) for r in done]}
        for q in quantities:
            entry[f"{q} mean"], entry[f"{q} std"], entry[f"{q} n"] = mean_and_spread([r.get(q) for r in done])
        out.append(entry)
    group_columns = ["group"] + others + ["cases", "finished", "realizations"] + \
        [f"{q} {what}" for q in quantities for what in ("mean", "std", "n")]
    return out, group_columns


def plot(study, rows):
    done = [r for r in rows if r["status"] == "finished"]
    if not done or not study.metrics:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(study.metrics), figsize=(4.5 * len(study.metrics), 3.6), squeeze=False)
    for ax, m in zip(axes[0], study.metrics):
        points = [(r["loop_wall_s"], r[m]) for r in done if isinstance(r[m], (int, float))]
        if points:
            ax.plot(*zip(*points), "o")
        ax.set_xscale("log")
        ax.set_xlabel("wall time of the time loop (s)")
        ax.set_title(m, fontsize=9)
    fig.suptitle(f"study {study.name}: what each case costs")
    fig.tight_layout()
    fig.savefig(os.path.join(study.directory, "table.png"), dpi=110)
    plt.close(fig)


def write_scenes(study):
    """Each case's scene as <Directory>/<Name>/scenes/case_K.xml (not in the case folders, where a finished
    case's scene must stay the one its results came from); returns the paths."""
    folder = os.path.join(study.directory, "scenes")
    os.makedirs(folder, exist_ok=True)
    paths = []
    for k, case in enumerate(study.cases()):
        paths.append(os.path.join(folder, f"case_{k}.xml"))
        with open(paths[-1], "w") as f:
            f.write(study.scene_text(case))
    return paths


def slurm_script(study, fracas):
    os.makedirs(study.directory, exist_ok=True)
    path = os.path.join(study.directory, "slurm.sh")
    n = len(study.cases())
    with open(path, "w") as f:
        f.write(f"""#!/bin/bash
# A job array of the {n} cases of study '{study.name}' ({study.path}), written by scripts/study.py.
#SBATCH --job-name=fracas-{study.name}
#SBATCH --array=0-{n - 1}
#SBATCH --ntasks={study.ranks}
#SBATCH --cpus-per-task={study.threads}
#SBATCH --output={study.directory}/slurm-%a.out
set -euo pipefail
{sys.executable} {os.path.abspath(__file__)} run-case {study.path} "$SLURM_ARRAY_TASK_ID" --fracas {fracas}
""")
    os.chmod(path, 0o755)
    return path


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("command", choices=["run", "slurm", "run-case", "table", "scenes"])
    parser.add_argument("study")
    parser.add_argument("case", nargs="?", type=int)
    parser.add_argument("--fracas", default=FRACAS)
    a = parser.parse_args(argv)
    try:
        study = Study(a.study)
        if a.command == "run":
            todo = [k for k in range(len(study.cases())) if not finished(study, k)]
            print(f"study {study.name}: {len(study.cases())} cases, {len(study.cases()) - len(todo)} finished, "
                  f"running {len(todo)}, {study.parallel} at a time")
            with concurrent.futures.ThreadPoolExecutor(max_workers=study.parallel) as pool:
                for record in pool.map(lambda k: run_case(study, k, a.fracas), todo):
                    print(f"case {record['case']} {record['values']}: {record['status']}"
                          + (f" ({record.get('error')})" if record["status"] != "finished" else ""))
            rows = table(study, a.fracas)
            print(f"table: {os.path.join(study.directory, 'table.csv')}")
            return 0 if all(r["status"] == "finished" for r in rows) else 3
        if a.command == "run-case":
            if a.case is None or not 0 <= a.case < len(study.cases()):
                raise StudyError(f"run-case needs a case number from 0 to {len(study.cases()) - 1}")
            return 0 if run_case(study, a.case, a.fracas)["status"] == "finished" else 3
        if a.command == "slurm":
            print(slurm_script(study, a.fracas))
            return 0
        if a.command == "scenes":
            for path in write_scenes(study):
                print(path)
            return 0
        table(study, a.fracas)
        return 0
    except (StudyError, ET.ParseError, study_metrics.MetricError) as e:
        print(f"study: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
