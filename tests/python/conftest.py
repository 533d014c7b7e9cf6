# Shared set-up for the grader_sim module's tests (run by ctest's python_module test, which puts
# the build tree on PYTHONPATH and names the CLI binary and the scenarios directory).
import csv
import os
import subprocess

import pytest

BIN = os.environ.get("GRADER_SIM_BIN", "build/grader-sim")
SCENARIOS = os.environ.get("GRADER_SIM_SCENARIOS", "scenarios")


def cli(*args, env=None):
    """Runs grader-sim; returns (exit code, stdout, stderr)."""
    r = subprocess.run([BIN, *args], capture_output=True, text=True, env=env)
    return r.returncode, r.stdout, r.stderr


def read_csv(path):
    """timeseries.csv as (header, rows of strings)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def printed(fmt, v):
    """A value as timeseries.csv prints it (sim/timeseries.cpp: printf formats, no "-0")."""
    return fmt % (0.0 if v == 0 else v)


@pytest.fixture
def write(tmp_path):
    """write(name, text) -> path of a file in the test's own directory."""
    def _write(name, text):
        p = tmp_path / name
        p.write_text(text)
        return str(p)
    return _write
