#!/usr/bin/env python3
"""Plots of the ROBIN rotor-plane case written by `rotorsim panel --case ... --out-dir DIR` (paper Figs 2-8).

Usage: plot_panel.py DIR   -> DIR/fig2_4_contours.png, DIR/fig5_line_Y0.png, DIR/fig6_8_lines_X.png
Reads DIR/rotor_plane_grid.csv and DIR/rotor_plane_lines.csv (normalised ubar, vbar, wbar of eqs 51-53).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    grid = read(f"{out}/rotor_plane_grid.csv")
    lines = read(f"{out}/rotor_plane_lines.csv")
    methods = list(dict.fromkeys(r["method"] for r in grid))
    comps = [("ubar", r"$\bar u$ (Fig. 2)"), ("vbar", r"$\bar v$ (Fig. 3)"), ("wbar", r"$\bar w$ (Fig. 4)")]

    fig, axes = plt.subplots(len(methods), 3, figsize=(15, 4.6 * len(methods)), squeeze=False)
    for m_i, m in enumerate(methods):
        rows = [r for r in grid if r["method"] == m]
        X = np.array([float(r["X_m"]) for r in rows])
        Y = np.array([float(r["Y_m"]) for r in rows])
        tri = mtri.Triangulation(X, Y)
        for c_i, (key, title) in enumerate(comps):
            ax = axes[m_i][c_i]
            val = np.array([float(r[key]) for r in rows])
            lim = max(abs(val.min()), abs(val.max()))
            cs = ax.tricontourf(tri, val, levels=np.linspace(-lim, lim, 21), cmap="RdBu_r")
            fig.colorbar(cs, ax=ax, shrink=0.85)
            ax.set_aspect("equal")
            ax.set_title(f"{title}, {m}")
            ax.set_xlabel("X (m, aft)")
            ax.set_ylabel("Y (m, starboard)")
            for xl in (0.0, 1.4):
                ax.axvline(xl, color="k", lw=0.6, ls=":")
            ax.axhline(0.0, color="k", lw=0.6, ls=":")
    fig.suptitle("ROBIN isolated fuselage, rotor tip-path plane: |V| = 28.65 m/s, alpha_f = -0.5 deg, alpha_s = -3 deg")
    fig.tight_layout()
    fig.savefig(f"{out}/fig2_4_contours.png", dpi=110)

    by = defaultdict(list)
    for r in lines:
        by[(r["method"], r["line"])].append(r)
    styles = {"direct": "-", "neumann": "--"}

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for ax, key, title in ((axes[0], "ubar", r"$\bar u$ (Fig. 5a)"), (axes[1], "wbar", r"$\bar w$ (Fig. 5b)")):
        for m in methods:
            rows = by[(m, "Y=0")]
            ax.plot([float(r["X_m"]) for r in rows], [float(r[key]) for r in rows], styles.get(m, "-"), label=m)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("X (m, aft)")
        ax.set_title(f"{title} along Y = 0")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/fig5_line_Y0.png", dpi=110)

    fig, axes = plt.subplots(3, 2, figsize=(12, 11))
    for row, (key, fig_no) in enumerate((("ubar", 6), ("vbar", 7), ("wbar", 8))):
        for col, line in enumerate(("X=0", "X=1.4")):
            ax = axes[row][col]
            for m in methods:
                rows = by[(m, line)]
                ax.plot([float(r["Y_m"]) for r in rows], [float(r[key]) for r in rows], styles.get(m, "-"), label=m)
            ax.axhline(0, color="k", lw=0.5)
            ax.set_xlabel("Y (m, starboard)")
            ax.set_title(f"{key} along {line} m (Fig. {fig_no}{'ab'[col]})")
            ax.grid(alpha=0.3)
            ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/fig6_8_lines_X.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
