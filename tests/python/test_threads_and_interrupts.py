"""Runs in parallel threads (the GIL released) and Ctrl-C: a KeyboardInterrupt stops a run at its
step, keeps its rows and leaves the interpreter usable."""

import _thread
import threading
import time

import numpy as np
import pytest

import tandem
from conftest import MSD, read_csv_log

LONG = 2000.0  # s of simulated time: 2e6 steps of the mass-spring-damper, 0.1 s or more


def timed_run(diagram, results, key, **options):
    start = time.perf_counter()
    results[key] = diagram.run(**options)
    results[key + "_wall"] = time.perf_counter() - start


def test_a_run_releases_the_gil():
    # While one thread runs a long diagram, this one keeps running Python: with the GIL held
    # for the run it could not (it would count nothing until the run ended). Counted, not timed,
    # so that a loaded machine does not fail it.
    diagram = tandem.load(MSD)
    diagram.run(duration=1)  # warm
    results = {}
    worker = threading.Thread(target=timed_run, args=(diagram, results, "long"),
                              kwargs={"duration": LONG, "signals": ["x.y"]})
    worker.start()
    counted = 0
    while worker.is_alive():
        counted += 1
        time.sleep(0)
    worker.join()
    assert counted > 100, f"the main thread ran {counted} times during the run"
    assert results["long"]["x.y"].shape[0] == int(LONG * 1000) + 1


def test_two_threads_run_the_same_diagram_at_once():
    diagram = tandem.load(MSD)
    results = {}
    timed_run(diagram, results, "alone", duration=LONG, signals=["x.y"])
    threads = [threading.Thread(target=timed_run, args=(diagram, results, f"t{i}"),
                                kwargs={"duration": LONG, "signals": ["x.y"], "set": {"k": 50 + i}})
               for i in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert np.array_equal(results["t0"]["x.y"], results["alone"]["x.y"])  # k = 50 both
    assert not np.array_equal(results["t1"]["x.y"], results["alone"]["x.y"])


def test_threads_with_overrides_match_serial_runs():
    diagram = tandem.load(MSD)
    gains = [40, 45, 50, 55, 60, 65]
    serial = {k: diagram.run(set={"k": k}, duration=3).data for k in gains}
    parallel = {}

    def work(k):
        parallel[k] = diagram.run(set={"k": k}, duration=3).data

    threads = [threading.Thread(target=work, args=(k,)) for k in gains]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for k in gains:
        assert parallel[k].tobytes() == serial[k].tobytes()


def test_keyboard_interrupt_stops_the_run_and_keeps_its_rows(tmp_path):
    diagram = tandem.load(MSD)
    log = tmp_path / "interrupted.csv"
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt) as interrupt:
        diagram.run(duration=1e5, log=log)
    elapsed = time.perf_counter() - start
    timer.join()
    assert elapsed < 5.0  # stopped at once, not after 10^8 steps
    rows = interrupt.value.result
    assert 1000 < len(rows) < 100_000_000
    assert rows.summary["steps"] == len(rows) - 1
    assert rows.summary["interrupted"] == "SIGINT"
    # the log keeps the same whole rows
    header, logged = read_csv_log(log)
    assert np.array_equal(logged, rows.data)
    # and the interpreter goes on
    assert len(diagram.run(duration=0.01)) == 11


def test_a_diagram_with_a_python_block_runs_in_threads():
    calls = []
    lock = threading.Lock()

    def law(t, e):
        with lock:
            calls.append(t)
        return 2.0 * e

    b = tandem.Builder("python_in_threads").duration(0.2)
    b.block("c", "constant", value=1.0).python_block("p", law, inputs={"e": 1}, outputs={"u": 1})
    b.wire("c.y", "p.e")
    diagram = b.build()
    outcomes = []
    threads = [threading.Thread(target=lambda: outcomes.append(diagram.run()["p.u"])) for _ in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(calls) == 3 * 201
    assert all(np.array_equal(u, np.full(201, 2.0)) for u in outcomes)


def test_keyboard_interrupt_stops_a_sweep_and_keeps_its_partial_rows(in_tmp):
    # eight runs of 10^5 s each (10^8 steps, seconds each even on a fast machine: a run of
    # 10^4 s could end before the interrupt), interrupted after half a second
    (in_tmp / "long.yaml").write_text(MSD.read_text().replace("duration: 10 ", "duration: 100000 "))
    (in_tmp / "sweep.yaml").write_text(
        "diagram: long.yaml\nruns:\n" + "".join(f"  - {{name: r{i}, set: {{k: {40 + i}}}}}\n" for i in range(8)))
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        tandem.sweep(in_tmp / "sweep.yaml", jobs=2, out=in_tmp / "out.csv", frame=False)
    timer.join()
    assert time.perf_counter() - start < 10
    assert not (in_tmp / "out.csv").exists()
    # OUT.partial starts with the sweep's fingerprint for --resume, then the table
    fingerprint, header, *rows = (in_tmp / "out.csv.partial").read_text().splitlines()
    assert fingerprint.startswith("# tandem resume sweep=")
    assert header.startswith("run,name,seed,status")
    assert len(rows) == 2 and all(",interrupted," in row for row in rows)  # the two under way
    assert len(tandem.load(MSD).run(duration=0.01)) == 11  # the interpreter goes on


def test_keyboard_interrupt_inside_a_python_block_stops_the_run():
    def law(t, e):
        if t >= 0.25:
            _thread.interrupt_main()  # as a Ctrl-C arriving while the function runs
            time.sleep(0.001)
        return e

    b = tandem.Builder("interrupted_python").duration(1e4)
    b.block("c", "constant", value=1.0).python_block("p", law, inputs={"e": 1}, outputs={"u": 1})
    b.wire("c.y", "p.e")
    with pytest.raises(KeyboardInterrupt) as interrupt:
        b.build().run()
    rows = interrupt.value.result
    assert 250 <= len(rows) - 1 <= 252  # stopped at the end of the step it came in
    assert rows.summary["interrupted"] == "SIGINT"
