#!/usr/bin/env python3
"""Comparison report from the experiment sweeps (scenarios/experiments/*.xml).

    python3 scenarios/experiments/report.py OUT      # OUT holds gradeability/, gradeability_mu03/,
                                                      # drawbar/, configs/, configs_sim1..3/
Writes OUT/report.md and OUT/plots/*.png (gnuplot). Missing sweeps are skipped.
"""
import csv, math, os, subprocess, sys

OUT = sys.argv[1] if len(sys.argv) > 1 else "out"
PLOTS = os.path.join(OUT, "plots")
os.makedirs(PLOTS, exist_ok=True)
md = []

def rows(name):
    p = os.path.join(OUT, name, "sweep.csv")
    return list(csv.DictReader(open(p))) if os.path.exists(p) else None

def f(x):
    try: return float(x)
    except (TypeError, ValueError): return float("nan")

def gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=False)

MODE = {"none": "RWD", "single_pump_divider": "AWD single pump + divider", "dual_pump_pto": "AWD dual pump PTO"}

# --- gradeability -----------------------------------------------------------------------------
g = rows("gradeability")
if g:
    md.append("## Gradeability (from rest, F1, full throttle, 20 s)\n")
    md.append("Steepest grade climbed on the 2 % grid (RWD = front axle dead; AWD = single pump + divider, ECU), "
              "and the steady climbing speed at 10 %.\n")
    md.append("| surface | RWD max grade % | AWD max grade % | AWD gain (points) | RWD km/h @10 % | AWD km/h @10 % |")
    md.append("|---|---|---|---|---|---|")
    surf = []
    for r in g:
        if r["terrain.surface"] not in surf: surf.append(r["terrain.surface"])
    dat = open(os.path.join(PLOTS, "gradeability.dat"), "w")
    for s in surf:
        best, v10 = {}, {}
        for h in ("none", "single_pump_divider"):
            sel = [r for r in g if r["terrain.surface"] == s and r["hydraulics.config"] == h and r["complete"] == "1"]
            ok = [f(r["terrain.grade_percent"]) for r in sel if r["climbed"] == "1"]
            best[h] = max(ok) if ok else 0.0
            v = [f(r["final_speed_kmh"]) for r in sel if f(r["terrain.grade_percent"]) == 10 and r["climbed"] == "1"]
            v10[h] = v[0] if v else float("nan")
        md.append(f"| {s} | {best['none']:.0f} | {best['single_pump_divider']:.0f} | "
                  f"{best['single_pump_divider'] - best['none']:+.0f} | {v10['none']:.2f} | {v10['single_pump_divider']:.2f} |")
        dat.write(f"{s} {best['none']} {best['single_pump_divider']}\n")
    dat.close()
    gnuplot(f"""set terminal pngcairo size 900,450; set output '{PLOTS}/gradeability.png'
set style data histograms; set style histogram clustered gap 1; set style fill solid 0.8
set ylabel 'steepest grade climbed [%]'; set xtics rotate by -30; set key top right; set grid y
plot '{PLOTS}/gradeability.dat' using 2:xtic(1) title 'RWD', '' using 3 title 'AWD (single pump + divider)'
""")
    # Climbing speed vs grade on dry clay loam.
    with open(os.path.join(PLOTS, "climb_speed.dat"), "w") as d:
        for h in ("none", "single_pump_divider"):
            for r in g:
                if r["terrain.surface"] == "dry_clay_loam" and r["hydraulics.config"] == h and r["climbed"] == "1":
                    d.write(f"{r['terrain.grade_percent']} {r['final_speed_kmh']}\n")
            d.write("\n\n")
    gnuplot(f"""set terminal pngcairo size 700,450; set output '{PLOTS}/climb_speed.png'
set xlabel 'grade [%]'; set ylabel 'steady climbing speed [km/h]'; set grid; set title 'dry clay loam, F1'
plot '{PLOTS}/climb_speed.dat' index 0 w lp title 'RWD', '' index 1 w lp title 'AWD'
""")
    md.append("\n![gradeability](plots/gradeability.png) ![climbing speed](plots/climb_speed.png)\n")

m = rows("gradeability_mu03")
if m:
    L, a, h, mu, c = 6.1, 0.7 * 6.1, 1.3, 0.3, 0.02
    rwd = (mu * a - c * (L - a)) / (L - (mu + c) * h)
    md.append("## Gradeability against the closed forms (mu 0.3, c_rr 0.02, 0.5 % grid)\n")
    md.append("| mode | measured max grade % | closed form % | error |")
    md.append("|---|---|---|---|")
    for hcfg, ref, lab in (("none", rwd, "RWD: (mu a - c (L-a)) / (L - (mu+c) h)"), ("single_pump_divider", mu - c, "AWD: mu - c")):
        ok = [f(r["terrain.grade_percent"]) for r in m if r["hydraulics.config"] == hcfg and r["climbed"] == "1"]
        best = max(ok) if ok else 0
        md.append(f"| {lab} | {best:.1f} | {100 * ref:.1f} | {100 * (best / 100 - ref) / ref:+.1f} % |")
    md.append("")

# --- drawbar pull vs slip ---------------------------------------------------------------------
d = rows("drawbar")
if d:
    md.append("## Drawbar pull vs slip (level, F1, full throttle, blade force ramped 0 -> 250 kN)\n")
    for s in sorted(set(r["terrain.surface"] for r in d)):
        md.append("\n| surface | configuration | pull while still moving [kN] | vs RWD |")
        md.append("|---|---|---|---|")
        base = None
        plots = []
        for r in d:
            if r["terrain.surface"] != s: continue
            p = f(r["pull_moving_N"]) / 1000
            if r["hydraulics.config"] == "none": base = p
            md.append(f"| {s} | {MODE[r['hydraulics.config']]} | {p:.1f} | "
                      f"{'' if base is None or r['hydraulics.config'] == 'none' else f'{100 * (p / base - 1):+.0f} %'} |")
            ts = os.path.join(OUT, "drawbar", "runs", r["name"], "timeseries.csv")
            if os.path.exists(ts):
                dat = os.path.join(PLOTS, f"drawbar_{r['name']}.dat")
                with open(dat, "w") as o:
                    for t in csv.DictReader(open(ts)):
                        if f(t["vehicle_speed_kmh"]) > 0.05 or f(t["slip_rear"]) > 0.5:
                            o.write(f"{t['slip_rear']} {t['slip_front']} {f(t['blade_force_N']) / 1000}\n")
                plots.append(f"'{dat}' u 1:3 w l title '{MODE[r['hydraulics.config']]} (rear slip)'")
                if r["hydraulics.config"] != "none":
                    plots.append(f"'{dat}' u 2:3 w l dt 2 title '{MODE[r['hydraulics.config']]} (front slip)'")
        if plots:
            gnuplot(f"""set terminal pngcairo size 700,450; set output '{PLOTS}/drawbar_{s}.png'
set xlabel 'slip'; set ylabel 'drawbar pull (blade force) [kN]'; set grid; set key bottom right
set title 'pull vs slip, {s}'; set xrange [0:1]
plot {', '.join(plots)}
""")
            md.append(f"\n![drawbar {s}](plots/drawbar_{s}.png)\n")

# --- configuration comparison -----------------------------------------------------------------
METRICS = [("mean_traction_total_N", "traction [kN]", 1e-3, +1), ("sync_error", "front/rear sync error [%]", 100, -1),
           ("hydraulic_efficiency", "hydraulic efficiency [%]", 100, +1), ("heat_kJ", "heat [kJ]", 1, -1),
           ("mean_engine_power_kW", "engine power [kW]", 1, -1), ("distance_m", "distance [m]", 1, +1)]
COMPONENTS = {"single_pump_divider": "1 pump, 2 motors, divider valve", "dual_pump_pto": "2 pumps + PTO, 2 motors"}
cases = []
for n in ("configs_sim1", "configs_sim2", "configs_sim3"):
    r = rows(n)
    if r: cases.append((n.replace("configs_", ""), r))
c = rows("configs")
if c:
    for surf in ("dry_clay_loam", "ice"):
        for st in ("0", "25"):
            sel = [r for r in c if r["terrain.surface_right"] == surf and r["schedule.steer_deg"] == st]
            lab = ("split-mu (ice right)" if surf == "ice" else "uniform") + (", full lock 25 deg" if st == "25" else ", straight")
            cases.append((lab, sel))
if cases:
    md.append("## Configuration comparison: single pump + divider vs dual pump PTO\n")
    md.append("Components: " + "; ".join(f"{MODE[k]}: {v}" for k, v in COMPONENTS.items()) + ".\n")
    md.append("| case | metric | RWD | single + divider | dual PTO | winner (by) |")
    md.append("|---|---|---|---|---|---|")
    for lab, sel in cases:
        by = {r["hydraulics.config"]: r for r in sel}
        for key, name, k, sign in METRICS:
            v = {h: f(by[h][key]) * k if h in by else float("nan") for h in ("none", "single_pump_divider", "dual_pump_pto")}
            s, dd = v["single_pump_divider"], v["dual_pump_pto"]
            if math.isnan(s) or math.isnan(dd) or s == dd:
                win = "tie"
            else:
                w = "single" if (s - dd) * sign > 0 else "dual"
                ref = dd if w == "single" else s
                win = f"{w} ({abs(s - dd) / abs(ref) * 100:.0f} %)" if ref else w
            rw = "" if key in ("hydraulic_efficiency", "heat_kJ", "sync_error") else f"{v['none']:.2f}"
            md.append(f"| {lab} | {name} | {rw} | {s:.2f} | {dd:.2f} | {win} |")
    md.append("")

open(os.path.join(OUT, "report.md"), "w").write("# grader-sim experiments\n\n" + "\n".join(md) + "\n")
print(os.path.join(OUT, "report.md"))
