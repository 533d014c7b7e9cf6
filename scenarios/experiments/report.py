#!/usr/bin/env python3
"""Markdown report with plots from any grader-sim sweep (Python 3 + gnuplot).

    python3 scenarios/experiments/report.py [--md FILE] [--img DIR] RESULTS SWEEP.xml [SWEEP.xml ...]

Each sweep's results are read from RESULTS/<sweep name>/sweep.csv (as `grader-sim sweep F.xml -o
RESULTS/<name>` writes them). Everything the report says about a sweep comes from its own file: its
<vary> list (values or from/to/step: the grid), its <bisect> (field, range, resolution, pass) and its
<output> list. Writes FILE (default RESULTS/report.md) and the PNGs beside it (<sweep>_*.png), or in
DIR (linked relative to FILE; PNGs in DIR that this report does not use are removed).
scripts/run_experiments.sh reruns every sweep into OUT/report.md (with -d into docs/experiments.md).

Per sweep: the description (the sweep file's comment), what was varied and at what resolution, a
table of every run, and plots:
  - a bisection: bars of the bracketed value per case, from 0, lower bounds (the top of the range
    passed) marked ">=" and cases where nothing passed marked "<";
  - a grid with a numeric vary of 3+ values: every numeric output against it, one line per case;
    load-car points (steady_draft_N with steady_slip_*): drawbar pull against wheel slip;
  - timeseries="1" with a ramped draft: draft against wheel slip from each run's timeseries, cut at the
    stall (the first sample, after the machine has moved, below 0.3 km/h);
  - hydraulics.config varied: a side-by-side comparison of the configurations.
A grid's steepest passing value (column climbed) is flagged as a lower bound when it is the top of
the grid. Axes carry units; gnuplot text is noenhanced (underscores print as they are).
"""
import csv, math, os, re, subprocess, sys
import xml.etree.ElementTree as ET

STALL_KMH = 0.3  # below this after moving = stalled (the sweep's pull_moving_N uses the same)

# Column unit from its name: (display unit, scale from the CSV value).
def unit(col):
    c = col.split(".")[-1].split(":")[-1]
    if c.endswith("_fail"): c = c[:-5]
    if "slip" in c: return ("%", 100.0)
    if c.endswith("_l_per_kNkm"): return ("l/(kN km)", 1.0)
    if c.endswith("_per_km_l"): return ("l/km", 1.0)
    for suf, u, k in (("_N", "kN", 1e-3), ("_kmh", "km/h", 1), ("_kJ", "kJ", 1), ("_kW", "kW", 1),
                      ("_lph", "l/h", 1), ("_l", "l", 1), ("_m", "m", 1), ("_bar", "bar", 1),
                      ("_rpm", "rpm", 1), ("_percent", "%", 1), ("_pct", "%", 1), ("_deg", "deg", 1),
                      ("_s", "s", 1), ("_Nm", "kNm", 1e-3)):
        if c.endswith(suf): return (u, k)
    if c in ("hydraulic_efficiency", "sync_error", "final_front_share"): return ("%", 100.0)
    if c in ("friction", "rolling_resistance", "friction_right", "rolling_resistance_right"): return ("-", 1.0)
    if c == "throttle" or c == "brake" or c == "inching": return ("%", 1.0)
    return ("", 1.0)

def label(col):
    u = unit(col)[0]
    return f"{col} [{u}]" if u else col

def num(x):
    try: return float(x)
    except (TypeError, ValueError): return float("nan")

def fmt(x, col=""):
    v = num(x)
    if math.isnan(v): return str(x) if x not in (None, "") else "-"
    v *= unit(col)[1]
    if v == int(v) and abs(v) < 1e6: return str(int(v))
    return f"{v:.3g}" if abs(v) < 100 else f"{v:.1f}"

def gnuplot(script):
    r = subprocess.run(["gnuplot"], input="set encoding utf8\n" + script, text=True, capture_output=True)
    if r.returncode != 0: sys.stderr.write(r.stderr)

def term(png, w=900, h=480):
    return f"set terminal pngcairo noenhanced size {w},{h} font ',10'; set output '{png}'\n"

class Sweep:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.path, self.name = path, root.get("name")
        self.timeseries = root.get("timeseries") == "1"
        self.vary, self.outputs, self.bisect = [], [], None
        for e in root:
            if e.tag == "vary":
                if e.get("values") is not None:
                    self.vary.append((e.get("name"), e.get("values").split(), None))
                else:
                    a, b, s = (float(e.get(k)) for k in ("from", "to", "step"))
                    self.vary.append((e.get("name"), [f"{a + i * s:.10g}" for i in range(int(math.floor((b - a) / s + 1e-9)) + 1)], s))
            elif e.tag == "output": self.outputs.append(e.get("column"))
            elif e.tag == "bisect":
                self.bisect = {k: e.get(k) for k in ("name", "from", "to", "resolution", "pass")}
        src = open(path).read()
        m = re.search(r"<!--(.*?)-->", src, re.S)
        self.comment = re.sub(r"\s+", " ", m.group(1)).strip() if m else ""

    def cases(self, rows, exclude=()):
        """Rows grouped by the vary values other than `exclude`, in grid order."""
        keys = [v[0] for v in self.vary if v[0] not in exclude and len(v[1]) > 1]
        groups = {}
        for r in rows: groups.setdefault(tuple(r[k] for k in keys), []).append(r)
        return keys, groups

def case_label(keys, vals):
    return ", ".join(f"{k.split('.')[-1].split(':')[-1]}={v}" for k, v in zip(keys, vals)) or "all"

def table(cols, rows, heads=None):
    out = ["| " + " | ".join(heads or [label(c) for c in cols]) + " |", "|" + "---|" * len(cols)]
    for r in rows: out.append("| " + " | ".join(r) + " |")
    return out

def report_sweep(sw, rows, outdir, results):
    md = [f"## {sw.name}\n", f"`{os.path.relpath(sw.path)}`: {sw.comment}\n" if sw.comment else ""]
    ok = [r for r in rows if r.get("complete") == "1"]
    res = []
    for n, vals, step in sw.vary:
        res.append(f"`{n}` from {vals[0]} to {vals[-1]} in steps of {step:g}" if step else f"`{n}` in {{{', '.join(vals)}}}")
    if sw.bisect:
        b = sw.bisect
        res.append(f"`{b['name']}` bracketed by bisection in [{b['from']}, {b['to']}] to a resolution of "
                   f"{b['resolution']} (pass: `{b['pass']}`)")
    md.append("Varied: " + "; ".join(res) + f". {len(rows)} rows, {len(rows) - len(ok)} failed.\n")

    # --- the table of every row -----------------------------------------------------------
    vcols = [v[0] for v in sw.vary]
    bcols = [sw.bisect["name"], sw.bisect["name"] + "_fail", "bisect_result", "bisect_failed"] if sw.bisect else []
    cols = vcols + bcols + sw.outputs
    body = []
    for r in rows:
        cells = [r.get(c, "") for c in vcols]
        if sw.bisect:
            v, res_ = r.get(sw.bisect["name"], ""), r.get("bisect_result", "")
            shown = f">= {v}" if res_ == "lower_bound" else f"< {sw.bisect['from']}" if res_ == "none" else v
            cells += [shown, r.get(sw.bisect["name"] + "_fail", ""), res_, r.get("bisect_failed", "-")]
        cells += [fmt(r.get(c, ""), c) for c in sw.outputs]
        body.append(cells)
    md += table(cols, body) + [""]
    if sw.bisect:
        lb = [r for r in rows if r.get("bisect_result") == "lower_bound"]
        dv = [r for r in rows if num(r.get("bisect_failed")) > 0]
        if dv:
            md.append("**Diverged runs** (a run that fails counts as not passing, so these limits may be set by the "
                      "simulation rather than the machine): " + ", ".join(
                          f"{case_label(vcols, [r[c] for c in vcols])} ({r['bisect_failed']} of {r['bisect_runs']} runs)" for r in dv) + ".\n")
        md.append(f"Bisection resolution {sw.bisect['resolution']} (the true limit lies between `{sw.bisect['name']}` "
                  f"and `{sw.bisect['name']}_fail`). "
                  + (f"{len(lb)} case(s) passed at the top of the range: lower bounds, marked >=." if lb else
                     "No case reached the top of the range.") + "\n")

    # --- bisection bars -------------------------------------------------------------------------
    if sw.bisect and ok:
        bn = sw.bisect["name"]
        first = sw.vary[0][0] if sw.vary else None
        keys, groups = sw.cases(ok, exclude=(first,) if first else ())
        cats = sw.vary[0][1] if sw.vary else ["all"]
        dat = os.path.join(outdir, f"{sw.name}_bisect.dat")
        with open(dat, "w") as f:
            for c in cats:
                vals = []
                for g in groups.values():
                    r = next((r for r in g if not first or r[first] == c), None)
                    vals.append(num(r.get(bn)) if r and r.get("bisect_result") != "none" else 0.0)
                    vals.append(1 if r and r.get("bisect_result") == "lower_bound" else 0)
                f.write(f'"{c}" ' + " ".join(f"{v:g}" for v in vals) + "\n")
        plots = []
        for i, k in enumerate(groups):
            plots.append(f"'{dat}' using {2 + 2 * i}:xtic(1) title '{case_label(keys, k)}'")
        png = f"{sw.name}_bisect.png"
        top = float(sw.bisect["to"])
        if any(r.get("bisect_result") == "lower_bound" for r in ok):
            plots.append(f"{top:g} with lines dashtype 2 lc rgb 'gray' title 'top of the range: bars here are lower bounds'")
            yr = f"[0:{1.1 * top:g}]"
        else:
            yr = "[0:*]"
        gnuplot(term(os.path.join(outdir, png)) + f"""set style data histograms; set style histogram clustered gap 1
set style fill solid 0.8 border -1; set yrange {yr}; set grid y; set key below font ',9'
set ylabel '{label(bn)}, bisection to {sw.bisect['resolution']}'; set xtics rotate by -30
set xlabel '{label(first) if first else ""}'
set title '{sw.name}: steepest passing {bn.split('.')[-1]} ({sw.bisect['pass']})'
plot {', '.join(plots)}
""")
        md.append(f"![{sw.name}]({png})\n")

    # --- grid: steepest passing value, lower bound flag ------------------------------------
    num_vary = [v for v in sw.vary if len(v[1]) >= 3 and all(not math.isnan(num(x)) for x in v[1])]
    if not sw.bisect and "climbed" in sw.outputs and num_vary:
        n, vals, step = num_vary[-1]
        keys, groups = sw.cases(ok, exclude=(n,))
        md.append(f"Steepest `{n}` with climbed = 1 on the grid ({'step ' + format(step, 'g') if step else 'values ' + ' '.join(vals)}):\n")
        body = []
        for k, g in groups.items():
            best = [num(r[n]) for r in g if r.get("climbed") == "1"]
            top = max(num(x) for x in vals)
            b = max(best) if best else None
            body.append([case_label(keys, k), "none" if b is None else (f">= {b:g} (lower bound: top of the grid)" if b == top else f"{b:g}")])
        md += table(["case", n], body) + [""]

    # --- grid line plots --------------------------------------------------------------------------
    if not sw.bisect and num_vary and ok:
        n = num_vary[-1][0]
        keys, groups = sw.cases(ok, exclude=(n,))
        pts_ok = ok
        if "steady_draft_N" in sw.outputs:
            # Load-car points: only where the car held its set speed (5 %); the pull-slip curves.
            held = [r for r in ok if n != "schedule.load_speed_kmh" or "steady_speed_kmh" not in r
                    or abs(num(r["steady_speed_kmh"]) - num(r[n])) <= 0.05 * num(r[n])]
            if len(held) < len(ok):
                md.append(f"Load-car points where the steady speed missed the set speed by more than 5 % (not steady, left "
                          f"out of the curves): " + ", ".join(f"{case_label(vcols, [r[c] for c in vcols])} "
                          f"({fmt(r['steady_speed_kmh'])} km/h)" for r in ok if r not in held) + ".\n")
            pts_ok = held
            keys, groups = sw.cases(held, exclude=(n,))
            pairs = [(s_, y) for s_ in ("steady_slip_rear", "steady_slip_front") if s_ in sw.outputs
                     for y in ("steady_draft_N", "fuel_per_drawbar_work_l_per_kNkm") if y in sw.outputs]
        else:
            pairs = [(n, o) for o in sw.outputs if len({r.get(o) for r in ok}) > 1 and not math.isnan(num(ok[0].get(o)))]
        for x, y in pairs:
            dat = os.path.join(outdir, f"{sw.name}_{x.split('.')[-1]}_{y}.dat")
            plots, ys = [], []
            with open(dat, "w") as f:
                i = 0
                for k, g in groups.items():
                    pts = sorted((num(r[x]) * unit(x)[1], num(r[y]) * unit(y)[1]) for r in g)
                    pts = [p for p in pts if not (math.isnan(p[0]) or math.isnan(p[1]) or (y.startswith("fuel_per") and p[1] == 0))]
                    if not pts or all(abs(p[0]) < 1e-9 for p in pts): continue
                    for px, py in pts: f.write(f"{px:g} {py:g}\n")
                    f.write("\n\n")
                    ys += [p[1] for p in pts]
                    plots.append(f"'{dat}' index {i} with linespoints title '{case_label(keys, k)}'")
                    i += 1
            if not plots: continue
            png = f"{sw.name}_{x.split('.')[-1]}_{y}.png"
            yr = "[0:*]" if min(ys) >= 0 else "[*:*]"
            gnuplot(term(os.path.join(outdir, png), 800, 620) + f"""set grid; set key below font ',9'; set yrange {yr}
set xlabel '{label(x)}'; set ylabel '{label(y)}'; set title '{sw.name}: {y} vs {x}'
plot {', '.join(plots)}
""")
            md.append(f"![{sw.name} {y} vs {x}]({png})")
        md.append("")

    # --- draft traces cut at the stall ----------------------------------------------------------
    if sw.timeseries and ok:
        plots, dats = [], []
        for r in ok:
            ts = os.path.join(results, sw.name, "runs", r["name"], "timeseries.csv")
            if not os.path.exists(ts): continue
            t = list(csv.DictReader(open(ts)))
            if not t or "draft_force_N" not in t[0]: continue
            demand = [num(s["blade_force_N"]) for s in t[1:]]  # t = 0 is the settled state, before the schedule
            if max(demand) - min(demand) <= 0: continue  # a draft ramp, not a constant load
            moved, cut = False, []
            for s in t:
                v = num(s["vehicle_speed_kmh"])
                if v > STALL_KMH: moved = True
                elif moved: break
                cut.append(s)
            dat = os.path.join(outdir, f"{sw.name}_trace_{r['name']}.dat")
            with open(dat, "w") as f:
                for s in cut: f.write(f"{100 * num(s['slip_rear']):g} {100 * num(s['slip_front']):g} {num(s['draft_force_N']) / 1e3:g}\n")
            lab = case_label(vcols, [r[c] for c in vcols])
            plots.append(f"'{dat}' using 1:3 with lines title '{lab} rear'")
            if r.get("hydraulics.config", "none") != "none":
                plots.append(f"'{dat}' using 2:3 with lines dashtype 2 title '{lab} front'")
        if plots:
            png = f"{sw.name}_traces.png"
            gnuplot(term(os.path.join(outdir, png), 900, 680) + f"""set grid; set key below font ',9'; set yrange [0:*]; set xrange [0:100]
set xlabel 'wheel slip [%]'; set ylabel 'draft_force_N [kN]'
set title '{sw.name}: draft vs slip, each run up to its stall (speed < {STALL_KMH} km/h)'
plot {', '.join(plots)}
""")
            md.append(f"![{sw.name} traces]({png})\n")

    # --- configuration comparison ----------------------------------------------------------------
    if "hydraulics.config" in vcols and ok and not sw.bisect and not num_vary:
        cfgs = next(v[1] for v in sw.vary if v[0] == "hydraulics.config")
        keys, groups = sw.cases(ok, exclude=("hydraulics.config",))
        md.append(f"Configurations side by side ({', '.join(cfgs)}):\n")
        body = []
        for k, g in groups.items():
            by = {r["hydraulics.config"]: r for r in g}
            for o in sw.outputs:
                body.append([case_label(keys, k), label(o)] + [fmt(by[c].get(o, ""), o) if c in by else "-" for c in cfgs])
        md += table(["case", "output"] + cfgs, body, ["case", "output"] + cfgs) + [""]
    return md

def main(argv):
    md_path = img = None
    while argv and argv[0] in ("--md", "--img"):
        if len(argv) < 2: sys.exit(__doc__)
        if argv[0] == "--md": md_path = argv[1]
        else: img = argv[1]
        argv = argv[2:]
    if len(argv) < 2: sys.exit(__doc__)
    results, sweeps = argv[0], argv[1:]
    md_path = md_path or os.path.join(results, "report.md")
    md_dir = os.path.dirname(os.path.abspath(md_path))
    outdir = os.path.abspath(img) if img else md_dir
    os.makedirs(outdir, exist_ok=True)
    rel = os.path.relpath(outdir, md_dir)
    md = ["# grader-sim experiments\n", "Generated by `scenarios/experiments/report.py` (rerun everything: "
          "`scripts/run_experiments.sh -d`) from the sweep files and their `sweep.csv` results. Units are in the "
          "column names; forces are shown in kN and slips in %.\n"]
    # A hand-written reading of the results beside the report (<name>-findings.md), linked if there.
    stem = os.path.splitext(os.path.basename(md_path))[0]
    if os.path.exists(os.path.join(md_dir, stem + "-findings.md")):
        md.append(f"What the results say, and which conclusions changed: [{stem}-findings.md]({stem}-findings.md).\n")
    for p in sweeps:
        sw = Sweep(p)
        csvp = os.path.join(results, sw.name, "sweep.csv")
        if not os.path.exists(csvp):
            md.append(f"## {sw.name}\n\nNo results ({csvp} missing).\n")
            continue
        md += report_sweep(sw, list(csv.DictReader(open(csvp))), outdir, results)
    for f in os.listdir(outdir):
        if f.endswith(".dat"): os.remove(os.path.join(outdir, f))
    text = "\n".join(md) + "\n"
    if img:  # a folder of its own: plots an earlier report made and this one did not are stale
        for f in os.listdir(outdir):
            if f.endswith(".png") and f"({f})" not in text: os.remove(os.path.join(outdir, f))
    if rel != ".": text = re.sub(r"\]\(([^)/]+\.png)\)", lambda m: f"]({rel}/{m.group(1)})", text)
    open(md_path, "w").write(text)
    print(md_path)

if __name__ == "__main__":
    main(sys.argv[1:])
