#!/usr/bin/env python3
"""Plots a `rotorsim bench --out F.csv` run (docs/bench_cli.md): our Fig. 18 of the paper, the computational time
ratio (compute / simulated) against the fuselage panel count (0 = the fuselage interaction off), one line per
inflow state count and airspeed (solid: hover / the lowest speed, dashed and dotted: the others), with the paper's
~1.2 at 33 states and 625 panels (2.3 GHz dual-core PC, its section 3.6) marked for reference. Rows whose status is
not ok are left out (and listed on stderr). The time ratio axis is logarithmic (ours is ~50 x below the paper's).
Usage: plot_bench.py IN.csv OUT.png [COLUMN]   (numpy + matplotlib; COLUMN default time_ratio, e.g. cpu_time_ratio: the
thread CPU time, which a loaded machine inflates less)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

PAPER_STATES, PAPER_PANELS, PAPER_RATIO = 33, 625, 1.2
STYLES = ["-", "--", ":", "-."]


def main(csv_path, png, column="time_ratio"):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_bench.py: {csv_path}: no rows")
    ok = [r for r in rows if r.get("status", "ok") == "ok"]
    for r in rows:
        if r.get("status", "ok") != "ok":
            print(f"plot_bench.py: left out {r['states']} states, {r['panels']} panels, {r['speed_kt']} kt: "
                  f"{r['status']}", file=sys.stderr)
    if not ok:
        sys.exit(f"plot_bench.py: {csv_path}: no row with status ok")
    speeds = sorted({float(r["speed_kt"]) for r in ok})
    states = sorted({int(r["states"]) for r in ok})
    cmap = plt.get_cmap("viridis")
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for i, n in enumerate(states):
        colour = cmap(i / max(1, len(states) - 1) * 0.9)
        for k, v in enumerate(speeds):
            g = sorted((int(r["panels"]), float(r[column])) for r in ok
                       if int(r["states"]) == n and float(r["speed_kt"]) == v)
            if not g:
                continue
            ax.plot([p for p, _ in g], [t for _, t in g], STYLES[k % len(STYLES)], color=colour, marker="o", ms=4,
                    label=f"{n} states, {v:g} kt")
    ax.plot([PAPER_PANELS], [PAPER_RATIO], "r*", ms=14,
            label=f"paper: ~{PAPER_RATIO:g} at {PAPER_STATES} states, {PAPER_PANELS} panels (2.3 GHz PC)")
    ax.axhline(1.0, color="grey", lw=0.8, ls="--")
    ax.text(0, 1.05, "real time", color="grey", fontsize=8)
    ax.axhline(0.02, color="tab:red", lw=0.8, ls=":")
    ax.text(900, 0.021, "issue 17 target 0.02 (33 states, 625 panels)", color="tab:red", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel("fuselage panels (0 = fuselage interaction off)")
    ax.set_ylabel("computational time ratio (compute / simulated)" if column == "time_ratio" else column)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("rotorsim bench: time ratio vs states and panels (cf. the paper's Fig. 18)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
