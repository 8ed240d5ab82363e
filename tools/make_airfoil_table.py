#!/usr/bin/python3
"""Builds the aerofoil tables and Leishman-Beddoes parameter files in config/airfoils/.

Reproducible: `/usr/bin/python3 tools/make_airfoil_table.py [--reference-dir DIR] [--out-dir DIR]`
rewrites config/airfoils/{naca0012,naca23012}.csv and {naca0012,naca23012}_lb.yaml from
  - ../shared/reference/naca23012.csv (NeuralFoil 0.3.3 polar, Re 3e6, incompressible: an ESTIMATE),
  - the NACA 0012 Leishman-Beddoes parameters versus Mach of leishman_beddoes.md section 4
    (laurapla/BLcode2.0 input_NACA0012.m, M = 0.3 column as Leishman-Beddoes 1989; not confirmed),
and the documented modelling choices below. Every table produced is an ESTIMATE, not a measurement.
Only numpy is needed; the outputs are committed, so nothing at build or test time runs Python.
"""
import argparse
import csv
import math
import os

import numpy as np

# --------------------------------------------------------------------------------------------
# Grids shared by both tables.
MACH_ROWS = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9]
ALPHA_DEG = np.concatenate([np.arange(-180.0, -40.0, 2.0), np.arange(-40.0, 40.0, 0.25),
                            np.arange(40.0, 180.0 + 1e-9, 2.0)])

CD_MAX_2D = 2.0        # normal-force coefficient of a 2-D flat plate at 90 deg (Hoerner: 1.98)
KORN_KAPPA = 0.87      # Korn equation technology factor of a conventional (non-supercritical) section
THICKNESS = 0.12       # both sections are 12 % thick
PG_MACH_CAP = 0.75     # Prandtl-Glauert is applied up to this Mach and held above (it diverges at M=1)
REVERSED_LIFT_FACTOR = 0.7   # AirfoilPrep/Viterna convention for lift with the trailing edge leading

# NACA 0012 Leishman-Beddoes parameters versus Mach (leishman_beddoes.md section 4; angles in deg,
# cn_alpha per deg). alpha0 and cm0 are set to zero for the symmetric section (see symmetric_fix).
N0012_MACH = [0.035, 0.072, 0.11, 0.185, 0.215, 0.25, 0.28, 0.30, 0.40, 0.50, 0.60, 0.70, 0.75, 0.80]
N0012 = {
    "cn_alpha_per_deg": [.108, .108, .108, .110, .112, .114, .116, .113, .113, .113, .113, .113, .113, .113],
    "alpha0_deg": [-0.3, 0, 0, 0, 0, 0, 0.2, 0.17, 0.17, 0.17, 0.17, 0.17, 0.17, 0.17],
    "cd0": [.012, .012, .008, .005, .005, .005, .005, .005, .005, .005, .005, .005, .005, .005],
    "cm0": [0, -.015, -.005, -.005, -.005, -.005, -.006, -.0037, -.0037, -.0037, -.0037, -.0037, -.0037, -.0037],
    "alpha1_deg": [15.0, 18.5, 18.7, 20.0, 18.5, 17.2, 16.0, 15.25, 12.5, 10.5, 8.5, 5.6, 3.5, 0.7],
    "S1_deg": [3.5, 4.0, 3.5, 3.5, 3.0, 3.0, 2.5, 3.0, 3.25, 3.5, 4.0, 4.5, 3.5, 0.7],
    "S2_deg": [0.7, 1.5, 1.2, 1.2, 1.1, 1.0, 1.0, 2.3, 1.6, 1.2, 0.7, 0.5, 0.8, 0.18],
    "K0": [.02, .02, .01, .01, .01, .01, .01, .0025, .006, .02, .038, .03, .001, -.01],
    "K1": [-.12, -.10, -.12, -.12, -.12, -.12, -.12, -.135, -.135, -.125, -.12, -.09, -.13, .02],
    "K2": [.03, .02, .04, .04, .04, .04, .04, .04, .05, .04, .04, .15, -.02, -.01],
    "Tp": [3.0, 3.5, 4.0, 3.5, 2.5, 1.5, 1.2, 1.7, 1.8, 2.0, 2.5, 3.0, 3.3, 4.3],
    "Tf": [3.0, 3.0, 3.0, 3.0, 3.5, 3.5, 3.5, 3.0, 2.5, 2.2, 2.0, 2.0, 2.0, 2.0],
    "eta": [.965, .965, .965, .965, .965, .965, .965, .965, .96, .96, .96, .96, .955, .955],
    "cn1": [1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.2, 1.05, 0.92, 0.68, 0.5, 0.18],
    "Tv": [6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 4],
    "Tvl": [3.3, 3.8, 4.5, 4.0, 4.7, 4.5, 4.5, 7.0, 9, 9, 9, 9, 9, 9],
}


def interp_param(name, mach):
    """Linear in Mach between the section-4 columns, held constant outside 0.035..0.8."""
    return float(np.interp(mach, N0012_MACH, N0012[name]))


def smoothstep(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def kirchhoff_f_exp(a_deg, a0, a1, s1, s2):
    """Leishman-Beddoes exponential separation-point fit, mirrored about alpha0 (symmetric use)."""
    d = abs(a_deg - a0)
    d1 = a1 - a0
    if d <= d1:
        return 1.0 - 0.3 * math.exp((d - d1) / s1)
    return 0.04 + 0.66 * math.exp((d1 - d) / s2)


def viterna(a_deg, a_s_deg, cl_s, cd_s):
    """Viterna-Corrigan post-stall extension from the stall point (a_s, cl_s, cd_s), |a| <= 90 deg
    on the side of a_s (flat-plate limit cl = CD_MAX/2 sin 2a, cd = CD_MAX sin^2 a)."""
    a = math.radians(a_deg)
    a_s = math.radians(a_s_deg)
    b1 = CD_MAX_2D
    b2 = (cd_s - b1 * math.sin(a_s) ** 2) / math.cos(a_s)
    a1 = b1 / 2.0
    a2 = (cl_s - b1 * math.sin(a_s) * math.cos(a_s)) * math.sin(a_s) / math.cos(a_s) ** 2
    cl = a1 * math.sin(2 * a) + a2 * math.cos(a) ** 2 / math.sin(a)
    cd = b1 * math.sin(a) ** 2 + b2 * math.cos(a)
    return cl, cd


def extend_360(alpha_deg, near, a_pos, a_neg, cd_rev):
    """cl, cd, cm over -180..180 deg: `near(a)` between the stall points a_neg < a_pos, Viterna beyond
    them up to +-90, the AirfoilPrep mirror (lift x REVERSED_LIFT_FACTOR) for the reversed side, and
    a linear return to (cl = 0, cd = cd_rev) at +-180. The moment past the stall points is that of a
    plate whose centre of pressure moves from the near-model value to mid-chord at 90 deg and to
    the three-quarter chord at 180 deg (trailing edge leading)."""
    clp, cdp, cmp_ = near(a_pos)
    cln, cdn, cmn = near(a_neg)

    def post(a, a_s, cl_s, cd_s, cm_s):
        cl, cd = viterna(a, a_s, cl_s, cd_s)
        ar = math.radians(a)
        cn = cl * math.cos(ar) + cd * math.sin(ar)
        cn_s = cl_s * math.cos(math.radians(a_s)) + cd_s * math.sin(math.radians(a_s))
        x_s = 0.25 - cm_s / cn_s if cn_s != 0 else 0.25   # centre of pressure at the stall point
        w = (abs(a) - abs(a_s)) / (90.0 - abs(a_s))
        x = x_s + (0.5 - x_s) * w
        return cl, cd, -(x - 0.25) * cn

    out = []
    for a in alpha_deg:
        if a_neg <= a <= a_pos:
            out.append(near(a))
            continue
        sgn = 1.0 if a > 0 else -1.0
        a_s, cl_s, cd_s, cm_s = (a_pos, clp, cdp, cmp_) if sgn > 0 else (a_neg, cln, cdn, cmn)
        m = abs(a)
        if m <= 90.0:
            out.append(post(a, a_s, cl_s, cd_s, cm_s))
            continue
        mirror = sgn * (180.0 - m)           # same |incidence| seen from the trailing edge
        lim = 180.0 - abs(a_s)
        if m <= lim:
            cl, cd, _ = post(mirror, a_s, cl_s, cd_s, cm_s)
            cl = -REVERSED_LIFT_FACTOR * cl
        else:
            cl_l, cd_l = cl_s, cd_s      # the mirror image of the stall point, at 180 - |a_s|
            frac = (180.0 - m) / (180.0 - lim)
            cl = -REVERSED_LIFT_FACTOR * cl_l * frac
            cd = cd_rev + (cd_l - cd_rev) * frac
        ar = math.radians(a)
        cn = cl * math.cos(ar) + cd * math.sin(ar)
        x = 0.5 + 0.25 * (m - 90.0) / 90.0
        out.append((cl, cd, -(x - 0.25) * cn))
    return out


def wave_drag(mach, cl):
    """Korn equation for the drag-divergence Mach and Lock's fourth-power law (dcd/dM = 0.1 at Mdd)."""
    mdd = KORN_KAPPA - THICKNESS - abs(cl) / 10.0
    mcrit = mdd - (0.1 / 80.0) ** (1.0 / 3.0)
    return 20.0 * (mach - mcrit) ** 4 if mach > mcrit else 0.0


def beta(mach):
    return math.sqrt(1.0 - min(mach, PG_MACH_CAP) ** 2)


# --------------------------------------------------------------------------------------------
def naca0012_row(mach):
    """Static NACA 0012 at one Mach: the Leishman-Beddoes static reconstruction (Kirchhoff normal
    force with the exponential f fit, chord force eta*cn_alpha*a^2*sqrt(f), moment
    cm0 + (K0 + K1 (1-f) + K2 sin(pi f^2)) cn) between the stall points, Viterna beyond.
    symmetric_fix: alpha0 = 0 and cm0 = 0 because the section is symmetric; the small non-zero
    values of section 4 are tunnel/measurement offsets and would break the -alpha symmetry."""
    p = {k: interp_param(k, mach) for k in N0012}
    cna = p["cn_alpha_per_deg"] * 180.0 / math.pi
    a1, s1, s2 = p["alpha1_deg"], p["S1_deg"], p["S2_deg"]

    def near(a):
        f = kirchhoff_f_exp(a, 0.0, a1, s1, s2)
        ar = math.radians(a)
        cn = cna * ar * ((1 + math.sqrt(f)) / 2) ** 2
        cc = p["eta"] * cna * ar * ar * math.sqrt(f)
        cl = cn * math.cos(ar) + cc * math.sin(ar)
        cd = cn * math.sin(ar) - cc * math.cos(ar) + p["cd0"]
        cm = (p["K0"] + p["K1"] * (1 - f) + p["K2"] * math.sin(math.pi * f * f)) * cn
        return cl, cd + wave_drag(mach, cl), cm

    a_s = min(a1 + 10.0, 30.0)   # switch to Viterna where the exponential fit leaves its data
    rows = extend_360(ALPHA_DEG, near, a_s, -a_s, cd_rev=2.0 * p["cd0"] + 0.01)
    return rows, p


def load_23012(ref_dir, re="3e+06"):
    a, cl, cd, cm = [], [], [], []
    with open(os.path.join(ref_dir, "naca23012.csv")) as fh:
        for r in csv.DictReader(fh):
            if r["Re"] == re:
                a.append(float(r["alpha_deg"]))
                cl.append(float(r["cl"]))
                cd.append(float(r["cd"]))
                cm.append(float(r["cm_c4"]))
    return np.array(a), np.array(cl), np.array(cd), np.array(cm)


def naca23012_rows(ref_dir):
    """NACA 23012 at every Mach row from the Re = 3e6 incompressible polar (an ESTIMATE):
    - compressibility: Prandtl-Glauert on cl and cm (x 1/beta, held above PG_MACH_CAP);
    - stall with Mach: angles from alpha0 are stretched by s(M) so that alpha1 (f = 0.7) falls by the
      same amount as the NACA 0012 alpha1 of section 4 falls from M = 0.3 (no change below 0.3);
    - negative stall: no data below -10 deg, so the positive branch mirrored about alpha0 is used
      there, blended in over -10..-8 deg;
    - wave drag: Korn + Lock; post stall: Viterna from the last polar point (20 deg), mirrored."""
    a, cl, cd, cm = load_23012(ref_dir)
    sel = (a >= -4) & (a <= 6)
    ar = np.radians(a)
    cn = cl * np.cos(ar) + cd * np.sin(ar)
    slope, icpt = np.polyfit(ar[sel], cn[sel], 1)
    a0 = -icpt / slope * 180 / math.pi      # deg
    cm0 = float(np.interp(a0, a, cm))
    amax = a.max()

    def data(x, arr):
        return float(np.interp(x, a, arr))

    def near_inc(x):
        """Incompressible cl, cd, cm at angle x (deg) from the polar or its mirror."""
        if x >= -8.0:
            return data(x, cl), data(x, cd), data(x, cm)
        xm = 2 * a0 - x
        mir = (-data(xm, cl), data(xm, cd), 2 * cm0 - data(xm, cm))
        if x <= -10.0:
            return mir
        w = smoothstep((x + 10.0) / 2.0)
        dat = (data(x, cl), data(x, cd), data(x, cm))
        return tuple(w * d + (1 - w) * m for d, m in zip(dat, mir))

    # Incompressible alpha1 (f = 0.7 on the Kirchhoff inversion) of the positive branch.
    fine = np.arange(a0 + 2, amax, 0.01)
    f_inv = []
    for x in fine:
        c, d, _ = near_inc(x)
        xr = math.radians(x)
        cnx = c * math.cos(xr) + d * math.sin(xr)
        r = cnx / (slope * math.radians(x - a0))
        f_inv.append(min(1.0, max(0.0, 2 * math.sqrt(max(r, 0)) - 1) ** 2))
    f_inv = np.array(f_inv)
    idx = np.nonzero(f_inv <= 0.7)[0]
    a1_inc = float(fine[idx[0]])
    a1_0012_ref = float(np.interp(0.3, N0012_MACH, N0012["alpha1_deg"]))

    rows_all, meta = [], []
    for M in MACH_ROWS:
        drop = 0.0 if M <= 0.3 else a1_0012_ref - float(np.interp(M, N0012_MACH, N0012["alpha1_deg"]))
        a1_M = a1_inc - drop
        s = (a1_inc - a0) / (a1_M - a0)
        b = beta(M)

        def near(x, s=s, b=b, M=M):
            xs = a0 + (x - a0) * s
            c, d, m = near_inc(xs)
            c_m = c / (b * s)
            # The moment about c/4 departs from cm0 in proportion to cn (centre-of-pressure travel
            # with f), so its departure shrinks with cn by 1/s: the arm K(f) is the same at all Mach.
            return c_m, d + wave_drag(M, c_m), (cm0 + (m - cm0) / s) / b

        a_pos = a0 + (amax - a0) / s
        a_neg = a0 - (amax - a0) / s
        rows_all.append(extend_360(ALPHA_DEG, near, a_pos, a_neg, cd_rev=2.0 * data(a0, cd) + 0.01))
        meta.append({"mach": M, "cn_alpha_per_rad": slope / b, "alpha0_deg": a0, "alpha1_deg": a1_M, "s": s})
    return rows_all, meta, {"slope": slope, "a0": a0, "cm0": cm0, "a1_inc": a1_inc}


# --------------------------------------------------------------------------------------------
def kirchhoff_f_table(alpha_deg, rows, cna_per_rad, a0_deg):
    """Separation point inverted from a static row exactly as src/aero does (for the fits here)."""
    f = []
    for a, (cl, cd, _) in zip(alpha_deg, rows):
        ar = math.radians(a)
        cn = cl * math.cos(ar) + cd * math.sin(ar)
        da = math.radians(a - a0_deg)
        if abs(da) < 1e-9 or abs(a) > 90:
            f.append(1.0 if abs(da) < 1e-9 else 0.0)
            continue
        r = cn / (cna_per_rad * da)
        f.append(min(1.0, max(0.0, 2 * math.sqrt(max(r, 0.0)) - 1) ** 2) if r > 0.25 else 0.0)
    return np.array(f)


def critical_cn(alpha_deg, rows, f, a0_deg):
    """OpenFAST default (section 3): cn at alpha1/alpha2, the first angle beyond which f <= 0.7."""
    cn = np.array([cl * math.cos(math.radians(a)) + cd * math.sin(math.radians(a))
                   for a, (cl, cd, _) in zip(alpha_deg, rows)])
    # Start 1 deg away from alpha0, where the inversion is ill-conditioned (cn and alpha - alpha0 -> 0).
    pos = [i for i, a in enumerate(alpha_deg) if a0_deg + 1 < a < 40 and f[i] <= 0.7]
    neg = [i for i, a in enumerate(alpha_deg) if -40 < a < a0_deg - 1 and f[i] <= 0.7]
    return float(cn[pos[0]]), float(cn[neg[-1]])


def fit_moment_arm(alpha_deg, rows, f, cm0, a0_deg, a_hi):
    """Least-squares K0, K1, K2 of (cm - cm0)/cn = K0 + K1 (1 - f) + K2 sin(pi f^2) on the positive
    branch from alpha0 + 3 deg (where cn is not small) to the end of the polar a_hi."""
    A, y = [], []
    for a, (cl, cd, cm), fi in zip(alpha_deg, rows, f):
        if a0_deg + 3 <= a <= a_hi:
            ar = math.radians(a)
            cn = cl * math.cos(ar) + cd * math.sin(ar)
            A.append([1.0, 1 - fi, math.sin(math.pi * fi * fi)])
            y.append((cm - cm0) / cn)
    k, *_ = np.linalg.lstsq(np.array(A), np.array(y), rcond=None)
    return [float(v) for v in k]


HEADER_FORMAT = """# Format (rotorsim aerofoil table, version 1): lines starting with '#' are comments. The first
# non-comment line is the header naming the columns mach,alpha_deg,cl,cd,cm (any order, all five
# required). Then one row per (Mach, alpha): rows are grouped by Mach (strictly increasing from
# block to block, at least two blocks); every block has the same alpha grid, strictly increasing from
# -180 to 180 deg. cl, cd are the lift and drag coefficients, cm the pitching moment about the
# quarter chord, positive nose up. Lookup is bilinear; alpha is periodic (wrapped into -180..180),
# Mach is held at the first/last row outside the table."""


def write_csv(path, name, provenance, rows_by_mach):
    with open(path, "w") as fh:
        fh.write(f"# {name} aerofoil table for rotorsim, written by tools/make_airfoil_table.py (do not edit).\n")
        for line in provenance:
            fh.write(f"# {line}\n")
        fh.write(HEADER_FORMAT + "\n")
        fh.write("mach,alpha_deg,cl,cd,cm\n")
        for M, rows in zip(MACH_ROWS, rows_by_mach):
            for a, (cl, cd, cm) in zip(ALPHA_DEG, rows):
                fh.write(f"{M:g},{a:g},{cl:.6f},{cd:.6f},{cm:.6f}\n")


def yaml_list(vals, fmt="{:.6g}"):
    return "[" + ", ".join(fmt.format(v) for v in vals) + "]"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reference-dir", default=os.path.join(here, "..", "..", "shared", "reference"))
    ap.add_argument("--out-dir", default=os.path.join(here, "..", "config", "airfoils"))
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    std_indicial = [("form", 0, ""), ("A1", 0.3, "OpenFAST/L-B default"), ("A2", 0.7, "OpenFAST/L-B default"),
                    ("b1", 0.14, "OpenFAST/L-B default"), ("b2", 0.53, "OpenFAST/L-B default"),
                    ("A5", 1.0, "pitch-rate moment lag, OpenFAST default"), ("b5", 5.0, "OpenFAST default")]

    # ---- NACA 0012
    rows0012, params = [], []
    for M in MACH_ROWS:
        r, p = naca0012_row(M)
        rows0012.append(r)
        params.append(p)
    write_csv(os.path.join(args.out_dir, "naca0012.csv"), "NACA 0012", [
        "ESTIMATE, not a measurement: static Leishman-Beddoes reconstruction from the parameters versus Mach",
        "of leishman_beddoes.md section 4 (laurapla/BLcode2.0, not confirmed against L-B 1989), linear in",
        "Mach between its columns and held outside 0.035..0.8; alpha0 = cm0 = 0 (symmetric section);",
        "Viterna-Corrigan extension beyond min(alpha1 + 10, 30) deg with a 2-D flat plate cd_max = 2.0;",
        "reversed flow per AirfoilPrep (lift x 0.7); wave drag by Korn (kappa 0.87) + Lock 20(M-Mcrit)^4."],
        rows0012)
    # The 0012 LB parameters are those of section 4 at the table's Mach rows (same interpolation).
    mach = N0012_MACH
    cols = {"cn_alpha_per_rad": [v * 180 / math.pi for v in N0012["cn_alpha_per_deg"]],
            "alpha0_deg": [0.0] * len(mach),
            "cn1": N0012["cn1"], "cn2": [-v for v in N0012["cn1"]],
            "Tp": N0012["Tp"], "Tf": N0012["Tf"], "Tv": N0012["Tv"], "Tvl": N0012["Tvl"],
            "eta": N0012["eta"], "K0": N0012["K0"], "K1": N0012["K1"], "K2": N0012["K2"]}
    comments = {"cn_alpha_per_rad": "section 4 C_Nalpha (given per deg)",
                "alpha0_deg": "0: symmetric section (section 4 offsets dropped)",
                "cn1": "section 4 C_N1", "cn2": "-C_N1 (symmetric section)",
                "Tp": "section 4, semichords", "Tf": "section 4, semichords", "Tv": "section 4, semichords",
                "Tvl": "section 4, semichords", "eta": "section 4 chord-force recovery",
                "K0": "section 4", "K1": "section 4", "K2": "section 4"}
    ind = [("form", "compressible", "")] + std_indicial[1:]
    write_lb_yaml(os.path.join(args.out_dir, "naca0012_lb.yaml"), "NACA 0012", "naca0012.csv",
                    ["Source: leishman_beddoes.md section 4 (laurapla/BLcode2.0 input_NACA0012.m; M = 0.3 column",
                     "matches L-B 1989 as recalled, not confirmed). Time constants in semichords."],
                    mach, cols, comments, ind)

    # ---- NACA 23012
    rows23, meta, fit = naca23012_rows(args.reference_dir)
    write_csv(os.path.join(args.out_dir, "naca23012.csv"), "NACA 23012", [
        "ESTIMATE, not a measurement: NeuralFoil 0.3.3 polar (Re 3e6, incompressible, -10..20 deg;",
        "../shared/reference/naca23012.csv) with Prandtl-Glauert on cl and cm (held above M = 0.75), stall",
        "angle falling with Mach as the NACA 0012 alpha1 of leishman_beddoes.md section 4 falls above M = 0.3,",
        "negative stall mirrored from the positive branch about alpha0 (no data below -10 deg), Korn + Lock",
        "wave drag, Viterna-Corrigan extension beyond the polar with cd_max = 2.0, AirfoilPrep reversed flow.",
        f"Fitted: cn slope {fit['slope']:.4f}/rad, alpha0 {fit['a0']:.3f} deg, cm0 {fit['cm0']:.4f}, "
        f"alpha1 (f = 0.7) {fit['a1_inc']:.2f} deg at M = 0."], rows23)
    cn1, cn2 = [], []
    for m, rows in zip(meta, rows23):
        f = kirchhoff_f_table(ALPHA_DEG, rows, m["cn_alpha_per_rad"], m["alpha0_deg"])
        c1, c2 = critical_cn(ALPHA_DEG, rows, f, m["alpha0_deg"])
        cn1.append(c1)
        cn2.append(c2)
    # The moment arm K(f) is Mach-invariant by construction (see naca23012_rows): fit it at M = 0.
    f_inc = kirchhoff_f_table(ALPHA_DEG, rows23[0], meta[0]["cn_alpha_per_rad"], meta[0]["alpha0_deg"])
    K = [fit_moment_arm(ALPHA_DEG, rows23[0], f_inc, fit["cm0"], fit["a0"], 20.0)] * len(MACH_ROWS)
    n0012_at = lambda key: [float(np.interp(M, N0012_MACH, N0012[key])) for M in MACH_ROWS]
    cols = {"cn_alpha_per_rad": [m["cn_alpha_per_rad"] for m in meta],
            "alpha0_deg": [m["alpha0_deg"] for m in meta],
            "cn1": cn1, "cn2": cn2,
            "Tp": n0012_at("Tp"), "Tf": n0012_at("Tf"), "Tv": n0012_at("Tv"), "Tvl": n0012_at("Tvl"),
            "eta": n0012_at("eta"), "K0": [k[0] for k in K], "K1": [k[1] for k in K], "K2": [k[2] for k in K]}
    comments = {"cn_alpha_per_rad": "fit of the polar's cn on -4..6 deg / beta (ESTIMATE)",
                "alpha0_deg": "fit of the polar (ESTIMATE)",
                "cn1": "cn where f = 0.7, positive side (OpenFAST default procedure; ESTIMATE)",
                "cn2": "cn where f = 0.7, negative side (mirrored branch; ESTIMATE)",
                "Tp": "NACA 0012 values (same 12 % thickness; ESTIMATE)", "Tf": "NACA 0012 values (ESTIMATE)",
                "Tv": "NACA 0012 values (ESTIMATE)", "Tvl": "NACA 0012 values (ESTIMATE)",
                "eta": "NACA 0012 values (ESTIMATE)",
                "K0": "least-squares moment-arm fit (ESTIMATE)", "K1": "least-squares fit (ESTIMATE)",
                "K2": "least-squares fit (ESTIMATE)"}
    write_lb_yaml(os.path.join(args.out_dir, "naca23012_lb.yaml"), "NACA 23012", "naca23012.csv",
                    ["ESTIMATE: no published Leishman-Beddoes set for the NACA 23012 exists in the sources consulted",
                     "(leishman_beddoes.md section 7). Derived from the estimated table by the OpenFAST default",
                     "procedure (section 3); time constants borrowed from the NACA 0012 of section 4."],
                    list(MACH_ROWS), cols, comments, ind)
    print("wrote", args.out_dir)


def write_lb_yaml(path, name, table, header_lines, mach, cols, comments, indicial):
    with open(path, "w") as fh:
        fh.write(f"# Leishman-Beddoes parameters of the {name}, written by tools/make_airfoil_table.py.\n")
        for line in header_lines:
            fh.write(f"# {line}\n")
        fh.write(f"airfoil: {name}\n")
        fh.write(f"table_file: {table}\n")
        fh.write("indicial:                # shed-wake indicial function; b1, b2, b5 per semichord\n")
        for k, v, c in indicial:
            fh.write(f"  {k}: {v}" + (f"   # {c}" if c else "") + "\n")
        fh.write("vortex:\n")
        fh.write("  strouhal_shedding: 0.19      # St_sh, OpenFAST default (section 3)\n")
        fh.write("  cp_travel_chord: 0.2         # x_cp bar, OpenFAST default (section 3)\n")
        fh.write("unsteady_cutout_deg: 45.0      # static table beyond this |alpha| (OpenFAST UACutout default)\n")
        fh.write("min_speed_m_s: 1.0             # unsteady terms use at least this speed (V -> 0 guard, not aerodynamics)\n")
        fh.write("by_mach:                       # linear in Mach, held outside the first/last value\n")
        fh.write(f"  mach: {yaml_list(mach)}\n")
        for k in cols:
            fh.write(f"  {k}: {yaml_list(cols[k])}   # {comments[k]}\n")


if __name__ == "__main__":
    main()
