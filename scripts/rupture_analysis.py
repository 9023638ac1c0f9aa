#!/usr/bin/env python3
"""Rupture velocity along a fault from the first-arrival (rupture) times that Fracas writes to
<results>/faults.h5 (packages/faults/FaultRecorder.hpp), following Okubo et al. (FDEM earthquake rupture paper,
Okubo et al. 2019, Geophys. J. Int. 217, section "Rupture velocity" and Figure 10).

Usage (CLI):  rupture_analysis.py RESULTS_DIR [--fault NAME] [--R0 m] [--scene SCENE.xml] [--window N] [--all]
prints distance/R0, v_r/c_s +- error and the regime along both sides of the hypocentre, and the supershear
transition distance.  As a module: load_fault(), analyse(), transition_distance(), rupture_time_at(), symmetry().

Method (what the paper says, and what is done here)
---------------------------------------------------
The paper: "The rupture velocity is calculated based on first arrival times along the main fault. [...] We take
the time derivatives of first arrival time in discretized space along the main fault to calculate the
representative rupture velocity at a certain position. Since it is difficult to capture the exact time when the
rupture velocity jumps to supershear, which is where the curve of first arrival time has a kink and is
non-differentiable, the error caused by the smoothing of the rupture velocity is taken into account as shown by
the error bars [...]. Therefore, the markers in the forbidden zone c_R < v_R < c_s do not conclusively indicate
that the rupture velocity is between them due to the uncertainty in the method used to calculate it."
Figure 10's caption: "The error is estimated from the difference between the slope of c_R and c_s, the grid
spacing and the sampling rate of slip velocity."  The paper gives no formulas; this is the reading used here:

1. First arrival times.  Fracas marks, at every time step, the first time the slip rate at a fault node exceeds
   the group's `rupture_threshold` (the `rupture_time` dataset, -1 where never).  Its sampling interval dt_s is
   therefore the time step (read from the `time` and `step` datasets), not the coarser output interval of the
   slip-rate series; first_arrival_from_slip_rate() gives the paper-like alternative from the sampled slip rate
   (then dt_s is the output interval).
2. Hypocentre and sides.  The nodes that ruptured first, together (within a millionth of the arrival-time
   range), are the nucleation patch; the hypocentre is its middle, unless given.  Each side is treated
   separately, with r = distance along the fault from the hypocentre; a side stops before its first node that
   never ruptured (an arrested rupture).  Patch nodes get regime "nucleation" (v = inf) and the windows of the
   other nodes use only the last of them, the patch edge.
3. "Time derivative of the first arrival time in discretized space", smoothed: at every node the slowness
   dt/dr is the least-squares slope of t(r) over a window of `window` nodes (default 5, "a few nodes": the paper
   does not give its number) centred on it (shifted inwards at the ends of a side), and v_r = 1 / slope.  A slope
   <= 0 gives v_r = inf / negative (simultaneous or backward arrival, e.g. around a daughter crack), classified
   "above c_p" / "undefined".
4. Error bar: (a) + (b) + (c), then widened by (d):
   a. grid spacing and sampling rate: each arrival time is known only to within the sampling interval
      (+- dt_s / 2), at nodes a grid spacing apart.  The bound on the least-squares slope is
      |d slope| <= dt_s / 2 * sum|r_i - mean r| / sum (r_i - mean r)^2, and d v = v^2 |d slope|; for a two-node
      difference this is the familiar v^2 dt_s / ds.
   b. grid scatter: on a grid the numerical front advances node by node in uneven jerks, so the arrival times
      scatter about the local straight line by more than the sampling allows; the standard error of the
      least-squares slope from the residuals of the window (v^2 * se(slope)) is added.  Zero on a straight t(r).
   c. smoothing: where the arrival-time curve has a kink, the centred slope mixes the two sides of it.  The
      slopes over the backward and the forward half-windows (window//2 + 1 nodes each) are computed, and the
      distance from v to what each half-window allows (its slope +- its own sampling bound, part a) is added
      (the larger of the two).  Zero on a straight t(r), large across a jump to supershear.
   d. the difference between the slopes of c_R and c_s: a smoothed value in the forbidden zone c_R < v < c_s is
      taken to be an unresolved jump between the two (steady mode-II rupture is not admissible there, and the
      paper says such markers are not conclusive): its error bar is widened, if needed, to reach both c_R and
      c_s (error >= max(v - c_R, c_s - v)).
   The bar is symmetric and first order in the slope error.  With the default window, on the quick scene
   (R0/ds = 5, dt_s = 0.013 s) part (a) is about 5 % of v and the whole bar mostly 5 to 10 %.
5. Regimes from the central value: "sub-Rayleigh" (v < c_R), "c_R..c_s" (forbidden zone), "supershear"
   (c_s < v < c_p), "above c_p" (>= c_p, or simultaneous arrival), "undefined" (backward or no value),
   "nucleation" (the patch, item 2).
6. Supershear transition distance on a side: the distance r of the first node beyond which every node of the
   side has v > c_s (at least `min_nodes` of them, default `window`, so that a few noisy nodes at a fault tip do
   not count), None if there is no such run; the first node's distance if the side is supershear from the start.
   It uses the central values, and the nodes of the fault, so it is resolved to a grid spacing (the tests check
   two).

The paper's text speaks of rupture velocity "as a function of time"; here it is given against distance (the
arrival time of each node is printed alongside).  Wave speeds default to the tables' rock (docs/physics.md
section 4: c_s = 3333.3, c_R = 3064.7, c_p = 5773.5 m/s) and are read from `fracas --check` when a scene is
found; lengths are reported as distance / R0 and times as t / (R0 / c_s).
"""
import argparse
import json
import os
import re
import subprocess
import sys

import h5py
import numpy as np

import transition_measures as tm

C_S = 3333.3
C_R = 3064.7
C_P = 5773.5
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRACAS = os.path.join(REPO, "build", "app", "fracas")

SUB_RAYLEIGH, FORBIDDEN, SUPERSHEAR, ABOVE_CP, UNDEFINED, NUCLEATION = "sub-Rayleigh", "c_R..c_s", "supershear", \
    "above c_p", "undefined", "nucleation"


class Fault:
    """One fault group of faults.h5: nodes (x, y, s = distance along the fault), the time series and the rupture
    times.  `dt` is the time step (the sampling interval of rupture_time)."""

    def __init__(self, name, nodes, time, step, rupture_time, threshold=None, slip=None, slip_rate=None,
                 shear_traction=None, normal_traction=None):
        self.name = name
        nodes = np.asarray(nodes, dtype=float)
        self.x, self.y, self.s = nodes[:, 0], nodes[:, 1], nodes[:, 2]
        self.time = np.asarray(time, dtype=float)
        self.step = np.asarray(step, dtype=float)
        self.rupture_time = np.asarray(rupture_time, dtype=float)
        self.threshold = threshold
        self.slip, self.slip_rate = slip, slip_rate
        self.shear_traction, self.normal_traction = shear_traction, normal_traction

    @property
    def dt(self):
        """The time step, from the recorded (step, time) pairs; nan with fewer than two records."""
        if len(self.time) < 2:
            return float("nan")
        ds = np.diff(self.step)
        ok = ds > 0
        return float(np.median(np.diff(self.time)[ok] / ds[ok])) if ok.any() else float("nan")

    @property
    def output_interval(self):
        return float(np.median(np.diff(self.time))) if len(self.time) > 1 else float("nan")


def faults_file(path):
    return path if os.path.isfile(path) else os.path.join(path, "faults.h5")


def fault_names(path):
    with h5py.File(faults_file(path), "r") as f:
        return sorted(k for k in f.keys() if isinstance(f[k], h5py.Group))


def load_fault(path, name=None, series=True):
    """Reads fault group `name` (default: the only one, or "fault") of RESULTS_DIR/faults.h5 (or of an .h5 file)."""
    with h5py.File(faults_file(path), "r") as f:
        names = sorted(k for k in f.keys() if isinstance(f[k], h5py.Group))
        if name is None:
            if len(names) == 1:
                name = names[0]
            elif "fault" in names:
                name = "fault"
            else:
                raise SystemExit(f"{faults_file(path)} holds faults {names}: pick one with --fault")
        if name not in names:
            raise SystemExit(f"no fault '{name}' in {faults_file(path)} (it has {names})")
        g = f[name]
        get = (lambda k: np.array(g[k]) if k in g else None) if series else (lambda k: None)
        return Fault(name, np.array(g["nodes"]), np.array(g["time"]), np.array(g["step"]),
                     np.array(g["rupture_time"]), float(g.attrs.get("rupture_threshold", np.nan)), get("slip"),
                     get("slip_rate"), get("shear_traction"), get("normal_traction"))


def first_arrival_from_slip_rate(time, slip_rate, threshold):
    """Paper-like first arrival from the sampled slip rate (T x N): the first record with |rate| > threshold,
    -1 where never.  Its sampling interval is the output interval."""
    above = np.abs(np.asarray(slip_rate)) > threshold
    first = np.argmax(above, axis=0)
    t = np.asarray(time, dtype=float)[first]
    t[~above.any(axis=0)] = -1.0
    return t


def first_ruptured(rupture_time, tolerance=None):
    """Mask of the nodes that ruptured first, together (the nucleation patch): arrival within `tolerance`
    (default a millionth of the arrival-time range) of the earliest."""
    t = np.asarray(rupture_time, float)
    ok = t >= 0
    if not ok.any():
        return ok
    t0 = t[ok].min()
    if tolerance is None:
        tolerance = 1e-6 * max(t[ok].max() - t0, 1e-30)
    return ok & (t <= t0 + tolerance)


def hypocentre(s, rupture_time, tolerance=None):
    """Along-fault distance of the hypocentre: the middle of the nodes that ruptured first (first_ruptured)."""
    s = np.asarray(s, float)
    first = first_ruptured(rupture_time, tolerance)
    if not first.any():
        return float("nan")
    return 0.5 * (s[first].min() + s[first].max())


def side_profile(s, rupture_time, s_hypo, sign):
    """One side of the hypocentre: (r, t, index) sorted by r = sign * (s - s_hypo) >= 0, stopping before the first
    node that never ruptured (t < 0)."""
    s, t = np.asarray(s, float), np.asarray(rupture_time, float)
    r = sign * (s - s_hypo)
    tol = 1e-9 * (np.ptp(s) if len(s) else 1.0)
    pick = np.where(r > -tol)[0] if sign > 0 else np.where(r > tol)[0]  # a node at the hypocentre goes to +
    pick = pick[np.argsort(r[pick], kind="stable")]
    never = np.where(t[pick] < 0)[0]
    if len(never):
        pick = pick[:never[0]]
    return np.maximum(r[pick], 0.0), t[pick], pick


def _slope(r, t, dt_s=0.0):
    """Least-squares dt/dr over the nodes (r, t): (slope, sampling factor sum|r - mean| / sum (r - mean)^2,
    standard error of the slope from the scatter about the line; nan with fewer than 3 nodes).  A slope whose
    time change over the nodes is below a millionth of dt_s is zero (simultaneous arrival)."""
    rc = r - r.mean()
    d = np.sum(rc * rc)
    if d <= 0:
        return float("nan"), float("nan"), float("nan")
    p = float(np.sum(rc * (t - t.mean())) / d)
    if abs(p) * (r.max() - r.min()) <= 1e-6 * max(dt_s, 1e-300):
        p = 0.0
    scatter = float("nan")
    if len(r) > 2:
        res = t - t.mean() - p * rc
        scatter = float(np.sqrt(np.sum(res * res) / (len(r) - 2) / d))
    return p, float(np.sum(np.abs(rc)) / d), scatter


def _velocity(p):
    if not np.isfinite(p):
        return float("nan")
    return float("inf") if p == 0 else 1.0 / p


def classify(v, c_R=C_R, c_s=C_S, c_p=C_P):
    if not np.isfinite(v) and not (np.isinf(v) and v > 0):
        return UNDEFINED
    if v <= 0:
        return UNDEFINED
    if v < c_R:
        return SUB_RAYLEIGH
    if v <= c_s:
        return FORBIDDEN
    if v < c_p:
        return SUPERSHEAR
    return ABOVE_CP


def side_velocity(r, t, dt_s, window=5, c_R=C_R, c_s=C_S, c_p=C_P, patch=0):
    """Smoothed rupture velocity and its error bar along one side (r ascending, t the arrival times, dt_s their
    sampling interval).  The first `patch` nodes failed together (nucleation patch): they get v = inf and regime
    "nucleation", and the windows of the others use only the last of them (the patch edge).  Returns a dict of
    arrays: v, error and its parts error_sampling, error_scatter, error_smoothing (before the forbidden-zone
    widening), and the list regime."""
    r, t = np.asarray(r, float), np.asarray(t, float)
    start = max(0, min(int(patch), len(r)) - 1) if patch > 1 else 0
    if start:
        out = side_velocity(r[start:], t[start:], dt_s, window, c_R, c_s, c_p)
        pad = np.full(start, np.nan)
        for k in ("v", "error", "error_sampling", "error_scatter", "error_smoothing"):
            out[k] = np.concatenate([pad, out[k]])
        out["v"][:start + 1] = np.inf
        out["regime"] = [NUCLEATION] * (start + 1) + out["regime"][1:]
        for k in ("error", "error_sampling", "error_scatter", "error_smoothing"):
            out[k][start] = np.nan
        return out
    n = len(r)
    window = max(2, int(window))
    half = max(1, window // 2)
    nan = np.full(n, np.nan)
    v, e_samp, e_scat, e_smooth, err = nan.copy(), nan.copy(), nan.copy(), nan.copy(), nan.copy()
    for i in range(n if n >= 2 else 0):
        w = min(window, n)
        j0 = min(max(0, i - half), n - w)
        p, k, sp = _slope(r[j0:j0 + w], t[j0:j0 + w], dt_s)
        v[i] = _velocity(p)
        if not (np.isfinite(v[i]) and v[i] > 0):
            continue
        v2 = v[i] ** 2
        e_samp[i] = v2 * 0.5 * dt_s * k
        e_scat[i] = v2 * sp if np.isfinite(sp) else 0.0
        # smoothing: the slopes over the half windows ending at / starting from node i
        worst = 0.0
        for a, b in ((i - half, i + 1), (i, i + half + 1)):
            if a < 0 or b > n:
                continue
            ps, ks, _ = _slope(r[a:b], t[a:b], dt_s)
            if not np.isfinite(ps):
                continue
            own = 0.5 * dt_s * ks  # what sampling alone allows the half-window slope to differ by
            lo = 1.0 / (ps + own) if ps + own > 0 else -np.inf
            hi = 1.0 / (ps - own) if ps - own > 0 else np.inf
            if ps + own <= 0:  # the half window runs backwards or is simultaneous: only slowness is safe
                gap = v2 * max(0.0, abs(ps - p) - own)
            else:
                gap = max(0.0, lo - v[i], v[i] - hi)
            worst = max(worst, gap)
        e_smooth[i] = worst
        err[i] = e_samp[i] + e_scat[i] + e_smooth[i]
        if c_R < v[i] < c_s:
            err[i] = max(err[i], v[i] - c_R, c_s - v[i])
    regime = [classify(x, c_R, c_s, c_p) for x in v]
    return {"v": v, "error": err, "error_sampling": e_samp, "error_scatter": e_scat, "error_smoothing": e_smooth,
            "regime": regime}


def transition_distance(r, v, c_s=C_S, min_nodes=5):
    """First distance beyond which the rupture stays supershear (v > c_s at every node from there to the end of
    the side, at least min_nodes of them); None if none."""
    r, v = np.asarray(r, float), np.asarray(v, float)
    if len(r) == 0:
        return None
    fast = np.where(np.isnan(v), False, v > c_s)
    slow = np.where(~fast)[0]
    first = 0 if len(slow) == 0 else slow[-1] + 1
    if first >= len(r) or len(r) - first < max(1, min_nodes):
        return None
    return float(r[first])


def analyse(fault, R0=None, hypo=None, window=5, rupture_time=None, dt_s=None, c_R=C_R, c_s=C_S, c_p=C_P,
            min_nodes=None):
    """Rupture velocity on both sides of the hypocentre.  Returns a dict with hypocentre (along-fault distance),
    dt_s, and sides {+1: {...}, -1: {...}}, each with r (m), t, index, v, error, regime, transition (m or None)."""
    t_all = fault.rupture_time if rupture_time is None else np.asarray(rupture_time, float)
    dt_s = fault.dt if dt_s is None else dt_s
    if not np.isfinite(dt_s):
        dt_s = 0.0
    s_h = hypocentre(fault.s, t_all) if hypo is None else hypo
    out = {"hypocentre": s_h, "dt_s": dt_s, "window": window, "R0": R0, "c_R": c_R, "c_s": c_s, "c_p": c_p,
           "sides": {}}
    patch = first_ruptured(t_all)
    for sign in (+1, -1):
        r, t, idx = side_profile(fault.s, t_all, s_h, sign)
        lead = int(np.argmin(patch[idx])) if len(idx) and not patch[idx].all() else len(idx)
        side = {"r": r, "t": t, "index": idx, "patch_end": lead}
        side.update(side_velocity(r, t, dt_s, window, c_R, c_s, c_p, patch=lead))
        side["transition"] = transition_distance(r, side["v"], c_s, window if min_nodes is None else min_nodes)
        out["sides"][sign] = side
    return out


def rupture_time_at(fault, distance, hypo=None, rupture_time=None):
    """Rupture time at `distance` (m, along the fault) on the + and the - side of the hypocentre, linearly
    interpolated between nodes; nan beyond a side's ruptured part.  Returns (t_plus, t_minus)."""
    t_all = fault.rupture_time if rupture_time is None else np.asarray(rupture_time, float)
    s_h = hypocentre(fault.s, t_all) if hypo is None else hypo
    out = []
    for sign in (+1, -1):
        r, t, _ = side_profile(fault.s, t_all, s_h, sign)
        if sign < 0:  # let the - side interpolate from the hypocentre too, when a node sits there
            r0, t0, _ = side_profile(fault.s, t_all, s_h, +1)
            if len(r0) and r0[0] == 0.0:
                r, t = np.concatenate([[0.0], r]), np.concatenate([[t0[0]], t])
        out.append(float(np.interp(distance, r, t, left=np.nan, right=np.nan)) if len(r) > 1 else float("nan"))
    return tuple(out)


def symmetry(fault, distances, hypo=None):
    """Rupture-time symmetry about the hypocentre: rows (distance, t_plus, t_minus, t_plus - t_minus)."""
    rows = []
    for d in np.atleast_1d(distances):
        tp, tm = rupture_time_at(fault, float(d), hypo)
        rows.append((float(d), tp, tm, tp - tm))
    return rows


def check_scales(scene, fault=None, fracas=FRACAS):
    """R0, c_s, c_R, c_p of `fault` from `fracas --check SCENE.xml` (the block of the named fault, or the first)."""
    text = subprocess.run([fracas, "--check", scene], capture_output=True, text=True, check=True).stdout
    blocks = re.split(r"^fault\s+", text, flags=re.M)[1:]
    pick = None
    for b in blocks:
        if fault is None or b.split()[0] == fault:
            pick = b
            break
    if pick is None:
        raise SystemExit(f"fracas --check {scene} lists no fault '{fault}'")
    out = {}
    m = re.search(r"^\s*R0\s+([0-9.eE+-]+)", pick, flags=re.M)
    if m:
        out["R0"] = float(m.group(1))
    m = re.search(r"c_s, c_R, c_p\s+([0-9.eE+-]+)\s*m/s,\s*([0-9.eE+-]+)\s*m/s,\s*([0-9.eE+-]+)", pick)
    if m:
        out["c_s"], out["c_R"], out["c_p"] = (float(m.group(i)) for i in (1, 2, 3))
    return out


def summary_scales(results, fault=None):
    """R0 and the wave speeds of `fault` as the run wrote them to its summary.json ("faults"), or None."""
    folder = results if os.path.isdir(results) else os.path.dirname(os.path.abspath(results))
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            faults = json.load(f).get("faults", {})
    except (OSError, ValueError):
        return None
    entry = faults.get(fault) if fault else (next(iter(faults.values())) if len(faults) == 1 else faults.get("fault"))
    if not entry:
        return None
    return {"R0": entry["R0_m"], "c_s": entry["c_s_m_per_s"], "c_R": entry["c_R_m_per_s"],
            "c_p": entry["c_p_m_per_s"]}


def find_scales(results, fault=None, R0=None, scene=None, fracas=FRACAS):
    """R0 and wave speeds: --R0 if given; else the run's own summary.json; else fracas --check on --scene, or on
    input/<scene name>.xml (the name from results/summary.json)."""
    scales = {"c_s": C_S, "c_R": C_R, "c_p": C_P}
    own = summary_scales(results, fault) if scene is None else None
    if own is not None:
        scales.update(own)
        if R0 is not None:
            scales["R0"] = R0
        return scales
    if scene is None and R0 is None:
        try:
            folder = results if os.path.isdir(results) else os.path.dirname(os.path.abspath(results))
            with open(os.path.join(folder, "summary.json")) as f:
                candidate = os.path.join(REPO, "input", json.load(f)["scene"] + ".xml")
            scene = candidate if os.path.isfile(candidate) else None
        except (OSError, KeyError, ValueError):
            scene = None
    if scene is not None and os.path.isfile(fracas):
        try:
            scales.update(check_scales(scene, fault, fracas))
        except (subprocess.CalledProcessError, OSError) as e:
            print(f"warning: fracas --check {scene} failed ({e})", file=sys.stderr)
    if R0 is not None:
        scales["R0"] = R0
    if "R0" not in scales:
        raise SystemExit("R0 unknown: pass --R0 (m) or --scene SCENE.xml")
    return scales


def add_arguments(parser):
    parser.add_argument("results", help="results directory (holding faults.h5) or a faults.h5 file")
    parser.add_argument("--fault", help="fault group (default: the only one, or 'fault')")
    parser.add_argument("--R0", type=float, help="process-zone size R0 in m (default: from fracas --check)")
    parser.add_argument("--scene", help="scene file for fracas --check (default: input/<summary scene>.xml)")
    parser.add_argument("--hypocentre", type=float, help="along-fault distance of the hypocentre in m "
                        "(default: middle of the first-ruptured nodes)")
    parser.add_argument("--window", type=int, default=5, help="nodes in the smoothing window (default 5)")
    parser.add_argument("--static-friction", type=float, default=0.6,
                        help="f_s of the fault, for the stress ratio ahead of the front (default 0.6)")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(parser)
    parser.add_argument("--all", action="store_true", help="print every node, not about 15 per side")
    a = parser.parse_args(argv)
    fault = load_fault(a.results, a.fault, series=True)
    sc = find_scales(a.results, fault.name, a.R0, a.scene)
    R0, c_s = sc["R0"], sc["c_s"]
    res = analyse(fault, R0, a.hypocentre, a.window, c_R=sc["c_R"], c_s=c_s, c_p=sc["c_p"])
    h = res["hypocentre"]
    i = int(np.argmin(np.abs(fault.s - h)))
    print(f"fault '{fault.name}': {len(fault.s)} nodes, ds ~ {np.median(np.diff(np.sort(fault.s))):.1f} m, "
          f"rupture-time sampling dt = {res['dt_s']:.4g} s, R0 = {R0:.1f} m, window {a.window} nodes")
    print(f"hypocentre at s = {h:.1f} m along the fault (x = {fault.x[i]:.1f}, y = {fault.y[i]:.1f} m); "
          f"c_R/c_s = {sc['c_R'] / c_s:.4f}, c_p/c_s = {sc['c_p'] / c_s:.4f}")
    print(f"{'distance/R0':>12} {'t/(R0/c_s)':>11} {'v_r/c_s':>8}   {'error':>6}  regime")
    for sign in (-1, +1):
        side = res["sides"][sign]
        n = len(side["r"])
        order = range(n - 1, -1, -1) if sign < 0 else range(n)
        stride = 1 if a.all else max(1, n // 15)
        for k, j in enumerate(order):
            if not a.all and (n - 1 - j if sign < 0 else j) % stride and j != n - 1:
                continue
            v, e = side["v"][j] / c_s, side["error"][j] / c_s
            vs = f"{v:8.3f}" if np.isfinite(v) else f"{'inf' if v > 0 else 'nan':>8}"
            es = f"{e:6.3f}" if np.isfinite(e) else f"{'-':>6}"
            d, t = sign * side["r"][j] / R0, side["t"][j] / (R0 / c_s)
            print(f"{d:12.2f} {t:11.2f} {vs} +- {es}  {side['regime'][j]}")
    for k in (2.5, 5.0, 10.0):
        (_, tp, tm, diff), = symmetry(fault, k * R0, h)
        if np.isfinite(tp) and np.isfinite(tm):
            print(f"rupture time at +-{k:g} R0: {tp:.4f} / {tm:.4f} s (difference {diff:+.4f} s = "
                  f"{diff / (R0 / c_s):+.3f} R0/c_s)")
    for sign, label in ((+1, "+"), (-1, "-")):
        side = res["sides"][sign]
        d = side["transition"]
        reach = side["r"][-1] / R0 if len(side["r"]) else 0.0
        print(f"supershear transition ({label} side): " +
              (f"{d / R0:.2f} R0 ({d:.0f} m)" if d is not None else f"none (ruptured to {reach:.2f} R0)"))
    print_transition_measures(fault, res, R0, c_s, a.static_friction)
    return res


def print_transition_measures(fault, res, R0, c_s, static_friction):
    """The two transition measures of transition_measures.py and the stress ratio ahead of the front."""
    at = lambda d: f"{d / R0:.2f} R0 ({d:.0f} m)" if d is not None else "none"
    has_series = fault.slip_rate is not None and len(fault.time) > 1
    if has_series:
        peaks = tm.peak_times(fault.time, fault.slip_rate)
        min_drop = max(3 * fault.output_interval, 0.1 * R0 / c_s)
        ratio = tm.peak_stress_ratio(fault.time, fault.shear_traction, fault.normal_traction, fault.rupture_time,
                                     static_friction)
        wave = tm.wave_peak_ratio(fault.time, fault.shear_traction, fault.normal_traction, fault.rupture_time,
                                  static_friction)
    for sign, label in ((+1, "+"), (-1, "-")):
        side = res["sides"][sign]
        # The nucleation patch fails at once, by construction: only what ruptured later counts.
        beyond = side["t"] > np.min(side["t"]) + 2 * max(res["dt_s"], 1e-9) if len(side["t"]) else slice(None)
        front = tm.front_transition(side["r"][beyond], side["t"][beyond], c_s)
        print(f"front faster than c_s over 1 km ({label} side): {at(front)}")
        if not has_series:
            continue
        # The peak can only hand over to a supershear front once there is one.
        after = beyond & (side["r"] >= front) if front is not None else np.zeros(len(side["r"]), bool)
        handover = tm.peak_rate_handover(side["r"][after], side["t"][after], peaks[side["index"]][after], min_drop)
        print(f"peak slip rate hands over to the leading front ({label} side): {at(handover)}")
        for k in (10.0, 20.0, 30.0):
            j = np.searchsorted(side["r"], k * R0)
            if j < len(side["r"]):
                w = wave[side["index"][j]]
                print(f"peak shear stress / f_s sigma_n before the front at {label}{k:g} R0: "
                      f"{ratio[side['index'][j]]:.4f}; the waves' peak ahead of the tip's rise: "
                      + (f"{w:.4f}" if np.isfinite(w) else "none (no dip)"))


if __name__ == "__main__":
    main()
