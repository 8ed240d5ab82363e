#!/usr/bin/python3
"""Plots Leishman-Beddoes hysteresis loops written by `rotorsim aero` (cn, cm, cd against alpha).

Usage: plot_aero_loops.py LOOP.csv [MORE.csv ...] --out loops.png [--last-cycle] [--title TEXT]
Each CSV has '#' comment lines (one may be '# table: PATH', the static aerofoil table) and the
columns t_s,alpha_deg,cn,cc,cm,cl,cd. The static curve of the first file's table, at the Mach row
nearest the run's Mach, is overlaid. Needs numpy and matplotlib.
"""
import argparse
import io
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Columns of a CSV whose leading '#' lines are comments (genfromtxt would take one as the header)."""
    with open(path) as fh:
        body = "".join(line for line in fh if not line.startswith("#"))
    return np.genfromtxt(io.StringIO(body), delimiter=",", names=True)


def read_run(path):
    meta = {}
    with open(path) as fh:
        for line in fh:
            if not line.startswith("#"):
                break
            m = re.search(r"table: (.*)$", line)
            if m:
                meta["table"] = m.group(1).strip()
            m = re.search(r" M ([0-9.eE+-]+),", line)
            if m:
                meta["mach"] = float(m.group(1))
            m = re.search(r"dt ([0-9.eE+-]+) s", line)
            if m:
                meta["dt"] = float(m.group(1))
            m = re.search(r"omega = ([0-9.eE+-]+) rad/s", line)
            if m:
                meta["omega"] = float(m.group(1))
    return meta, read_csv(path)


def static_curve(table, mach):
    d = read_csv(table)
    rows = np.unique(d["mach"])
    row = rows[np.argmin(np.abs(rows - mach))]
    sel = d["mach"] == row
    a = d["alpha_deg"][sel]
    ar = np.radians(a)
    cn = d["cl"][sel] * np.cos(ar) + d["cd"][sel] * np.sin(ar)
    return row, a, cn, d["cm"][sel], d["cd"][sel]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--last-cycle", action="store_true", help="plot only the last oscillation cycle")
    ap.add_argument("--title", default="")
    args = ap.parse_args()

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.4))
    lo, hi = 1e9, -1e9
    first_meta = None
    for path in args.csv:
        meta, d = read_run(path)
        first_meta = first_meta or meta
        sel = np.ones(len(d), dtype=bool)
        if args.last_cycle and "omega" in meta and "dt" in meta:
            per = int(round(2 * np.pi / meta["omega"] / meta["dt"]))
            sel[:-(per + 1)] = False  # one extra sample closes the loop
        a = d["alpha_deg"][sel]
        lo, hi = min(lo, a.min()), max(hi, a.max())
        label = path.split("/")[-1] + (f" (dt {meta['dt'] * 1e3:g} ms)" if "dt" in meta else "")
        for ax, key in zip(axes, ["cn", "cm", "cd"]):
            ax.plot(a, d[key][sel], lw=1.2, label=label)
    if first_meta and "table" in first_meta:
        try:
            row, a, cn, cm, cd = static_curve(first_meta["table"], first_meta.get("mach", 0.0))
            m = (a >= lo - 2) & (a <= hi + 2)
            for ax, v in zip(axes, [cn, cm, cd]):
                ax.plot(a[m], v[m], "k--", lw=1.0, label=f"static table, M = {row:g}")
        except OSError:
            pass
    for ax, key in zip(axes, ["normal force cn", "moment cm (c/4, nose up)", "drag cd"]):
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel(key)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
