#!/usr/bin/env python3
"""The AWD envelope corpus (docs/envelope.md, docs/events.md): a seeded generator of scenarios
across the machine's operating envelope, and the report of their run events.

  scripts/envelope.py generate DIR [--seed 1] [--count 300] [--subset]
      writes DIR/env_NNNN_<family>.xml and DIR/envelope.xml, a sweep over them
      (`<vary name="scenario">`): `grader-sim sweep DIR/envelope.xml -j 2 -o OUT`, or sharded on
      Slurm (scripts/slurm/sweep.sbatch). --subset keeps every 5th scenario (the ctest label
      `envelope`: ~60 scenarios, every family).
  scripts/envelope.py report OUT/sweep.csv [--out docs/envelope.md] [--commit C]
      event counts by kind and by family, and every defect event (from OUT/runs/*/events.csv).

The same seed gives the same files, byte for byte. Families are generated round-robin, so every
subset of every k-th scenario spans all of them.
"""
import argparse
import csv
import datetime
import os
import random
import re
import sys

SURFACES = ["concrete", "dry_clay_loam", "wet_clay_loam", "rutted_clay", "quarry", "loose_gravel",
            "dry_sand", "wet_sand", "packed_snow", "ice"]
CONFIGS = ["single_pump_divider", "dual_pump_pto"]


def terrain(rng, grade=None, surface=None, right=None):
    surface = surface or rng.choice(SURFACES)
    grade = rng.choice([-25, -15, -8, 0, 0, 5, 10, 15, 20, 30]) if grade is None else grade
    kind = "flat" if grade == 0 else "slope"
    g = f' grade_percent="{grade}"' if grade != 0 else ""
    r = f' surface_right="{right}"' if right else ""
    return f'<terrain type="{kind}"{g} surface="{surface}"{r}/>', grade, surface


def throttle_rows(rng, gear, awd_at=0.0):
    """A throttle profile: a step, a ramp or a lift-off and back."""
    th = rng.choice([40, 60, 80, 100])
    prof = rng.choice(["step", "ramp", "liftoff"])
    awd = f' awd="{1 if awd_at == 0 else 0}"'
    rows = [f'<at t="0" gear="{gear}" throttle="0" mode="work"{awd}/>']
    if prof == "step":
        rows += [f'<at t="0.5" throttle="0"/>', f'<at t="0.5" throttle="{th}"/>']
    elif prof == "ramp":
        rows += [f'<at t="0.5" throttle="0"/>', f'<at t="3.5" throttle="{th}"/>']
    else:
        rows += [f'<at t="0.5" throttle="0"/>', f'<at t="0.5" throttle="{th}"/>', f'<at t="5" throttle="{th}"/>',
                 '<at t="5" throttle="0"/>', '<at t="7" throttle="0"/>', f'<at t="7" throttle="{th}"/>']
    if awd_at > 0:
        rows.append(f'<at t="{awd_at}" awd="1"/>')
    return rows, f"{prof}{th}"


def fam_straight(rng):
    t, grade, surf = terrain(rng)
    gear = rng.choice([1, 2, 3, 4])
    rows, prof = throttle_rows(rng, gear)
    return 12, t, rows, "", f"F{gear} {prof} {grade}% {surf}"


def fam_reverse(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([-10, 0, 0, 8, 15]))
    gear = rng.choice([-1, -2, -3])
    rows, prof = throttle_rows(rng, gear)
    return 12, t, rows, "", f"R{-gear} {prof} {grade}% {surf}"


def fam_turn(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 0, 5, 10]), surface=rng.choice(["dry_clay_loam", "concrete", "quarry", "wet_clay_loam"]))
    steer = rng.choice([10, 15, 20, 25]) * rng.choice([1, -1])
    turn_in = rng.choice([0.5, 4.0])
    draft = rng.choice([0, 0, 30000, 60000])
    during = rng.random() < 0.5
    rows = [f'<at t="0" gear="1" throttle="60" mode="work" awd="{0 if during else 1}" steer_deg="0" blade_force_N="0"/>',
            f'<at t="1" steer_deg="0" blade_force_N="0"/>',
            f'<at t="{1 + turn_in}" steer_deg="{steer}" blade_force_N="{draft}"/>']
    if during:
        rows.append(f'<at t="{1 + turn_in / 2}" awd="1"/>')
    return 16, t, rows, "", f"steer {steer} in {turn_in}s draft {draft // 1000}kN {'during' if during else 'before'}"


def fam_draft(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 0, 5, 10]), surface=rng.choice(["dry_clay_loam", "rutted_clay", "loose_gravel", "concrete"]))
    draft = rng.choice([20000, 40000, 60000, 80000])
    gear = rng.choice([1, 2])
    rows = [f'<at t="0" gear="{gear}" throttle="100" mode="work" awd="1" blade_force_N="0"/>',
            f'<at t="2" blade_force_N="0"/>', f'<at t="5" blade_force_N="{draft}"/>']
    return 12, t, rows, "", f"F{gear} draft {draft // 1000}kN {grade}% {surf}"


def fam_loadcar(rng):
    t, grade, surf = terrain(rng, grade=0, surface=rng.choice(["concrete", "dry_clay_loam", "wet_clay_loam"]))
    v = rng.choice([1, 2, 3])
    rows = [f'<at t="0" gear="1" throttle="100" mode="work" awd="1" load_speed_kmh="{v}"/>']
    return 14, t, rows, "", f"load car {v} km/h {surf}"


def fam_obstacle(rng):
    t, grade, surf = terrain(rng, grade=0, surface=rng.choice(["dry_clay_loam", "concrete", "quarry"]))
    h = rng.choice([0.1, 0.2, 0.3])
    side = rng.choice([1.25, -1.25])
    rows = [f'<at t="0" gear="1" throttle="70" mode="work" awd="1"/>']
    obst = f'<obstacle x_m="10" y_m="{side}" length_m="0.8" width_m="0.8" height_m="{h}"/>'
    return 14, t, rows, obst, f"block {h} m {'left' if side > 0 else 'right'} {surf}"


def fam_shuttle(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 0, 5]), surface=rng.choice(["dry_clay_loam", "concrete", "wet_clay_loam"]))
    th = rng.choice([50, 70, 100])
    at = rng.choice([4, 6])
    rows = [f'<at t="0" gear="1" throttle="{th}" mode="work" awd="1"/>', f'<at t="{at}" gear="-1"/>',
            f'<at t="{at + 6}" gear="1"/>']
    return 16, t, rows, "", f"F1-R1-F1 at {at}s throttle {th} {surf}"


def fam_shift(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 0, 5]), surface=rng.choice(["dry_clay_loam", "concrete"]))
    draft = rng.choice([0, 15000, 30000])
    rows = [f'<at t="0" gear="1" throttle="100" mode="work" awd="1" blade_force_N="{draft}"/>',
            '<at t="3" gear="2"/>', '<at t="6" gear="3"/>', '<at t="9" gear="4"/>']
    return 13, t, rows, "", f"F1-F4 upshifts draft {draft // 1000}kN {grade}% {surf}"


def fam_creep(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 0, 5, 10]), surface=rng.choice(["dry_clay_loam", "concrete", "wet_clay_loam"]))
    a, b = rng.choice([30, 50, 100]), rng.choice([0, 20, 60])
    rows = ['<at t="0" gear="0" throttle="0" mode="creep" direction="1"/>', f'<at t="1" throttle="0"/>',
            f'<at t="1" throttle="{a}"/>', f'<at t="7" throttle="{a}"/>', f'<at t="7" throttle="{b}"/>']
    return 13, t, rows, "", f"creep {a}->{b} % {grade}% {surf}"


def fam_splitmu(rng):
    t, grade, surf = terrain(rng, grade=rng.choice([0, 5, 10, 15]), surface=rng.choice(["dry_clay_loam", "concrete"]),
                             right=rng.choice(["ice", "packed_snow", "wet_sand"]))
    lock = rng.choice([0, 1])
    rows = [f'<at t="0" gear="1" throttle="100" mode="work" awd="1" diff_lock="{lock}"/>']
    return 12, t, rows, "", f"split-mu {grade}% {surf}/right low, diff lock {lock}"


def fam_hillstart(rng):
    grade = rng.choice([5, 10, 15, 20])
    t, grade, surf = terrain(rng, grade=grade, surface=rng.choice(["dry_clay_loam", "concrete", "wet_clay_loam"]))
    rows = ['<at t="0" gear="1" throttle="100" mode="work" awd="1" hill_start="1"/>']
    return 12, t, rows, "", f"hill start {grade}% {surf}"


FAMILIES = [("straight", fam_straight), ("reverse", fam_reverse), ("turn", fam_turn), ("draft", fam_draft),
            ("loadcar", fam_loadcar), ("obstacle", fam_obstacle), ("shuttle", fam_shuttle), ("shift", fam_shift),
            ("creep", fam_creep), ("splitmu", fam_splitmu), ("hillstart", fam_hillstart)]


def generate(out, seed, count, subset):
    os.makedirs(out, exist_ok=True)
    rng = random.Random(seed)
    names = []
    for i in range(count):
        fam, fn = FAMILIES[i % len(FAMILIES)]
        duration, terr, rows, extra, what = fn(rng)
        config = rng.choice(CONFIGS)
        mass = rng.choice([12000, 14000, 16000, 18000, 20000, 22000])
        keep = not subset or i % 5 == 0
        if not keep:
            continue
        name = f"env_{i:04d}_{fam}"
        rows = sorted(rows, key=lambda r: float(re.search(r't="([0-9.]+)"', r).group(1)))  # stable: steps keep order
        body = "\n".join(f"    {r}" for r in rows)
        xml = (f"<!-- envelope corpus, seed {seed}, #{i}: {fam}: {what}, {config}, {mass} kg -->\n"
               f'<scenario name="{name}" duration="{duration}" timestep="0.002" output_dt="0.01">\n'
               f"  {terr}\n" + (f"  {extra}\n" if extra else "") +
               f'  <hydraulics config="{config}"/>\n'
               f'  <param name="vehicle.mass_kg" value="{mass}"/>\n'
               f"  <schedule>\n{body}\n  </schedule>\n</scenario>\n")
        with open(os.path.join(out, name + ".xml"), "w") as f:
            f.write(xml)
        names.append(name + ".xml")
    values = " ".join(names)
    with open(os.path.join(out, "envelope.xml"), "w") as f:
        f.write(f'<!-- the envelope corpus, seed {seed}: {len(names)} scenarios (scripts/envelope.py) -->\n'
                f'<sweep name="envelope">\n  <vary name="scenario" values="{values}"/>\n'
                '  <output column="max_speed_kmh"/><output column="distance_m"/><output column="rollback_m"/>\n'
                '  <output column="hydraulic_efficiency"/>\n</sweep>\n')
    print(f"wrote {len(names)} scenarios and {out}/envelope.xml (seed {seed})")


def family_of(name):
    # env_NNNN_<family>.xml, or a sweep run's <value>
    base = os.path.basename(name)
    parts = base.replace(".xml", "").split("_", 2)
    return parts[2] if len(parts) == 3 else "?"


def report(sweep_csv, out, commit):
    rows = list(csv.DictReader(open(sweep_csv)))
    kinds = [c[len("events_"):] for c in rows[0].keys() if c.startswith("events_") and c != "events_defects"] if rows else []
    fams = {}
    for r in rows:
        f = family_of(r["scenario"])
        d = fams.setdefault(f, {"runs": 0, "failed": 0, "defects": 0, "with_defects": 0, **{k: 0 for k in kinds}})
        d["runs"] += 1
        if r["complete"] != "1":
            d["failed"] += 1
            continue
        n = int(r["events_defects"] or 0)
        d["defects"] += n
        d["with_defects"] += n > 0
        for k in kinds:
            d[k] += int(r["events_" + k] or 0)
    base = os.path.dirname(os.path.abspath(sweep_csv))
    defects = []
    for r in rows:
        p = os.path.join(base, "runs", r["name"], "events.csv")
        if os.path.exists(p):
            for e in csv.DictReader(open(p)):
                if e["defect"] == "1":
                    defects.append((r["scenario"], e))
    shown = [k for k in kinds if k != "awd_state"]
    total = {k: sum(d[k] for d in fams.values()) for k in shown + ["runs", "failed", "defects", "with_defects"]}
    lines = ["# The AWD envelope: run events across the operating envelope", "",
             f"Generated by `scripts/envelope.py` (seed 1, {total['runs']} scenarios, every family) and run as one sweep; "
             f"{datetime.date.today().isoformat()}, commit {commit}. Regenerate: see docs/events.md. "
             "Counts are events (docs/events.md); a *defect* is one of the defect rules there.", "",
             f"**{total['defects']} defect events in {total['with_defects']} of {total['runs']} runs; "
             f"{total['failed']} runs failed.**", "",
             "| family | runs | failed | runs with defects | defects | " + " | ".join(shown) + " |",
             "|---|" + "---|" * (4 + len(shown))]
    for f in sorted(fams):
        d = fams[f]
        lines.append(f"| {f} | {d['runs']} | {d['failed']} | {d['with_defects']} | {d['defects']} | " +
                     " | ".join(str(d[k]) for k in shown) + " |")
    lines.append(f"| **all** | {total['runs']} | {total['failed']} | {total['with_defects']} | {total['defects']} | " +
                 " | ".join(str(total[k]) for k in shown) + " |")
    lines += ["", "## Defect events", ""]
    if not defects:
        lines.append("None.")
    else:
        lines += ["| scenario | start [s] | kind | where | tag | peak | explanation |", "|---|---|---|---|---|---|---|"]
        for sc, e in defects:
            lines.append(f"| {sc} | {e['start_s']} | {e['kind']} | {e['where']} | {e['tag']} | {e['peak']} {e['peak_unit']} | {e['explanation']} |")
    text = "\n".join(lines) + "\n"
    if out:
        with open(out, "w") as f:
            f.write(text)
        print(f"wrote {out}")
    else:
        sys.stdout.write(text)
    return total["defects"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate")
    g.add_argument("dir")
    g.add_argument("--seed", type=int, default=1)
    g.add_argument("--count", type=int, default=330)
    g.add_argument("--subset", action="store_true")
    r = sub.add_parser("report")
    r.add_argument("sweep_csv")
    r.add_argument("--out")
    r.add_argument("--commit", default="?")
    a = ap.parse_args()
    if a.cmd == "generate":
        generate(a.dir, a.seed, a.count, a.subset)
    else:
        report(a.sweep_csv, a.out, a.commit)


if __name__ == "__main__":
    main()
