"""Shared fixtures of the Python module's tests: where the sources, the command line and the
test plugins are (set by ctest, tests/CMakeLists.txt), and helpers that run the CLI."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("TANDEM_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("TANDEM_BINARY", str(SOURCE / "build" / "bin" / "tandem"))
PLUGIN_DIR = pathlib.Path(os.environ.get("TANDEM_TEST_PLUGIN_DIR", SOURCE / "build" / "tests" / "plugins"))

MSD = SOURCE / "diagrams" / "examples" / "mass_spring_damper.yaml"
PID = SOURCE / "docs" / "examples" / "pid.yaml"


def run_cli(*arguments, check=True):
    """Runs bin/tandem with `arguments`; returns the CompletedProcess."""
    done = subprocess.run([BINARY, *map(str, arguments)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"tandem {' '.join(map(str, arguments))}: {done.returncode}\n{done.stderr}")
    return done


def cli_summary(tmp_path, *arguments):
    """The --summary JSON of `tandem run ARGUMENTS --no-log`."""
    summary = tmp_path / "cli_summary.json"
    run_cli("run", *arguments, "--no-log", "--summary", summary)
    return json.loads(summary.read_text())


def read_csv_log(path):
    """A CSV log as (header, rows as a float64 array), each number parsed exactly; `#` lines
    (the units line of a log whose blocks declare units) skipped."""
    lines = [line for line in pathlib.Path(path).read_text().splitlines()
             if not line.startswith("#")]
    header = lines[0].split(",")
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return header, rows


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """Runs the test in its own temporary working folder."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
