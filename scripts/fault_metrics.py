#!/usr/bin/env python3
"""Metrics of the paper's three open questions (docs/open-questions.md): the branch that grows from a kink, the
jump of a rupture across a step-over, and the residual stress and damage along a rough fault.  Library functions on
arrays (what faults.h5 and traces.h5 hold), so that each can be tested on synthetic input with a known answer;
`*_of_run` helpers read a run's results directory.

Conventions (docs/physics.md): tension positive, so a fault in compression has normal traction sigma_n < 0 and its
shear-to-normal stress ratio is tau / -sigma_n; angles in degrees counter-clockwise from +x.
"""
import math
import os

import numpy as np


# --- the branch at a kink ----------------------------------------------------------------------------------------

def _vertex_ids(points, tolerance):
    """Ids of the distinct end points of the traces (points: 2N x 2), two ends closer than `tolerance` being one."""
    keys = np.round(np.asarray(points, float) / tolerance).astype(np.int64)
    _, ids = np.unique(keys, axis=0, return_inverse=True)
    return ids.reshape(-1)


def branch_measure(points, broken, start, reach, tolerance=1e-3):
    """The longest path of broken interfaces that starts near `start` (the kink): the traces whose `broken` flag is
    set form a graph through their shared end points; the branch is every vertex connected to a vertex within
    `reach` [m] of `start`.  Returns a dict:
      length_m     the longest of the shortest paths from `start` to any vertex of the branch: straight to a start
                   vertex, then along broken traces (0 without a branch)
      tip          that farthest vertex (x, y)
      angle_deg    the direction from `start` to the tip, counter-clockwise from +x (nan without a branch)
      traces       how many broken traces the branch holds
    points: 2N x 2 (the two ends of each trace in turn), broken: N booleans."""
    points = np.asarray(points, float).reshape(-1, 2)
    broken = np.asarray(broken, bool).reshape(-1)
    start = np.asarray(start, float)
    empty = {"length_m": 0.0, "tip": (math.nan, math.nan), "angle_deg": math.nan, "traces": 0}
    if not broken.any():
        return empty
    ends = points.reshape(-1, 2, 2)[broken]
    ids = _vertex_ids(ends.reshape(-1, 2), tolerance).reshape(-1, 2)
    nvertices = int(ids.max()) + 1
    position = np.zeros((nvertices, 2))
    position[ids.reshape(-1)] = ends.reshape(-1, 2)
    lengths = np.hypot(*(ends[:, 1] - ends[:, 0]).T)
    neighbours = [[] for _ in range(nvertices)]
    for (a, b), w in zip(ids, lengths):
        neighbours[a].append((b, w))
        neighbours[b].append((a, w))
    sources = np.flatnonzero(np.hypot(*(position - start).T) <= reach)
    if len(sources) == 0:
        return empty
    # Dijkstra from all the start vertices at once, each at its straight distance from `start`.
    import heapq
    distance = np.full(nvertices, math.inf)
    distance[sources] = np.hypot(*(position[sources] - start).T)
    heap = [(float(distance[v]), int(v)) for v in sources]
    while heap:
        d, v = heapq.heappop(heap)
        if d > distance[v]:
            continue
        for u, w in neighbours[v]:
            if d + w < distance[u]:
                distance[u] = d + w
                heapq.heappush(heap, (d + w, u))
    reached = np.isfinite(distance)
    tip = int(np.argmax(np.where(reached, distance, -1.0)))
    in_branch = reached[ids[:, 0]]
    direction = position[tip] - start
    return {"length_m": float(distance[tip]), "tip": tuple(position[tip]),
            "angle_deg": float(math.degrees(math.atan2(direction[1], direction[0]))),
            "traces": int(in_branch.sum())}


def conjugate_plane_angles(sigma1_deg, friction):
    """The two Mohr-Coulomb failure planes (Coulomb's conjugate planes) of a rock with friction coefficient
    `friction`: at +-(45 - phi / 2) degrees from the sigma_1 direction, phi = atan(friction).  Directions in
    (-90, 90]."""
    half = 45.0 - 0.5 * math.degrees(math.atan(friction))
    return tuple(_line_angle(sigma1_deg + s * half) for s in (1.0, -1.0))


def _line_angle(deg):
    """A line's direction folded into (-90, 90]."""
    a = (deg + 90.0) % 180.0 - 90.0
    return 90.0 if a == -90.0 else a


def angle_to_conjugate_planes(angle_deg, sigma1_deg, friction):
    """The smallest angle [deg] between a line at `angle_deg` and either conjugate plane."""
    line = _line_angle(angle_deg)
    return min(abs(_line_angle(line - plane)) for plane in conjugate_plane_angles(sigma1_deg, friction))


# --- the jump across a step-over ---------------------------------------------------------------------------------

def jump_measure(first_along, first_rupture, second_rupture, end_of_first):
    """Whether the rupture jumped to the second fault of a step-over, and with what delay.
      first_along, first_rupture: along-fault distance [m] and rupture time [s] (-1: never) of the first fault's
        points; end_of_first: the along-fault distance of its end towards the second fault;
      second_rupture: rupture times of the second fault's points.
    Returns (jumped, delay_s): jumped when any point of the second fault ruptured; the delay is the second fault's
    first rupture time minus the time the first fault's rupture reached its end (linear in along between the last
    ruptured points; nan if the first fault's rupture did not reach within 1 % of its length of the end)."""
    along = np.asarray(first_along, float)
    t1 = np.asarray(first_rupture, float)
    t2 = np.asarray(second_rupture, float)
    jumped = bool((t2 >= 0).any())
    ok = t1 >= 0
    span = along.max() - along.min()
    if not ok.any() or np.min(np.abs(along[ok] - end_of_first)) > 0.01 * span:
        return jumped, math.nan
    order = np.argsort(along[ok])
    reached = float(np.interp(end_of_first, along[ok][order], t1[ok][order]))
    return jumped, (float(t2[t2 >= 0].min()) - reached) if jumped else math.nan


def tip_side_share(midpoints, tip, direction, towards, radius):
    """Of the points (midpoints: M x 2, e.g. weakened traces) within `radius` of a fault's `tip`, the share on the
    side of the point `towards` (e.g. a step-over's second fault) against the fault's line through the tip along
    `direction`, and their count.  Returns (share, count); share is nan when no point lies within the radius."""
    p = np.asarray(midpoints, float).reshape(-1, 2) - np.asarray(tip, float)
    d = np.asarray(direction, float) / np.hypot(*direction)
    near = np.hypot(p[:, 0], p[:, 1]) <= radius
    side = np.sign(d[0] * (towards[1] - tip[1]) - d[1] * (towards[0] - tip[0]))
    if side == 0:
        raise ValueError("the point `towards` lies on the fault's line: it has no side")
    on_side = np.sign(d[0] * p[:, 1] - d[1] * p[:, 0]) == side
    count = int(near.sum())
    return (float((near & on_side).sum() / count) if count else math.nan), count


# --- residual stress and damage along a rough fault --------------------------------------------------------------

def local_geometry(nodes):
    """Per fault point (nodes: N x 3, x, y, along; in fault order): the local slope angle [deg] of the fault against
    its mean direction (its end points) and the curvature [1/m] (d angle / d along)."""
    nodes = np.asarray(nodes, float)
    order = np.argsort(nodes[:, 2])
    x, y, s = nodes[order, 0], nodes[order, 1], nodes[order, 2]
    mean = math.atan2(y[-1] - y[0], x[-1] - x[0])
    theta = np.unwrap(np.arctan2(np.gradient(y, s), np.gradient(x, s))) - mean
    curvature = np.gradient(theta, s)
    slope, bend = np.empty_like(theta), np.empty_like(theta)
    slope[order], bend[order] = np.degrees(theta), curvature
    return slope, bend


def residual_stress(shear, normal, slope_deg, ruptured):
    """What the ruptured points hold (shear, normal: one record's tractions [Pa], tension positive): the ratio
    tau / -sigma_n on those in compression (an open point has none), the shear stress tau and the compression
    -sigma_n on all of them, each with its mean, standard deviation (ddof 1) and Pearson correlation with the local
    slope angle.  Returns a dict with keys points (ruptured), compressed (of them in compression) and
    ratio_* / shear_* / normal_* for * in mean, std, slope_correlation ([Pa] for shear and normal)."""
    shear, normal = np.asarray(shear, float), np.asarray(normal, float)
    slope = np.asarray(slope_deg, float)
    use = np.asarray(ruptured, bool)
    compressed = use & (normal < 0)
    out = {"points": int(use.sum()), "compressed": int(compressed.sum())}
    ratio = np.divide(shear, -normal, out=np.full(len(shear), math.nan), where=compressed)
    for name, values, mask in (("ratio", ratio, compressed), ("shear", shear, use), ("normal", -normal, use)):
        out.update({f"{name}_mean": math.nan, f"{name}_std": math.nan, f"{name}_slope_correlation": math.nan})
        v, x = values[mask], slope[mask]
        if mask.sum() >= 2:
            out.update({f"{name}_mean": float(v.mean()), f"{name}_std": float(v.std(ddof=1))})
            if v.std() > 0 and x.std() > 0:
                out[f"{name}_slope_correlation"] = float(np.corrcoef(v, x)[0, 1])
    return out


def damage_against_geometry(midpoints, nodes, quantity, edges):
    """Off-fault damage binned by a geometric quantity of the fault (e.g. the local slope or curvature of
    local_geometry): each weakened trace (midpoints: M x 2) is assigned to its nearest fault point; per bin of
    `quantity` (one value per fault point, bins `edges`) returns the traces per metre of fault in that bin and the
    90th percentile of their distance to the fault [m] (nan for an empty bin).  A trace belongs to the fault point
    nearest to the foot of its perpendicular on the fault line; fault length per point: half the distance to its
    two neighbours along the fault."""
    nodes = np.asarray(nodes, float)
    midpoints = np.asarray(midpoints, float).reshape(-1, 2)
    quantity = np.asarray(quantity, float)
    along = nodes[:, 2]
    order = np.argsort(along)
    share = np.empty(len(along))
    s = along[order]
    share[order] = 0.5 * (np.diff(s, prepend=s[0]) + np.diff(s, append=s[-1]))
    distance, foot = project_on_polyline(midpoints, nodes[order, :2])
    # The fault point whose share of the fault holds the foot of the perpendicular.
    position = np.interp(foot, np.arange(len(s)), s)
    nearest = order[np.clip(np.searchsorted(0.5 * (s[1:] + s[:-1]), position), 0, len(s) - 1)]
    bins = np.digitize(quantity, edges) - 1
    density, width = [], []
    for b in range(len(edges) - 1):
        length = share[bins == b].sum()
        mine = bins[nearest] == b
        density.append(mine.sum() / length if length > 0 else math.nan)
        width.append(float(np.percentile(distance[mine], 90)) if mine.any() else math.nan)
    return np.array(density), np.array(width)


def project_on_polyline(points, vertices, block=1024):
    """Distance [m] of each point (M x 2) to the polyline through `vertices` (N x 2, in order), and the foot of
    its perpendicular as a fractional vertex index (k + t: between vertices k and k + 1)."""
    points = np.asarray(points, float).reshape(-1, 2)
    a, b = vertices[:-1], vertices[1:]
    ab = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    distance, foot = np.empty(len(points)), np.empty(len(points))
    for start in range(0, len(points), block):
        p = points[start:start + block, None, :]
        t = np.clip(np.einsum("mij,ij->mi", p - a[None], ab) / length2, 0.0, 1.0)
        d = np.hypot(*(p - (a[None] + t[..., None] * ab[None])).transpose(2, 0, 1))
        k = np.argmin(d, axis=1)
        rows = np.arange(len(k))
        distance[start:start + block] = d[rows, k]
        foot[start:start + block] = k + t[rows, k]
    return distance, foot


def arrest_position(along, rupture_time):
    """Where a rupture stopped on a fault: the smallest and largest along-fault distance [m] that ruptured (nan,
    nan if none did), and whether it ran the whole fault (its first and last points ruptured)."""
    along = np.asarray(along, float)
    t = np.asarray(rupture_time, float)
    ok = t >= 0
    if not ok.any():
        return math.nan, math.nan, False
    order = np.argsort(along)
    whole = bool(t[order][0] >= 0 and t[order][-1] >= 0)
    return float(along[ok].min()), float(along[ok].max()), whole


# --- from a run's files -------------------------------------------------------------------------------------------

def read_fault_record(results, fault="fault", record=-1):
    """nodes, rupture_time, one record's tractions and slip rate (the last by default; 0 is the prestress at
    t = 0) of a fault in <results>/faults.h5, and the rupture threshold (the slip rate that marks rupture)."""
    import h5py
    with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
        g = f[fault]
        return {"nodes": np.array(g["nodes"]), "rupture_time": np.array(g["rupture_time"]).reshape(-1),
                "shear": np.array(g["shear_traction"][record]), "normal": np.array(g["normal_traction"][record]),
                "slip_rate": np.array(g["slip_rate"][record]), "threshold": float(g.attrs["rupture_threshold"])}


def read_traces(results):
    """The final state of <results>/traces.h5: points (2N x 2), weakening and break times (N)."""
    import h5py
    path = os.path.join(results, "traces.h5")
    if not os.path.exists(path):
        raise SystemExit(f"{path} does not exist: the scene has no damage zone")
    with h5py.File(path, "r") as f:
        return {"points": np.array(f["points"]).reshape(-1, 2),
                "weakening_time": np.array(f["weakening_time"]).reshape(-1),
                "break_time": np.array(f["break_time"]).reshape(-1)}
