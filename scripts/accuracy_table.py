#!/usr/bin/env python3
"""Mesh-convergence table of the quick sub-Rayleigh scene (input/planar_s1.0_quick.xml, S = 1.0).

Runs the scene at several fault resolutions R0/ds (modified copies in a temporary folder: `Fine element size`
= R0 / (R0/ds) with R0 = 1194 m; the output of each run in its own directory through Output->Directory; the
fault polyline keeps its points at +-1546 m, so the nucleation patch edges stay at nodes; snapshots are cut to the
first and last to save disk, which does not change the physics), one run at a time, coarsest first.  Before each
run, `fracas --check` gives its elements and steps, and its wall time is predicted from the cost per
element-step of the previous run; runs that would not fit in --budget seconds of run time are skipped.

For each run it tabulates elements, steps, wall time (summary.json's wall_time_s, and the whole process), the
rupture time at x = 10 R0 (the mean of the + and - sides, interpolated along the fault;
rupture_analysis.rupture_time_at) and the difference of the two sides, the mean rupture velocity between 5 and
10 R0 (5 R0 over the travel time, mean of the sides: it leaves out when the rupture got going) and the final slip
at the centre (interpolated at x = 0), with their differences to the finest run, and the observed convergence
order from consecutive triples of runs, (q_i - q_j) / (q_j - q_k) = (h_i^p - h_j^p) / (h_j^p - h_k^p).

Usage: accuracy_table.py [--resolutions 4,8,16,32,64,128,256] [--budget 600] [--threads 1] [--damping F]
                         [--reuse] [--write-docs]
--damping F adds Elasticity->Stiffness damping = F x the undamped time step of each resolution.  The markdown
table goes to stdout; --write-docs puts it into docs/accuracy.md between the markers
<!-- accuracy-table:begin KEY --> and <!-- accuracy-table:end KEY --> (KEY: plain, or damping-F), keeping the rest
of that file (the discussion).  The runs stay in results/accuracy/R0ds_N[_dampingF]/ (--reuse reads them back
when their scene.xml matches).
"""
import argparse
import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rupture_analysis as ra  # noqa: E402

REPO = ra.REPO
SCENE = os.path.join(REPO, "input", "planar_s1.0_quick.xml")
R0 = 1194.0
MARK = "<!-- accuracy-table:{} {} -->"


def _param(parent, name):
    for p in parent.findall("Parameter"):
        if p.get("name") == name:
            return p
    return None


def _sublist(parent, name):
    for p in parent.findall("ParameterList"):
        if p.get("name") == name:
            return p
    return ET.SubElement(parent, "ParameterList", {"name": name})


def _set(parent, name, kind, value):
    p = _param(parent, name)
    if p is None:
        p = ET.SubElement(parent, "Parameter", {"name": name, "type": kind, "value": value})
    p.set("type", kind)
    p.set("value", value)


def scene_text(base, resolution, directory, stiffness_damping=0.0):
    """The scene at R0/ds = resolution, writing to `directory`, with Elasticity->Stiffness damping set to
    `stiffness_damping` (0 removes the damping the scene file carries)."""
    root = ET.parse(base).getroot()
    _set(_sublist(root, "Elasticity"), "Stiffness damping", "double", repr(stiffness_damping))
    mesh = _sublist(root, "Mesh")
    _set(mesh, "Fine element size", "double", repr(R0 / resolution))
    points = _param(_sublist(_sublist(mesh, "Lines"), "fault"), "Points").get("value")
    if "1546" not in points:
        raise SystemExit(f"the fault polyline of {base} lost its points at +-1546 m: {points}")
    out = _sublist(root, "Output")
    _set(out, "Directory", "string", directory)
    _set(out, "Interval", "double", "0")  # first and last snapshots only
    _set(out, "Fields", "string", "velocity")
    return ET.tostring(root, encoding="unicode") + "\n"


def check(fracas, scene):
    text = subprocess.run([fracas, "--check", scene], capture_output=True, text=True, check=True).stdout
    grab = lambda key: re.search(rf"^{key}\s+([0-9.eE+-]+)", text, flags=re.M)  # noqa: E731
    return {"elements": int(grab("elements").group(1)), "steps": int(grab("steps").group(1)),
            "time_step": float(grab("time step").group(1))}


def _read_float(path):
    try:
        with open(path) as f:
            return float(f.read())
    except (OSError, ValueError):
        return None


def measure(directory):
    """Quantities of one finished run."""
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    fault = ra.load_fault(directory, "fault")
    order = np.argsort(fault.x)
    s_h = float(np.interp(0.0, fault.x[order], fault.s[order]))  # the nucleation centre, x = 0
    t_plus, t_minus = ra.rupture_time_at(fault, 10.0 * R0, hypo=s_h)
    t5_plus, t5_minus = ra.rupture_time_at(fault, 5.0 * R0, hypo=s_h)
    v510 = 0.5 * (5.0 * R0 / (t_plus - t5_plus) + 5.0 * R0 / (t_minus - t5_minus)) / ra.C_S
    slip = float(np.interp(0.0, fault.x[order], fault.slip[-1][order]))
    ds = float(np.median(np.diff(np.sort(fault.s))))
    return {"elements": summary["elements"], "steps": summary["steps"], "wall": summary["wall_time_s"],
            "ds": ds, "t10": 0.5 * (t_plus + t_minus), "t10_asym": t_plus - t_minus, "slip0": slip, "v510": v510,
            "process_wall": _read_float(os.path.join(directory, "process_wall_s.txt")),
            "final_time": float(fault.time[-1]), "dt": fault.dt, "version": summary.get("fracas_version", "?")}


def order_of(q, h):
    """Observed order p from three runs (h descending): (q0 - q1) / (q1 - q2) = (h0^p - h1^p) / (h1^p - h2^p).
    Returns p, or a string saying why there is none."""
    d01, d12 = q[0] - q[1], q[1] - q[2]
    if d01 == 0 and d12 == 0:
        return "identical"
    if d12 == 0 or d01 == 0 or (d01 > 0) != (d12 > 0):
        return "oscillating"
    ratio = d01 / d12
    if ratio <= 1.0:
        return "differences grow"
    f = lambda p: (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p) - ratio  # noqa: E731
    lo, hi = 1e-3, 12.0
    if f(lo) * f(hi) > 0:
        return "out of range"
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def table(rows):
    finest = rows[-1]
    lines = ["| R0/ds | ds [m] | elements | steps | wall [s] | process [s] | t_r(10 R0) [s] | diff to finest [s] | "
             "t_r(+) - t_r(-) [s] | v_r(5-10 R0) / c_s | diff to finest | final slip at x = 0 [m] | "
             "diff to finest [m] |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        d_t, d_s, d_v = r["t10"] - finest["t10"], r["slip0"] - finest["slip0"], r["v510"] - finest["v510"]
        fin = r is finest
        proc = f"{r['process_wall']:.1f}" if r.get("process_wall") else "-"
        lines.append(f"| {r['resolution']:g} | {r['ds']:.1f} | {r['elements']} | {r['steps']} | {r['wall']:.2f} | "
                     f"{proc} | "
                     f"{r['t10']:.4f} | {'(reference)' if fin else f'{d_t:+.4f}'} | {r['t10_asym']:+.4f} | "
                     f"{r['v510']:.4f} | {'(reference)' if fin else f'{d_v:+.4f}'} | "
                     f"{r['slip0']:.4f} | {'(reference)' if fin else f'{d_s:+.4f}'} |")
    notes = []
    for key, label in (("t10", "rupture time at 10 R0"), ("v510", "v_r(5-10 R0)"),
                       ("slip0", "final slip at the centre")):
        orders = []
        for i in range(len(rows) - 2):
            trio = rows[i:i + 3]
            p = order_of([x[key] for x in trio], [x["ds"] for x in trio])
            names = "/".join(f"{x['resolution']:g}" for x in trio)
            orders.append(f"{names}: " + (p if isinstance(p, str) else f"{p:.2f}"))
        if orders:
            notes.append(f"- observed order, {label} (from R0/ds triples): " + "; ".join(orders))
    return "\n".join(lines) + ("\n\n" + "\n".join(notes) if notes else "") + "\n"


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            m = re.search(r"^model name\s*:\s*(.+)$", f.read(), flags=re.M)
            cpu = m.group(1).strip() if m else cpu
    except OSError:
        pass
    return f"{platform.node()}, {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def write_docs(path, block, key):
    """Puts `block` between the markers of `key` in docs/accuracy.md, keeping everything else."""
    begin, end = MARK.format("begin", key), MARK.format("end", key)
    header = ("# Mesh convergence of the quick sub-Rayleigh scene\n\n"
              "The tables are generated by `scripts/accuracy_table.py --write-docs` between their markers; the text "
              "outside them is kept on reruns.\n\n")
    text = header
    if os.path.isfile(path):
        with open(path) as f:
            text = f.read()
    if begin not in text or end not in text:
        text = text.rstrip("\n") + "\n\n" + begin + "\n" + end + "\n"
    a, b = text.index(begin) + len(begin), text.index(end)
    with open(path, "w") as f:
        f.write(text[:a] + "\n" + block + text[b:])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolutions", default="4,8,16,32,64,128,256", help="R0/ds values, coarsest first")
    parser.add_argument("--budget", type=float, default=600.0, help="seconds of fracas run time in all")
    parser.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for fracas (default 1)")
    parser.add_argument("--scene", default=SCENE)
    parser.add_argument("--fracas", default=ra.FRACAS)
    parser.add_argument("--out", default=os.path.join(REPO, "results", "accuracy"),
                        help="parent of the run directories")
    parser.add_argument("--damping", type=float, default=0.0,
                        help="Elasticity->Stiffness damping = DAMPING x the undamped time step at each resolution "
                             "(Day et al. 2005 use 0.1 to 0.3); default 0: no damping, whatever the scene file holds")
    parser.add_argument("--reuse", action="store_true", help="reuse a finished run made from the same scene text")
    parser.add_argument("--write-docs", action="store_true", help="write the table into docs/accuracy.md")
    a = parser.parse_args(argv)
    resolutions = sorted(float(x) for x in a.resolutions.split(","))
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads), OMP_PROC_BIND="false")
    rows, spent, rate, overhead = [], 0.0, None, 0.0
    tmp = tempfile.mkdtemp(prefix="fracas-accuracy-")
    try:
        for res in resolutions:
            tag = f"R0ds_{res:g}" + (f"_damping{a.damping:g}" if a.damping > 0 else "")
            directory = os.path.join(a.out, tag)
            scene = os.path.join(tmp, f"planar_s1.0_quick_{tag}.xml")
            beta = 0.0
            if a.damping > 0:
                with open(scene, "w") as f:
                    f.write(scene_text(a.scene, res, directory))
                beta = a.damping * check(a.fracas, scene)["time_step"]
            text = scene_text(a.scene, res, directory, beta)
            with open(scene, "w") as f:
                f.write(text)
            copy = os.path.join(directory, "scene.xml")
            if a.reuse and os.path.isfile(copy) and os.path.isfile(os.path.join(directory, "summary.json")):
                with open(copy) as f:
                    if f.read() == text:
                        row = measure(directory)
                        row.update(resolution=res, reused=True)
                        rows.append(row)
                        print(f"R0/ds = {res:g}: reused {directory}", file=sys.stderr)
                        rate = row["wall"] / (row["elements"] * row["steps"])
                        if row.get("process_wall"):
                            overhead = max(0.0, row["process_wall"] - row["wall"]) / row["elements"]
                        continue
            plan = check(a.fracas, scene)
            cost = plan["elements"] * plan["steps"]
            guess = rate * cost + overhead * plan["elements"] if rate else None
            if guess is not None and spent + guess > a.budget:
                print(f"R0/ds = {res:g}: skipped, {plan['elements']} elements x {plan['steps']} steps would take "
                      f"~{guess:.0f} s, {a.budget - spent:.0f} s of the budget left", file=sys.stderr)
                break
            print(f"R0/ds = {res:g}: {plan['elements']} elements, {plan['steps']} steps"
                  + (f", ~{guess:.0f} s predicted" if guess else ""), file=sys.stderr, flush=True)
            if os.path.isdir(directory):
                shutil.rmtree(directory)
            start = time.time()
            run = subprocess.run([a.fracas, "--quiet", scene], capture_output=True, text=True, env=env, cwd=REPO)
            elapsed = time.time() - start
            spent += elapsed
            if run.returncode != 0:
                raise SystemExit(f"fracas failed on {scene} ({run.returncode}):\n{run.stdout}\n{run.stderr}")
            with open(copy, "w") as f:
                f.write(text)
            with open(os.path.join(directory, "process_wall_s.txt"), "w") as f:
                f.write(f"{elapsed:.3f}\n")
            row = measure(directory)
            row.update(resolution=res, reused=False)
            rows.append(row)
            rate = row["wall"] / cost  # stepping, per element-step; the rest (mesh, set-up, output) per element
            overhead = max(0.0, elapsed - row["wall"]) / row["elements"]
            print(f"    wall {row['wall']:.2f} s (process {elapsed:.2f} s)", file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if len(rows) < 2:
        raise SystemExit("fewer than two runs: no table")
    key = "plain" if a.damping == 0 else f"damping-{a.damping:g}"
    with open(os.path.join(a.out, f"accuracy-{key}.json"), "w") as f:
        json.dump(rows, f, indent=1)
    body = table(rows)
    print(body)
    if a.write_docs:
        command = (f"/usr/bin/python3 scripts/accuracy_table.py --resolutions {a.resolutions} --budget {a.budget:g} "
                   f"--threads {a.threads}" + (f" --damping {a.damping:g}" if a.damping else "") + " --write-docs")
        variant = ("without damping (Stiffness damping = 0)" if a.damping == 0 else
                   f"with Elasticity->Stiffness damping = {a.damping:g} x the undamped time step of each resolution")
        block = (f"Measured {datetime.date.today().isoformat()} on {machine()}; fracas {rows[-1]['version']} "
                 f"(build/app/fracas), one rank, OMP_NUM_THREADS={a.threads}, runs one at a time.  Rerun with\n\n"
                 f"    {command}\n\n"
                 f"Scene: input/planar_s1.0_quick.xml (S = 1.0, 40 x 20 km, 30 km fault, end time "
                 f"{rows[-1]['final_time']:g} s), {variant}, with `Fine element size` = R0 / (R0/ds), R0 = {R0:g} m; "
                 f"t_r(10 R0) is the mean of the rupture times at x = +-10 R0 = +-{10 * R0:g} m (interpolated "
                 f"between fault nodes), t_r(+) - t_r(-) their difference; the final slip is at x = 0 at the end "
                 f"time.  Wall time is summary.json's wall_time_s.\n\n" + body)
        write_docs(os.path.join(REPO, "docs", "accuracy.md"), block, key)
        print("wrote docs/accuracy.md", file=sys.stderr)


if __name__ == "__main__":
    main()
