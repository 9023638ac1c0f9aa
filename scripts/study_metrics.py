"""The metrics a study (scripts/study.py) extracts from each case's results; docs/studies.md defines them.

    rupture time at N R0   mean of the rupture times at +N R0 and -N R0 from the hypocentre (s), interpolated
                           between fault points (rupture_analysis.rupture_time_at)
    front transition       where the rupture front first runs faster than c_s over 1 km, mean of the two sides,
                           in R0 (transition_measures.front_transition); None where it never does
    handover               where the peak slip rate moves to the leading supershear front, mean of the two sides,
                           in R0 (transition_measures.peak_rate_handover); None where it does not
    weakened per km        damage-zone interfaces that weakened (D > 0) per km of fault (traces.h5)
    broken per km          the same for the broken ones (D = 1 at both ends)
    zone width             the 90th percentile of the distance from the fault lines of the weakened interfaces'
                           midpoints (m): how far from the fault the damage reaches
    tensile share          the share of the weakened interfaces whose damage last grew mostly in opening (D^T > 0.5)
"""
import os
import re
import subprocess

import h5py
import numpy as np

import rupture_analysis as ra
import transition_measures as tm


class MetricError(Exception):
    pass


def parse(metric):
    """(kind, argument) of a metric's name; MetricError for an unknown one."""
    m = re.fullmatch(r"rupture time at ([0-9.]+) R0", metric)
    if m:
        return "rupture time", float(m.group(1))
    if metric in ("front transition", "handover", "weakened per km", "broken per km", "zone width",
                  "tensile share"):
        return metric, None
    raise MetricError(f"unknown metric '{metric}' (known: rupture time at N R0, front transition, handover, "
                      "weakened per km, broken per km, zone width, tensile share)")


def results_directory(case_directory):
    """The results a case's run wrote (study.py sets its Output->Directory to `output`)."""
    folder = os.path.join(case_directory, "output")
    if not os.path.isfile(os.path.join(folder, "summary.json")):
        raise MetricError(f"{folder} holds no finished run (no summary.json)")
    return folder


def process_zone(fracas, scene, results=None):
    """R0 (m) of the scene's first fault: from the run's summary.json, else from fracas --check."""
    own = ra.summary_scales(results) if results else None
    if own is not None:
        return own["R0"]
    out = subprocess.run([fracas, "--check", scene], capture_output=True, text=True, check=True).stdout
    m = re.search(r"^\s+R0\s+([0-9.eE+-]+) m", out, re.M)
    if not m:
        raise MetricError(f"fracas --check {scene} prints no R0: give the study an 'R0'")
    return float(m.group(1))


def _mean(values):
    values = [v for v in values if v is not None and np.isfinite(v)]
    return float(np.mean(values)) if values else None


def rupture_time(fault, distance):
    return _mean(ra.rupture_time_at(fault, distance))


def transitions(fault, R0, c_s=ra.C_S):
    """(front transition, handover) in R0, each the mean of the two sides (None where neither side has one)."""
    res = ra.analyse(fault, R0)
    peaks = tm.peak_times(fault.time, fault.slip_rate) if fault.slip_rate is not None else None
    interval = float(np.median(np.diff(fault.time))) if len(fault.time) > 1 else 0.0
    fronts, handovers = [], []
    for sign in (+1, -1):
        side = res["sides"][sign]
        if not len(side["t"]):
            continue
        # The nucleation patch fails at once, by construction: only what ruptured later counts.
        beyond = side["t"] > np.min(side["t"]) + 2 * max(res["dt_s"], 1e-9)
        front = tm.front_transition(side["r"][beyond], side["t"][beyond], c_s)
        fronts.append(front / R0 if front is not None else None)
        if peaks is None or front is None:
            continue
        after = beyond & (side["r"] >= front)
        handover = tm.peak_rate_handover(side["r"][after], side["t"][after], peaks[side["index"]][after],
                                         max(3 * interval, 0.1 * R0 / c_s))
        handovers.append(handover / R0 if handover is not None else None)
    return _mean(fronts), _mean(handovers)


def traces_per_km(results, which):
    """Interfaces of traces.h5 that weakened (or broke) per km of the fault lines in faults.h5."""
    with h5py.File(os.path.join(results, "traces.h5"), "r") as f:
        times = np.array(f["weakening_time" if which == "weakened" else "break_time"])
    length = 0.0
    with h5py.File(ra.faults_file(results), "r") as f:
        for name in f:
            nodes = np.array(f[name]["nodes"])
            length += float(np.sum(np.hypot(np.diff(nodes[:, 0]), np.diff(nodes[:, 1]))))
    if length <= 0.0:
        raise MetricError(f"{results} has no fault to measure traces per km against")
    return float(np.sum(times >= 0.0)) / (length / 1000.0)


def _fault_segments(results):
    """Every segment of the fault lines in faults.h5, as (start, end) arrays of shape (M, 2)."""
    starts, ends = [], []
    with h5py.File(ra.faults_file(results), "r") as f:
        for name in f:
            nodes = np.array(f[name]["nodes"])[:, :2]
            starts.append(nodes[:-1])
            ends.append(nodes[1:])
    return np.concatenate(starts), np.concatenate(ends)


def distance_to_segments(points, starts, ends):
    """Distance from each point (N, 2) to the nearest of the segments."""
    d = ends - starts
    length2 = np.maximum(np.sum(d * d, axis=1), 1e-300)
    rel = points[:, None, :] - starts[None, :, :]
    f = np.clip(np.sum(rel * d[None, :, :], axis=2) / length2[None, :], 0.0, 1.0)
    nearest = starts[None, :, :] + f[:, :, None] * d[None, :, :]
    return np.min(np.hypot(points[:, None, 0] - nearest[:, :, 0], points[:, None, 1] - nearest[:, :, 1]), axis=1)


def weakened_traces(results):
    """Midpoints (N, 2) and damage types (N) of the interfaces in traces.h5 that weakened."""
    with h5py.File(os.path.join(results, "traces.h5"), "r") as f:
        points = np.array(f["points"]).reshape(-1, 2, 2)
        weakened = np.array(f["weakening_time"]).ravel() >= 0.0
        kind = np.array(f["damage_type"]).ravel()
    return points.mean(axis=1)[weakened], kind[weakened]


def zone_width(results):
    middle, _ = weakened_traces(results)
    if not len(middle):
        return None
    return float(np.percentile(distance_to_segments(middle, *_fault_segments(results)), 90))


def tensile_share(results):
    _, kind = weakened_traces(results)
    return float(np.mean(kind > 0.5)) if len(kind) else None


def evaluate(metric, results, R0):
    kind, argument = parse(metric)
    if kind == "rupture time":
        return rupture_time(ra.load_fault(results), argument * R0)
    if kind in ("front transition", "handover"):
        front, handover = transitions(ra.load_fault(results), R0)
        return front if kind == "front transition" else handover
    if kind == "zone width":
        return zone_width(results)
    if kind == "tensile share":
        return tensile_share(results)
    return traces_per_km(results, kind.split()[0])
