#!/usr/bin/env python3
"""What controls the supershear transition: one-at-a-time variants of a planar scene, measured.

Usage: transition_study.py --study quick|paper [--fine 75,37.5] [--only NAME,...] [--every N | --interval S]
                           [--reuse] [--out results/transition] [--threads 1]

Each variant is the study's base scene (quick: input/planar_s0.7_quick.xml; paper: input/planar_s1.0.xml, its
fault and domain lengthened, see PAPER_LONG) with one thing changed (VARIANTS below: the stiffness damping as
shipped, 0 or k x the undamped time step of the mesh; the far-field `Element size`; the `Growth distance`; the
`Safety factor`; `Method` penalty; the paper's "without damage" convention, a damage zone of 1500 m half width
whose Interface Law has Tensile strength and Cohesion 1e12 Pa; the damping only in a layer along the fault,
`Stiffness damping half width`), run at each `Fine element size` of --fine, on one rank, one run at a time, in OUT/STUDY/VARIANT_FINE/ (snapshots cut to the first and last; the fault series
recorded every N time steps, --every, default 1, or about every S seconds, --interval).

Per run it prints one markdown row: both transition measures on the + / - side (scripts/transition_measures.py:
the front faster than c_s over 1 km, the peak slip rate's handover to the leading front), in R0 = 1194 m; the
stress ratio ahead of the front at 10, 20 (and 30) R0, + / - side, two ways: `wave peak`
(transition_measures.wave_peak_ratio: the largest |tau| / (f_s sigma_n) before the dip that precedes the crack
tip's own rise, the peak the waves carry ahead of the front, which nucleates a daughter crack when it reaches 1;
"-" where the history has no such dip) and `before t_r` (peak_stress_ratio, as rupture_analysis.py prints it:
the largest ratio before the rupture time, which with fine records tends to 1 at any node the crack tip reaches);
the elements, steps and the wall time (summary.json). --reuse reads a run back when its scene.xml is unchanged.
All rows also go to OUT/STUDY/rows.json; --summary VARIANT extrapolates a variant's three finest runs from it
(Richardson: observed order from the three, extrapolated value, error bar = its distance to the finest).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy_table as at  # noqa: E402
import rupture_analysis as ra  # noqa: E402
import transition_measures as tm  # noqa: E402

REPO = ra.REPO
R0 = 1194.0
BASES = {"quick": os.path.join(REPO, "input", "planar_s0.7_quick.xml"),
         "paper": os.path.join(REPO, "input", "planar_s1.0.xml")}
# The paper-size S = 1.0 scene, lengthened so that a transition near L_trans = 29 R0 can be seen: fault to
# +-50 km (41.9 R0), domain x +-55 km, end time 20 s.
PAPER_LONG = {"x": 55000.0, "fault": 50000.0, "end": 20.0}


def _path(root, path):
    """The ParameterList for 'A/B' (made if missing) and the parameter name, from 'A/B/name'."""
    *lists, name = path.split("/")
    node = root
    for sub in lists:
        node = at._sublist(node, sub)
    return node, name


def set_param(root, path, value):
    node, name = _path(root, path)
    kind = "string" if isinstance(value, str) else "double"
    at._set(node, name, kind, value if isinstance(value, str) else repr(float(value)))


def no_damage_zone(root, dt):
    zone = at._sublist(root, "Damage Zone")
    at._set(zone, "Shape", "string", "band")
    at._set(zone, "Half width", "double", "1500.0")
    law = at._sublist(zone, "Interface Law")
    at._set(law, "Tensile strength", "double", "1e12")
    at._set(law, "Cohesion", "double", "1e12")


# name -> (what, edit(root, undamped time step)); the edit is applied to the base scene at the run's resolution.
VARIANTS = {
    "shipped": ("as shipped", lambda r, dt: None),
    "damping0": ("Stiffness damping 0", lambda r, dt: set_param(r, "Elasticity/Stiffness damping", 0.0)),
    "damping0.1dt": ("Stiffness damping 0.1 dt", lambda r, dt: set_param(r, "Elasticity/Stiffness damping", 0.1 * dt)),
    "damping0.2dt": ("Stiffness damping 0.2 dt", lambda r, dt: set_param(r, "Elasticity/Stiffness damping", 0.2 * dt)),
    "damping0.4dt": ("Stiffness damping 0.4 dt", lambda r, dt: set_param(r, "Elasticity/Stiffness damping", 0.4 * dt)),
    "far600": ("Element size 600 m", lambda r, dt: set_param(r, "Mesh/Element size", 600.0)),
    "far2400": ("Element size 2400 m", lambda r, dt: set_param(r, "Mesh/Element size", 2400.0)),
    "growth3000": ("Growth distance 3000 m", lambda r, dt: set_param(r, "Mesh/Growth distance", 3000.0)),
    "growth12000": ("Growth distance 12000 m", lambda r, dt: set_param(r, "Mesh/Growth distance", 12000.0)),
    "sf0.35": ("Safety factor 0.35", lambda r, dt: set_param(r, "Time/Safety factor", 0.35)),
    "sf0.95": ("Safety factor 0.95", lambda r, dt: set_param(r, "Time/Safety factor", 0.95)),
    "penalty": ("Method penalty", lambda r, dt: set_param(r, "Faults/fault/Method", "penalty")),
    "nodamage": ("damage zone, cohesion 1e12 Pa", no_damage_zone),
    "far600_growth12000": ("Element size 600 m, Growth distance 12000 m", lambda r, dt: (
        set_param(r, "Mesh/Element size", 600.0), set_param(r, "Mesh/Growth distance", 12000.0))),
    "far300_growth12000": ("Element size 300 m, Growth distance 12000 m", lambda r, dt: (
        set_param(r, "Mesh/Element size", 300.0), set_param(r, "Mesh/Growth distance", 12000.0))),
    "far1000_growth24000": ("Element size 1000 m, Growth distance 24000 m", lambda r, dt: (
        set_param(r, "Mesh/Element size", 1000.0), set_param(r, "Mesh/Growth distance", 24000.0))),
    "far1000_growth24000_0.2dt": ("Element size 1000 m, Growth distance 24000 m, damping 0.2 dt", lambda r, dt: (
        set_param(r, "Mesh/Element size", 1000.0), set_param(r, "Mesh/Growth distance", 24000.0),
        set_param(r, "Elasticity/Stiffness damping", 0.2 * dt))),
    "far700_growth24000": ("Element size 700 m, Growth distance 24000 m", lambda r, dt: (
        set_param(r, "Mesh/Element size", 700.0), set_param(r, "Mesh/Growth distance", 24000.0))),
    "layer250": ("shipped damping within 250 m of the fault",
                 lambda r, dt: set_param(r, "Elasticity/Stiffness damping half width", 250.0)),
    "layer1000": ("shipped damping within 1000 m of the fault",
                  lambda r, dt: set_param(r, "Elasticity/Stiffness damping half width", 1000.0)),
    "layer250_0.2dt": ("0.2 dt within 250 m of the fault", lambda r, dt: (
        set_param(r, "Elasticity/Stiffness damping", 0.2 * dt),
        set_param(r, "Elasticity/Stiffness damping half width", 250.0))),
}


def base_root(study, fine, directory):
    root = ET.parse(BASES[study]).getroot()
    set_param(root, "Mesh/Fine element size", fine)
    if study == "paper":
        L = PAPER_LONG
        set_param(root, "Mesh/x min", -L["x"])
        set_param(root, "Mesh/x max", L["x"])
        node, name = _path(root, "Mesh/Lines/fault/Points")
        pts = at._param(node, name)
        pts.set("value", f"{{{-L['fault']:g}, 0, -1546, 0, 1546, 0, {L['fault']:g}, 0}}")
        set_param(root, "Time/End time", L["end"])
    out = at._sublist(root, "Output")
    at._set(out, "Directory", "string", directory)
    at._set(out, "Interval", "double", "0")  # first and last snapshots only
    at._set(out, "Fields", "string", "velocity")
    ck = [p for p in root.findall("ParameterList") if p.get("name") == "Checkpoint"]
    for p in ck:
        root.remove(p)
    return root


def write(root, path):
    text = ET.tostring(root, encoding="unicode") + "\n"
    with open(path, "w") as f:
        f.write(text)
    return text


def scene_for(fracas, study, variant, fine, directory, every, tmp, interval=0.0):
    """The variant's scene text: the undamped step (for damping = k dt) and the actual step (for the fault
    record interval) come from fracas --check."""
    path = os.path.join(tmp, "scene.xml")
    root = base_root(study, fine, directory)
    set_param(root, "Elasticity/Stiffness damping", 0.0)
    write(root, path)
    dt0 = at.check(fracas, path)["time_step"]
    root = base_root(study, fine, directory)
    VARIANTS[variant][1](root, dt0)
    write(root, path)
    dt = at.check(fracas, path)["time_step"]
    set_param(root, "Faults/fault/Output interval", max(1, round(interval / dt)) * dt if interval > 0 else every * dt)
    return write(root, path), path


def measure(directory, c_s=ra.C_S):
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    fault = ra.load_fault(directory, "fault")
    res = ra.analyse(fault, R0, c_s=c_s)
    peaks = tm.peak_times(fault.time, fault.slip_rate)
    min_drop = max(3 * fault.output_interval, 0.1 * R0 / c_s)
    peak = tm.peak_stress_ratio(fault.time, fault.shear_traction, fault.normal_traction, fault.rupture_time, 0.6)
    speak = tm.wave_peak_ratio(fault.time, fault.shear_traction, fault.normal_traction, fault.rupture_time, 0.6)
    row = {"elements": summary["elements"], "steps": summary["steps"], "wall": summary["wall_time_s"],
           "dt": fault.dt, "record": fault.output_interval, "end": float(fault.time[-1])}
    for sign, label in ((+1, "+"), (-1, "-")):
        side = res["sides"][sign]
        beyond = side["t"] > np.min(side["t"]) + 2 * max(res["dt_s"], 1e-9)
        front = tm.front_transition(side["r"][beyond], side["t"][beyond], c_s)
        after = beyond & (side["r"] >= front) if front is not None else np.zeros(len(side["r"]), bool)
        hand = tm.peak_rate_handover(side["r"][after], side["t"][after], peaks[side["index"]][after], min_drop)
        row["front" + label] = front / R0 if front is not None else None
        row["handover" + label] = hand / R0 if hand is not None else None
        row["reach" + label] = float(side["r"][-1] / R0) if len(side["r"]) else 0.0
        for k in (10, 20, 30):
            j = np.searchsorted(side["r"], k * R0)
            ok = j < len(side["r"])
            row[f"peak{label}{k}"] = float(peak[side["index"][j]]) if ok else None
            row[f"speak{label}{k}"] = float(speak[side["index"][j]]) if ok and np.isfinite(speak[side["index"][j]]) \
                else None
    return row


def fmt(x, spec=".2f"):
    return "-" if x is None else format(x, spec)


def table_row(r):
    pair = lambda a, b, s=".2f": f"{fmt(r[a], s)} / {fmt(r[b], s)}"  # noqa: E731
    ks = (10, 20, 30) if r.get("peak+30") is not None or r.get("peak-30") is not None else (10, 20)
    stress = "; ".join(f"{pair(f'speak+{k}', f'speak-{k}', '.3f')}" for k in ks)
    peak = "; ".join(f"{pair(f'peak+{k}', f'peak-{k}', '.3f')}" for k in ks)
    return (f"| {r['what']} | {r['fine']:g} | {pair('front+', 'front-')} | {pair('handover+', 'handover-')} | "
            f"{stress} | {peak} | {r['elements']} | {r['steps']} | {r['wall']:.1f} |")


HEADER = ("| variant | Fine element size [m] | front > c_s over 1 km (+ / -) [R0] | peak rate hands over (+ / -) [R0] | "
          "wave peak / (f_s sigma_n) at 10; 20 (; 30) R0 (+ / -) | peak before t_r (+ / -) | elements | steps | wall [s] |\n"
          "|---|---:|---|---|---|---|---:|---:|---:|")


def richardson(h, q):
    """From three runs at h, h/2, h/4 (h descending): (order p, extrapolated q, error bar |q_ext - q_finest|), or
    (None, None, spread) when the differences do not shrink monotonically (then the spread of the three is all
    that can be said)."""
    d1, d2 = q[0] - q[1], q[1] - q[2]
    if d1 == 0 or d2 == 0 or (d1 > 0) != (d2 > 0) or abs(d2) >= abs(d1):
        return None, None, max(q) - min(q)
    p = np.log(d1 / d2) / np.log(h[0] / h[1])
    ext = q[2] - d2 / ((h[1] / h[2]) ** p - 1.0)
    return float(p), float(ext), float(abs(ext - q[2]))


def summary(rows, study, variant):
    """Richardson extrapolation of every measure over the variant's three finest runs in rows.json."""
    runs = sorted((r for r in rows.values() if r["study"] == study and r["variant"] == variant),
                  key=lambda r: -r["fine"])[-3:]
    if len(runs) < 3:
        raise SystemExit(f"{variant}: {len(runs)} runs in rows.json, need 3")
    h = [r["fine"] for r in runs]
    print(f"{variant}, Fine element size {', '.join(f'{x:g}' for x in h)} m:")
    keys = [k for k in runs[-1] if k.startswith(("front", "handover", "speak"))]
    for k in keys:
        q = [r.get(k) for r in runs]
        if any(x is None for x in q):
            continue
        p, ext, err = richardson(h, q)
        vals = ", ".join(f"{x:.4f}" for x in q)
        print(f"  {k:10s} {vals}: " + (f"order {p:.2f}, extrapolated {ext:.4f} +- {err:.4f}" if p is not None
                                       else f"no monotone convergence, spread {err:.4f}"))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--study", choices=sorted(BASES), default="quick")
    p.add_argument("--fine", default="75,37.5", help="Fine element sizes [m], comma-separated")
    p.add_argument("--only", default=",".join(VARIANTS), help="variants, comma-separated: " + ",".join(VARIANTS))
    p.add_argument("--every", type=int, default=1, help="record the fault series every N steps (default 1)")
    p.add_argument("--interval", type=float, default=0.0,
                   help="record the fault series every INTERVAL s instead (rounded to whole steps; the wave peak "
                        "is smooth over ~0.1 s, so 0.004 s keeps it within 1e-4 and the files small)")
    p.add_argument("--out", default=os.path.join(REPO, "results", "transition"))
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--reuse", action="store_true")
    p.add_argument("--fracas", default=ra.FRACAS)
    p.add_argument("--summary", metavar="VARIANT", help="only print the Richardson extrapolation of VARIANT's "
                   "three finest runs from rows.json (orders, extrapolated values, error bars)")
    p.add_argument("--table", action="store_true", help="only print the table of the runs in rows.json (variants in "
                   "the order of VARIANTS, coarsest first)")
    a = p.parse_args(argv)
    if a.table:
        rows = json.load(open(os.path.join(a.out, a.study, "rows.json")))
        order = list(VARIANTS)
        print(HEADER)
        for r in sorted(rows.values(), key=lambda r: (order.index(r["variant"]), -r["fine"])):
            print(table_row(r))
        return
    if a.summary:
        summary(json.load(open(os.path.join(a.out, a.study, "rows.json"))), a.study, a.summary)
        return
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads), OMP_PROC_BIND="false")
    out = os.path.join(a.out, a.study)
    os.makedirs(out, exist_ok=True)
    store = os.path.join(out, "rows.json")
    rows = json.load(open(store)) if os.path.isfile(store) else {}
    print(HEADER, flush=True)
    for variant in a.only.split(","):
        for fine in (float(x) for x in a.fine.split(",")):
            tag = f"{variant}_{fine:g}"
            directory = os.path.join(out, tag)
            tmp = tempfile.mkdtemp(prefix="fracas-transition-")
            try:
                text, scene = scene_for(a.fracas, a.study, variant, fine, directory, a.every, tmp, a.interval)
                copy = os.path.join(directory, "scene.xml")
                fresh = not (a.reuse and os.path.isfile(copy) and open(copy).read() == text
                             and os.path.isfile(os.path.join(directory, "summary.json")))
                if fresh:
                    if os.path.isdir(directory):
                        shutil.rmtree(directory)
                    start = time.time()
                    run = subprocess.run([a.fracas, "--quiet", scene], capture_output=True, text=True, env=env,
                                         cwd=REPO)
                    if run.returncode != 0:
                        print(f"{tag}: fracas failed ({run.returncode}) after {time.time() - start:.0f} s:\n"
                              f"{run.stdout[-2000:]}\n{run.stderr[-2000:]}", file=sys.stderr)
                        continue
                    with open(copy, "w") as f:
                        f.write(text)
            finally:
                shutil.rmtree(tmp, ignore_errors=True)
            row = measure(directory)
            row.update(variant=variant, what=VARIANTS[variant][0], fine=fine, study=a.study)
            rows[tag] = row
            with open(store, "w") as f:
                json.dump(rows, f, indent=1)
            print(table_row(row), flush=True)


if __name__ == "__main__":
    main()
