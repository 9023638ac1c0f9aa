#!/usr/bin/env python3
"""Plots a run of Fracas: particle-velocity magnitude at four snapshots and the energy budget in time.
Usage: plot_snapshots.py RESULTS_DIR   (writes RESULTS_DIR/figure.png)"""
import csv
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np


def main(directory):
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as f:
        xy = np.array(f["mesh/coordinates"])
        triangles = np.array(f["mesh/triangles"])
        keys = sorted(f["snapshots"].keys())
        picks = [keys[int(round(i))] for i in np.linspace(0, len(keys) - 1, 4)]
        frames = [(float(f["snapshots"][k].attrs["time"]), np.linalg.norm(np.array(f["snapshots"][k]["velocity"]), axis=1))
                  for k in picks]
    grid = mtri.Triangulation(xy[:, 0] / 1e3, xy[:, 1] / 1e3, triangles)
    vmax = max(v.max() for _, v in frames) or 1.0

    figure = plt.figure(figsize=(13, 8))
    for i, (t, speed) in enumerate(frames):
        ax = figure.add_subplot(2, 3, i + 1 if i < 2 else i + 2)
        image = ax.tripcolor(grid, speed, shading="gouraud", cmap="viridis", vmin=0, vmax=vmax)
        ax.set_aspect("equal")
        ax.set_title(f"|v| at t = {t:.3f} s")
        ax.set_xlabel("x [km]")
        ax.set_ylabel("y [km]")
    figure.colorbar(image, ax=figure.axes, shrink=0.6, label="particle velocity [m/s]")

    with open(os.path.join(directory, "energy.csv")) as f:
        rows = list(csv.DictReader(f))
    time = np.array([float(r["time"]) for r in rows])
    ax = figure.add_subplot(2, 3, 3)
    skip = {"time", "step", "balance", "relative balance error"}
    for name in rows[0]:
        if name not in skip:
            ax.plot(time, [float(r[name]) for r in rows], label=name)
    ax.plot(time, [float(r["balance"]) for r in rows], "k--", label="balance")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("energy [J/m]")
    ax.legend(fontsize=7)
    ax.set_title("energy budget")
    ax = figure.add_subplot(2, 3, 6)
    ax.plot(time, [float(r["relative balance error"]) for r in rows])
    ax.set_xlabel("t [s]")
    ax.set_title("relative balance error")
    out = os.path.join(directory, "figure.png")
    figure.savefig(out, dpi=110)
    print(f"figure: {out}")


if __name__ == "__main__":
    main(sys.argv[1])
