#!/usr/bin/env python3
"""Plots the rupture on one fault of a Fracas run, after the paper's Figures 9 and 10 (Okubo et al., FDEM
earthquake rupture; Okubo et al. 2019, Geophys. J. Int. 217):

  RESULTS_DIR/rupture_xt.png        (rupture_xt_<fault>.png when the run has several faults) x-t diagram of the slip rate: x / R0 (along the fault, from the hypocentre)
                                    against t / (R0 / c_s), with reference lines of slope c_p, c_s and c_R from
                                    the hypocentre (Figure 9);
  RESULTS_DIR/rupture_velocity.png  v_r / c_s against distance / R0 with error bars, and the levels c_R / c_s, 1
                                    and c_p / c_s (Figure 10).  v_r and its error bar are those of
                                    rupture_analysis.py (see its docstring for the method).

Usage: plot_rupture.py RESULTS_DIR [--fault NAME] [--R0 m] [--scene SCENE.xml] [--hypocentre s] [--window N]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import h5py  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rupture_analysis as ra  # noqa: E402


def plot_xt(fault, res, path, title):
    R0, c_s = res["R0"], res["c_s"]
    T0 = R0 / c_s
    order = np.argsort(fault.s)
    x = (fault.s[order] - res["hypocentre"]) / R0
    t = fault.time / T0
    rate = np.abs(fault.slip_rate[:, order])
    positive = rate[rate > 0]
    vmax = float(np.percentile(positive, 99.5)) if positive.size else 1.0

    fig, ax = plt.subplots(figsize=(9, 6.2), constrained_layout=True)
    image = ax.pcolormesh(t, x, rate.T, shading="nearest", cmap="Greys", vmin=0.0, vmax=vmax, rasterized=True)
    bar = fig.colorbar(image, ax=ax, pad=0.01, extend="max")
    bar.set_label("slip rate [m/s]")
    ok = fault.rupture_time >= 0
    t_h = float(fault.rupture_time[ok].min()) / T0 if ok.any() else 0.0
    tt = np.linspace(t_h, t[-1], 200)
    styles = (("c_p", res["c_p"], ":", "tab:blue"), ("c_s", c_s, "--", "tab:red"), ("c_R", res["c_R"], "-.",
                                                                                    "tab:orange"))
    x_top = float(x.max())
    for label, c, ls, colour in styles:
        slope = c / c_s
        for sign in (+1, -1):
            ax.plot(tt, sign * slope * (tt - t_h), ls, color=colour, lw=1.3)
        # name the line where it leaves the plot (top edge, or right edge)
        t_end = t_h + x_top / slope
        at = (t_end, x_top) if t_end <= t[-1] else (t[-1], slope * (t[-1] - t_h))
        top = t_end <= t[-1]
        ax.annotate(f"${label[0]}_{label[2]}$", at, xytext=(0, 2) if top else (4, 0), textcoords="offset points",
                    ha="center" if top else "left", va="bottom" if top else "center", color=colour, fontsize=12,
                    annotation_clip=False)
    # the rupture front (first arrival) on top, thin
    rt = fault.rupture_time[order]
    m = rt >= 0
    if m.sum() > 150:  # dots would hide the front on fine meshes
        ax.plot(rt[m] / T0, x[m], "-", lw=0.7, color="tab:green", alpha=0.9, label="rupture time")
    else:
        ax.plot(rt[m] / T0, x[m], ".", ms=2.0, color="tab:green", label="rupture time")
    for sign in (+1, -1):
        d = res["sides"][sign]["transition"]
        if d is not None:
            ax.axhline(sign * d / R0, color="tab:purple", lw=1, ls=(0, (4, 2)),
                       label="supershear transition" if sign > 0 or res["sides"][+1]["transition"] is None else None)
    ax.set_xlim(t[0], t[-1])
    ax.set_ylim(x.min(), x.max())
    ax.set_xlabel(r"$t\ /\ (R_0 / c_s)$")
    ax.set_ylabel(r"$x\ /\ R_0$  (along the fault, from the hypocentre)")
    ax.set_title(title, pad=18)
    ax.legend(loc="upper left", fontsize=9, framealpha=0.9)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def plot_velocity(fault, res, path, title, y_max=2.0):
    R0, c_s = res["R0"], res["c_s"]
    fig, ax = plt.subplots(figsize=(9, 5.2), constrained_layout=True)
    x_all, patch = [], []
    for sign, colour in ((+1, "tab:blue"), (-1, "tab:red")):
        side = res["sides"][sign]
        x = sign * side["r"] / R0
        v, e = side["v"] / c_s, side["error"] / c_s
        x_all.extend(x)
        nucleation = np.array([g == ra.NUCLEATION for g in side["regime"]], dtype=bool)
        finite = np.isfinite(v) & (v > 0) & (v <= y_max) & ~nucleation
        every = max(1, int(finite.sum()) // 70)  # keep the bars readable on fine meshes
        ax.errorbar(x[finite], v[finite], yerr=e[finite], fmt="o", ms=3.5 if every == 1 else 2.5, color=colour,
                    ecolor=colour, elinewidth=0.8, capsize=2, alpha=0.85, errorevery=every,
                    label=f"{'+' if sign > 0 else '-'} side" + (f" (bars on 1 in {every})" if every > 1 else ""))
        over = ~finite & ~nucleation & ~(v <= 0)
        if over.any():
            ax.plot(x[over], np.full(over.sum(), y_max * 0.985), "^", color=colour, ms=5, alpha=0.6,
                    label=f"above {y_max:g} c_s" if sign > 0 else None)
        patch.extend(x[nucleation])
        d = side["transition"]
        if d is not None:
            ax.axvline(sign * d / R0, color="tab:purple", lw=1, ls=(0, (4, 2)),
                       label="supershear transition" if sign > 0 or res["sides"][+1]["transition"] is None else None)
    if patch:
        ax.axvspan(min(patch), max(patch), color="tab:green", alpha=0.12, lw=0,
                   label="nucleation (failed at once)")
    ax.axhspan(res["c_R"] / c_s, 1.0, color="0.85", alpha=0.6, lw=0)
    for level, label, ls in ((res["c_p"] / c_s, r"$c_p$", ":"), (1.0, r"$c_s$", "--"),
                             (res["c_R"] / c_s, r"$c_R$", "-.")):
        ax.axhline(level, color="k", lw=1, ls=ls)
        ax.annotate(label, (1.0, level), xycoords=("axes fraction", "data"), xytext=(4, 0),
                    textcoords="offset points", va="center", fontsize=11)
    if x_all:
        lo, hi = min(x_all), max(x_all)
        ax.set_xlim(lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
    ax.set_ylim(0.0, y_max)
    ax.set_xlabel(r"distance along the fault from the hypocentre $/\ R_0$")
    ax.set_ylabel(r"$v_r\ /\ c_s$")
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=9, ncol=2, framealpha=0.9)
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ra.add_arguments(parser)
    a = parser.parse_args(argv)
    fault = ra.load_fault(a.results, a.fault)
    sc = ra.find_scales(a.results, fault.name, a.R0, a.scene)
    res = ra.analyse(fault, sc["R0"], a.hypocentre, a.window, c_R=sc["c_R"], c_s=sc["c_s"], c_p=sc["c_p"])
    directory = a.results if os.path.isdir(a.results) else os.path.dirname(os.path.abspath(a.results))
    name = os.path.basename(os.path.normpath(directory))
    ds = float(np.median(np.diff(np.sort(fault.s))))
    info = f"{name}, fault '{fault.name}': R0 = {sc['R0']:.0f} m, R0/ds = {sc['R0'] / ds:.1f}"
    # One fault: rupture_xt.png; several: rupture_xt_<fault>.png, so that plotting each keeps the others.
    with h5py.File(os.path.join(directory, "faults.h5"), "r") as f:
        suffix = "" if len(f.keys()) == 1 else "_" + fault.name
    xt = os.path.join(directory, f"rupture_xt{suffix}.png")
    vel = os.path.join(directory, f"rupture_velocity{suffix}.png")
    plot_xt(fault, res, xt, "slip rate, " + info)
    plot_velocity(fault, res, vel, f"rupture velocity ({a.window}-node smoothing), " + info)
    print(xt)
    print(vel)


if __name__ == "__main__":
    main()
