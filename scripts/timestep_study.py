#!/usr/bin/env python3
"""Timestep convergence study (issue 27, docs/performance.md "Timestep convergence").

  scripts/timestep_study.py OUT [--binary build/grader-sim] [--envelope DIR] [--every 16]
                                [--steps-ms 0.25,0.5,1,2,3,4,5] [--jobs 2] [--only NAME,...] [--reuse]

Runs every shipped scenario (scenarios/*.xml) and every --every-th scenario of the envelope
corpus (`scripts/envelope.py generate DIR`; left out without --envelope) at each step, the first
being the reference, and writes OUT/figures.json (every run's figures), OUT/errors.csv (every
figure's error against the reference), OUT/table.md (the headline per step) and
OUT/convergence.png (gnuplot; skipped with a message without it).

The step is set with `--set timestep=`, the rows with `--set output_dt=` (the step itself from 1 ms
up, 1 ms below: the extrema are taken on the rows) and the duration is the scenario's, rounded
down to a whole number of steps (3 ms: 25 s -> 24.999 s). Figures:
  - summary: every number at the top level of summary.json but the run's own bookkeeping;
  - transients, from timeseries.csv, per event in order, each over TRANSIENT_WINDOW_S after it:
      engage_peak_Nm   the largest |front_torque_actual_Nm| after the clutches lock (awd_active 0->1)
      engage_peak_bar  the largest pressure_high_bar there
      engage_dip_kmh   vehicle_speed_kmh at the lock less its least value there (>= 0)
      liftoff_min_Nm   the least front_torque_actual_Nm after the throttle falls by
                       LIFTOFF_DROP_PCT points or more from one row to the next
Error = |x - reference| / max(|reference|, FLOOR x scale): relative, except where the reference
figure is near zero, where it is a fraction of its quantity's scale (a 0.01 km/h dip is not
measured in per cent of itself, nor a 0.02 kJ store at the end in per cent of that). The scale of
a transient is the largest |value| of its column in the reference run; of a summary figure, the
largest reference figure of the same unit (the name's last word: kJ, m, rpm, kmh, bar...).
--reuse recomputes the tables and the plot from OUT/figures.json without running anything.
"""
import argparse
import concurrent.futures as cf
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys

TRANSIENT_WINDOW_S = 2.0   # the engagement and lift-off transients settle within it (sim1: ~1 s)
LIFTOFF_DROP_PCT = 20.0    # a throttle step down this large is a lift-off (the AWD tests use 60-100 -> 0)
FLOOR = 0.01               # near-zero figures: error as a fraction of 1 % of the quantity's scale
# summary.json numbers that describe the run, not the machine
BOOKKEEPING = {"timestep_s", "steps", "wall_time_s", "real_time_factor", "duration_s", "grade_percent"}
ROW_DT_BELOW_1MS_S = 0.001


def steps_of(duration_s, dt_s):
    return math.floor(duration_s / dt_s + 1e-9)


def scenario_duration(path):
    import xml.etree.ElementTree as ET
    return float(ET.parse(path).getroot().get("duration"))


def run_one(binary, path, dt_s, out_dir):
    duration = steps_of(scenario_duration(path), dt_s) * dt_s
    row_dt = dt_s if dt_s >= ROW_DT_BELOW_1MS_S - 1e-12 else ROW_DT_BELOW_1MS_S
    cmd = [binary, "run", path, "-q", "-o", out_dir, "--set", f"timestep={dt_s:.6g}",
           "--set", f"output_dt={row_dt:.6g}", "--duration", f"{duration:.6f}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 6):  # 6: complete, a model outside its stated range
        return {"error": f"exit {p.returncode}: {p.stderr.strip()[:300]}"}
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    figures = {"summary": {k: v for k, v in summary.items() if isinstance(v, (int, float)) and
                           not isinstance(v, bool) and k not in BOOKKEEPING}}
    figures["transient"], figures["scale"] = transients(os.path.join(out_dir, "timeseries.csv"))
    shutil.rmtree(out_dir)  # the rows are large at 0.25 ms; the figures are kept
    return figures


def transients(csv_path):
    with open(csv_path) as f:
        r = csv.reader(f)
        head = next(r)
        col = {n: i for i, n in enumerate(head)}
        rows = [[float(x) for x in row] for row in r]
    t = [x[col["t_s"]] for x in rows]
    tq = [x[col["front_torque_actual_Nm"]] for x in rows]
    p = [x[col["pressure_high_bar"]] for x in rows]
    v = [x[col["vehicle_speed_kmh"]] for x in rows]
    act = [x[col["awd_active"]] for x in rows]
    thr = [x[col["throttle_pct"]] for x in rows]

    def window(i0):
        return [i for i in range(i0, len(t)) if t[i] <= t[i0] + TRANSIENT_WINDOW_S]

    out = {}
    k = 0
    for i in range(1, len(t)):
        if act[i] > 0.5 >= act[i - 1]:
            w = window(i)
            out[f"engage{k}_peak_Nm"] = max(abs(tq[j]) for j in w)
            out[f"engage{k}_peak_bar"] = max(p[j] for j in w)
            out[f"engage{k}_dip_kmh"] = max(0.0, v[i] - min(v[j] for j in w))
            k += 1
    k = 0
    for i in range(1, len(t)):
        if thr[i - 1] - thr[i] >= LIFTOFF_DROP_PCT:
            out[f"liftoff{k}_min_Nm"] = min(tq[j] for j in window(i))
            k += 1
    scale = {"Nm": max(map(abs, tq), default=0.0), "bar": max(map(abs, p), default=0.0),
             "kmh": max(map(abs, v), default=0.0)}
    return out, scale


def unit_of(name):
    return name.rsplit("_", 1)[-1]


def error(x, ref, scale):
    return abs(x - ref) / max(abs(ref), FLOOR * scale) if max(abs(ref), scale) > 0 else 0.0


def compare(figs, ref):
    """Rows (kind, figure, value, reference, error) of one run against its reference."""
    rows = []
    scale = {}  # per unit (the name's last word): the largest figure of that unit in the reference
    for k, r in ref["summary"].items():
        scale[unit_of(k)] = max(scale.get(unit_of(k), 0.0), abs(r))
    for k, r in ref["summary"].items():
        x = figs["summary"].get(k)
        if x is None:
            continue
        rows.append(("summary", k, x, r, error(x, r, scale[unit_of(k)])))
    for k, r in ref["transient"].items():
        x = figs["transient"].get(k)
        unit = k.rsplit("_", 1)[1]
        rows.append(("transient", k, x, r, math.inf if x is None else error(x, r, ref["scale"][unit])))
    for k in figs["transient"]:
        if k not in ref["transient"]:
            rows.append(("transient", k, figs["transient"][k], None, math.inf))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--binary", default="build/grader-sim")
    ap.add_argument("--envelope", help="a folder from `scripts/envelope.py generate`")
    ap.add_argument("--every", type=int, default=16, help="every N-th envelope scenario (16: 21 of 330, all 11 families)")
    ap.add_argument("--steps-ms", default="0.25,0.5,1,2,3,4,5", help="the first is the reference")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", help="scenario names, comma-separated")
    ap.add_argument("--reuse", action="store_true", help="tables and plot from OUT/figures.json")
    a = ap.parse_args()
    steps = [float(s) / 1000 for s in a.steps_ms.split(",")]
    paths = sorted(glob.glob("scenarios/*.xml"))
    if a.envelope:
        env = sorted(glob.glob(os.path.join(a.envelope, "env_*.xml")))
        paths += env[::a.every]
    if a.only:
        keep = set(a.only.split(","))
        paths = [p for p in paths if os.path.splitext(os.path.basename(p))[0] in keep]
    os.makedirs(a.out, exist_ok=True)
    names = [os.path.splitext(os.path.basename(p))[0] for p in paths]
    if a.reuse:
        with open(os.path.join(a.out, "figures.json")) as f:
            figures = json.load(f)
        names = sorted({k.split("@")[0] for k in figures})
    else:
        jobs = {}
        with cf.ThreadPoolExecutor(a.jobs) as ex:
            for p, name in zip(paths, names):
                for dt in steps:
                    jobs[(name, dt)] = ex.submit(run_one, a.binary, p, dt, os.path.join(a.out, "runs", f"{name}_{dt * 1e3:g}ms"))
        figures = {f"{n}@{dt * 1e3:g}ms": j.result() for (n, dt), j in jobs.items()}
        with open(os.path.join(a.out, "figures.json"), "w") as f:
            json.dump(figures, f, indent=1, sort_keys=True)
        names = sorted(set(names))
    errors = []  # (step_ms, scenario, kind, figure, value, reference, error)
    failed = []
    for n in names:
        ref = figures[f"{n}@{steps[0] * 1e3:g}ms"]
        if "error" in ref:
            failed.append((n, steps[0] * 1e3, ref["error"]))
            continue
        for dt in steps[1:]:
            figs = figures[f"{n}@{dt * 1e3:g}ms"]
            if "error" in figs:
                failed.append((n, dt * 1e3, figs["error"]))
                continue
            errors += [(dt * 1e3, n) + r for r in compare(figs, ref)]
    with open(os.path.join(a.out, "errors.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["step_ms", "scenario", "kind", "figure", "value", "reference", "error"])
        w.writerows(errors)
    write_table(a.out, steps[1:], errors, failed, len(names))
    plot(a.out, steps[1:], errors)


def quantile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))] if xs else float("nan")


def write_table(out, steps, errors, failed, n_scenarios):
    lines = [f"{n_scenarios} scenarios; error against the {0.25:g} ms reference (docs/performance.md).", "",
             "| step | summary: median / 95 % / max | worst summary figure | within 1 % | transient: median / 95 % / max | worst transient | within 5 % |",
             "|---|---|---|---|---|---|---|"]
    for dt in steps:
        dt_ms = dt * 1e3
        row = [f"{dt_ms:g} ms"]
        for kind, limit in (("summary", 0.01), ("transient", 0.05)):
            es = [e for e in errors if e[0] == dt_ms and e[2] == kind]
            vals = [e[6] for e in es]
            worst = max(es, key=lambda e: e[6], default=None)
            row.append(" / ".join(pct(quantile(vals, q)) for q in (0.5, 0.95)) + " / " + pct(max(vals, default=0)))
            row.append(f"{worst[3]} ({worst[1]})" if worst else "-")
            row.append(f"{sum(v <= limit for v in vals)} of {len(vals)}")
        lines.append("| " + " | ".join(row) + " |")
    for n, dt, e in failed:
        lines.append(f"\nfailed: {n} at {dt:g} ms: {e}")
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def pct(x):
    return "inf" if math.isinf(x) else f"{100 * x:.3g} %"


def plot(out, steps, errors):
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no convergence.png", file=sys.stderr)
        return
    dat = os.path.join(out, "convergence.dat")
    with open(dat, "w") as f:
        f.write("# step_ms summary_median summary_p95 summary_max transient_median transient_p95 transient_max\n")
        for dt in steps:
            cols = [dt * 1e3]
            for kind in ("summary", "transient"):
                vals = [max(e[6], 1e-7) for e in errors if e[0] == dt * 1e3 and e[2] == kind and not math.isinf(e[6])]
                cols += [100 * quantile(vals, 0.5), 100 * quantile(vals, 0.95), 100 * max(vals, default=1e-7)]
            f.write(" ".join(f"{c:.6g}" for c in cols) + "\n")
    script = f"""set terminal pngcairo size 900,600
set output '{os.path.join(out, "convergence.png")}'
set logscale xy
set xlabel 'timestep [ms]'
set ylabel 'error against the 0.25 ms reference [%]'
set key bottom right font ',10'
set grid
set xrange [0.4:6]
set xtics (0.5, 1, 2, 3, 4, 5)
set title 'Timestep convergence: summary figures and transients'
plot '{dat}' u 1:2 w lp lw 2 lc rgb '#1f77b4' t 'summary, median', \\
     '' u 1:3 w lp lw 2 dt 2 lc rgb '#1f77b4' t 'summary, 95 %', \\
     '' u 1:5 w lp lw 2 lc rgb '#d62728' t 'transients, median', \\
     '' u 1:6 w lp lw 2 dt 2 lc rgb '#d62728' t 'transients, 95 %', \\
     '' u 1:7 w lp lw 1 dt 3 lc rgb '#d62728' t 'transients, max', \\
     1 w l lc rgb 'gray' t '1 %', 5 w l lc rgb 'black' dt 4 t '5 %'
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
