#!/usr/bin/env python3
"""Generates docs/validation/paper.md: rotorsim's results beside the paper's (§3.2-3.6: Fig. 9, Table 1, Figs 10-17,
the time ratio), every number taken from the rotorsim CLI run by this script (issue 16, item 4).

Usage (from anywhere; needs numpy and matplotlib, e.g. /usr/bin/python3):
  tools/paper_report.py [--rotorsim BIN] [--config FILE] [--out-dir DIR] [--work-dir DIR] [--quick]

  --rotorsim BIN   the CLI (default build/release/bin/rotorsim of this checkout)
  --config FILE    the aircraft (default config/bo105.yaml)
  --out-dir DIR    where paper.md and its PNGs go (default docs/validation)
  --work-dir DIR   where the raw CLI outputs (JSON, CSV, stdout, stderr) are kept (default DIR/paper_raw is NOT used:
                   a temporary directory, removed at the end, unless given)
  --quick          a fast model (15 inflow states, modes 2,1,1) and fewer trim points: for the test, not for reading
  --reuse          with --work-dir: reuse the outputs of commands already run there with the same arguments

One function per section (section_*): each runs the commands it needs, keeps the raw outputs, returns its markdown.
A new section is one more function in SECTIONS. Progress goes to stderr.
"""
import argparse
import csv
import json
import math
import os
import re
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# The paper's control ranges (§3.2: "theta0^R = 19.6, theta1s^R = 15.5, theta1c^R = 10" deg), its Fig. 9 error scales.
PAPER_RANGE_DEG = {"theta0": 19.6, "theta1s": 15.5, "theta1c": 10.0}
TABLE1_SPEED_KT = 80.0
TABLE1_ALTITUDE_M = 914.0
FIG16_SCENARIO = "config/scenarios/fig16_lateral_doublet_response.yaml"
DEG = 180.0 / math.pi


def log(msg):
    print(f"paper_report: {msg}", file=sys.stderr, flush=True)


def g4(v):
    """Derivatives in the tables: 4 significant digits, C's %.4g (the test formats the JSON's values the same way)."""
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else "%.4g" % v


def f(v, fmt):
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, fmt)


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


class Context:
    """What every section shares: the CLI, the model switches, the directories, the measured times, the commands run."""

    def __init__(self, a):
        self.quick = a.quick
        self.rotorsim = Path(a.rotorsim).resolve()
        self.config = Path(a.config).resolve()
        self.out = Path(a.out_dir).resolve()
        self.work = Path(a.work_dir).resolve() if a.work_dir else Path(tempfile.mkdtemp(prefix="paper_report_"))
        self.keep_work = bool(a.work_dir)
        self.reuse = a.reuse
        self.out.mkdir(parents=True, exist_ok=True)
        self.work.mkdir(parents=True, exist_ok=True)
        # The report's model: the docs' reference configuration (33 states; the paper: "33 flow-states ... sufficient",
        # its Fig. 16-17 runs and our shipped scenarios use 33); --quick: the CLI tests' fast model.
        self.states = 15 if a.quick else 33
        self.modes = "2,1,1" if a.quick else None  # None: the config's (6 per DOF, the paper's)
        self.sweep = "0:0.36:0.18" if a.quick else "0:0.36:0.03"
        self.commands = []  # (what, command line, wall s, CPU s)
        self.cpu = {}  # CPU seconds (user + system) of each command by tag
        self.perf = {}
        self.data = {}  # numbers by section, written to WORK/paper_report.json
        self.loads = []  # the 1-minute load average at the end of each command

    def model_args(self):
        args = ["--states", str(self.states)]
        if self.modes:
            args += ["--modes", self.modes]
        return args

    def rel(self, p):
        """A path as the report shows it: WORK/... in the work directory, relative to the repository inside it."""
        p = Path(p).resolve()
        for root, shown in ((self.work, "WORK"), (REPO, None)):
            try:
                r = p.relative_to(root)
                return f"{shown}/{r}" if shown else str(r)
            except ValueError:
                pass
        return str(p)

    def run(self, tag, argv, expect=(0,)):
        """Runs `rotorsim argv...` in the repository; stdout to WORK/tag.out, stderr to WORK/tag.err; returns
        (stdout text, stderr text, wall seconds)."""
        cmd = [str(self.rotorsim)] + [str(x) for x in argv]
        shown = "rotorsim " + " ".join(shlex.quote(self.rel(x) if isinstance(x, Path) else str(x)) for x in argv)
        done = self.work / f"{tag}.done"
        if self.reuse and done.exists():  # --reuse: the kept outputs of an earlier run with the same command
            rec = json.loads(done.read_text())
            if rec["argv"] == [str(x) for x in argv]:
                log(f"{tag}: reused ({shown})")
                self.commands.append((tag, shown, rec["wall_s"], rec.get("cpu_s")))
                self.cpu[tag] = rec.get("cpu_s")
                if rec.get("load_1min") is not None:
                    self.loads.append(rec["load_1min"])
                return (self.work / f"{tag}.out").read_text(), (self.work / f"{tag}.err").read_text(), rec["wall_s"]
        done.unlink(missing_ok=True)
        log(f"{tag}: {shown}")
        t0 = time.monotonic()
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        with open(self.work / f"{tag}.out", "w") as so, open(self.work / f"{tag}.err", "w") as se:
            rc = subprocess.call(cmd, cwd=REPO, stdout=so, stderr=se)
        wall = time.monotonic() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)  # the commands run one at a time: the difference is this one's
        cpu = (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)
        self.cpu[tag] = cpu
        out = (self.work / f"{tag}.out").read_text()
        err = (self.work / f"{tag}.err").read_text()
        if rc not in expect:
            tail = "\n".join(err.strip().splitlines()[-8:])
            raise SystemExit(f"paper_report: {tag}: exit {rc} ({shown}):\n{tail}")
        load = os.getloadavg()[0]
        self.loads.append(load)
        done.write_text(json.dumps({"argv": [str(x) for x in argv], "wall_s": wall, "cpu_s": cpu, "load_1min": load}))
        log(f"{tag}: done in {wall:.1f} s ({cpu:.1f} s CPU)")
        self.commands.append((tag, shown, wall, cpu))
        return out, err, wall


# ---- data read from the repository ----------------------------------------------------------------------------

def read_table1():
    rows = []
    with open(REPO / "tests/data/table1_bo105.csv") as fh:
        lines = [l for l in fh if not l.startswith("#")]
    for r in csv.DictReader(lines):
        def num(k):
            return float(r[k]) if r[k].strip() else None
        rows.append({"name": r["name"], "unit": r["unit"], "AFDD": num("AFDD"), "DLR": num("DLR"), "NAE": num("NAE"),
                     "sim_nf": num("sim_nf"), "sim_wf": num("sim_wf"), "rel": num("rel_dev_pct")})
    return rows


def read_control_ranges(config):
    """Blade-angle span of each control over 0-100 % of travel (deg), from the config's `controls:` section."""
    import yaml
    c = yaml.safe_load(open(config))["controls"]
    span = lambda k: abs(c[k]["at_100_pct_deg"] - c[k]["at_0_pct_deg"])
    return {"theta0": span("collective"), "theta1s": span("longitudinal_cyclic"), "theta1c": span("lateral_cyclic"),
            "theta0tr": span("pedal")}


def read_csv_columns(path):
    with open(path) as fh:
        r = list(csv.DictReader(fh))
    return {k: [float(x[k]) for x in r] for k in r[0].keys()} if r else {}


def identification_sign_and_range(row):
    ids = [row[k] for k in ("AFDD", "DLR", "NAE") if row[k] is not None]
    pos = sum(1 for v in ids if v > 0)
    neg = len(ids) - pos
    majority = 1 if pos > neg else -1 if neg > pos else 0  # a tie (M_theta1c: DLR -, NAE +): either sign counts
    return majority, min(ids), max(ids)


# ---- sections ---------------------------------------------------------------------------------------------------

def section_header(ctx):
    mode = "`--quick` (a fast test model: NOT the report's numbers)" if ctx.quick else "full"
    lines = [
        "# rotorsim beside the paper (§3.2–3.6): Fig. 9, Table 1, Figs 10–17, computational time",
        "",
        "Generated by `tools/paper_report.py` (issue 16, item 4) from the rotorsim CLI's own outputs; do not edit by "
        "hand, regenerate:",
        "",
        "```",
        "/usr/bin/python3 tools/paper_report.py            # full (this file); --quick: a fast model, for the test",
        "```",
        "",
        f"Run: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, mode {mode}; configuration "
        f"`{ctx.rel(ctx.config)}`, {ctx.states} inflow states, modes {ctx.modes or 'the config’s (6 per DOF)'}, the "
        "config's other choices (20 elements, wake distortion on, the 1678-panel stand-in body). The paper is "
        "`../shared/reference/paper.md` (its figures' curves are not in our copy: only its text and Table 1), Table 1 "
        "is transcribed in `tests/data/table1_bo105.csv`.",
        "",
        "Each result is set beside what the paper states, with the difference and a discussion. [E] marks an "
        "estimate (a number of ours where the Bo105's or the paper's is not public).",
        "",
    ]
    return "\n".join(lines)


def section_data_gaps(ctx):
    rng = read_control_ranges(ctx.config)
    ctx.data["control_ranges_deg"] = rng
    return f"""## What we lack, and what stands in for it

The comparisons below are limited first by data the paper used and we do not have:

| the paper's input | what rotorsim uses instead | where it shows |
| --- | --- | --- |
| the Bo105 blade structure (Ref. 53) and the paper's modal content (Ref. 29) | an estimated Bo105-like blade [E] (`config/bo105.yaml` `blade:`, docs/validation/blade.md): flap 1.115, 2.86, 5.18, 8.14 /rev, lag 0.703 /rev, torsion 3.71 /rev | damping and cross-coupling derivatives, blade loads (Figs 10–15) |
| the fuselage force and moment look-up tables of Ref. 24 | Padfield's Helisim polynomials [H] with Padfield's large-angle shapes [E], in the free stream and, where the skewed wake column covers the body, the rotor's downwash (aircraft/fuselage_wake.hpp [E]; no rolling moment) | M_u, M_w (the paper: "influenced significantly by the ... fuselage pitching moment"), the hover download |
| the Bo105 fuselage geometry for the panel method | the ROBIN shape scaled to the Bo105 [E] (`meshes/bo105_fuselage.obj`, 1678 panels; the paper: 900) | every fuselage-interaction difference |
| NACA 23012 section tables | an estimated table and Leishman–Beddoes set [E] (`airfoils/naca23012_lb.yaml`, tools/make_airfoil_table.py) | power, θ0, the control derivatives |
| the wake-curvature (Zhao–Prasad) gains and time constants | K_Re schedule of J-GenHel's UH-60 [E], τ = 32/(15π V) [E] (`inflow:` in the config) | L_q, M_p, Fig. 17(b) without wake distortion |
| where the Bo105's control ranges (§3.2: θ0 19.6°, θ1s 15.5°, θ1c 10°) sit in the travel | the config's `controls:` spans [P], offsets centred on our trims [E]: collective {rng['theta0']:.1f}°, longitudinal {rng['theta1s']:.1f}°, lateral {rng['theta1c']:.1f}°, pedal {rng['theta0tr']:.1f}° | every control derivative per % and every % input |
| the Fig. 16 input and the flight-test curves of Figs 9, 10–17 | an estimated ±10 % lateral doublet [E] (`{FIG16_SCENARIO}`) | no amplitude or phase comparison with flight test is possible |

"""


def trim_sweep(ctx, fus):
    out, err, wall = ctx.run(f"trim_sweep_{fus}", ["trim", "--config", ctx.config, "--sweep-mu", ctx.sweep, "--fuselage", fus,
                                                   *ctx.model_args(), "--json"])
    d = json.loads(out)
    return d, wall


def section_fig9(ctx):
    sweeps = {}
    for fus in ("off", "direct", "neumann"):
        sweeps[fus], _ = trim_sweep(ctx, fus)
    weight = sweeps["off"]["weight_N"]
    pts = {fus: {round(p["mu"], 6): p for p in s["points"]} for fus, s in sweeps.items()}
    mus = sorted(set(pts["off"]) & set(pts["direct"]) & set(pts["neumann"]))
    hi, lo = max(mus), min(mus)

    def theta_range(fus):
        return abs(pts[fus][hi]["pitch_deg"] - pts[fus][lo]["pitch_deg"])

    # Differences with interaction - without, normalised as the paper's Fig. 9 errors: power by its value, the controls
    # by the paper's ranges, Theta by the model's own |Theta(0.36) - Theta(0)|.
    diffs = {}
    for fus in ("direct", "neumann"):
        rows = []
        for mu in mus:
            a, b = pts[fus][mu], pts["off"][mu]
            rows.append({"mu": mu, "kt": a["speed_kt"],
                         "power_pct": 100 * (a["power_kW"] - b["power_kW"]) / b["power_kW"],
                         "theta0_pct": 100 * (a["theta0_deg"] - b["theta0_deg"]) / PAPER_RANGE_DEG["theta0"],
                         "theta1s_pct": 100 * (a["theta1s_deg"] - b["theta1s_deg"]) / PAPER_RANGE_DEG["theta1s"],
                         "theta1c_pct": 100 * (a["theta1c_deg"] - b["theta1c_deg"]) / PAPER_RANGE_DEG["theta1c"],
                         "theta1c_deg": a["theta1c_deg"] - b["theta1c_deg"],
                         "pitch_pct": 100 * (a["pitch_deg"] - b["pitch_deg"]) / theta_range(fus)})
        diffs[fus] = rows

    # The power minimum (level flight): a parabola through the lowest point of the sweep and its neighbours.
    def power_minimum(fus):
        p = [(mu, pts[fus][mu]["power_kW"], pts[fus][mu]["speed_kt"]) for mu in mus]
        k = min(range(len(p)), key=lambda i: p[i][1])
        if k == 0 or k == len(p) - 1:
            return p[k][2], p[k][1]
        (x0, y0, v0), (x1, y1, v1), (x2, y2, v2) = p[k - 1], p[k], p[k + 1]
        den = (x0 - x1) * (x0 - x2) * (x1 - x2)
        A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
        C = y1 - A * x1 * x1 - B * x1
        xm = -B / (2 * A)
        return xm * v1 / x1, A * xm * xm + B * xm + C

    hover = pts["direct"][lo] if lo == 0 else None
    hov_off = pts["off"][lo] if lo == 0 else None
    d_hi = {fus: diffs[fus][-1] for fus in diffs}
    ctx.data["fig9"] = {"mus": mus, "diff_at_max_mu": d_hi, "weight_N": weight}

    plot = ctx.out / "paper_fig9_trim.png"
    plot_fig9(plot, mus, pts, diffs)

    # Tables.
    rows = []
    for mu in mus:
        o, dr, nm = pts["off"][mu], pts["direct"][mu], pts["neumann"][mu]
        rows.append([f(mu, ".2f"), f(o["speed_kt"], ".1f"),
                     f"{o['power_kW']:.1f} / {dr['power_kW']:.1f} / {nm['power_kW']:.1f}",
                     f"{o['theta0_deg']:.3f} / {dr['theta0_deg']:.3f} / {nm['theta0_deg']:.3f}",
                     f"{o['theta1s_deg']:.3f} / {dr['theta1s_deg']:.3f} / {nm['theta1s_deg']:.3f}",
                     f"{o['theta1c_deg']:.3f} / {dr['theta1c_deg']:.3f} / {nm['theta1c_deg']:.3f}",
                     f"{o['pitch_deg']:.3f} / {dr['pitch_deg']:.3f} / {nm['pitch_deg']:.3f}",
                     f"{o['roll_deg']:.3f} / {dr['roll_deg']:.3f} / {nm['roll_deg']:.3f}"])
    trim_table = md_table(["μ", "V kt", "power kW", "θ0 °", "θ1s °", "θ1c °", "Θ °", "Φ °"], rows)
    drows = []
    for i, mu in enumerate(mus):
        dd, dn = diffs["direct"][i], diffs["neumann"][i]
        drows.append([f(mu, ".2f"), f"{dd['power_pct']:+.2f} / {dn['power_pct']:+.2f}",
                      f"{dd['theta0_pct']:+.2f} / {dn['theta0_pct']:+.2f}", f"{dd['theta1s_pct']:+.2f} / {dn['theta1s_pct']:+.2f}",
                      f"{dd['theta1c_pct']:+.2f} / {dn['theta1c_pct']:+.2f}", f"{dd['pitch_pct']:+.2f} / {dn['pitch_pct']:+.2f}"])
    diff_table = md_table(["μ", "power % of P", "θ0 % of 19.6°", "θ1s % of 15.5°", "θ1c % of 10°", "Θ % of its range"], drows)

    pm = {fus: power_minimum(fus) for fus in ("off", "direct")}
    max_abs = lambda fus, k: max(abs(r[k]) for r in diffs[fus])
    t1s = [r["theta1s_pct"] for r in diffs["direct"]]
    t1c = [r["theta1c_pct"] for r in diffs["direct"]]
    text = f"""## Fig. 9: trim from hover to μ = {hi:.2f} (§3.2)

`rotorsim trim --sweep-mu {ctx.sweep}` three times: fuselage interaction `off`, `direct` (the paper's eq. 8) and
`neumann` (the full no-penetration solve), ISA sea level, the config's 2200 kg (weight {weight:.0f} N). Each point
warm-starts from the previous one (docs/trim_cli.md). Plot: `paper_fig9_trim.png`.

![Fig. 9 equivalent](paper_fig9_trim.png)

Our trim, off / direct / neumann:

{trim_table}
The fuselage interaction, (with − without), normalised as the paper normalises its Fig. 9 errors (power by its value,
the controls by the paper's ranges θ0 19.6°, θ1s 15.5°, θ1c 10°, Θ by the model's own |Θ({hi:.2f}) − Θ(0)|),
direct / neumann:

{diff_table}
| the paper states (§3.2) | ours | difference, discussion |
| --- | --- | --- |
| power: "no noticeable difference" with and without the fuselage | largest change {max_abs('direct', 'power_pct'):.2f} % (direct), {max_abs('neumann', 'power_pct'):.2f} % (neumann) | agrees: a few % at most, largest at the highest speed |
| θ0: no noticeable difference | largest {max_abs('direct', 'theta0_pct'):.2f} % of 19.6° (direct), {max_abs('neumann', 'theta0_pct'):.2f} % (neumann) | agrees |
| θ1s: "affects only slightly ... tends to increase with flight speed" | {t1s[0]:+.2f} % at μ = {mus[0]:.2f} to {t1s[-1]:+.2f} % of 15.5° at μ = {hi:.2f} (direct); {d_hi['neumann']['theta1s_pct']:+.2f} % (neumann) | slight, as stated; the growth with speed is visible in the table above |
| θ1c: "influenced considerably ... at high speed"; at μ ≈ 0.36 an increase "of the order of 5 % of the total control range" (≈ 0.5°) | {d_hi['direct']['theta1c_pct']:+.2f} % ({d_hi['direct']['theta1c_deg']:+.3f}°, direct), {d_hi['neumann']['theta1c_pct']:+.2f} % ({d_hi['neumann']['theta1c_deg']:+.3f}°, neumann) at μ = {hi:.2f} | the sign (an increase) and the growth with speed ({t1c[0]:+.2f} % at μ = {mus[0]:.2f}) agree; the size is {d_hi['direct']['theta1c_pct'] / 5.0:.2f} (direct) and {d_hi['neumann']['theta1c_pct'] / 5.0:.2f} (neumann) of the paper's 5 %: NOT MET. Our body is the ROBIN-shaped stand-in, not the Bo105's fuselage; the fore-aft gradient of w̄ at the disc sets θ1c. neumann's \\|w̄\\| is 20–35 % larger ahead of the hub (docs/validation/panel.md), yet moves θ1c by {d_hi['neumann']['theta1c_deg'] - d_hi['direct']['theta1c_deg']:+.3f}° against direct |
| Θ: "the aerodynamic influence of the fuselage on the pitch attitude ... is negligible" | largest {max_abs('direct', 'pitch_pct'):.2f} % of the Θ range (direct), {max_abs('neumann', 'pitch_pct'):.2f} % (neumann) | agrees |
| hover: the wake's download on the fuselage ≈ 8 % of the weight | {"fuselage Z force in hover %.1f N = %.2f %% W; the total thrust in hover is %.4f W (off: %.4f W)" % (hover['fuselage_Z_N'], 100 * hover['fuselage_Z_N'] / weight, hover['thrust_N'] / weight, hov_off['thrust_N'] / weight) if hover else "(no hover point in this sweep)"} | {"%.2f of the paper's figure. Ours is the fuselage's large-angle Z table [E] in the downwash k λ_m ΩR of the vortex cylinder at each of eight plan-area stations of the stand-in body (k ≈ 1.25 at their depth; aircraft/fuselage_wake.hpp [E]). The paper gives no method for its estimate. The download turns the hover collective and power up and pitches the nose up (the table's moment), and it fades as the column skews off the body (none at 80 kt, so Table 1 does not see it)" % (100 * hover['fuselage_Z_N'] / weight / 8.0) if hover else ""} |
| power and θ0 against flight test: −3 % near hover, within ±15 % (power) and −3 % to −10 % (θ0, at μ ≈ 0.24); θ1s within ±7 %; θ1c within ±3 % for μ ≥ 0.1; Θ within ±20 % | our power minimum at {pm['off'][0]:.1f} kt ({pm['off'][1]:.0f} kW) without, {pm['direct'][0]:.1f} kt ({pm['direct'][1]:.0f} kW) with the interaction (a parabola through the lowest sweep points) | cannot be compared: the flight-test points of Fig. 9 (Ref. 55) are not in our copy of the paper |

"""
    return text


def plot_fig9(png, mus, pts, diffs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("power_kW", "main-rotor power, kW"), ("theta0_deg", "θ0 (0.75 R), deg"), ("theta1s_deg", "θ1s, deg"),
              ("theta1c_deg", "θ1c, deg"), ("pitch_deg", "pitch Θ, deg")]
    fig, axes = plt.subplots(3, 2, figsize=(8, 8), sharex=True)
    axes = axes.ravel()
    styles = {"off": ("k--", "fuselage off"), "direct": ("b-", "direct (eq. 8)"), "neumann": ("r-.", "neumann")}
    for fus, (st, label) in styles.items():
        for ax, (k, yl) in zip(axes, panels):
            ax.plot(mus, [pts[fus][m][k] for m in mus], st, marker="o", ms=2.5, lw=1, label=label)
            ax.set_ylabel(yl, fontsize=8)
    for fus in ("direct", "neumann"):
        axes[5].plot(mus, [r["theta1c_pct"] for r in diffs[fus]], styles[fus][0], marker="o", ms=2.5, lw=1, label=styles[fus][1])
    axes[5].axhline(5.0, color="g", lw=0.8, ls=":", label="paper: ≈ 5 % at μ ≈ 0.36")
    axes[5].set_ylabel("Δθ1c (with − without), % of 10°", fontsize=8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=7)
    axes[5].legend(fontsize=7)
    for ax in axes[4:]:
        ax.set_xlabel("μ = V / (ΩR)", fontsize=8)
    fig.suptitle("rotorsim trim (cf. the paper's Fig. 9)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=80)
    plt.close(fig)
    log(f"wrote {png}")


TABLE1_NAMES = ["Xu", "Yv", "Zw", "Mu", "Mw", "Lv", "Lw", "Mq", "Lp", "Mp", "Lq", "Nr", "Lr", "Np",
                "Z_theta0", "M_theta1s", "L_theta1c", "M_theta1c", "L_theta1s"]
# The issue's fuselage-interaction bands (Table 1's Rel. dev. column): (names, test on |rel| in %, text).
BANDS = [(["Mu"], "growth", "M_u grows by a factor ≥ 2"),
         (["Lq", "Lr", "Mw", "Lw", "Lv"], (5.0, 20.0), "\\|L_q\\|, \\|L_r\\|, \\|M_w\\|, \\|L_w\\|, \\|L_v\\| change by 5–20 %"),
         (["Mq", "Lp", "Nr", "Z_theta0", "M_theta1s", "L_theta1c", "M_theta1c", "L_theta1s"], (0.0, 3.0),
          "M_q, L_p, N_r and the control derivatives change by under 3 %")]
# Which pilot control each Table 1 control derivative is per % of, for the rescaling to the paper's ranges.
CONTROL_OF = {"Z_theta0": "theta0", "M_theta1s": "theta1s", "L_theta1s": "theta1s", "L_theta1c": "theta1c",
              "M_theta1c": "theta1c"}


def derivs_run(ctx, tag, fus, extra=(), table1=True):
    argv = ["derivs", "--config", ctx.config, "--speed-kt", f"{TABLE1_SPEED_KT:g}", "--altitude-m", f"{TABLE1_ALTITUDE_M:g}",
            "--fuselage", fus, *ctx.model_args(), "--json", *extra]
    if table1:
        argv.append("--table1")
    out, err, wall = ctx.run(tag, argv)
    (ctx.work / f"{tag}.json").write_text(out)
    d = json.loads(out)
    m = re.search(r"model built in ([0-9.]+) s", err)
    d["_build_s"] = float(m.group(1)) if m else None
    d["_wall_s"] = wall
    return d


def counts(values, t1):
    sign = inside = 0
    for row in t1:
        maj, lo, hi = identification_sign_and_range(row)
        v = values[row["name"]]
        sign += (maj == 0 or (v > 0) == (maj > 0))
        inside += (lo <= v <= hi)
    return sign, inside


def section_table1(ctx):
    t1 = read_table1()
    assert [r["name"] for r in t1] == TABLE1_NAMES, "tests/data/table1_bo105.csv: unexpected rows"
    direct = derivs_run(ctx, "derivs_direct", "direct")
    neumann = derivs_run(ctx, "derivs_neumann", "neumann", table1=not ctx.quick)
    off = direct["table1_other"]
    D = {"off": off["derivatives"], "direct": direct["derivatives"], "neumann": neumann["derivatives"]}
    determinism = None
    if "table1_other" in neumann:  # the same fuselage-off set computed twice: it must agree bit for bit
        o2 = neumann["table1_other"]["derivatives"]
        determinism = max(abs(o2[k] - off["derivatives"][k]) for k in off["derivatives"])
    half = {}
    if not ctx.quick:  # the issue: insensitive to halving the perturbation sizes (within 2 %), per fuselage setting
        base = {"off": off, "direct": direct, "neumann": neumann}
        for fus in ("off", "direct", "neumann"):
            h = derivs_run(ctx, f"derivs_{fus}_half_steps", fus, extra=["--step-scale", "0.5", "--threads", "2"], table1=False)
            if fus == "direct":
                ctx.perf["derivs_half_threads2_wall_s"] = h["_wall_s"]
                ctx.perf["derivs_half_threads2_set_s"] = h["trim"]["seconds"] + h["seconds"]
            b = base[fus]["derivatives"]
            rels = {k: 100 * abs(h["derivatives"][k] - b[k]) / abs(b[k]) for k in TABLE1_NAMES}
            half[fus] = {"rels": rels, "values": {k: h["derivatives"][k] for k in TABLE1_NAMES}}
    ctx.perf["derivs_direct"] = direct
    ctx.perf["derivs_neumann"] = neumann

    rng = read_control_ranges(ctx.config)
    rows, paper_rows = [], []
    for r in t1:
        n = r["name"]
        maj, lo, hi = identification_sign_and_range(r)
        o, dr, nm = D["off"][n], D["direct"][n], D["neumann"][n]
        mark = lambda v: ("ok" if (maj == 0 or (v > 0) == (maj > 0)) else "**NO**") + (" in" if lo <= v <= hi else "")
        rows.append([n, r["unit"], g4(o), g4(dr), f"{100 * (dr - o) / o:+.1f}", g4(nm), f"{100 * (nm - o) / o:+.1f}",
                     g4(r["sim_nf"]), g4(r["sim_wf"]), f"{r['rel']:+.1f}", g4(r["AFDD"]), g4(r["DLR"]), g4(r["NAE"]),
                     f"{mark(o)} / {mark(dr)} / {mark(nm)}"])
    table = md_table(["deriv", "unit", "ours off", "ours direct", "rel %", "ours neumann", "rel %", "paper nf", "paper wf",
                      "paper rel %", "AFDD", "DLR", "NAE", "sign, range: off / direct / neumann"], rows)
    c = {k: counts(D[k], t1) for k in D}
    paper_c = {k: counts({r["name"]: r[k] for r in t1}, t1) for k in ("sim_nf", "sim_wf")}
    ctx.data["table1"] = {"counts": c, "paper_counts": paper_c, "derivatives": {k: {n: D[k][n] for n in TABLE1_NAMES} for k in D}}

    # Bands of the issue, per method.
    band_rows = []
    for names, test, text in BANDS:
        for fus in ("direct", "neumann"):
            cells = []
            ok_all = True
            for n in names:
                o, w = D["off"][n], D[fus][n]
                if test == "growth":
                    ratio = w / o if o != 0 else float("inf")
                    ok = ratio >= 2.0
                    cells.append(f"{n} ×{ratio:.2f}")
                else:
                    rel = 100 * abs(abs(w) - abs(o)) / abs(o)
                    ok = test[0] <= rel <= test[1] if test[0] > 0 else rel < test[1]
                    cells.append(f"{n} {rel:.2f} %")
                ok_all &= ok
            paper_cells = []
            for n in names:
                pr = next(r for r in t1 if r["name"] == n)
                paper_cells.append(f"{n} ×{pr['sim_wf'] / pr['sim_nf']:.2f}" if test == "growth" else f"{n} {abs(pr['rel']):.2f} %")
            band_rows.append([text, fus, ", ".join(cells), "met" if ok_all else "**NOT MET**", ", ".join(paper_cells)])
    bands = md_table(["issue's band", "method", "ours (with vs without)", "", "the paper's Table 1"], band_rows)

    # The control derivatives rescaled from our % (the config's spans) to the paper's control ranges [E].
    crow = []
    for n, k in CONTROL_OF.items():
        pr = next(r for r in t1 if r["name"] == n)
        s = PAPER_RANGE_DEG[k] / rng[k]
        ids = [g4(pr[x]) for x in ("AFDD", "DLR", "NAE")]
        crow.append([n, g4(D["direct"][n]), f"{PAPER_RANGE_DEG[k]:g}/{rng[k]:g}", g4(D["direct"][n] * s), g4(pr["sim_wf"]), " / ".join(ids)])
    ctable = md_table(["deriv", "ours direct (per % of our span)", "scale (paper range / our span, deg)", "rescaled [E]",
                       "paper wf", "AFDD / DLR / NAE"], crow)

    # Modes.
    mrows = []
    for fus, d in (("direct", direct), ("neumann", neumann), ("off", off)):
        for m in d["eigenvalues"]:
            ev = f"{m['re']:.4f}" + (f" ± {abs(m['im']):.4f}i" if m["oscillatory"] else "")
            th = f"half {m['time_to_half_s']:.2f}" if m["time_to_half_s"] else (f"double {m['time_to_double_s']:.2f}" if m["time_to_double_s"] else "-")
            mrows.append([fus, m["name"], ev, f(m["natural_frequency_rad_s"], ".3f"), f(m["damping_ratio"], ".3f"),
                          f(m["period_s"], ".2f") if m["period_s"] else "-", th])
    modes = md_table(["fuselage", "mode", "eigenvalue 1/s", "ωn rad/s", "ζ", "period s", "time to half / double s"], mrows)

    det = ("the fuselage-off set computed twice (with the direct and the neumann run's `--table1`) agrees to "
           f"{determinism:.1e} (bit-identical is 0)" if determinism is not None else "(the off set is computed once in --quick)")
    def half_line(fus):
        rels = half[fus]["rels"]
        worst = max(rels, key=rels.get)
        others = {k: v for k, v in rels.items() if k != worst}
        w2 = max(others, key=others.get)
        ok = rels[worst] <= 2.0
        txt = (f"{fus}: the largest change {rels[worst]:.2f} % ({worst}: {g4(D[fus][worst])} → {g4(half[fus]['values'][worst])})"
               + ("" if ok else f", the next {others[w2]:.2f} % ({w2})") + f": {'met' if ok else '**NOT MET**'}")
        return txt

    halftext = ("halving every perturbation step (`--step-scale 0.5`; the issue: every derivative within 2 %), "
                + "; ".join(half_line(fus) for fus in ("off", "direct", "neumann"))
                + (f". The step-dependent derivatives are small differences of large terms (M_u: {g4(D['direct']['Mu'])} direct, "
                   f"{g4(D['off']['Mu'])} off, rad/(m s)); the dependence says the loads are not smooth in u within ±1 m/s of the trim"
                   + ("; the fuselage-off set is smooth (the tailplane's on/off wake test is in it too), so the cause is in the "
                      "interaction: the disc operator's wake-skew table (5° steps, interpolated linearly) is the first candidate, "
                      "not traced here; which step gives the right M_u is open, so its sign with the interaction is not established"
                      if max(half['off']['rels'].values()) <= 2.0 else "")
                   if any(max(half[x]['rels'].values()) > 2.0 for x in half) else "")
                if half else "the step-halving check is skipped in --quick")
    mu_d = lambda fus: D[fus]["Mu"]
    sign_wrong = {fus: [n for n in TABLE1_NAMES if not (identification_sign_and_range(next(r for r in t1 if r["name"] == n))[0] == 0
                   or (D[fus][n] > 0) == (identification_sign_and_range(next(r for r in t1 if r["name"] == n))[0] > 0))]
                  for fus in D}
    paper_wrong = [r["name"] for r in t1 if not (identification_sign_and_range(r)[0] == 0 or (r["sim_wf"] > 0) == (identification_sign_and_range(r)[0] > 0))]
    build = (direct["_build_s"], neumann["_build_s"])

    def where(n, fus="direct"):
        row = next(r for r in t1 if r["name"] == n)
        maj, lo, hi = identification_sign_and_range(row)
        v = D[fus][n]
        sgn = "" if (maj == 0 or (v > 0) == (maj > 0)) else "**wrong sign**, "
        return f"{n} {sgn}" + (f"inside the identified {g4(lo)} to {g4(hi)}" if lo <= v <= hi else f"outside the identified {g4(lo)} to {g4(hi)}")

    nd = {n: 100 * abs(D['neumann'][n] - D['direct'][n]) / abs(D['off'][n]) for n in TABLE1_NAMES}  # of the off value
    nd_max = max(nd.items(), key=lambda kv: kv[1])
    it = {n: 100 * abs(D['direct'][n] - D['off'][n]) / abs(D['off'][n]) for n in TABLE1_NAMES}
    int_max = max(it.items(), key=lambda kv: kv[1])

    half_mu_row = (f"| M_u with halved steps (off: {g4(half['off']['values']['Mu'])}) | {g4(half['direct']['values']['Mu'])} | "
                   f"{g4(half['neumann']['values']['Mu'])} |\n" if half else "")

    mu_note = ""
    if half and (D["neumann"]["Mu"] > 0) != (half["neumann"]["values"]["Mu"] > 0):
        mu_note = ("The count of right signs does not decide it: neumann's M_u sign changes with the perturbation step "
                   f"({g4(D['neumann']['Mu'])} at the default steps, {g4(half['neumann']['values']['Mu'])} at half of them). ")

    mu_ratio_note = (": the issue's ratio test (×2) is not meaningful here, our M_u without the interaction having the other "
                     "sign" if D["off"]["Mu"] < 0 else "")

    def dmu(fus):
        return f"{D[fus]['Mu'] - D['off']['Mu']:+.4f}"

    dmu_half = (f" (with halved steps {half['direct']['values']['Mu'] - half['off']['values']['Mu']:+.4f} and "
                f"{half['neumann']['values']['Mu'] - half['off']['values']['Mu']:+.4f})" if half else "")

    def ratio_id(n, scale=1.0):
        row = next(r for r in t1 if r["name"] == n)
        ids = [row[k] for k in ("AFDD", "DLR", "NAE") if row[k] is not None]
        return D["direct"][n] * scale / (sum(ids) / len(ids))

    def rel(n, fus="direct"):
        return f"{n} {100 * (D[fus][n] - D['off'][n]) / D['off'][n]:+.2f} %"
    text = f"""## Table 1: stability and control derivatives at 80 kt, 914 m (§3.3)

`rotorsim derivs --speed-kt 80 --altitude-m 914 --table1 --json` with `--fuselage direct` (its `--table1` adds the
fuselage-off set) and `--fuselage neumann`: trim, ± perturbations of u, v, w, p, q, r and the four controls, each
marched to 1P periodicity, central differences (docs/derivs_cli.md). Force derivatives per mass, M per I_yy, L and N
primed (the I_xz coupling solved), control derivatives per % of travel in Table 1's senses. μ = {direct['condition']['mu']:.4f},
ρ = {direct['condition']['density_kg_m3']:.4f} kg/m³. rel % = (with − without) / without. "sign": the sign of the
majority of AFDD, DLR, NAE (a tie, M_θ1c, accepts either); "in": inside the range they span.

{table}
| count (of 19) | ours off | ours direct | ours neumann | paper nf | paper wf | the issue's goal |
| --- | --- | --- | --- | --- | --- | --- |
| sign of the identification majority | {c['off'][0]} | {c['direct'][0]} | {c['neumann'][0]} | {paper_c['sim_nf'][0]} | {paper_c['sim_wf'][0]} | 19 |
| inside the AFDD–DLR–NAE range | {c['off'][1]} | {c['direct'][1]} | {c['neumann'][1]} | {paper_c['sim_nf'][1]} | {paper_c['sim_wf'][1]} | ≥ 12 |

(The paper's counts here are computed from its transcribed values with the same rule; the issue quotes 8 and 7.) Wrong
signs: off {', '.join(sign_wrong['off']) or 'none'}; direct {', '.join(sign_wrong['direct']) or 'none'}; neumann
{', '.join(sign_wrong['neumann']) or 'none'}; the paper's wf {', '.join(paper_wrong) or 'none'}. The issue's goal (≥ 12 of 19
inside the range, every sign right) is **{'met' if min(c['direct'][1], c['neumann'][1]) >= 12 and not sign_wrong['direct'] else 'NOT MET'}**.

Checks of the numbers themselves: {halftext}; {det}.

### The fuselage-interaction trends (Table 1's Rel. dev. column)

{bands}
### Discussion

- **Force and heave damping** (X_u, Y_v, Z_w): ours (direct) {g4(D['direct']['Xu'])}, {g4(D['direct']['Yv'])}, {g4(D['direct']['Zw'])}
  against the paper's {g4(t1[0]['sim_wf'])}, {g4(t1[1]['sim_wf'])}, {g4(t1[2]['sim_wf'])}: {where('Xu')}, {where('Yv')}, {where('Zw')}. Like
  the paper's they are less damped than identified. Z_w, the rotor's heave damping, rests on the section lift slope
  and the inflow model; X_u and Y_v on the fuselage drag and side-force polynomials [H], where the paper blames its
  Ref. 24 tables too. The interaction changes them by {rel('Xu')}, {rel('Yv')}, {rel('Zw')} (the paper: 1–3 %).
- **M_u, M_w** (speed and incidence stability): M_u {g4(mu_d('off'))} (off), {g4(mu_d('direct'))} (direct), {g4(mu_d('neumann'))}
  (neumann) against the paper's 0.0023 → 0.0072 and DLR 0.029, NAE 0.0078; M_w {g4(D['direct']['Mw'])}, {where('Mw')}, against
  the paper's 0.134–0.149. The paper attributes both to the fuselage pitching moment of its Ref. 24 tables, which we do
  not have (the Helisim polynomial stands in); M_u is a small difference of the rotor's and the fuselage's speed
  derivatives, so its sign and size are the most fragile of Table 1. In absolute terms the interaction moves it by
  {dmu('direct')} (direct) and {dmu('neumann')} (neumann) rad/(m s){dmu_half}, against the paper's +0.0049{mu_ratio_note}.
- **L_v, L_w**: {where('Lv')}, {where('Lw')}; the paper notes them unaffected by the fuselage tables (no fuselage rolling
  moment, as ours). The interaction: {rel('Lv')}, {rel('Lw')} (the paper +8.3 %, +13.3 %).
- **Damping M_q, L_p, N_r**: {g4(D['direct']['Mq'])}, {g4(D['direct']['Lp'])}, {g4(D['direct']['Nr'])}: {where('Mq')}, {where('Lp')},
  {where('Nr')}; the paper's −4.29, −6.09, −0.94. The roll damping is set by the blade's flap stiffness and Lock number:
  the estimated blade structure [E] is the first suspect (the paper used Ref. 53's). The interaction changes them by
  {rel('Mq')}, {rel('Lp')}, {rel('Nr')} (the paper: ≈ 0.5 %, "negligible").
- **Cross-coupling M_p, L_q**: {g4(D['direct']['Mp'])}, {g4(D['direct']['Lq'])}: {where('Mp')}, {where('Lq')}. The paper's L_q changes by
  −9.3 % with the fuselage (the fore-aft upwash gradient over the disc in pitch); ours by {rel('Lq')} (direct) and
  {rel('Lq', 'neumann')} (neumann). The wake-curvature gains [E] enter both.
- **N_r, L_r, N_p**: L_r {g4(D['direct']['Lr'])}, {where('Lr')}. Until 2026-12-17 its sign was wrong (−3.96 /s): the
  blades were counted twice, the config's mass already holding them and the rotor's loads holding their D'Alembert
  load in the turn (docs/derivs_cli.md). `AircraftOptions::subtract_blade_rigid_share` takes their rigid share out;
  it is on by default since the hover whirl it showed was traced to the frame's one-frame lag on the body
  accelerations, now extrapolated (docs/aircraft.md, "The body accelerations the rotor sees"). Through I_xz L_r
  enters the primed N_r and N_p ({g4(D['direct']['Np'])}, {where('Np')}).
- **Control derivatives**: ours are per % of the config's spans, set to the paper's ranges (§3.2) since
  2026-12-17 (the spans [P], their offsets [E]); where a span differs the table rescales to the paper's ranges (the
  paper's Table 1 is per % of full travel):

{ctable}
  The rescaling removes a factor {PAPER_RANGE_DEG['theta1s'] / rng['theta1s']:.2f} (θ1s), {PAPER_RANGE_DEG['theta1c'] / rng['theta1c']:.2f} (θ1c),
  {PAPER_RANGE_DEG['theta0'] / rng['theta0']:.2f} (θ0). Against the mean of the identified values, the rescaled on-axis derivatives are
  ×{ratio_id('M_theta1s', PAPER_RANGE_DEG['theta1s'] / rng['theta1s']):.2f} (M_θ1s) and ×{ratio_id('L_theta1c', PAPER_RANGE_DEG['theta1c'] / rng['theta1c']):.2f} (L_θ1c), the damping
  ×{ratio_id('Mq'):.2f} (M_q) and ×{ratio_id('Lp'):.2f} (L_p): the moments per unit of cyclic and per unit of rate are too large together,
  as a flap stiffness or Lock number above the Bo105's would make them (the blade is an estimate [E]). L_θ1s has
  the paper model's sign (negative, as NAE) against AFDD's and DLR's positive one; the paper attributes the scatter of
  the off-axis control derivatives to the identification's time delays.
- **Modes** (A8, the 8-state linear model):

{modes}
### Which fuselage method should be the default?

The panel validation (docs/validation/panel.md) shows that the paper's eq. 8 (`direct`, σ from the onset, no solve)
gives 2/3 of the exact perturbation on a sphere and 54 % of it in cross flow on a 4:1 spheroid, while `neumann` (the
no-penetration solve) is within 2–3.3 % of exact; on the ROBIN case neumann's \\|w̄\\| is 20–35 % larger ahead of the
hub. What the choice does here:

| | direct | neumann |
| --- | --- | --- |
| Table 1 signs right / inside the identification range | {c['direct'][0]}/19, {c['direct'][1]}/19 | {c['neumann'][0]}/19, {c['neumann'][1]}/19 |
| M_u (off: {g4(mu_d('off'))}; the paper ×3.1 with interaction) | {g4(mu_d('direct'))} | {g4(mu_d('neumann'))} |
{half_mu_row}| L_q, L_v, L_w change with interaction (the paper −9.3, +8.3, +13.3 %) | {rel('Lq')}, {rel('Lv')}, {rel('Lw')} | {rel('Lq', 'neumann')}, {rel('Lv', 'neumann')}, {rel('Lw', 'neumann')} |
| Δθ1c at μ = {hi_mu(ctx):.2f} (the paper ≈ +5 % of 10°) | {ctx.data['fig9']['diff_at_max_mu']['direct']['theta1c_pct']:+.2f} % | {ctx.data['fig9']['diff_at_max_mu']['neumann']['theta1c_pct']:+.2f} % |
| model build (the dense solve of neumann; the per-frame cost is the same: the disc operator is precomputed either way) | {f(build[0], '.2f')} s | {f(build[1], '.2f')} s |

The largest difference neumann − direct over the 19 derivatives is {nd_max[1]:.2f} % of the fuselage-off value
({nd_max[0]}), against an interaction effect (direct − off) of up to {int_max[1]:.1f} % ({int_max[0]}).

**Argument.** The default should be `neumann`: it is the method whose flow is right against closed forms, it costs
only start-up time, and {'on this body it changes the flight-dynamics results little against direct (at most %.2f %%, the table above), so nothing that agrees with the paper is lost by it' % nd_max[1] if nd_max[1] < 5 else 'it changes the results against direct by up to %.1f %% of the fuselage-off value (%s); the rows above show where that moves towards the paper and where not' % (nd_max[1], nd_max[0])}. `direct` stays selectable (`--fuselage direct`,
`fuselage_mesh.method`) to reproduce the paper's own formulation, and Table 1 above is reported with both. Neither
method brings the interaction effects up to the paper's size: that gap lies in the body (the ROBIN-shaped stand-in for
the Bo105's fuselage), not in the panel method. {mu_note}The config's default (today
`direct`) is the configuration owner's decision; it is not changed here.

"""
    if not ctx.quick:
        text += section_table1_oscillation(ctx, t1, D["off"])
    return text


def section_table1_oscillation(ctx, t1, quasi_static):
    """Table 1's derivatives by forced oscillation at the identification's frequencies (fuselage off)."""
    names = ["Lp", "Mq", "Lq", "Mp", "Mw", "L_theta1c", "M_theta1s", "L_theta1s", "M_theta1c"]
    rows = []
    for w in (2.0, 3.0, 4.0):
        d = derivs_run(ctx, f"derivs_off_oscillation_{w:g}", "off", extra=["--oscillation-rad-s", f"{w:g}", "--threads", "2"],
                       table1=False)
        inph = d["oscillation"]["in_phase"]
        sign, inside = counts(inph, t1)
        rows.append([f"{w:g}"] + [f"{inph[n] / quasi_static[n]:.2f}" for n in names] + [f"{sign}/19", f"{inside}/19"])
    sign0, inside0 = counts(quasi_static, t1)
    rows.insert(0, ["0 (Table 1 above)"] + ["1"] * len(names) + [f"{sign0}/19", f"{inside0}/19"])
    table = md_table(["ω rad/s"] + names + ["signs", "in range"], rows)
    return f"""### Table 1's derivatives at the identification's frequencies (forced oscillation)

`rotorsim derivs --fuselage off --oscillation-rad-s W` (docs/derivs_cli.md, "Forced oscillation"): each state or
control oscillated alone about the trim, the loads' part in phase with the motion (as a fraction of the quasi-static
derivative above) and the counts against the identifications. The identified 6-DOF models are fitted to manoeuvres
whose content lies at these frequencies; the quasi-static derivatives are the ω → 0 limit (checked to 0.4 % at 0.25
rad/s by `analysis_oscillation_validation`).

{table}
The roll derivatives that are too large (L_p, L_θ1c) keep their size to 4 rad/s: the rotor's response lag (the roll
moment lags the roll rate by about 35 ms) does not explain the gap to the identifications, which lies in the model's
roll-moment effectiveness (hub stiffness, roll inertia: data we lack). The cross-coupling and pitch derivatives fall
with frequency (L_q and M_p by about a quarter at 4 rad/s). These counts are reported beside Table 1, not in its place:
the issue's comparison is the quasi-static one.

"""


def hi_mu(ctx):
    return max(ctx.data["fig9"]["mus"])


def section_loads(ctx):
    """Figs 10-15 from `rotorsim loads --json`: both cases, without and with the fuselage (the config's method)."""
    argv = ["loads", "--config", ctx.config, "--case", "all", *ctx.model_args(), "--json"]
    if ctx.quick:
        argv += ["--targets", "weight"]  # the fast unit-test targets (C_T from the weight, zero hub moments) [E]
    out, err, wall = ctx.run("loads", argv)
    d = json.loads(out)
    ctx.perf["loads_wall_s"] = wall
    ctx.perf["loads_total_s"] = d.get("total_s")
    names = [("flap_0.144", "flap 0.144 R"), ("flap_0.57", "flap 0.57 R"), ("chord_0.144", "chord 0.144 R"),
             ("chord_0.45", "chord 0.45 R"), ("torsion_0.40", "torsion 0.40 R")]
    text = ["## Figs 10–15: oscillatory blade loads (§3.4)\n",
            "`rotorsim loads` (docs/loads_cli.md): the isolated rotor in the tunnel at the paper's two conditions, trimmed "
            "to thrust and hub moments (targets: " + ("C_T from the weight and zero hub moments [E], the fast model"
            if ctx.quick else "our own aircraft's main rotor trimmed at the same speed, since our copy of the paper "
            "does not give the flight test's") + "), without and with fuselage interaction. Amplitudes in N m over one "
            "revolution (blade 0), harmonics 1P–4P shown; all 8 are in the command's CSV.\n"]
    data = {}
    for c in d["cases"]:
        runs = {r["fuselage"]: r for r in c["runs"]}
        off = runs.get("off")
        wf = next((r for k, r in runs.items() if k != "off"), None)
        rows = []
        for key, label in names:
            for tag, r in (("off", off), (wf["fuselage"] if wf else "-", wf)):
                if r is None:
                    continue
                L = r["loads"][key]
                rows.append([label, tag, f"{L['mean_N_m']:.1f}"] + [f"{x:.1f}" for x in L["amplitude_N_m"][:4]])
        text.append(f"### μ = {c['mu']:.3f}, α_s = {c['shaft_alpha_deg']:.1f}°\n")
        text.append(md_table(["load", "fuselage", "mean", "1P", "2P", "3P", "4P"], rows))
        if off and wf:
            ch = {}
            for key, _ in names:
                a0 = off["loads"][key]["amplitude_N_m"]
                a1 = wf["loads"][key]["amplitude_N_m"]
                ch[key] = [100.0 * (y - x) / x if x else float("nan") for x, y in zip(a0[:3], a1[:3])]
            data[c["case"]] = {"changes_pct": ch,
                               "vibratory_pp_N_m": [off["vibratory_root_flap_peak_to_peak_N_m"], wf["vibratory_root_flap_peak_to_peak_N_m"]],
                               "root_flap_1P": off["loads"]["flap_0.144"]["amplitude_N_m"][0],
                               "root_flap_next": max(off["loads"]["flap_0.144"]["amplitude_N_m"][1:])}
            text.append(f"\nThe fuselage's change of the 1P, 2P, 3P amplitudes (with − without, % of without): "
                        + "; ".join(f"{lab} {ch[k][0]:+.1f}, {ch[k][1]:+.1f}, {ch[k][2]:+.1f}" for k, lab in names)
                        + f". Vibratory root flap moment (k = m N_b, Fig. 15), peak to peak: {off['vibratory_root_flap_peak_to_peak_N_m']:.1f} N m "
                          f"without, {wf['vibratory_root_flap_peak_to_peak_N_m']:.1f} N m with.\n")
    ctx.data["loads"] = data
    text.append("""
What the paper states, beside these: the 1P flap moment at the root dominates and is captured in amplitude and phase
(the trim to thrust and hub moments); 2P is over- and 3P under-predicted against flight test; the interaction improves
3P flap at both speeds and the chord moment up to 3P at μ = 0.306; the 8P content of the flight test (the 4th flap mode
near 8P) is not captured; torsion at 0.40 R is mostly 1P, unchanged by the interaction; Fig. 15's text calls the
measured vibratory flap moment mostly 3P and 5P, which the filter k = m N_b it states removes for four blades (our
command keeps 4P, 8P, …, the stated filter; docs/loads_cli.md). We have no flight-test amplitudes to set beside ours
(the paper's figures are plots), and the blade structure is an estimate [E] that sets every mode and so every
harmonic: these rows show the model's behaviour, not a validation of its amplitudes. The paper's claims checked on
them (1P dominance, the fuselage's change of 3P flap and 1P–3P chord at μ = 0.306, torsion nearly unchanged) are
printed MET / NOT MET by the `loads_validation` test.
""")
    return "\n".join(text) + "\n"


def quick_scenario(ctx):
    """The shipped Fig. 16 scenario with the fast model (--quick): same schedule and duration, 15 states, modes 2,1,1."""
    src = (REPO / FIG16_SCENARIO).read_text()
    src = re.sub(r"^config:.*$", f"config: {ctx.config}", src, flags=re.M)
    src = re.sub(r"^switches:.*$", "switches: {states: 15, modes: [2, 1, 1]}", src, flags=re.M)
    path = ctx.work / "fig16_lateral_doublet_response.yaml"
    path.write_text(src)
    return path


def analyse_response(d, t_in, pulses):
    t = d["time_s"]
    p = [x * DEG for x in d["p_rad_s"]]
    q = [x * DEG for x in d["q_rad_s"]]
    r = [x * DEG for x in d["r_rad_s"]]
    n = len(t)
    pre = [i for i in range(n) if t[i] < t_in - 1e-9]
    at = lambda tt: min(range(n), key=lambda i: abs(t[i] - tt))
    res = {"pre_max_deg_s": max(max(abs(p[i]), abs(q[i]), abs(r[i])) for i in pre) if pre else float("nan")}
    i3 = at(t_in + 0.3)
    res.update(p_03=p[i3], q_03=q[i3], ratio_03=q[i3] / p[i3] if p[i3] else float("nan"))
    res["pulses"] = []
    for (a, b, sgn) in pulses:
        idx = [i for i in range(n) if a <= t[i] <= b]
        if not idx:
            continue
        k = max(idx, key=lambda i: sgn * p[i])
        qmax = max(abs(q[i]) for i in idx)
        pmax = max(abs(p[i]) for i in idx)
        res["pulses"].append({"t": t[k], "p": p[k], "q": q[k], "sign_ok": sgn * p[k] > 0, "qmax_over_pmax": qmax / pmax,
                              "qmean_over_pmean": sum(q[i] for i in idx) / sum(p[i] for i in idx)})
    res["t"], res["p"], res["q"] = t, p, q
    return res


def section_response(ctx):
    scen = quick_scenario(ctx) if ctx.quick else REPO / FIG16_SCENARIO
    rdir = ctx.work / "response"
    out, err, wall = ctx.run("response_fig16", ["response", "--scenario", scen, "--out", rdir])
    ctx.perf["response_wall_s"] = wall
    stem = Path(scen).stem
    lines = {}
    for m in re.finditer(r"rotorsim response: (\S+): trim .*?time ratio ([0-9.]+) \(trim ([0-9.]+) s\)", out):
        lines.setdefault(m.group(1), {}).update(ratio=float(m.group(2)), trim_s=float(m.group(3)))
    for m in re.finditer(r"rotorsim response: (\S+): largest rate before the input ([0-9.eE+-]+) deg/s; after it roll peak "
                         r"\|p\| ([0-9.]+) deg/s at t = ([0-9.]+) s, q there ([0-9.eE+-]+) deg/s \(off-axis q/p ([0-9.eE+-]+)\)", out):
        lines.setdefault(m.group(1), {}).update(pre=float(m.group(2)), peak=float(m.group(3)), peak_t=float(m.group(4)),
                                               q_at_peak=float(m.group(5)), qp=float(m.group(6)))
    ctx.perf["response_variants"] = lines
    variants = ["with_fuselage", "without_fuselage", "without_wake_distortion"]
    data = {v: read_csv_columns(rdir / f"{stem}_{v}.csv") for v in variants}
    # The input from the CSV itself: the lateral column's offset from its first value.
    d0 = data["with_fuselage"]
    off = [x - d0["lateral_pct"][0] for x in d0["lateral_pct"]]
    tt = d0["time_s"]
    moving = [i for i in range(len(off)) if abs(off[i]) > 1e-9]
    t_in = tt[moving[0]]
    # Pulses: maximal runs of one sign of the offset.
    pulses, start = [], moving[0]
    for i in range(moving[0] + 1, len(off) + 1):
        if i == len(off) or (off[i] > 0) != (off[start] > 0) or abs(off[i]) <= 1e-9:
            if abs(off[start]) > 1e-9:
                pulses.append((tt[start], tt[i - 1], 1 if off[start] > 0 else -1, off[start]))
            start = i
            if i < len(off) and abs(off[i]) <= 1e-9:
                break
    A = {v: analyse_response(data[v], t_in, [(a, b, s) for a, b, s, _ in pulses]) for v in variants}
    ctx.data["response"] = {v: {k: x for k, x in A[v].items() if k not in ("t", "p", "q")} for v in variants}
    ctx.data["response_lines"] = lines
    plot = ctx.out / "paper_fig17_response.png"
    plot_fig17(plot, A, d0, off)

    def dev(v1, v2, key):
        a, b = A[v1][key], A[v2][key]
        m = min(len(a), len(b))
        peak = max(abs(x) for x in a[:m])
        return max(abs(a[i] - b[i]) for i in range(m)), peak

    dp_f, pk = dev("with_fuselage", "without_fuselage", "p")
    dq_f, _ = dev("with_fuselage", "without_fuselage", "q")
    dp_w, _ = dev("with_fuselage", "without_wake_distortion", "p")
    dq_w, qpk = dev("with_fuselage", "without_wake_distortion", "q")
    rows = []
    for v in variants:
        a, l = A[v], lines.get(v, {})
        ps = a["pulses"]
        pulse_txt = "; ".join(f"{pp['p']:+.2f} at {pp['t']:.2f} s ({'right sign' if pp['sign_ok'] else '**wrong sign**'})" for pp in ps)
        rows.append([v.replace("_", " "), f"{l.get('pre', float('nan')):.4f} ({a['pre_max_deg_s']:.4f})", pulse_txt,
                     f"{a['p_03']:+.2f} / {a['q_03']:+.2f} = **{a['ratio_03']:+.3f}**",
                     f"{ps[0]['qmax_over_pmax']:.3f} / {ps[0]['qmean_over_pmean']:+.3f}" if ps else "-",
                     f"{l.get('peak', float('nan')):.2f} at {l.get('peak_t', float('nan')):.2f} s, q/p {l.get('qp', float('nan')):+.3f}",
                     f"{l.get('ratio', float('nan')):.3f}"])
    table = md_table(["variant", "largest \\|p\\|,\\|q\\|,\\|r\\| before the input, deg/s: every frame (100 Hz rows)",
                      "on-axis p peak in each pulse, deg/s", "initial off-axis: p, q at t_in + 0.3 s, q/p",
                      "first pulse: max\\|q\\| / max\\|p\\|, mean q / mean p", "CLI: whole-run \\|p\\| peak, q/p there", "time ratio"], rows)
    r_w, r_n = A["with_fuselage"]["ratio_03"], A["without_wake_distortion"]["ratio_03"]
    m_w = A["with_fuselage"]["pulses"][0]["qmean_over_pmean"] if A["with_fuselage"]["pulses"] else float("nan")
    m_n = A["without_wake_distortion"]["pulses"][0]["qmean_over_pmean"] if A["without_wake_distortion"]["pulses"] else float("nan")
    follows = all(pp["sign_ok"] for v in variants for pp in A[v]["pulses"]) and len(pulses) >= 2
    pre_ok = all(lines.get(v, {}).get("pre", 1e9) <= 0.5 for v in variants)
    pulse_desc = ", ".join(f"{s * abs(o):+g} % from {a:.2f} s" for a, b, s, o in pulses)
    speed_kt = float(re.search(r"^speed_kt:\s*([0-9.]+)", Path(scen).read_text(), re.M).group(1))
    text = f"""## Figs 16–17: nonlinear control response near hover, μ ≈ 0.04 (§3.5)

`rotorsim response --scenario {ctx.rel(scen)}`: trimmed at {speed_kt:g} kt, then the lateral doublet
[E] ({pulse_desc}; the paper's Fig. 16 curve is not in our copy, so its size and timing are an estimate), flown three
times: with fuselage interaction (`direct`), without, and without wake distortion (the paper's "nwd"). t_in =
{t_in:.2f} s is the first row where a control moves. Rates in deg/s. Plot: `paper_fig17_response.png`.

![Fig. 17 equivalent](paper_fig17_response.png)

{table}
| the paper states (§3.5) | ours | difference, discussion |
| --- | --- | --- |
| "the first second ... the respective roll and pitch rates are practically zero" (the issue: ≤ 0.5 °/s before the input) | largest before the input over every frame: {', '.join(f"{lines.get(v, {}).get('pre', float('nan')):.4f}" for v in variants)} °/s | {'met' if pre_ok else '**NOT MET**'}: the trim is a rest state of the free flight |
| on-axis roll rate: "very good correlation in amplitude and phase" with flight test | p follows the doublet: {'each pulse gives a roll-rate peak of the input’s sign' if follows else '**not every pulse gives a peak of the input’s sign**'} (table) | the shape is there; amplitude and phase cannot be compared (no flight-test curve, the input is [E]) |
| "the effect of fuselage induced flow on the predicted on-axis response is almost negligible" | largest \\|p(with) − p(without)\\| {dp_f:.3f} °/s against a peak \\|p\\| of {pk:.2f} °/s ({100 * dp_f / pk:.1f} %); q: {dq_f:.3f} °/s | agrees |
| without wake distortion the off-axis response "correlates poorly"; with it, "a small improvement" on-axis | the initial off-axis ratio q/p at t_in + 0.3 s: **{r_w:+.3f}** with wake distortion, **{r_n:+.3f}** without ({'a change of %.0f %%' % (100 * (r_n - r_w) / abs(r_w)) if r_w else ''}); over the first pulse, mean q / mean p **{m_w:+.3f}** with, **{m_n:+.3f}** without; largest \\|Δq\\| {dq_w:.2f} °/s (peak \\|q\\| {qpk:.2f} °/s), \\|Δp\\| {dp_w:.2f} °/s | wake distortion off changes the off-axis pitch response {'markedly' if dq_w > 0.3 * qpk else 'only slightly'} (\\|Δq\\| up to {100 * dq_w / qpk:.0f} % of the peak \\|q\\|){', as Fig. 17(b) shows' if dq_w > 0.3 * qpk else ', less than Fig. 17(b) shows'}; whether ours with it matches the flight test's q cannot be checked here |

The off-axis ratio depends on the wake-curvature gain K_Re and the time constants [E] (J-GenHel's UH-60 schedule:
K_Re = 1.5 up to 20 kt, so fully active at 17 kt), and on the blade's flap frequency [E]: both are estimates.

"""
    return text


def plot_fig17(png, A, d0, off):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    style = {"with_fuselage": "b-", "without_fuselage": "k--", "without_wake_distortion": "r-."}
    for v, a in A.items():
        ax[0].plot(a["t"], a["p"], style[v], lw=1, label=v.replace("_", " "))
        ax[1].plot(a["t"], a["q"], style[v], lw=1, label=v.replace("_", " "))
    ax[2].plot(d0["time_s"], off, "g-", lw=1)
    ax[0].set_ylabel("roll rate p, deg/s (on-axis)", fontsize=8)
    ax[1].set_ylabel("pitch rate q, deg/s (off-axis)", fontsize=8)
    ax[2].set_ylabel("lateral from trim, % [E]", fontsize=8)
    ax[2].set_xlabel("time, s", fontsize=8)
    for x in ax:
        x.grid(True, alpha=0.3)
        x.tick_params(labelsize=7)
    ax[0].legend(fontsize=7)
    fig.suptitle("rotorsim response, lateral doublet at μ ≈ 0.04 (cf. the paper's Figs 16–17)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=80)
    plt.close(fig)
    log(f"wrote {png}")


def section_performance(ctx):
    out, err, wall = ctx.run("trim_80kt", ["trim", "--config", ctx.config, "--speed-kt", "80", "--fuselage", "direct",
                                           *ctx.model_args(), "--json"])
    tj = json.loads(out)
    pt = tj["points"][0]
    m = re.search(r"model built in ([0-9.]+) s", err)
    build_s = float(m.group(1)) if m else float("nan")
    dd, dn = ctx.perf["derivs_direct"], ctx.perf["derivs_neumann"]
    set_s = dd["trim"]["seconds"] + dd["seconds"]
    set_n = dn["trim"]["seconds"] + dn["seconds"]
    lines = ctx.perf["response_variants"]
    ratios = [lines[v]["ratio"] for v in lines if "ratio" in lines[v]]
    load_txt = f"{min(ctx.loads):.1f} to {max(ctx.loads):.1f}" if ctx.loads else "not recorded (reused outputs)"
    load_hi = max(ctx.loads) if ctx.loads else float("nan")
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        cpu = "unknown CPU"
    half = ""
    if "derivs_half_threads2_wall_s" in ctx.perf:
        half = (f"| the same set with halved steps, `--threads 2` | {ctx.perf['derivs_half_threads2_set_s']:.2f} s (trim + marches) | "
                f"{ctx.perf['derivs_half_threads2_wall_s']:.1f} s | {f(ctx.cpu.get('derivs_direct_half_steps'), '.1f')} s | ≤ 30 s | "
                f"{'met' if ctx.perf['derivs_half_threads2_set_s'] <= 30 else '**NOT MET**'}; two perturbations at a time (the numbers do not depend on the thread count) |\n")
    def verdict(own_s, goal_s, cpu_s):
        if own_s <= goal_s:
            return "met"
        return (f"**NOT MET** in wall time at a load up to {load_hi:.0f} on {os.cpu_count()} cores" +
                (f"; the process used {cpu_s:.1f} s of CPU, so on an unloaded core it would be met" if cpu_s is not None and cpu_s <= goal_s else ""))

    ctx.data["performance"] = {"trim_80kt_s": pt["trim_s"], "trim_80kt_wall_s": wall, "derivs_set_s": set_s,
                               "derivs_wall_s": dd["_wall_s"], "response_wall_s": ctx.perf["response_wall_s"], "ratios": ratios}
    return f"""## Computational time (§3.6 and the issue's performance figures)

Measured by this script on this machine: {os.cpu_count()} cores ({cpu}), shared with other jobs: the 1-minute load
average at the end of each command was {load_txt}, so wall times are upper bounds; the CPU time (user + system of the
process) is the one the load does not inflate. Release build,
{ctx.states} inflow states{', modes ' + ctx.modes if ctx.modes else ''}.

| what | the command's own time | wall time of the process | CPU time of the process | goal | note |
| --- | --- | --- | --- | --- | --- |
| one trim at 80 kt, fuselage direct, from cold | {pt['trim_s']:.2f} s ({pt['iterations']} iterations, {pt['frames']} frames) | {wall:.1f} s (model build {build_s:.2f} s) | {f(ctx.cpu.get('trim_80kt'), '.1f')} s | ≤ 3 s (issue 15) | {verdict(pt['trim_s'], 3, ctx.cpu.get('trim_80kt'))} |
| the full derivative set at 80 kt, direct (trim + 20 perturbation marches) | {set_s:.2f} s ({dd['frames']} frames) | {dd['_wall_s']:.1f} s for two sets (`--table1`: direct and off) | {f(ctx.cpu.get('derivs_direct'), '.1f')} s for the two | ≤ 30 s | {verdict(set_s, 30, ctx.cpu.get('derivs_direct'))} |
| the same, neumann | {set_n:.2f} s | {dn['_wall_s']:.1f} s (model build {f(dn['_build_s'], '.2f')} s){' for two sets' if 'table1_other' in dn else ''} | {f(ctx.cpu.get('derivs_neumann'), '.1f')} s | ≤ 30 s | {verdict(set_n, 30, ctx.cpu.get('derivs_neumann'))} |
{half}| the Fig. 16 response, 3 variants (trim + 6 s flight each) | time ratio {', '.join(f'{x:.3f}' for x in ratios)} (compute / simulated time of the flight) | {ctx.perf['response_wall_s']:.1f} s | {f(ctx.cpu.get('response_fig16'), '.1f')} s | real time: ratio < 1 | {'met' if ratios and max(ratios) < 1 else '**NOT MET**'}; the paper: ≈ 1.2 at 33 states and 625 panels on its 2.3 GHz dual core |
| the blade-load cases (Figs 10–15), both conditions, without and with the fuselage | {f(ctx.perf.get('loads_total_s'), '.1f')} s | {ctx.perf['loads_wall_s']:.1f} s | {f(ctx.cpu.get('loads'), '.1f')} s | | |

"""


def section_commands(ctx):
    rows = [[tag, f"`{cmd}`", f"{wall:.1f}", f(cpu, ".1f")] for tag, cmd, wall, cpu in ctx.commands]
    return "## The commands this report ran\n\n" + md_table(["step", "command", "wall s", "CPU s"], rows) + \
        f"\nWORK is the directory of the raw outputs: {'the one given by `--work-dir`' if ctx.keep_work else 'a temporary directory, removed (`--work-dir DIR` keeps them)'}.\n"


# The report's sections in order. Each takes the Context and returns markdown. The performance section reads what the
# sections before it measured.
SECTIONS = [section_header, section_data_gaps, section_fig9, section_table1, section_loads, section_response,
            section_performance, section_commands]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rotorsim", default=str(REPO / "build/release/bin/rotorsim"), help="the rotorsim executable")
    ap.add_argument("--config", default=str(REPO / "config/bo105.yaml"), help="aircraft YAML")
    ap.add_argument("--out-dir", default=str(REPO / "docs/validation"), help="where paper.md and the PNGs go")
    ap.add_argument("--work-dir", default=None, help="keep the raw CLI outputs here (default: a temporary directory)")
    ap.add_argument("--quick", action="store_true", help="fast model and fewer points (for the test)")
    ap.add_argument("--reuse", action="store_true", help="with --work-dir: reuse the outputs of commands already run there "
                    "with the same arguments (the times reported are then those of the first run)")
    a = ap.parse_args(argv)
    if not Path(a.rotorsim).is_file():
        sys.exit(f"paper_report: --rotorsim: no executable at '{a.rotorsim}' (build the rotorsim target)")
    ctx = Context(a)
    t0 = time.monotonic()
    parts = []
    for k, sec in enumerate(SECTIONS):
        log(f"section {k + 1}/{len(SECTIONS)}: {sec.__name__}")
        parts.append(sec(ctx))
    md = ctx.out / "paper.md"
    md.write_text("\n".join(parts).rstrip() + "\n")
    (ctx.work / "paper_report.json").write_text(json.dumps(ctx.data, indent=1, default=str))
    log(f"wrote {md} in {time.monotonic() - t0:.1f} s")
    if not ctx.keep_work:
        shutil.rmtree(ctx.work, ignore_errors=True)


if __name__ == "__main__":
    main()
