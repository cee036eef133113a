"""tandem.Builder: diagrams written in Python, the same as their files; blocks written in
Python, checked against the built-in blocks they replace."""

import numpy as np
import pytest

import tandem
from conftest import MSD, SOURCE


def msd_builder():
    b = tandem.Builder("mass_spring_damper", rate=1000).duration(10)
    b.solver("ode2").parameter("m", 2.0).parameter("k", 50.0).parameter("c", 1.0)
    b.block("force", "step", time=1.0, after=1.0).block("accel", "sum", signs="+--")
    b.block("inv_m", "gain", k="1/$m").block("v", "integrator", x0=0.0)
    b.block("x", "integrator", x0=0.0).block("spring", "gain", k="$k").block("damper", "gain", k="$c")
    for source, target in [("force.y", "accel.u1"), ("spring.y", "accel.u2"), ("damper.y", "accel.u3"),
                           ("accel.y", "inv_m.u"), ("inv_m.y", "v.u"), ("v.y", "x.u"),
                           ("x.y", "spring.u"), ("v.y", "damper.u")]:
        b.wire(source, target)
    return b.log(["x.y", "v.y"], "msd.csv")


def test_a_built_diagram_runs_as_its_file_does():
    built = msd_builder().build().run()
    loaded = tandem.load(MSD).run()
    assert built.data.tobytes() == loaded.data.tobytes()


def test_builder_overrides_and_metrics():
    b = msd_builder().metric("peak", of="x.y", kind="max", from_=1.0)
    diagram = b.build()
    result = diagram.run(set={"k": 60})
    assert result.metrics["peak"] == np.max(result["x.y"][1000:])
    assert b.to_dict()["metrics"]["peak"] == {"of": "x.y", "kind": "max", "from": 1.0}


def test_builder_subsystem(in_tmp):
    (in_tmp / "gain2.yaml").write_text(
        "name: gain2\nparameters: {k: 2}\nblocks:\n  g: {type: gain, k: $k}\n"
        "inputs: {u: [g.u]}\noutputs: {y: g.y}\n")
    b = tandem.Builder("outer", rate=10).duration(0.5)
    b.block("c", "constant", value=1.5).subsystem("twice", "gain2.yaml", k=4).wire("c.y", "twice.u")
    result = b.build().run(signals=["twice.y"])
    assert np.array_equal(result["twice.y"], np.full(6, 6.0))


def test_builder_mistakes_are_located_at_the_call():
    b = tandem.Builder("broken").block("g", "gian", k=1).block("c", "constant", value=1)
    b.wire("c.y", "g.u")
    with pytest.raises(tandem.DiagramError) as error:
        b.build()
    assert "builder 'broken', block 'g'" in str(error.value)
    assert "unknown block type 'gian'" in str(error.value) and "did you mean 'gain'" in str(error.value)
    twice = tandem.Builder("twice").block("a", "constant", value=1).block("a", "constant", value=2)
    with pytest.raises(tandem.DiagramError, match="'a'"):
        twice.build()


def first_order_loop(controller):
    """A first-order plant T x' = -x + u under proportional control, 2 s at 1 kHz; the
    controller is added by `controller(builder)` as block 'ctrl' with input e and output u."""
    b = tandem.Builder("loop", rate=1000).duration(2).solver("ode4")
    b.block("ref", "constant", value=1.0).block("err", "sum", signs="+-")
    b.block("plant_in", "gain", k=1 / 0.3).block("leak", "gain", k=-1 / 0.3)
    b.block("x", "integrator").block("rate", "sum", signs="++")
    controller(b)
    b.wire("ref.y", "err.u1").wire("x.y", "err.u2").wire("err.y", "ctrl.e")
    b.wire("ctrl.u", "plant_in.u").wire("plant_in.y", "rate.u1").wire("x.y", "leak.u")
    b.wire("leak.y", "rate.u2").wire("rate.y", "x.u")
    return b.log(["x.y", "ctrl.u"]).build()


def test_a_python_block_runs_as_the_block_it_replaces():
    kp = 4.0
    python = first_order_loop(lambda b: b.python_block("ctrl", lambda t, e: kp * e,
                                                       inputs={"e": 1}, outputs={"u": 1}))
    # the same law from built-in blocks: kp e through a zero-order hold, discrete at the base rate
    b = tandem.Builder("loop", rate=1000).duration(2).solver("ode4")
    b.block("ref", "constant", value=1.0).block("err", "sum", signs="+-")
    b.block("plant_in", "gain", k=1 / 0.3).block("leak", "gain", k=-1 / 0.3)
    b.block("x", "integrator").block("rate", "sum", signs="++")
    b.block("hold", "zero_order_hold").block("ctrl", "gain", k=kp)
    b.wire("ref.y", "err.u1").wire("x.y", "err.u2").wire("err.y", "hold.u").wire("hold.y", "ctrl.u")
    b.wire("ctrl.y", "plant_in.u").wire("plant_in.y", "rate.u1").wire("x.y", "leak.u")
    b.wire("leak.y", "rate.u2").wire("rate.y", "x.u")
    expected = b.log(["x.y", "ctrl.y"]).build().run()
    got = python.run()
    assert np.array_equal(got["x.y"], expected["x.y"])
    assert np.array_equal(got["ctrl.u"], expected["ctrl.y"])
    # steady state of T x' = -x + kp (1 - x): x = kp / (1 + kp)
    assert got["x.y"][-1] == pytest.approx(kp / (1 + kp), abs=1e-3)


def test_python_block_vectors_several_outputs_and_time():
    seen = []

    def split(t, u):
        seen.append(t)
        return {"total": float(np.sum(u)), "scaled": 2 * u}

    b = tandem.Builder("vectors", rate=100).duration(0.05)
    b.block("c", "constant", value=[1.0, 2.0, 3.0])
    b.python_block("f", split, inputs={"u": 3}, outputs={"total": 1, "scaled": 3})
    b.wire("c.y", "f.u")
    result = b.build().run()
    assert np.array_equal(result["f.total"], np.full(6, 6.0))
    assert np.array_equal(result["f.scaled"][3], [2.0, 4.0, 6.0])
    assert seen == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04, 0.05])  # once per tick


def test_a_python_block_that_raises_fails_the_run_at_its_time():
    def fails(t, e):
        if t >= 0.5:
            raise ValueError("gain schedule undefined")
        return e

    diagram = first_order_loop(lambda b: b.python_block("ctrl", fails, inputs=["e"], outputs=["u"]))
    with pytest.raises(tandem.RunError) as error:
        diagram.run()
    assert error.value.block == "ctrl"
    assert error.value.time == 0.5
    assert "gain schedule undefined" in str(error.value) and "ValueError" in str(error.value)
    assert len(error.value.result) == 500  # the rows up to the failure


def test_a_python_block_output_of_the_wrong_width_is_an_error():
    diagram = first_order_loop(lambda b: b.python_block("ctrl", lambda t, e: [e, e],
                                                        inputs={"e": 1}, outputs={"u": 1}))
    with pytest.raises(tandem.RunError, match="output 'u' has width 1; the function returned 2"):
        diagram.run()
    missing = first_order_loop(lambda b: b.python_block(
        "ctrl", lambda t, e: {"v": e}, inputs={"e": 1}, outputs={"u": 1, "w": 1}))
    with pytest.raises(tandem.RunError, match="no output 'u'"):
        missing.run()
    with pytest.raises(ValueError, match="not an identifier"):
        tandem.Builder("x").python_block("p", lambda t: 0, outputs={"a.b": 1})


def test_a_sink_python_block_and_the_time_port_name():
    seen = []
    b = tandem.Builder("sink", rate=100).duration(0.03)
    b.block("c", "constant", value=2.0)
    b.python_block("record", lambda t, u: seen.append((t, u)), inputs={"u": 1}, outputs={})
    b.wire("c.y", "record.u")
    b.build().run()
    assert seen == [(0.0, 2.0), (0.01, 2.0), (0.02, 2.0), (0.03, 2.0)]
    with pytest.raises(ValueError, match="'t' is the time argument"):
        tandem.Builder("x").python_block("p", lambda t: 0, inputs={"t": 1})
    b2 = tandem.Builder("widths").python_block("p", lambda t: [0, 0], outputs={"y": np.int64(2)})
    assert b2.to_dict()["blocks"]["p"]["type"] == "python:p"


def test_a_python_block_that_raises_names_the_python_exception():
    diagram = first_order_loop(lambda b: b.python_block(
        "ctrl", lambda t, e: 1 / 0, inputs={"e": 1}, outputs={"u": 1}))
    with pytest.raises(tandem.RunError) as error:
        diagram.run()
    assert "Python raised ZeroDivisionError: division by zero" in str(error.value)
    assert "\n" not in str(error.value)
