#!/usr/bin/python3
"""Prints the metrics of several `tandem run --summary` files side by side.

Usage: tools/metrics_table.py NAME=SUMMARY.json [NAME=SUMMARY.json ...] [--markdown]
"""
import json
import sys

ROWS = [
    ("completion_time", "completion time (s)"),
    ("human_mean_force", "human mean force (N)"),
    ("robot_mean_force", "robot mean force (N)"),
    ("human_work", "human work W_1 (J)"),
    ("robot_work", "robot work W_2 (J)"),
    ("table_work", "table work W_table (J)"),
    ("adi", "disagreement ADI (N s)"),
]


def main(argv):
    markdown = "--markdown" in argv
    runs = []
    for argument in argv:
        if argument == "--markdown":
            continue
        name, _, path = argument.partition("=")
        with open(path) as f:
            runs.append((name, json.load(f)))
    names = [name for name, _ in runs]
    lines = []
    if markdown:
        lines.append("| measure | " + " | ".join(names) + " |")
        lines.append("|---|" + "---:|" * len(names))
    else:
        lines.append(f"{'measure':<26}" + "".join(f"{n:>10}" for n in names))
    rows = list(ROWS)
    # The alpha histogram, summarised: share of time with alpha < -0.5, in between, > 0.5.
    for name, summary in runs:
        histogram = summary["metrics"].get("alpha_histogram", [])
        bins = len(histogram)
        if bins:
            low = sum(histogram[: bins // 4])
            high = sum(histogram[bins - bins // 4:])
            summary["metrics"]["alpha_low"] = low
            summary["metrics"]["alpha_mid"] = 1.0 - low - high
            summary["metrics"]["alpha_high"] = high
    rows += [("alpha_low", "time alpha < -0.5"), ("alpha_mid", "time |alpha| <= 0.5"),
             ("alpha_high", "time alpha > 0.5")]
    for key, label in rows:
        values = [summary["metrics"].get(key) for _, summary in runs]
        cells = ["-" if v is None else f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}" for v in values]
        if markdown:
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        else:
            lines.append(f"{label:<26}" + "".join(f"{c:>10}" for c in cells))
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1:])
