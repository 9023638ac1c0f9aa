"""Where a rupture goes supershear, measured two ways, and how close the stress ahead of a front came to failure.

- front_transition: where the leading front (the rupture time, a slip rate above the threshold, 1 mm/s by
  default) first runs faster than c_s over a given length (1 km): the start of the first window of that length
  whose least-squares speed exceeds c_s. On a front that switches from v1 < c_s to v2 > c_s at r0 this is
  r0 - (1 - f) L, f = (1/v1 - 1/c_s) / (1/v1 - 1/v2), the share of the window that must lie beyond r0.
- peak_rate_handover: where the peak slip rate leaves the sub-Rayleigh front for the leading supershear one.
  While a trailing front carries the peak, the delay from the rupture time (the leading front) to the peak grows
  with distance; where the peak jumps to the leading front the delay collapses. The handover is the node after
  the largest drop of that delay between neighbours, if the drop exceeds `min_drop`; None otherwise (one front).
- peak_stress_ratio: at a node, the largest |shear traction| / (f_s |normal traction|) before its rupture time:
  how near to its strength the stress ahead of the front came (1 at failure).  Recorded at every step it tends
  to 1 at any node the crack tip reaches (the stress rises to the strength just before the node slips), so it
  measures the sampling as much as the stress.
- wave_peak_ratio: at a node, the same ratio's largest value before the last dip of its history ahead of the
  rupture time, i.e. the peak carried ahead of the front by the waves (the one that nucleates a daughter crack
  when it reaches 1, Andrews 1976), without the crack tip's own final rise; nan where the history has no dip of
  at least `min_dip` before the tip's rise (one rising front, as ahead of a supershear front).

All take along-fault distances from the hypocentre on one side, sorted outwards."""
import numpy as np


def front_transition(r, t, c_s, length=1000.0, min_nodes=4):
    r, t = np.asarray(r, float), np.asarray(t, float)
    ok = np.isfinite(t) & (t >= 0)
    r, t = r[ok], t[ok]
    for i in range(len(r)):
        window = (r >= r[i]) & (r <= r[i] + length)
        if window.sum() < min_nodes or r[window][-1] - r[i] < 0.75 * length:
            continue
        slope = np.polyfit(r[window], t[window], 1)[0]  # s/m
        if slope > 0 and 1.0 / slope > c_s:
            return float(r[i])
    return None


def peak_times(time, slip_rate):
    """The time of the largest |slip rate| of each node (T x N series)."""
    rates = np.abs(np.asarray(slip_rate, float))
    return np.asarray(time, float)[np.argmax(rates, axis=0)]


def peak_rate_handover(r, rupture_time, peak_time, min_drop):
    r, t, p = (np.asarray(a, float) for a in (r, rupture_time, peak_time))
    ok = np.isfinite(t) & (t >= 0)
    r, delay = r[ok], (p - t)[ok]
    if len(r) < 2:
        return None
    drops = np.diff(delay)
    j = int(np.argmin(drops))
    return float(r[j + 1]) if -drops[j] > min_drop else None


def peak_stress_ratio(time, shear, normal, rupture_time, static_friction):
    """Per node: max over the records before its rupture time (all records if it never ruptured)."""
    time = np.asarray(time, float)
    ratio = np.abs(np.asarray(shear, float)) / (static_friction * np.abs(np.asarray(normal, float)) + 1e-300)
    t_r = np.asarray(rupture_time, float)
    before = time[:, None] < np.where(t_r >= 0, t_r, np.inf)[None, :]
    return np.where(before, ratio, 0.0).max(axis=0)


def wave_peak_ratio(time, shear, normal, rupture_time, static_friction, min_dip=0.01):
    """Per node: the largest ratio before the last local minimum preceding the rupture time, if the history dips
    by at least min_dip from that peak to that minimum; nan otherwise (and where the node never ruptured)."""
    time = np.asarray(time, float)
    ratio = np.abs(np.asarray(shear, float)) / (static_friction * np.abs(np.asarray(normal, float)) + 1e-300)
    out = np.full(ratio.shape[1], np.nan)
    for j, t_r in enumerate(np.asarray(rupture_time, float)):
        if not t_r >= 0:
            continue
        q = ratio[time < t_r, j]
        i = len(q) - 1
        while i > 0 and q[i - 1] <= q[i]:  # back down the tip's final rise to the dip
            i -= 1
        if i > 0 and q[:i].max() - q[i] >= min_dip:
            out[j] = q[:i].max()
    return out
