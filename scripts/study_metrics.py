"""The metrics a study (scripts/study.py) extracts from each case's results; docs/studies.md defines each one
(what it reads, the formula, the unit), and tests/app/test_study_metrics.py tests each on synthetic results.

    rupture time at [+-]N R0     rupture time at N R0 along the fault from the hypocentre (s): the + side, the -
                                 side, or without a sign the mean of the two
    delay at [+-]N R0            the same rupture time minus the reference run's (s; the study's Reference)
    front transition, handover   the two supershear transition measures, mean of the two sides (R0)
    weakened per km, broken per km, zone width, tensile share
                                 counts of the damage zone's traces per km of fault, their 90th percentile
                                 distance from the fault (m), the share of tensile ones
    weakened per R0, broken per R0
                                 the same counts per R0 of fault (a depth series' meshes are the same in R0)
    weakened length per km, broken length per km
                                 the total length of those traces per km of fault (m/km): unlike the counts,
                                 it does not grow with the number of edges a finer mesh has
    zone width profile [in R0], mean zone width [in R0]
                                 the 90th percentile distance in windows of 2 R0 along the fault (m or R0)
    extensional share            the share of the weakened traces on the extensional side of the fronts
    off-fault friction / fault friction, off-fault cohesion / fault friction
                                 energy ratios from the last row of energy.csv
    arrest along bend [in R0], passes bend
                                 how far past a kink's bend the rupture went (m or R0), and whether to the end
    branch length in R0, branch angle, branch angle to conjugate planes
                                 the longest path of broken traces from the kink (fault_metrics.branch_measure),
                                 its direction (deg from +x) and its smallest angle to the initial stress's
                                 Coulomb planes (deg)
    jumps step, jump delay       whether a step-over's second fault ruptured (slip beyond its D_c), and how long
                                 after the first fault's rupture reached its end (s)
    ruptures whole fault, rupture extent in R0
                                 whether the rupture ran the whole fault, and the length it ran (R0)
    residual ratio mean, residual ratio std, residual ratio slope correlation
                                 tau / -sigma_n left on the ruptured points that have stopped sliding at the end
                                 of the run, and its correlation with the local slope (fault_metrics.residual_stress)
    residual shear mean, ... std, ... slope correlation; residual normal mean, ... std, ... slope correlation
                                 the shear stress and the compression -sigma_n (MPa) on every ruptured point at
                                 the end of the run, stopped or still sliding (where a point slides, tau / -sigma_n
                                 is f_d by the friction law, so the stresses carry what differs along the fault)
    stopped share, opened share  the share of the ruptured points that have stopped sliding at the end, and of
                                 those that are open there (sigma_n >= 0)
    median slip rate at end      the median |slip rate| of the ruptured points in the last record (m/s): how far
                                 the fault is from a residual state
    tip damage towards step      of the weakened traces within 4 R0 of a step-over's first fault's tip (its end
                                 nearer the second fault), the share on the second fault's side of its line
    prestress shear std, ... slope correlation; prestress normal std, ... slope correlation
                                 the same statistics of the first record (t = 0) on the same points: what the
                                 geometry alone gives, to compare the residual ones with
    weakened per km against slope, zone width against slope
                                 the weakened traces per km of fault, and their 90th percentile distance from
                                 it (m), in bins of the fault's local slope (deg): [[bin centre, value], ...]
    weakened per km against curvature, zone width against curvature
                                 the same in bins of the fault's curvature (1/km, d slope / d along; positive
                                 where the fault turns counter-clockwise along its along coordinate)
"""
import csv
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET

import h5py
import numpy as np

import fault_metrics as fm
import rupture_analysis as ra
import transition_measures as tm


class MetricError(Exception):
    pass


FIXED = ("front transition", "handover", "weakened per km", "broken per km", "weakened per R0", "broken per R0",
         "weakened length per km", "broken length per km", "zone width", "tensile share",
         "zone width profile", "zone width profile in R0", "mean zone width", "mean zone width in R0",
         "extensional share", "off-fault friction / fault friction", "off-fault cohesion / fault friction",
         "arrest along bend", "arrest along bend in R0", "passes bend",
         "branch length in R0", "branch angle", "branch angle to conjugate planes", "jumps step", "jump delay",
         "ruptures whole fault", "rupture extent in R0", "residual ratio mean", "residual ratio std",
         "residual ratio slope correlation", "residual shear mean", "residual shear std",
         "residual shear slope correlation", "residual normal mean", "residual normal std",
         "residual normal slope correlation", "stopped share", "opened share", "median slip rate at end",
         "tip damage towards step", "prestress shear std",
         "prestress shear slope correlation", "prestress normal std", "prestress normal slope correlation",
         "weakened per km against slope", "zone width against slope", "weakened per km against curvature",
         "zone width against curvature")
WINDOW_R0 = 2.0  # the zone width profile's window along the fault, in R0
BRANCH_REACH_R0 = 0.5  # a branch starts within this distance of the kink
TIP_REACH_R0 = 4.0  # the tip damage of a step-over: weakened traces within this distance of the first fault's tip
SLOPE_EDGES_DEG = [-8.0, -4.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0, 8.0]  # the bins of the slope metrics
CURVATURE_EDGES_PER_KM = [-0.4, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2, 0.4]  # and of the curvature ones (1/km)


def parse(metric):
    """(kind, argument) of a metric's name; MetricError for an unknown one.  `rupture time at -5 R0` gives
    ("rupture time", (5.0, -1)); without a sign the side is None (the mean of the two)."""
    m = re.fullmatch(r"(rupture time|delay) at ([+-]?)([0-9.]+) R0", metric)
    if m:
        side = {"+": +1, "-": -1, "": None}[m.group(2)]
        return m.group(1), (float(m.group(3)), side)
    if metric in FIXED:
        return metric, None
    raise MetricError(f"unknown metric '{metric}' (known: rupture time at [+-]N R0, delay at [+-]N R0, "
                      + ", ".join(FIXED) + ")")


def needs_reference(metric):
    """Whether the metric compares the case with its reference run (the study's Reference)."""
    return parse(metric)[0] == "delay"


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


def _finite(value):
    return float(value) if value is not None and np.isfinite(value) else None


# --- rupture arrival -------------------------------------------------------------------------------------------

def rupture_time_s(fault, distance_m, side=None):
    """Rupture time (s) at `distance_m` along the fault from the hypocentre, interpolated between fault points:
    on the + side (side = +1), the - side (-1), or the mean of the sides that reached it (None); None where the
    rupture did not get there."""
    plus, minus = ra.rupture_time_at(fault, distance_m)
    if side is None:
        return _mean([plus, minus])
    return _finite(plus if side > 0 else minus)


def delay_s(fault, reference, distance_m, side=None):
    """Rupture time of the case minus that of the reference run (s) at `distance_m` from each run's own
    hypocentre: on one side, or without a side the mean of the sides that both runs reached.  Positive: the
    case's front arrives later.  None where either run did not get there."""
    sides = (side,) if side is not None else (+1, -1)
    delays = []
    for s in sides:
        t_case, t_reference = rupture_time_s(fault, distance_m, s), rupture_time_s(reference, distance_m, s)
        delays.append(t_case - t_reference if t_case is not None and t_reference is not None else None)
    return _mean(delays)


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


# --- the fault line and the traces -----------------------------------------------------------------------------

def _fault_groups(results):
    with h5py.File(ra.faults_file(results), "r") as f:
        return sorted(k for k in f if isinstance(f[k], h5py.Group))


def single_fault(results, metric):
    """The only fault of faults.h5 (rupture_analysis.Fault); MetricError naming the faults where there are more,
    since the metric measures along one fault line."""
    names = _fault_groups(results)
    if len(names) != 1:
        raise MetricError(f"metric '{metric}' measures along one fault, and {ra.faults_file(results)} holds "
                          f"{len(names)}: {names}")
    return ra.load_fault(results, names[0])


def traces_file(results, metric):
    """traces.h5 of the run; MetricError where the run has none (a scene without a damage zone)."""
    path = os.path.join(results, "traces.h5")
    if not os.path.isfile(path):
        raise MetricError(f"metric '{metric}' needs the damage zone's traces, and {results} has no traces.h5 "
                          "(a scene without a Damage Zone)")
    return path


def _fault_length_m(results):
    """The total length of the fault lines in faults.h5 (m)."""
    length = 0.0
    with h5py.File(ra.faults_file(results), "r") as f:
        for name in f:
            nodes = np.array(f[name]["nodes"])
            length += float(np.sum(np.hypot(np.diff(nodes[:, 0]), np.diff(nodes[:, 1]))))
    if length <= 0.0:
        raise MetricError(f"{results} has no fault to measure traces per km against")
    return length


def trace_length_per_km(results, which):
    """The summed length (m) of the interfaces of traces.h5 that weakened (or broke), per km of the fault lines."""
    with h5py.File(traces_file(results, f"{which} length per km"), "r") as f:
        times = np.array(f["weakening_time" if which == "weakened" else "break_time"]).reshape(-1)
        points = np.array(f["points"]).reshape(-1, 2, 2)
    lengths = np.hypot(*(points[:, 1] - points[:, 0]).T)
    return float(np.sum(lengths[times >= 0.0])) / (_fault_length_m(results) / 1000.0)


def traces_per_km(results, which):
    """Interfaces of traces.h5 that weakened (or broke) per km of the fault lines in faults.h5."""
    with h5py.File(traces_file(results, f"{which} per km"), "r") as f:
        times = np.array(f["weakening_time" if which == "weakened" else "break_time"])
    return float(np.sum(times >= 0.0)) / (_fault_length_m(results) / 1000.0)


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


def project_on_fault(points, fault):
    """For each point (N, 2): (distance to the fault polyline (m), the along-fault coordinate s of its nearest
    point (m), the side: +1 left of the fault walked towards increasing s, -1 right of it)."""
    nodes = np.column_stack([fault.x, fault.y])
    a, d = nodes[:-1], np.diff(nodes, axis=0)
    length2 = np.maximum(np.sum(d * d, axis=1), 1e-300)
    rel = points[:, None, :] - a[None, :, :]
    f = np.clip(np.sum(rel * d[None, :, :], axis=2) / length2[None, :], 0.0, 1.0)
    gap = rel - f[:, :, None] * d[None, :, :]
    distance = np.hypot(gap[:, :, 0], gap[:, :, 1])
    j = np.argmin(distance, axis=1)
    rows = np.arange(len(points))
    s = fault.s[j] + f[rows, j] * (fault.s[j + 1] - fault.s[j])
    cross = d[j, 0] * rel[rows, j, 1] - d[j, 1] * rel[rows, j, 0]
    return distance[rows, j], s, np.where(cross >= 0.0, 1.0, -1.0)


def weakened_traces(results, metric="weakened traces"):
    """Midpoints (N, 2) and damage types (N) of the interfaces in traces.h5 that weakened."""
    with h5py.File(traces_file(results, metric), "r") as f:
        points = np.array(f["points"]).reshape(-1, 2, 2)
        weakened = np.array(f["weakening_time"]).ravel() >= 0.0
        kind = np.array(f["damage_type"]).ravel()
    return points.mean(axis=1)[weakened], kind[weakened]


def zone_width(results):
    """The 90th percentile (numpy's linear interpolation) of the distance from the fault lines of the weakened
    interfaces' midpoints (m); None without weakened interfaces."""
    middle, _ = weakened_traces(results, "zone width")
    if not len(middle):
        return None
    return float(np.percentile(distance_to_segments(middle, *_fault_segments(results)), 90))


def tensile_share(results):
    """The share of the weakened interfaces whose damage last grew mostly in opening (D^T > 0.5)."""
    _, kind = weakened_traces(results, "tensile share")
    return float(np.mean(kind > 0.5)) if len(kind) else None


def hypocentre_m(fault):
    """Along-fault coordinate of the hypocentre (rupture_analysis.hypocentre); MetricError where nothing
    ruptured."""
    hypo = ra.hypocentre(fault.s, fault.rupture_time)
    if not np.isfinite(hypo):
        raise MetricError(f"fault '{fault.name}' never ruptured: no hypocentre to measure from")
    return hypo


def zone_width_profile_m(results, R0, metric="zone width profile"):
    """The damage zone's width along the fault: the weakened interfaces' midpoints are binned by the along-fault
    distance r = s - s_hypocentre of their nearest fault point into windows [2k R0, 2(k+1) R0); per window the
    90th percentile of their distance to the fault (m).  A list of [window centre (R0), width (m)] from the
    first to the last window holding a weakened interface, the width None in an empty window between them."""
    fault = single_fault(results, metric)
    middle, _ = weakened_traces(results, metric)
    if not len(middle):
        return []
    distance, s, _ = project_on_fault(middle, fault)
    r = s - hypocentre_m(fault)
    window = np.floor(r / (WINDOW_R0 * R0)).astype(int)
    profile = []
    for k in range(window.min(), window.max() + 1):
        inside = distance[window == k]
        profile.append([(k + 0.5) * WINDOW_R0, float(np.percentile(inside, 90)) if len(inside) else None])
    return profile


def mean_zone_width_m(profile):
    """The mean of a zone width profile's widths over its non-empty windows (the unit of the profile)."""
    return _mean([width for _, width in profile])


def extensional_share(results):
    """The share of the weakened interfaces on the extensional side of the front that passed them.  A front
    runs from the hypocentre each way along the fault; with right-lateral slip (the left side of the fault,
    walked towards increasing s, moving towards +s: positive slip in faults.h5) the extensional side is the
    right one (y < 0 on a fault along +x) ahead of the front to +s and the left one ahead of the front to -s:
    r side < 0, with r = s - s_hypocentre of the nearest fault point.  Left-lateral slip swaps them.  The sense
    is the sign of the sum of the final slip over the fault's nodes.  None without weakened interfaces."""
    fault = single_fault(results, "extensional share")
    middle, _ = weakened_traces(results, "extensional share")
    if not len(middle):
        return None
    if fault.slip is None or not len(fault.slip):
        raise MetricError(f"{ra.faults_file(results)} records no slip, so the slip sense is unknown")
    sense = np.sign(np.sum(np.asarray(fault.slip)[-1]))
    if sense == 0:
        raise MetricError(f"{ra.faults_file(results)}: the fault has not slipped, so the slip sense is unknown")
    _, s, side = project_on_fault(middle, fault)
    r = s - hypocentre_m(fault)
    return float(np.mean(sense * r * side < 0.0))


# --- energy ------------------------------------------------------------------------------------------------------

def final_energies(results):
    """The last row of energy.csv as {column: value} (J/m)."""
    path = os.path.join(results, "energy.csv")
    if not os.path.isfile(path):
        raise MetricError(f"{results} has no energy.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise MetricError(f"{path} has no rows")
    return {k.strip(): float(v) for k, v in rows[-1].items()}


def off_fault_fraction(results, which):
    """Energy dissipated off the fault as a fraction of the fault's friction, at the end of the run (energy.csv's
    last row): `off-fault friction` / `fault friction` (which = "friction"), or (`off-fault cohesion tensile` +
    `off-fault cohesion shear`) / `fault friction` (which = "cohesion").  None where the fault did no friction
    work."""
    e = final_energies(results)
    columns = ["fault friction"] + (["off-fault friction"] if which == "friction" else
                                    ["off-fault cohesion tensile", "off-fault cohesion shear"])
    missing = [c for c in columns if c not in e]
    if missing:
        raise MetricError(f"{os.path.join(results, 'energy.csv')} has no column {missing}")
    if e["fault friction"] <= 0.0:
        return None
    return sum(e[c] for c in columns[1:]) / e["fault friction"]


# --- the kink ----------------------------------------------------------------------------------------------------

def bend_node(fault, min_turn_degrees=1.0):
    """Index of the fault's bend: the inner node where the polyline turns most; MetricError on a straight fault
    (no turn above `min_turn_degrees`)."""
    d = np.diff(np.column_stack([fault.x, fault.y]), axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi)
    if not len(turn) or np.degrees(turn.max()) < min_turn_degrees:
        raise MetricError(f"fault '{fault.name}' has no bend (no turn above {min_turn_degrees} degrees): "
                          "'arrest along bend' is for a kink")
    return int(np.argmax(turn)) + 1


def arrest_along_bend(results):
    """(arrest distance (m), passes): walking from the bend node away from the hypocentre, the along-fault
    distance from the bend to the last node before the first that never ruptured (rupture_time < 0); 0 where
    the bend node itself never ruptured.  `passes` is whether every node up to the fault's end ruptured (its last
    node in faults.h5, which records the nodes between the tips: one element short of the tip)."""
    fault = single_fault(results, "arrest along bend")
    k = bend_node(fault)
    hypo = hypocentre_m(fault)
    order = np.arange(k, len(fault.s)) if hypo <= fault.s[k] else np.arange(k, -1, -1)
    ruptured = fault.rupture_time[order] >= 0.0
    count = len(order) if ruptured.all() else int(np.argmin(ruptured))  # nodes before the first unruptured
    if count == 0:
        return 0.0, False
    return float(abs(fault.s[order[count - 1]] - fault.s[k])), bool(count == len(order))


def scene_parameter(results, path, default):
    """A parameter `A->B->name` of the scene the run in `results` ran (the case's scene.xml beside its output
    folder), `default` where the scene leaves it out (fracas' default); MetricError without the scene."""
    scene = os.path.join(os.path.dirname(os.path.abspath(results)), "scene.xml")
    if not os.path.isfile(scene):
        raise MetricError(f"{scene} does not exist: the metric reads the case's scene")
    node = ET.parse(scene).getroot()
    *lists, name = [p.strip() for p in path.split("->")]
    for sub in lists:
        node = next((c for c in node.findall("ParameterList") if c.get("name") == sub), None)
        if node is None:
            return default
    p = next((c for c in node.findall("Parameter") if c.get("name") == name), None)
    return default if p is None else float(p.get("value"))


def kink_branch(results, R0):
    """fault_metrics.branch_measure of the broken traces from the kink (the bend node of the only fault), and
    the branch's smallest angle to the Coulomb planes of the initial stress: sigma_1 at -Psi from +x (Initial
    Stress->Psi, 60 deg by default), friction the damage zone's static friction (0.6 by default)."""
    fault = single_fault(results, "branch")
    k = bend_node(fault)
    traces_file(results, "branch")
    traces = fm.read_traces(results)
    branch = fm.branch_measure(traces["points"], traces["break_time"] >= 0, (fault.x[k], fault.y[k]),
                               BRANCH_REACH_R0 * R0)
    psi = scene_parameter(results, "Initial Stress->Psi", 60.0)
    friction = scene_parameter(results, "Damage Zone->Interface Law->Static friction", 0.6)
    branch["conjugate_deg"] = (fm.angle_to_conjugate_planes(branch["angle_deg"], -psi, friction)
                               if branch["traces"] else math.nan)
    return branch


def slip_beyond_times(time, slip, level):
    """Per point, the first time its |slip| exceeds `level` (linear between records; -1 where it never does).
    time: records (T), slip: (T, N)."""
    time, slip = np.asarray(time, float), np.abs(np.asarray(slip, float))
    out = np.full(slip.shape[1], -1.0)
    beyond = slip > level
    for n in np.flatnonzero(beyond.any(axis=0)):
        k = int(np.argmax(beyond[:, n]))
        if k == 0:
            out[n] = time[0]
        else:
            s0, s1 = slip[k - 1, n], slip[k, n]
            out[n] = time[k - 1] + (level - s0) / (s1 - s0) * (time[k] - time[k - 1])
    return out


def stepover_faults(results, metric):
    """(first, second, ends) of a step-over: the two faults' nodes (x, y, along), rupture times and the times
    their slip passed D_c ("beyond", -1: never), the first being the one whose slip passed D_c first, and the
    indices of the first fault's ends. A fault counts as ruptured where its slip
    exceeds its D_c (Faults-><name>->Dc of the case's scene): the passing waves push the slip rate of the second
    fault past faults.h5's 1 mm/s rupture threshold without any rupture (docs/stepover.md). `ends` is (tip, far
    end): the first fault's end nearer the second fault's points, then its other end. None where neither
    fault's slip has passed D_c."""
    names = ra.fault_names(results)
    if len(names) != 2:
        raise MetricError(f"'{metric}' is for two faults; faults.h5 has {names}")
    faults = []
    with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
        for n in names:
            dc = scene_parameter(results, f"Faults->{n}->Dc", None)
            if dc is None:
                raise MetricError(f"the case's scene gives fault '{n}' no Dc")
            g = f[n]
            faults.append({"nodes": np.array(g["nodes"]), "t": np.array(g["rupture_time"]).reshape(-1),
                           "beyond": slip_beyond_times(np.array(g["time"]), np.array(g["slip"]), dc)})
    first_times = [np.min(g["beyond"][g["beyond"] >= 0]) if (g["beyond"] >= 0).any() else math.inf for g in faults]
    if not np.isfinite(min(first_times)):
        return None
    first, second = (faults[0], faults[1]) if first_times[0] <= first_times[1] else (faults[1], faults[0])
    nodes = first["nodes"]
    ends = [int(np.argmin(nodes[:, 2])), int(np.argmax(nodes[:, 2]))]
    gap = [np.min(np.hypot(*(second["nodes"][:, :2] - nodes[e, :2]).T)) for e in ends]
    return first, second, (ends if gap[0] <= gap[1] else ends[::-1])


def step_jump(results):
    """(jumps, delay) of fault_metrics.jump_measure for a step-over (the faults of stepover_faults): the first
    fault's arrival at its end nearer the second fault is its rupture time there."""
    faults = stepover_faults(results, "jumps step")
    if faults is None:
        return False, math.nan  # neither fault has ruptured yet: no jump, and no delay to measure
    first, second, (tip, _) = faults
    nodes = first["nodes"]
    return fm.jump_measure(nodes[:, 2], first["t"], second["beyond"], nodes[tip, 2])


def tip_damage_towards_step(results, R0):
    """fault_metrics.tip_side_share of the weakened traces within TIP_REACH_R0 of the first fault's end nearer
    the second fault (stepover_faults), towards the second fault's middle."""
    metric = "tip damage towards step"
    faults = stepover_faults(results, metric)
    if faults is None:
        raise MetricError(f"neither fault of {results} has slipped past its D_c: no first fault, no tip")
    first, second, ends = faults
    midpoints, _ = weakened_traces(results, metric)
    tip, far = (first["nodes"][e, :2] for e in ends)
    share, count = fm.tip_side_share(midpoints, tip, tip - far, second["nodes"][:, :2].mean(axis=0),
                                     TIP_REACH_R0 * R0)
    if count == 0:
        raise MetricError(f"no weakened trace of {results} lies within {TIP_REACH_R0} R0 of the first fault's tip")
    return share


def geometry_bins(results, which):
    """[[bin centre, value], ...] of fault_metrics.damage_against_geometry: over SLOPE_EDGES_DEG of the local
    slope (deg) for the metrics `... against slope`, over CURVATURE_EDGES_PER_KM of the curvature (1/km) for
    `... against curvature`."""
    fault = single_fault(results, which)
    midpoints, _ = weakened_traces(results, which)
    nodes = np.column_stack([fault.x, fault.y, fault.s])
    slope, curvature = fm.local_geometry(nodes)
    quantity, edges = (slope, SLOPE_EDGES_DEG) if which.endswith("slope") else (curvature * 1e3, CURVATURE_EDGES_PER_KM)
    density, width = fm.damage_against_geometry(midpoints, nodes, quantity, edges)
    values = density * 1000.0 if which.startswith("weakened") else width
    centres = 0.5 * (np.array(edges[1:]) + np.array(edges[:-1]))
    return [[round(float(c), 9), _finite(float(v))] for c, v in zip(centres, values)]


# --- dispatch ----------------------------------------------------------------------------------------------------

def evaluate(metric, results, R0, reference=None):
    """The value of `metric` for the run in `results` (R0 in m; `reference`: the reference run's results, for
    the delays)."""
    kind, argument = parse(metric)
    if kind == "rupture time":
        return rupture_time_s(ra.load_fault(results), argument[0] * R0, argument[1])
    if kind == "delay":
        if reference is None:
            raise MetricError(f"metric '{metric}' needs a reference run: give the study a Reference "
                              "(docs/studies.md)")
        return delay_s(ra.load_fault(results), ra.load_fault(reference), argument[0] * R0, argument[1])
    if kind in ("front transition", "handover"):
        front, handover = transitions(ra.load_fault(results), R0)
        return front if kind == "front transition" else handover
    if kind == "zone width":
        return zone_width(results)
    if kind == "tensile share":
        return tensile_share(results)
    if kind.startswith("zone width profile") or kind.startswith("mean zone width"):
        profile = zone_width_profile_m(results, R0, metric)
        if kind.endswith("in R0"):
            profile = [[c, w / R0 if w is not None else None] for c, w in profile]
        return profile if kind.startswith("zone width profile") else mean_zone_width_m(profile)
    if kind == "extensional share":
        return extensional_share(results)
    if kind.startswith("off-fault"):
        return off_fault_fraction(results, kind.split()[1])
    if kind in ("arrest along bend", "arrest along bend in R0", "passes bend"):
        distance, passes = arrest_along_bend(results)
        return passes if kind == "passes bend" else distance / R0 if kind.endswith("in R0") else distance
    if kind.startswith("branch"):
        branch = kink_branch(results, R0)
        if kind == "branch length in R0":
            return branch["length_m"] / R0
        return _finite(branch["angle_deg"] if kind == "branch angle" else branch["conjugate_deg"])
    if kind == "tip damage towards step":
        return tip_damage_towards_step(results, R0)
    if kind in ("jumps step", "jump delay"):
        jumps, delay = step_jump(results)
        return jumps if kind == "jumps step" else _finite(delay)
    if kind in ("ruptures whole fault", "rupture extent in R0"):
        fault = single_fault(results, kind)
        low, high, whole = fm.arrest_position(fault.s, fault.rupture_time)
        return whole if kind == "ruptures whole fault" else _finite((high - low) / R0)
    if kind.startswith(("residual", "prestress")) or kind in ("stopped share", "opened share",
                                                               "median slip rate at end"):
        name = single_fault(results, kind).name
        final = fm.read_fault_record(results, name)
        slope, _ = fm.local_geometry(final["nodes"])
        ruptured = final["rupture_time"] >= 0
        # Residual: what a point holds once it has stopped; one still sliding sits at f_d by construction.
        stopped = ruptured & (np.abs(final["slip_rate"]) < final["threshold"])
        if kind in ("stopped share", "opened share", "median slip rate at end"):
            if not ruptured.any():
                raise MetricError(f"no point of {results} ruptured")
            if kind == "median slip rate at end":
                return float(np.median(np.abs(final["slip_rate"][ruptured])))
            counted = stopped if kind == "stopped share" else ruptured & (final["normal"] >= 0)
            return float(counted.sum() / ruptured.sum())
        quantity, statistic = kind.split()[1], "_".join(kind.split()[2:])
        if quantity == "ratio" and stopped.sum() < 2:
            raise MetricError(f"fewer than two ruptured points of {results} have stopped sliding at the end of the "
                              "run: run longer for a residual stress")
        tractions = fm.read_fault_record(results, name, 0) if kind.startswith("prestress") else final  # same points
        r = fm.residual_stress(tractions["shear"], tractions["normal"], slope,
                               stopped if quantity == "ratio" else ruptured)
        value = r[f"{quantity}_{statistic}"]
        return _finite(value / 1e6 if quantity != "ratio" and statistic != "slope_correlation" else value)
    if kind.endswith(("against slope", "against curvature")):
        return geometry_bins(results, kind)
    if kind.endswith("length per km"):
        return trace_length_per_km(results, kind.split()[0])
    if kind.endswith("per R0"):
        return traces_per_km(results, kind.split()[0]) * R0 / 1000.0
    return traces_per_km(results, kind.split()[0])
