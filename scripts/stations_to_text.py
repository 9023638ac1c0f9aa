#!/usr/bin/env python3
"""Writes the stations of a Fracas run (stations.h5) as plain-text files in the layout of the SCEC dynamic-rupture
benchmarks: header lines starting with '#' (the station, its location, the units, the column names), then one
row per record, time first and the values in columns.

  RESULTS_DIR/stations/<name>.txt
    body station:  t  h-disp  h-vel  n-disp  n-vel  sxx  syy  sxy
                   (h: along x, n: along y, the 2-D plane; s: Cauchy stress of the element holding the station)
    fault station: t  h-slip  h-slip-rate  h-shear-stress  n-stress
                   (along the fault's direction as in faults.h5; n-stress: normal traction, tension positive)
  Units: s, m, m/s, Pa (the "unit" attributes of stations.h5; the header repeats them).

Usage: stations_to_text.py RESULTS_DIR [--out DIR] [--stations NAME,...]
"""
import argparse
import os
import sys

import h5py
import numpy as np

BODY = [("h-disp", "displacement", 0), ("h-vel", "velocity", 0), ("n-disp", "displacement", 1),
        ("n-vel", "velocity", 1), ("sxx", "stress", 0), ("syy", "stress", 1), ("sxy", "stress", 2)]
FAULT = [("h-slip", "slip", None), ("h-slip-rate", "slip_rate", None), ("h-shear-stress", "shear_traction", None),
         ("n-stress", "normal_traction", None)]


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def station_columns(group):
    """(names, units, matrix) of one station group: time first, then its columns."""
    kind = text(group.attrs["kind"])
    layout = FAULT if kind == "fault" else BODY
    names, units, columns = ["t"], [text(group["time"].attrs["unit"])], [np.array(group["time"])]
    for name, dataset, component in layout:
        data = np.array(group[dataset])
        columns.append(data if component is None else data[:, component])
        names.append(name)
        units.append(text(group[dataset].attrs["unit"]))
    return kind, names, units, np.column_stack(columns)


def header(name, group, kind, names, units, source):
    x, y = group.attrs["position"]
    lines = [f"# Fracas station {name} ({kind}), from {source}",
             f"# location: x = {x:.6g} m, y = {y:.6g} m"]
    if kind == "fault":
        lines.append(f"# fault: {text(group.attrs['fault'])}, {float(group.attrs['along']):.6g} m along it")
    else:
        lines.append(f"# element: {int(group.attrs['element'])}")
    lines.append(f"# records: {len(group['time'])}")
    lines.append("# units: " + " ".join(f"{n} [{u}]" for n, u in zip(names, units)))
    lines.append("# " + " ".join(names))
    return "\n".join(lines) + "\n"


def export(results, out, only=None):
    path = os.path.join(results, "stations.h5")
    if not os.path.exists(path):
        raise SystemExit(f"stations_to_text.py: {path} does not exist (does the scene have Scene->Stations?)")
    os.makedirs(out, exist_ok=True)
    written = []
    with h5py.File(path, "r") as f:
        names = list(f.keys())
        missing = sorted(set(only or []) - set(names))
        if missing:
            raise SystemExit(f"stations_to_text.py: no station {', '.join(missing)} in {path} (stations: {', '.join(names)})")
        for name in names:
            if only and name not in only:
                continue
            kind, columns, units, matrix = station_columns(f[name])
            target = os.path.join(out, name + ".txt")
            with open(target, "w") as t:
                t.write(header(name, f[name], kind, columns, units, path))
                np.savetxt(t, matrix, fmt="%.9e")
            written.append(target)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results")
    parser.add_argument("--out", help="where the text files go (default RESULTS_DIR/stations)")
    parser.add_argument("--stations", help="comma-separated names (default: all)")
    a = parser.parse_args(argv)
    only = [s.strip() for s in a.stations.split(",")] if a.stations else None
    for path in export(a.results, a.out or os.path.join(a.results, "stations"), only):
        print(path)


if __name__ == "__main__":
    sys.exit(main())
