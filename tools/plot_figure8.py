#!/usr/bin/python3
"""Plots Figure 8 runs: the table's path against the plan and the robot's base (bird's-eye view,
as Figure 12), and alpha with the estimated human force over time (as Figure 17). A thin wrapper
of `tandem plot RUN.csv [RUN.csv ...] --preset figure8` (tools/tandem_plot.py), kept for old
command lines.

Usage: tools/plot_figure8.py RUN.csv [RUN.csv ...] --out figure.png
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tandem_plot  # noqa: E402

if __name__ == "__main__":
    sys.exit(tandem_plot.main(sys.argv[1:] + ["--preset", "figure8"]))
