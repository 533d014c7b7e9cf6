# The grader_sim module under misuse and interruption (issue 26, docs/python.md): paths as
# os.PathLike and never cut at a NUL byte, strict argument types, a failure that sticks, no
# signals before the machine has settled, a record that can be bounded or off, Ctrl-C inside a
# long step(), settle failures labelled as settle time. Run by ctest's python_module; ~5 s.
import os
import pathlib
import signal
import threading
import time

import pytest

import grader_sim
from conftest import SCENARIOS

SIM1 = os.path.join(SCENARIOS, "sim1.xml")
SHORT = """<scenario name="short" duration="3">
  <hydraulics config="single_pump_divider"/>
  <schedule><at t="0" gear="2" throttle="50" awd="1"/></schedule>
</scenario>
"""
RUNAWAY = """<scenario name="runaway" duration="60">
  <param name="sim.max_dof_speed" value="10"/>
  <schedule><at t="0" gear="6" throttle="100"/></schedule>
</scenario>
"""
# Slides down a 100 % slope on ice while settling (brakes on, 5 s): past sim.max_dof_speed
# before t = 0.
SETTLE_FAILS = """<scenario name="slide" duration="1">
  <param name="sim.max_dof_speed" value="10"/><param name="sim.settle_time_s" value="5"/>
  <terrain type="slope" grade_percent="100" surface="ice"/>
</scenario>
"""


def test_paths_are_pathlike_and_never_cut_at_nul(write, tmp_path):
    s = grader_sim.Simulation(pathlib.Path(SIM1))
    assert s.name == "sim1"
    summary = grader_sim.run(pathlib.Path(write("short.xml", SHORT)), tmp_path / "py")
    assert summary["complete"] is True and (tmp_path / "py" / "timeseries.csv").exists()
    with pytest.raises(ValueError, match="NUL"):
        grader_sim.Simulation(SIM1 + "\0ignored")
    with pytest.raises(ValueError, match="NUL"):
        grader_sim.run(write("short2.xml", SHORT), str(tmp_path / "a\0b"))
    with pytest.raises(TypeError):
        grader_sim.Simulation(SIM1.encode())
    with pytest.raises(TypeError):
        grader_sim.Simulation(42)


def test_set_inputs_types_are_strict():
    s = grader_sim.Simulation.from_string(SHORT)
    with pytest.raises(TypeError, match="gear: expected an int"):
        s.set_inputs(gear=True)
    with pytest.raises(TypeError, match="gear"):
        s.set_inputs(gear=2.0)
    with pytest.raises(ValueError, match=r"awd out of range \(got 2"):
        s.set_inputs(awd=2)
    with pytest.raises(TypeError, match="diff_lock"):
        s.set_inputs(diff_lock=0.5)
    with pytest.raises(TypeError, match="throttle: expected a number"):
        s.set_inputs(throttle=True)
    with pytest.raises(TypeError, match="mode"):
        s.set_inputs(mode=1)
    s.set_inputs(gear=3, awd=True, diff_lock=0, throttle=40)  # the right types still work
    s.step(1)
    sig = s.signals()
    assert sig["gear"] == 3 and sig["awd_button"] == 1 and sig["rear_diff_lock"] == 0


def test_a_failure_sticks(write):
    s = grader_sim.Simulation(write("runaway.xml", RUNAWAY))
    with pytest.raises(grader_sim.SimulationError) as first:
        s.run_until(60)
    t, steps = s.time, s.steps
    for again in (lambda: s.step(1), lambda: s.run_until(61), lambda: s.step(0)):
        with pytest.raises(grader_sim.SimulationError, match="create a new one") as e:
            again()
        assert e.value.t_s == first.value.t_s and e.value.cause.startswith(first.value.cause)
    assert (s.time, s.steps) == (t, steps)  # the broken state is not stepped again


def test_settle_failures_are_labelled_as_settle_time(write):
    s = grader_sim.Simulation(write("slide.xml", SETTLE_FAILS))
    with pytest.raises(grader_sim.SimulationError, match="while settling before t = 0") as e:
        s.settle()
    assert -5 < e.value.t_s < 0  # settle time: before the schedule's clock starts
    assert not s.settled
    with pytest.raises(grader_sim.SimulationError, match="create a new one"):
        s.settle()


def test_no_signals_before_the_machine_has_settled():
    s = grader_sim.Simulation.from_string(SHORT)
    assert not s.settled
    with pytest.raises(RuntimeError, match="not settled"):
        s.signals()
    s.settle()
    assert s.settled and s.signals()["t_s"] == 0


def test_record_can_be_off_or_bounded():
    full = grader_sim.Simulation.from_string(SHORT)
    off = grader_sim.Simulation.from_string(SHORT, record=False)
    last = grader_sim.Simulation.from_string(SHORT, record=7)
    for s in (full, off, last):
        s.run_until(1.0)
    assert len(full.record()["t_s"]) == 101
    assert all(len(a) == 0 for a in off.record().values())
    assert off.signals()["t_s"] == pytest.approx(1.0)  # signals() still works without a record
    rf, rl = full.record(), last.record()
    for k in rf:
        assert list(rl[k]) == list(rf[k][-7:]), k
    with pytest.raises(ValueError, match="record out of range"):
        grader_sim.Simulation.from_string(SHORT, record=0)
    with pytest.raises(TypeError):
        grader_sim.Simulation.from_string(SHORT, record="all")


def test_a_long_step_is_interruptible():
    # step(10**8) is days of stepping: Ctrl-C (SIGINT, sent from another thread after the step
    # has begun) must raise KeyboardInterrupt between blocks of steps, and the simulation stays
    # usable. (No timing is asserted: were it not interruptible, ctest's timeout would end it.)
    s = grader_sim.Simulation.from_string(SHORT.replace('duration="3"', 'duration="1000000"'), record=False)
    s.settle()
    def interrupt():
        while s.steps < 2000:  # .steps waits for the current block: the step has begun
            pass
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Thread(target=interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        s.step(10**8)
    timer.join()
    n = s.steps
    assert 0 < n < 10**8
    s.step(1)
    assert s.steps == n + 1


def test_run_and_sweep_stop_on_ctrl_c_as_the_cli_does(write, tmp_path):
    # Ctrl-C during run() / sweep(): the files say "terminated" (whole rows, no shard.json), then
    # KeyboardInterrupt; the next call in the same session is not stopped by the old signal.
    long = write("long.xml", SHORT.replace('duration="3"', 'duration="100000"'))
    sweep = write("sw.xml", f'<sweep name="w" base="{long}">\n<vary name="schedule.throttle" values="40 60"/>\n</sweep>\n')
    for call, folder, pattern in (
        (lambda: grader_sim.run(long, tmp_path / "run"), tmp_path / "run", "timeseries.csv"),
        (lambda: grader_sim.sweep(sweep, 2, tmp_path / "sweep"), tmp_path / "sweep", "runs/*/summary.json"),
    ):
        def interrupt():  # once the run has begun writing
            while not any(f.stat().st_size > 0 for f in folder.glob(pattern)):
                time.sleep(0.01)
            os.kill(os.getpid(), signal.SIGINT)

        timer = threading.Thread(target=interrupt)
        timer.start()
        with pytest.raises(KeyboardInterrupt, match="terminated by SIGINT"):
            call()
        timer.join()
        if folder.name == "run":
            text = (folder / "summary.json").read_text()
            assert '"terminated": "SIGINT"' in text and '"complete": false' in text
        else:
            assert not (folder / "shard.json").exists()
    summary = grader_sim.run(write("short.xml", SHORT), tmp_path / "after")
    assert summary["complete"] is True


@pytest.mark.parametrize("config", ["single_pump_divider", "dual_pump_pto"])
def test_save_and_load_state_branch_from_a_warm_state_with_the_same_bytes(config):
    # Settle once, then try throttle steps from that warm state (issue 26): each branch gives
    # exactly the record a fresh Simulation gives with the same inputs from the start, and a
    # branch tried twice gives the same record twice. The ECU and circuit states (in MuJoCo's
    # userdata), powertrain, tyres and schedule position all come back; both configurations.
    xml = SHORT.replace("single_pump_divider", config)
    warm = grader_sim.Simulation.from_string(xml)
    warm.settle()
    warm.run_until(0.5)
    state = warm.save_state()
    assert state.time == pytest.approx(0.5)
    branches, events = {}, {}
    for throttle in (30, 90, 30):
        warm.load_state(state)
        assert warm.time == pytest.approx(0.5)
        warm.set_inputs(throttle=throttle)
        warm.run_until(1.5)
        rec = warm.record()
        if throttle in branches:
            assert all(list(rec[k]) == list(branches[throttle][k]) for k in rec)
        branches[throttle] = rec
        events[throttle] = warm.events()  # the run monitor comes back with the state too
    for throttle, rec in branches.items():
        fresh = grader_sim.Simulation.from_string(xml)
        fresh.run_until(0.5)
        fresh.set_inputs(throttle=throttle)
        fresh.run_until(1.5)
        ref = fresh.record()
        for k in ref:
            assert list(rec[k]) == list(ref[k]), (throttle, k)
        assert events[throttle] == fresh.events(), throttle
    assert branches[90]["engine_speed_rpm"][-1] > branches[30]["engine_speed_rpm"][-1]
    other = grader_sim.Simulation.from_string(xml)
    with pytest.raises(ValueError, match="another Simulation"):
        other.load_state(state)
