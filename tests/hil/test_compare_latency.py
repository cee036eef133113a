#!/usr/bin/env python3
"""A short run of tools/compare-latency (2 s per run): four rows of latency percentiles, each
ordered p50 <= p99 <= p99.9 <= max; every paced tandem step either slept (a latency sample) or
overran; with --rt-priority, SCHED_FIFO either granted or its refusal said.

Arguments: TANDEM_BINARY SOURCE_DIR SCRATCH_DIR
"""

import json
import os
import subprocess
import sys

TANDEM, SOURCE, SCRATCH = sys.argv[1:4]
os.makedirs(SCRATCH, exist_ok=True)
figures = os.path.join(SCRATCH, "latency.json")
run = subprocess.run([sys.executable, os.path.join(SOURCE, "tools", "compare-latency"), "--duration",
                      "2", "--tandem", TANDEM, "--json", figures], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit("compare-latency failed:\n" + run.stdout + run.stderr)
print(run.stdout)
with open(figures) as f:
    rows = json.load(f)
failures = []
if len(rows) != 4:
    failures.append(f"{len(rows)} rows, not 4: {list(rows)}")
for name, r in rows.items():
    if not r["p50"] <= r["p99"] <= r["p999"] <= r["max"]:
        failures.append(f"{name}: percentiles out of order: {r}")
    if name.startswith("tandem"):
        if r["samples"] + r["overruns"] != 2000:
            failures.append(f"{name}: {r['samples']} wake-ups + {r['overruns']} overruns != 2000")
        if not r["granted"] and not r.get("refusals"):
            failures.append(f"{name}: SCHED_FIFO not granted and no refusal said")
    elif r["samples"] < 1000:
        failures.append(f"{name}: only {r['samples']} cyclictest samples in 2 s")
if failures:
    sys.exit("\n".join(failures))
