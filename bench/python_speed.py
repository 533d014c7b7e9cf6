#!/usr/bin/env python3
"""Real-time factor of the Python module stepping in blocks against the CLI's, on one scenario.

    PYTHONPATH=build python3 bench/python_speed.py [SCENARIO=scenarios/sim1.xml] [BLOCK=500] [REPEATS=3]

The CLI's figure is its own summary.json real_time_factor (its wall time includes settling and
writing the CSV; here settling and recording every column at output_dt are timed); each is
the best of REPEATS runs, alternated so that a busy machine slows both alike.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import grader_sim

scenario = sys.argv[1] if len(sys.argv) > 1 else "scenarios/sim1.xml"
block = int(sys.argv[2]) if len(sys.argv) > 2 else 500
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
binary = os.environ.get("GRADER_SIM_BIN", "build/grader-sim")

cli_rtf, py_rtf = [], []
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(repeats):
        subprocess.run([binary, "run", scenario, "-q", "-o", tmp], check=True)
        with open(os.path.join(tmp, "summary.json")) as f:
            cli_rtf.append(json.load(f)["real_time_factor"])
        sim = grader_sim.Simulation(scenario)
        n = round(sim.duration / sim.timestep)
        t0 = time.perf_counter()
        sim.settle()
        while sim.steps < n:
            sim.step(min(block, n - sim.steps))
        py_rtf.append(sim.duration / (time.perf_counter() - t0))
c, p = max(cli_rtf), max(py_rtf)
print(f"{scenario}: CLI {c:.2f}x real time, Python step({block}) {p:.2f}x: {100 * (p / c - 1):+.1f} %")
