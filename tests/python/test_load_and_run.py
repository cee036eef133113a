"""tandem.load and Diagram.run: the results as NumPy arrays, against the closed-form solution,
the CLI's CSV log (bit for bit) and its --summary."""

import math

import numpy as np
import pytest

import tandem
from conftest import MSD, PID, cli_summary, read_csv_log, run_cli


def msd_position(t, m=2.0, k=50.0, c=1.0, t_step=1.0):
    """x(t) of m x'' + c x' + k x = H(t - t_step), at rest before: the closed form."""
    tau = np.maximum(np.asarray(t) - t_step, 0.0)
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    return (1 / k) * (1 - np.exp(-zeta * wn * tau) *
                      (np.cos(wd * tau) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * tau)))


def test_run_gives_the_closed_form_solution():
    result = tandem.load(MSD).run()
    assert result.time.shape == (10001,)
    assert result.time.dtype == np.float64
    assert result.time[0] == 0.0 and result.time[-1] == 10.0
    assert result["x.y"].shape == (10001,)
    np.testing.assert_allclose(result["x.y"], msd_position(result.time), atol=2e-6)


def test_arrays_equal_the_csv_log_bit_for_bit(tmp_path):
    python_log = tmp_path / "python.csv"
    result = tandem.load(MSD).run(log=python_log)
    header, rows = read_csv_log(python_log)
    assert header == ["t"] + result.signals == result.columns()
    assert np.array_equal(rows, result.data)  # exact: the CSV's numbers read back exactly
    cli_log = tmp_path / "cli.csv"
    run_cli("run", MSD, "--log", cli_log)
    assert cli_log.read_bytes() == python_log.read_bytes()


def test_metrics_equal_the_cli_summary(tmp_path):
    result = tandem.load(PID).run()
    summary = cli_summary(tmp_path, PID)
    assert set(result.metrics) == {"overshoot", "settling", "iae"}
    assert result.metrics == summary["metrics"]
    assert result.summary["metrics"] == summary["metrics"]
    assert result.summary["steps"] == summary["steps"] == 10000
    assert result.summary["final"] == summary["final"]


def test_set_applies_to_one_run_only():
    diagram = tandem.load(MSD)
    stiff = diagram.run(set={"k": 60})
    again = diagram.run()
    assert np.array_equal(again["x.y"], diagram.run()["x.y"])
    assert not np.array_equal(stiff["x.y"], again["x.y"])
    np.testing.assert_allclose(stiff["x.y"], msd_position(stiff.time, k=60.0), atol=2e-6)
    # the same as loading with the override
    assert np.array_equal(stiff.data, tandem.load(MSD, set={"k": 60}).run().data)


def test_set_takes_formulas_lists_block_parameters_and_solver_settings(tmp_path):
    diagram = tandem.load(MSD)
    by_formula = diagram.run(set={"k": "2*30"})
    assert np.array_equal(by_formula.data, diagram.run(set={"k": 60}).data)
    started = diagram.run(set={"x.x0": 0.5}, duration=0.001)
    assert started["x.y"][0] == 0.5
    euler = diagram.run(set={"solver.method": "ode1"})
    assert euler.summary["solver"] == "ode1"
    assert not np.array_equal(euler.data, diagram.run().data)
    # a summary and a CLI run with the same overrides agree
    summary = cli_summary(tmp_path, MSD, "--set", "k=2*30")
    assert by_formula.summary["final"] == summary["final"]


def test_duration_and_structural_overrides_compile_as_needed():
    diagram = tandem.load(MSD)
    short = diagram.run(duration=2)
    assert short.time.shape == (2001,) and short.time[-1] == 2.0
    assert np.array_equal(short.data, diagram.run().data[:2001])


def test_signals_chooses_what_is_recorded_and_elements_are_columns():
    diagram = tandem.load(MSD)
    result = diagram.run(signals=["accel.y", "x.y"], duration=1.5)
    assert result.signals == ["accel.y", "x.y"]
    net_force = result["accel.y"]  # F - k x - c v: the step's 1 N just after it
    assert net_force[999] == 0.0 and net_force[1000] == 1.0  # at rest until t = 1 s
    assert np.array_equal(result["x.y[0]"], result["x.y"])
    with pytest.raises(KeyError, match="was not recorded"):
        result["v.y"]
    with pytest.raises(KeyError, match=r"has 1 element\(s\)"):
        result["x.y[1]"]


def test_a_diagram_without_log_records_every_output():
    b = tandem.Builder("vectors", rate=100).duration(0.1)
    b.block("c", "constant", value=[1.0, 2.0, 3.0]).block("g", "gain", k=2)
    b.wire("c.y", "g.u")
    result = b.build().run()
    assert result.signals == ["c.y", "g.y"]
    assert result["g.y"].shape == (11, 3)
    assert np.array_equal(result["g.y"][5], [2.0, 4.0, 6.0])
    assert np.array_equal(result["g.y[2]"], np.full(11, 6.0))
    assert result.columns() == ["t", "c.y[0]", "c.y[1]", "c.y[2]", "g.y[0]", "g.y[1]", "g.y[2]"]


def test_to_pandas_has_the_log_columns():
    pytest.importorskip("pandas")
    result = tandem.load(MSD).run(duration=1)
    frame = result.to_pandas()
    assert list(frame.columns) == ["x.y", "v.y"]
    assert frame.index.name == "t"
    assert np.array_equal(frame["v.y"].to_numpy(), result["v.y"])


def test_diagram_describes_itself():
    diagram = tandem.load(MSD)
    text = repr(diagram)
    assert "'mass_spring_damper'" in text and "spring: gain" in text and "7 blocks" in text
    assert diagram.blocks["x"] == "integrator"
    assert diagram.parameters == {"m": 2.0, "k": 50.0, "c": 1.0}
    assert diagram.logged == ["x.y", "v.y"]
    assert diagram.outputs["accel.y"] == 1
    assert (diagram.rate, diagram.duration, diagram.solver) == (1000.0, 10.0, "ode2")
    assert "duration" in tandem.Diagram.run.__doc__
    assert "10001 rows" in repr(diagram.run())


def test_same_run_same_bytes():
    diagram = tandem.load(PID)
    assert diagram.run(set={"kp": 55}).data.tobytes() == diagram.run(set={"kp": 55}).data.tobytes()
