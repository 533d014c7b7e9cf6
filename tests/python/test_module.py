# The grader_sim module's contract (issue 17, docs/python.md): its record equals the CLI's
# timeseries.csv, set_inputs acts as the same schedule row would, bad input raises InputError with
# the CLI's message, a divergence raises SimulationError with the CLI's time and cause, run() and
# sweep() write the CLI's bytes, and stepping releases the GIL. About 15 s in Release.
import csv
import filecmp
import json
import os
import threading
import time

import numpy as np
import pytest

import grader_sim
from conftest import SCENARIOS, cli, printed, read_csv

SIM1 = os.path.join(SCENARIOS, "sim1.xml")

# A short drive: 3 s in F2 with AWD, on the single-pump circuit under the ECU.
SHORT = """<scenario name="short" duration="3">
  <hydraulics config="single_pump_divider"/>
  <schedule><at t="0" gear="2" throttle="50" awd="1"/></schedule>
</scenario>
"""


def assert_record_prints_as_csv(rec, csv_path):
    """Every value of the module's record, printed with the CSV's format, is the CSV's text."""
    header, rows = read_csv(csv_path)
    assert header == grader_sim.columns()
    # A dict holds each name once: the CSV prints wheel_speed_fl/fr_rpm twice (the contract's
    # columns, then the per-wheel block), the same value both times.
    assert list(rec.keys()) == list(dict.fromkeys(header))
    fmts = grader_sim.column_formats()
    assert all(len(a) == len(rows) for a in rec.values()), (len(rows), len(rec["t_s"]))
    for j, name in enumerate(header):
        got = [printed(fmts[name], v) for v in rec[name]]
        want = [r[j] for r in rows]
        assert got == want, name


def test_record_of_sim1_equals_cli_timeseries(tmp_path):
    # Thesis Simulation 1 through the CLI and through the module: the same rows, every column
    # the same to the printed digits (exact: both come from one column table and one stepping).
    rc, _, err = cli("run", SIM1, "-q", "-o", str(tmp_path / "cli"))
    assert rc == 0, err
    sim = grader_sim.Simulation(SIM1)
    sim.settle()
    sim.run_until(sim.duration)
    rec = sim.record()
    assert_record_prints_as_csv(rec, tmp_path / "cli" / "timeseries.csv")
    # signals() is the last row, under the same names.
    sig = sim.signals()
    assert list(sig) == list(rec)
    assert all(sig[k] == rec[k][-1] for k in sig)
    assert sim.time == pytest.approx(25.0, abs=1e-9)
    assert rec["t_s"][0] == 0.0 and len(rec["t_s"]) == 2501  # t = 0 and every 0.01 s to 25 s


def test_from_string_is_the_file(write):
    # Same text from a file and from a string: the same record, bit for bit.
    a = grader_sim.Simulation(write("short.xml", SHORT))
    b = grader_sim.Simulation.from_string(SHORT)
    for s in (a, b):
        s.run_until(0.5)  # settles first on its own
    ra, rb = a.record(), b.record()
    assert all(np.array_equal(ra[k], rb[k]) for k in ra)
    assert a.name == b.name == "short" and a.timestep == 0.002 and a.output_dt == 0.01


# The same operator actions once as schedule rows (two rows at one time make a step) and once
# from Python. The steps fall midway between physics steps (1.001 s, 2.001 s) so that "the first
# step at or after" is the same step for both.
SCHEDULED = """<scenario name="sched" duration="3">
  <hydraulics config="single_pump_divider"/>
  <schedule>
    <at t="0" gear="2" throttle="40" awd="0"/>
    <at t="1.001" throttle="40"/>
    <at t="1.001" throttle="80" gear="3" awd="1" steer_deg="10" blade_force_N="20000"/>
    <at t="2.001" brake="0"/>
    <at t="2.001" brake="50" inching="30"/>
  </schedule>
</scenario>
"""
LIVE = """<scenario name="sched" duration="3">
  <hydraulics config="single_pump_divider"/>
  <schedule><at t="0" gear="2" throttle="40" awd="0"/></schedule>
</scenario>
"""


def test_set_inputs_acts_as_the_schedule_row():
    ref = grader_sim.Simulation.from_string(SCHEDULED)
    ref.run_until(3.0)
    live = grader_sim.Simulation.from_string(LIVE)
    live.run_until(1.001)
    live.set_inputs(throttle=80, gear=3, awd=True, steer_deg=10, blade_force_N=20000)
    live.run_until(2.001)
    live.set_inputs(brake=50, inching=30)  # merged: the earlier channels stay overridden
    live.run_until(3.0)
    a, b = ref.record(), live.record()
    # Exactly equal: the same inputs reach the same step of the same deterministic model.
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    # ...and the inputs did change the run (so equality is not trivial).
    t = a["t_s"]
    assert a["throttle_pct"][t < 1.0].max() == 40 and a["throttle_pct"][t > 1.01].min() == 80
    assert a["awd_button"][-1] == 1 and a["steer_cmd_deg"][-1] == 10 and a["brake_pct"][-1] == 50
    assert abs(a["articulation_deg"][-1]) > 5  # the frame followed the steering command


def test_set_inputs_steers_and_leans_the_front_wheels():
    # issue 28: wheel steer and lean are inputs of their own beside the articulation (steer_deg).
    s = grader_sim.Simulation.from_string(LIVE)
    s.run_until(0.5)
    s.set_inputs(wheel_steer_deg=20, lean_deg=-10)
    s.run_until(2.0)
    sig = s.signals()
    assert sig["wheel_steer_cmd_deg"] == 20 and sig["lean_cmd_deg"] == -10
    assert abs(sig["wheel_steer_deg"] - 20) < 1.0  # the knuckle servos followed (0.18 deg of flex measured)
    # The lean cylinders are position servos of 5e4 N m/rad carrying the axle's load on one edge
    # (models/grader.xml; 2.4 deg off here): the wheels lean the asked way, within 3.5 deg.
    for w in ("lean_fl_deg", "lean_fr_deg"):
        assert -10 - 3.5 < sig[w] < -10 + 3.5, (w, sig[w])
    # A separate input: the articulation stays commanded at 0; the steered wheels' side forces wind
    # its servo (1e6 N m/rad) by about 1 deg in the turn.
    assert sig["steer_cmd_deg"] == 0 and abs(sig["articulation_deg"]) < 2.0
    with pytest.raises(ValueError, match=r"wheel_steer_deg out of range \(got 40, expected -35 \.\. 35\)"):
        s.set_inputs(wheel_steer_deg=40)


def test_clear_inputs_hands_back_to_the_schedule():
    s = grader_sim.Simulation.from_string(SCHEDULED)
    s.settle()
    s.set_inputs(throttle=0)
    s.run_until(0.5)
    assert s.signals()["throttle_pct"] == 0
    s.clear_inputs()
    s.step()
    assert s.signals()["throttle_pct"] == 40


def test_set_inputs_rejects_what_a_schedule_row_rejects():
    s = grader_sim.Simulation.from_string(SHORT)
    with pytest.raises(ValueError, match=r"steer_deg out of range \(got 40, expected -25 \.\. 25\)"):
        s.set_inputs(steer_deg=40)
    with pytest.raises(ValueError, match=r"throttle out of range"):
        s.set_inputs(throttle=float("nan"))
    with pytest.raises(ValueError, match=r"unknown mode"):
        s.set_inputs(mode="fast")
    with pytest.raises(TypeError):
        s.set_inputs(70)  # keywords only


BAD = """<scenario name="bad" duration="3">
  <schedule>
    <at t="0" gear="2" throttle="150"/>
  </schedule>
</scenario>
"""


def test_bad_input_raises_input_error_with_the_cli_message(write):
    path = write("bad.xml", BAD)
    rc, out, err = cli("run", path, "-q", "-o", os.path.join(os.path.dirname(path), "out"))
    assert rc == 2 and out == ""
    with pytest.raises(grader_sim.InputError) as e:
        grader_sim.Simulation(path)
    assert str(e.value) + "\n" == err
    assert str(e.value).startswith(path + ":3: throttle")
    with pytest.raises(grader_sim.InputError, match=r"^<string>:3: throttle"):
        grader_sim.Simulation.from_string(BAD)
    with pytest.raises(grader_sim.InputError) as e2:
        grader_sim.run(path, os.path.join(os.path.dirname(path), "out"))
    assert str(e2.value) + "\n" == err
    assert not os.path.exists(os.path.join(os.path.dirname(path), "out"))  # nothing written
    assert issubclass(grader_sim.InputError, ValueError)


# Runs away in top gear: sim.max_dof_speed set low so that the wheels pass it (as
# tests/cli/test_divergence.cpp does through the CLI).
RUNAWAY = """<scenario name="runaway" duration="60">
  <param name="sim.max_dof_speed" value="10"/>
  <schedule><at t="0" gear="6" throttle="100"/></schedule>
</scenario>
"""


def test_divergence_raises_simulation_error_with_time_and_cause(write, tmp_path):
    path = write("runaway.xml", RUNAWAY)
    rc, _, err = cli("run", path, "-q", "-o", str(tmp_path / "cli"))
    assert rc == 3
    s = grader_sim.Simulation(path)
    with pytest.raises(grader_sim.SimulationError) as e:
        s.run_until(60)
    assert str(e.value) + "\n" == err
    assert e.value.cause.startswith("runaway velocity")
    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert e.value.t_s == pytest.approx(summary["failure"]["t_s"], abs=1e-12)
    assert 1.0 < e.value.t_s < 60.0
    assert isinstance(e.value, RuntimeError)


def test_run_writes_the_cli_files(write, tmp_path):
    path = write("short.xml", SHORT)
    rc, _, err = cli("run", path, "-q", "-o", str(tmp_path / "cli"))
    assert rc == 0, err
    summary = grader_sim.run(path, str(tmp_path / "py"))
    assert filecmp.cmp(tmp_path / "cli" / "timeseries.csv", tmp_path / "py" / "timeseries.csv", shallow=False)
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert summary == json.loads((tmp_path / "py" / "summary.json").read_text())
    assert set(summary) == set(cli_summary)
    # The CSV bytes are the same; the summary's full-precision figures may differ in the last
    # bit between the Python process and the CLI (1 ulp in distance_m seen since the AWD
    # controller's engagement states; the same ulp shows between the in-simulation and the
    # replayed controller, cause not found yet): 1e-12 relative.
    for k in ("distance_m", "max_speed_kmh", "final_x_m"):
        assert summary[k] == pytest.approx(cli_summary[k], rel=1e-12, abs=1e-12), k
    for k in ("steps", "complete"):
        assert summary[k] == cli_summary[k], k


def test_sweep_writes_the_cli_sweep_csv(write, tmp_path):
    write("base.xml", SHORT.replace('duration="3"', 'duration="1"'))
    sweep = write("sw.xml", """<sweep name="sw" base="base.xml">
  <vary name="schedule.throttle" values="30 60"/>
  <vary name="hydraulics.config" values="none single_pump_divider"/>
  <output column="max_speed_kmh"/><output column="distance_m"/>
</sweep>
""")
    rc, _, err = cli("sweep", sweep, "-j", "2", "-q", "-o", str(tmp_path / "cli"))
    assert rc == 0, err
    r = grader_sim.sweep(sweep, jobs=1, out_dir=str(tmp_path / "py"))
    assert (r["runs_total"], r["runs_done"], r["runs_failed"]) == (4, 4, 0)
    assert filecmp.cmp(tmp_path / "cli" / "sweep.csv", tmp_path / "py" / "sweep.csv", shallow=False)


def test_params_are_the_cli_params(write):
    path = write("heavy.xml", SHORT.replace("<schedule>", '<param name="vehicle.mass_kg" value="18000"/>\n  <schedule>'))
    rc, out, err = cli("params", path)
    assert rc == 0, err
    p = grader_sim.Simulation(path).params()
    assert p == json.loads(out)
    assert p["vehicle.mass_kg"] == 18000


def test_stepping_releases_the_gil():
    # While one thread is inside step(), another Python thread keeps running: it logs the
    # monotonic clock as fast as it can. Were the GIL held through the C++ loop, no entry could
    # fall inside the step's middle half; released, they arrive all through it.
    s = grader_sim.Simulation.from_string(SHORT)
    s.settle()
    stamps, done = [], threading.Event()

    def ticker():
        while not done.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    time.sleep(0.01)
    t0 = time.monotonic()
    s.step(1000)
    t1 = time.monotonic()
    done.set()
    th.join()
    lo, hi = t0 + 0.25 * (t1 - t0), t1 - 0.25 * (t1 - t0)
    assert any(lo < t < hi for t in stamps), (t1 - t0, len(stamps))


def test_events_are_the_cli_events_csv(write, tmp_path):
    """sim.events() after the whole run lists what the CLI's events.csv lists (docs/events.md)."""
    path = write("short.xml", SHORT)
    rc, _, err = cli("run", path, "-q", "-o", str(tmp_path / "cli"))
    assert rc == 0, err
    sim = grader_sim.Simulation(path)
    sim.run_until(sim.duration)
    ev = sim.events()
    with open(tmp_path / "cli" / "events.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(ev) == len(rows) > 0  # at least the controller engaging
    for e, r in zip(ev, rows):
        assert e["kind"] == r["kind"] and e["where"] == r["where"] and e["tag"] == r["tag"]
        assert "%.4f" % e["start_s"] == r["start_s"] and "%.4f" % e["end_s"] == r["end_s"]
        assert e["defect"] == (r["defect"] == "1") and e["explanation"] == r["explanation"]
