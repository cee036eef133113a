#!/usr/bin/python3
"""Plots Figure 8 runs: the table's path against the plan (bird's-eye view, as Figure 12),
and alpha with the estimated human force over time (as Figure 17).

Usage: tools/plot_figure8.py RUN.csv [RUN.csv ...] --out figure.png
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    fig, axes = plt.subplots(1 + len(args.runs), 1, figsize=(8, 4 + 2.5 * len(args.runs)),
                             gridspec_kw={"height_ratios": [3] + [1] * len(args.runs)})
    course = axes[0]
    for path in args.runs:
        run = read(path)
        course.plot(run["plan.pose[1]"], run["plan.pose[2]"], "k:", linewidth=0.8)
        course.plot(run["table.pose[1]"], run["table.pose[2]"], label=path)
        if "robot.base_pose[1]" in run:
            course.plot(run["robot.base_pose[1]"], run["robot.base_pose[2]"], linewidth=0.5)
    course.set_xlim(0, 8)
    course.set_ylim(0, 8)
    course.set_aspect("equal")
    course.set_xlabel("x (m)")
    course.set_ylabel("y (m)")
    course.legend(fontsize=7)
    for axis, path in zip(axes[1:], args.runs):
        run = read(path)
        axis.plot(run["t"], run["role.alpha"], label="alpha")
        twin = axis.twinx()
        twin.plot(run["t"], run["estimator.human_y"], "r--", linewidth=0.5, label="u_1,y,est (N)")
        axis.set_ylim(-1.1, 1.1)
        axis.set_xlabel("t (s)")
        axis.set_title(path, fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)


if __name__ == "__main__":
    main()
