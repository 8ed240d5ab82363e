#!/usr/bin/python3
"""Builds the aerofoil tables and Leishman-Beddoes parameter files in config/airfoils/.

The single regeneration path (REGEN_COMMAND below, run from the repository root; written into
every file it produces): rewrites config/airfoils/{naca0012,naca23012}.csv and
{naca0012,naca23012}_lb.yaml from
  - ../shared/reference/naca23012.csv (NeuralFoil 0.3.3 polar, Re 3e6, incompressible: an ESTIMATE),
  - the NACA 0012 Leishman-Beddoes parameters versus Mach of leishman_beddoes.md section 4
    (laurapla/BLcode2.0 input_NACA0012.m, M = 0.3 column as Leishman-Beddoes 1989; not confirmed),
  - the NACA 23012 centre-of-pressure constants K0, K1, K2 of naca23012_params.yaml
    (luizpancini/AeroBeams.jl "NACA23012A", fitted to Glasgow dynamic-stall data, M ~ 0.12),
and the documented modelling choices below, each marked [E] where it is an estimate. Every table
produced is an ESTIMATE, not a measurement.
Only numpy is needed; the outputs are committed, so nothing at build or test time runs Python.
"""
import argparse
import csv
import math
import os

import numpy as np

REGEN_COMMAND = "/usr/bin/python3 tools/make_airfoil_table.py --reference-dir ../shared/reference"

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


# The section-4 columns below M = 0.3 are not static-stall parameters: at M 0.035..0.25 their alpha1
# (15.0, 18.5, 18.7, 20.0, 18.5, 17.2 deg), S1, T_vl, C_Na, cd0, K1 and K2 equal, value for value, the
# alpha_ds0, S1, TvL, c_n_alpha, c_d0, K1, K2 columns of the NLR-7301 block ("not checked yet") of an
# extended (Sheng/Glasgow-type) B-L set, AllanKamimura/beddoes-leishman-model
# load_data/airfoil_parameters.jl (T_p and S2 are close). There alpha_ds0 is the DYNAMIC stall-onset
# angle; the static stall angle alpha_ss of the same columns is 1.4-5.0 deg lower. Built into a static table
# they gave cl_max 1.78 at 18.5 deg (M 0.1) and 1.89 at 19 deg (M 0.2), above the 1.50 of M 0.3 and
# above every NACA 0012 static measurement cited (McAlister et al., NASA TM 84245, c = 0.61 m:
# cl_max 1.39 near 16 deg). Only the M >= 0.3 columns (Leishman-Beddoes 1989) are used for the static
# section. Below M = 0.3 [E]: alpha1, S1, S2 (stall), cd0 and K0..K2 (moment) are held at their M = 0.3
# values and the lift slope follows Prandtl-Glauert from it, C_Na(M) = C_Na(0.3) beta(0.3)/beta(M).
# Why held: at a fixed chord the Reynolds number falls with M (Re ~ 1.4e7 M for McAlister's 0.61 m,
# 6.3e6 M for a 0.27 m blade), which lowers cl_max, while compressibility raises it as M falls; no
# static measurement available here (NASA TM 100019 and TM 4074 were not) fixes the net trend, and
# holding is the estimate that invents none. The dynamic parameters of those columns (T_p, T_f, T_v,
# T_vl, eta, C_N1) stay in the L-B parameter file as section 4 gives them.
STATIC_HELD_BELOW_M03 = ["alpha1_deg", "S1_deg", "S2_deg", "cd0", "K0", "K1", "K2"]
M_STATIC_REF = 0.3


def naca0012_static(name, mach):
    """A static NACA 0012 parameter at Mach `mach`: section 4 at M >= 0.3; below it, see above."""
    if mach >= M_STATIC_REF:
        return interp_param(name, mach)
    if name in STATIC_HELD_BELOW_M03:
        return interp_param(name, M_STATIC_REF)
    if name == "cn_alpha_per_deg":
        return interp_param(name, M_STATIC_REF) * beta(M_STATIC_REF) / beta(mach)
    return interp_param(name, mach)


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
    p = {k: naca0012_static(k, mach) for k in N0012}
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


# NACA 23012 centre-of-pressure constants (naca23012_params.yaml, beddoes_leishman_type_params_
# NACA23012A_low_mach: luizpancini/AeroBeams.jl src/Airfoil.jl "NACA23012A", fitted to University of
# Glasgow dynamic-stall data, Green & Giuni 2017, M ~ 0.12; confidence medium). Same law as L-B 1989,
# x_cp - 1/4 = K0 + K1 (1 - f) + K2 sin(pi f^kappa), in a modified B-L model (BLi) [E on the transfer]:
# (i) there f is a separation point of its own for the moment (alpha1 13.7 deg, S1 1.89, S2 4.70; the
# normal-force f has alpha1 14.4 deg), here the one f inverted from the lift; (ii) kappa is taken as
# 2 (L-B 1989; the value of that set was not seen); (iii) M ~ 0.12 values are held at every Mach, as
# the arm of the previous fit was. The previous table carried the polar's (NeuralFoil) moment, which
# has no break up to 20 deg (it rises to +0.02 at 17 deg): its least-squares arm was K0 0.0006,
# K1 +0.0087, K2 0.0117, the opposite sign of K1 to every helicopter section of leishman_beddoes.md
# section 8 (NACA 0012 -0.135, AMES-01 -0.08..-0.10, NLR-7301 -0.06..-0.12) and to this set (-0.17).
N23012_MOMENT = {"K0": -0.005, "K1": -0.17, "K2": 0.015}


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
    - wave drag: Korn + Lock; post stall: Viterna from the last polar point (20 deg), mirrored;
    - moment [E]: the L-B static law cm = cm0 + (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn (as for the
      NACA 0012) with the sourced K0, K1, K2 of N23012_MOMENT and f inverted from the polar's own
      lift, in place of the polar's cm, which has no moment break up to 20 deg (see N23012_MOMENT)."""
    a, cl, cd, cm = load_23012(ref_dir)
    sel = (a >= -4) & (a <= 6)
    ar = np.radians(a)

    def data(x, arr):
        return float(np.interp(x, a, arr))

    # Lift slope of the pressure normal force (least squares on -4..6 deg) and alpha0 where that normal
    # force is zero on the polar (c_d0 taken at alpha0: two passes). alpha0 is the polar's zero, not the
    # intercept of the fitted line: the inversion divides cn by C_Na (a - alpha0), and the 0.003 that the
    # polar's cn has at the intercept (-1.218 deg) made f drop to 0 at the node 0.03 deg from it.
    cd0 = data(0.0, cd)
    for _ in range(2):
        cn = cl * np.cos(ar) + (cd - cd0) * np.sin(ar)
        slope, _ = np.polyfit(ar[sel], cn[sel], 1)
        k = int(np.nonzero((a[:-1] >= -4) & (cn[:-1] < 0) & (cn[1:] >= 0))[0][0])
        a0 = float(a[k] - cn[k] * (a[k + 1] - a[k]) / (cn[k + 1] - cn[k]))      # deg
        cd0 = data(a0, cd)
    cm0 = float(np.interp(a0, a, cm))
    amax = a.max()

    def polar_inc(x):
        """Incompressible cl, cd at angle x (deg) from the polar or its mirror."""
        if x >= -8.0:
            return data(x, cl), data(x, cd)
        xm = 2 * a0 - x
        mir = (-data(xm, cl), data(xm, cd))
        if x <= -10.0:
            return mir
        w = smoothstep((x + 10.0) / 2.0)
        dat = (data(x, cl), data(x, cd))
        return tuple(w * d + (1 - w) * m for d, m in zip(dat, mir))

    def f_inc(x):
        """Kirchhoff separation point of the incompressible polar (as src/aero inverts a table row)."""
        c, d = polar_inc(x)
        lin = slope * math.radians(x - a0)
        if abs(lin) < 1e-9:
            return 1.0
        r = pressure_cn(x, c, d, cd0) / lin
        return 1.0 if r >= 1.0 else 0.0 if r <= 0.25 else (2 * math.sqrt(r) - 1) ** 2

    K0, K1, K2 = (N23012_MOMENT[k] for k in ("K0", "K1", "K2"))

    def near_inc(x):
        """Incompressible cl, cd, cm at angle x (deg): the polar's lift and drag, the L-B moment."""
        c, d = polar_inc(x)
        f = f_inc(x)
        arm = K0 + K1 * (1.0 - f) + K2 * math.sin(math.pi * f * f)
        return c, d, cm0 + arm * pressure_cn(x, c, d, cd0)

    # Incompressible alpha1 (f = 0.7 on the Kirchhoff inversion) of the positive branch.
    fine = np.arange(a0 + 2, amax, 0.01)
    f_inv = np.array([f_inc(x) for x in fine])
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
def row_cd0(alpha_deg, rows, a0_deg):
    """cd at alpha0, linear between the row's nodes (AirfoilTable::lookup, as src/aero takes c_d0)."""
    return float(np.interp(a0_deg, alpha_deg, [cd for _, cd, _ in rows]))


def pressure_cn(a_deg, cl, cd, cd0):
    """The normal force of the pressure field, c_n = c_l cos a + (c_d - c_d0) sin a: the friction drag
    c_d0 along the flow is no part of the Kirchhoff normal force (L-B 1989 adds it back in
    C_D = C_N sin a - C_C cos a + C_d0; the OpenFAST default procedure, leishman_beddoes.md section 3,
    subtracts it the same way). src/aero's LbModel inverts the same quantity."""
    ar = math.radians(a_deg)
    return cl * math.cos(ar) + (cd - cd0) * math.sin(ar)


def kirchhoff_f_table(alpha_deg, rows, cna_per_rad, a0_deg):
    """Separation point inverted from a static row exactly as src/aero does (for the fits here)."""
    f = []
    cd0 = row_cd0(alpha_deg, rows, a0_deg)
    for a, (cl, cd, _) in zip(alpha_deg, rows):
        cn = pressure_cn(a, cl, cd, cd0)
        da = math.radians(a - a0_deg)
        if abs(da) < 1e-9 or abs(a) > 90:
            f.append(1.0 if abs(da) < 1e-9 else 0.0)
            continue
        r = cn / (cna_per_rad * da)
        f.append(min(1.0, max(0.0, 2 * math.sqrt(max(r, 0.0)) - 1) ** 2) if r > 0.25 else 0.0)
    return np.array(f)


def critical_cn(alpha_deg, rows, f, a0_deg):
    """OpenFAST default (section 3): cn at alpha1/alpha2, the first angle beyond which f <= 0.7, with
    cn without c_d0 (section 3; the step compares it with C'_N, which has no friction part)."""
    cd0 = row_cd0(alpha_deg, rows, a0_deg)
    cn = np.array([pressure_cn(a, cl, cd, cd0) for a, (cl, cd, _) in zip(alpha_deg, rows)])
    # Start 1 deg away from alpha0, where the inversion is ill-conditioned (cn and alpha - alpha0 -> 0).
    pos = [i for i, a in enumerate(alpha_deg) if a0_deg + 1 < a < 40 and f[i] <= 0.7]
    neg = [i for i, a in enumerate(alpha_deg) if -40 < a < a0_deg - 1 and f[i] <= 0.7]
    return float(cn[pos[0]]), float(cn[neg[-1]])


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
        fh.write(f"# Regenerate (from the repository root; the only path that writes it): {REGEN_COMMAND}\n")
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
        "Mach between its columns and held above 0.8; alpha0 = cm0 = 0 (symmetric section).",
        "Below M = 0.3 [E]: the section-4 columns there are dynamic-stall parameters (their alpha1 is the",
        "alpha_ds0 of an extended B-L set, AllanKamimura/beddoes-leishman-model), so the static alpha1, S1,",
        "S2, cd0, K0..K2 are held at M = 0.3 and C_Na = C_Na(0.3) beta(0.3)/beta(M) (Prandtl-Glauert).",
        "cl_max (0..30 deg): " + ", ".join(
            f"M {M:g} {max(r[0] for a, r in zip(ALPHA_DEG, rows) if 0 <= a <= 30):.3f}"
            for M, rows in zip(MACH_ROWS, rows0012) if M <= 0.5) + ";",
        "measured (McAlister et al., NASA TM 84245, c = 0.61 m, M ~ 0.3): 1.39 near 16 deg (issue 13).",
        "Viterna-Corrigan extension beyond min(alpha1 + 10, 30) deg with a 2-D flat plate cd_max = 2.0;",
        "reversed flow per AirfoilPrep (lift x 0.7); wave drag by Korn (kappa 0.87) + Lock 20(M-Mcrit)^4."],
        rows0012)
    # The 0012 LB parameters: section 4 at its Mach points, except the static C_Na and K0..K2 below
    # M = 0.3, which are the table's own (naca0012_static), so that the inversion of the table gives f = 1
    # in attached flow and the step's moment law is the table's.
    mach = N0012_MACH
    static_at = lambda key: [naca0012_static(key, M) for M in mach]
    cols = {"cn_alpha_per_rad": [v * 180 / math.pi for v in static_at("cn_alpha_per_deg")],
            "alpha0_deg": [0.0] * len(mach),
            "cn1": N0012["cn1"], "cn2": [-v for v in N0012["cn1"]],
            "Tp": N0012["Tp"], "Tf": N0012["Tf"], "Tv": N0012["Tv"], "Tvl": N0012["Tvl"],
            "eta": N0012["eta"], "K0": static_at("K0"), "K1": static_at("K1"), "K2": static_at("K2")}
    comments = {"cn_alpha_per_rad": "section 4 C_Nalpha (given per deg); below M 0.3 Prandtl-Glauert from M 0.3 [E]",
                "alpha0_deg": "0: symmetric section (section 4 offsets dropped)",
                "cn1": "section 4 C_N1", "cn2": "-C_N1 (symmetric section)",
                "Tp": "section 4, semichords", "Tf": "section 4, semichords", "Tv": "section 4, semichords",
                "Tvl": "section 4, semichords", "eta": "section 4 chord-force recovery",
                "K0": "section 4; held at M 0.3 below it [E]", "K1": "section 4; held at M 0.3 below it [E]",
                "K2": "section 4; held at M 0.3 below it [E]"}
    ind = [("form", "compressible", "")] + std_indicial[1:]
    write_lb_yaml(os.path.join(args.out_dir, "naca0012_lb.yaml"), "NACA 0012", "naca0012.csv",
                    ["Source: leishman_beddoes.md section 4 (laurapla/BLcode2.0 input_NACA0012.m; M = 0.3 column",
                     "matches L-B 1989 as recalled, not confirmed). Time constants in semichords. Below M = 0.3",
                     "the static C_Nalpha and K0..K2 are the table's (held at M 0.3, see naca0012.csv) [E]."],
                    mach, cols, comments, ind)

    # ---- NACA 23012
    rows23, meta, fit = naca23012_rows(args.reference_dir)
    write_csv(os.path.join(args.out_dir, "naca23012.csv"), "NACA 23012", [
        "ESTIMATE, not a measurement: NeuralFoil 0.3.3 polar (Re 3e6, incompressible, -10..20 deg;",
        "../shared/reference/naca23012.csv) with Prandtl-Glauert on cl and cm (held above M = 0.75), stall",
        "angle falling with Mach as the NACA 0012 alpha1 of leishman_beddoes.md section 4 falls above M = 0.3,",
        "negative stall mirrored from the positive branch about alpha0 (no data below -10 deg), Korn + Lock",
        "wave drag, Viterna-Corrigan extension beyond the polar with cd_max = 2.0, AirfoilPrep reversed flow.",
        "Moment [E]: cm = cm0 + (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn (L-B 1989 static law, f inverted from",
        "the polar's lift) with K0 -0.005, K1 -0.17, K2 0.015 of luizpancini/AeroBeams.jl NACA23012A (fitted",
        "to Glasgow dynamic-stall data, M ~ 0.12; ../shared/reference/naca23012_params.yaml), in place of the",
        "polar's cm, which has no moment break up to 20 deg.",
        f"Fitted: cn slope {fit['slope']:.4f}/rad, alpha0 {fit['a0']:.3f} deg, cm0 {fit['cm0']:.4f}, "
        f"alpha1 (f = 0.7) {fit['a1_inc']:.2f} deg at M = 0."], rows23)
    cn1, cn2 = [], []
    for m, rows in zip(meta, rows23):
        f = kirchhoff_f_table(ALPHA_DEG, rows, m["cn_alpha_per_rad"], m["alpha0_deg"])
        c1, c2 = critical_cn(ALPHA_DEG, rows, f, m["alpha0_deg"])
        cn1.append(c1)
        cn2.append(c2)
    # The moment arm K(f) is the table's own law, the same at every Mach (see naca23012_rows).
    K = [[N23012_MOMENT[k] for k in ("K0", "K1", "K2")]] * len(MACH_ROWS)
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
                "K0": "AeroBeams.jl NACA23012A (Glasgow data, M ~ 0.12), the table's moment law (ESTIMATE)",
                "K1": "AeroBeams.jl NACA23012A, held at all Mach (ESTIMATE)",
                "K2": "AeroBeams.jl NACA23012A, kappa = 2 assumed (ESTIMATE)"}
    write_lb_yaml(os.path.join(args.out_dir, "naca23012_lb.yaml"), "NACA 23012", "naca23012.csv",
                    ["ESTIMATE: no published Leishman-Beddoes set for the NACA 23012 exists in the sources consulted",
                     "(leishman_beddoes.md section 7). Derived from the estimated table by the OpenFAST default",
                     "procedure (section 3); time constants borrowed from the NACA 0012 of section 4; K0..K2 from",
                     "AeroBeams.jl NACA23012A (naca23012_params.yaml), the moment law of the table."],
                    list(MACH_ROWS), cols, comments, ind)
    print("wrote", args.out_dir)


def write_lb_yaml(path, name, table, header_lines, mach, cols, comments, indicial):
    with open(path, "w") as fh:
        fh.write(f"# Leishman-Beddoes parameters of the {name}, written by tools/make_airfoil_table.py.\n")
        fh.write(f"# Regenerate (from the repository root; the only path that writes it): {REGEN_COMMAND}\n")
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
