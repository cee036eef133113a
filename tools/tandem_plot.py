#!/usr/bin/python3
"""tandem_plot.py: plots the logs tandem writes; `tandem plot` runs this script with its arguments.

    tandem plot LOG [LOG...] [SIGNAL...] [--panel A,B]... [--out FILE.png|svg|pdf] [--from S]
                [--to S] [--title TEXT] [--ylabel TEXT] [--preset figure8] [--describe FILE.json]

LOG is a CSV log as `tandem run --log` writes it (header `t,block.port,block.port[i],...`, one
row per base step) or a MATLAB MAT file (.mat, version 5 or 7.3): `t` (N x 1), one N x width
variable per logged signal named <block>_<port> (dots as `_`), and the char variables
`tandem_diagram`, `tandem_signals` and `tandem_variables` (the signals' names and their MAT
variables, comma-separated, in the same order), `tandem_solver` and `tandem_parameters`, and
`tandem_units` where the blocks declare units. A CSV log whose blocks declare units has them in a
first line `# units: t=s; table.pose[0]=rad; ...` (readers skip `#` lines, as in a sweep table).

Panels: by default one per logged signal (a vector signal's elements together); each `--panel
A,B` is one panel with those signals, then each positional SIGNAL (`x.y`, or one element
`x.y[1]`) one panel. Several logs before the signals (`tandem plot logs/*.csv motor.speed`)
draw each signal once per log, labelled with the log's file stem (a sweep's run name). `--title`
and `--ylabel` replace the title and every panel's y label. Time is on a shared x axis, every panel has a legend and its signals' names
as y label, each with its unit where the log has one (`table.pose (rad, m, m)`), and the title is the diagram's name (`tandem_diagram` of a MAT file, the file name
of a CSV log). `--from`/`--to` crop in time. Without `--out`, a window opens if there is a
display ($DISPLAY or $WAYLAND_DISPLAY and a GUI backend); otherwise `<log stem>.png` is written
next to the log. `--preset figure8` draws the table's path on the course against the plan and
the robot's base path, and alpha with the human force estimate over time, for one or more
Figure 8 logs (every positional argument is then a log). `--describe FILE.json` writes the
figure's panels, their lines (labels, first and last points) and axis labels as JSON.

Exit codes: 0 ok, 2 bad input (missing file, unknown signal, bad options), 1 failure while
plotting.
"""
import argparse
import difflib
import json
import math
import os
import re
import sys
import warnings

import numpy as np

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_BAD_INPUT = 2
FORMATS = (".png", ".svg", ".pdf")
ELEMENT = re.compile(r"^(.*)\[(\d+)\]$")
NON_INTERACTIVE_BACKENDS = {"agg", "cairo", "pdf", "pgf", "ps", "svg", "template"}
FIGURE8_SIGNALS = ["plan.pose", "table.pose", "role.alpha", "estimator.human_y"]


class BadInput(Exception):
    """Bad input (a missing file, an unknown signal, a bad option): exit code 2."""


class Log:
    """A log read from a file: its diagram's name, time and signals (name -> N x width array,
    in the order of the log)."""

    def __init__(self, path, diagram, t, signals, units=None):
        self.path = path
        self.diagram = diagram
        self.t = t
        self.signals = signals
        self.units = units or {}  # column name -> unit, where the blocks declare one

    def unit(self, name):
        """The unit of signal `name` or element `name[i]`, "" if the log does not say: a
        vector's one unit if its elements share it, else theirs in order (`rad, m, m`)."""
        if name in self.units:
            return self.units[name]
        if name in self.signals and self.signals[name].shape[1] > 1:
            units = [self.units.get(f"{name}[{i}]", "") for i in range(self.signals[name].shape[1])]
            if all(units):
                return units[0] if len(set(units)) == 1 else ", ".join(units)
        return ""

    def columns(self):
        """The column names as in a CSV header: `name`, or `name[i]` for a vector's elements."""
        names = []
        for name, values in self.signals.items():
            width = values.shape[1]
            names += [name] if width == 1 else [f"{name}[{i}]" for i in range(width)]
        return names

    def listing(self):
        """The signals for a message: `x.y, table.pose (width 3), ...`."""
        return ", ".join(name if values.shape[1] == 1 else f"{name} (width {values.shape[1]})"
                         for name, values in self.signals.items())

    def lines(self, name):
        """The (label, values) lines of signal `name` (every element of a vector) or of one
        element `name[i]`; BadInput, listing the log's signals, if the log has no such signal."""
        if name in self.signals:
            values = self.signals[name]
            if values.shape[1] == 1:
                return [(name, values[:, 0])]
            return [(f"{name}[{i}]", values[:, i]) for i in range(values.shape[1])]
        match = ELEMENT.match(name)
        if match and match.group(1) in self.signals:
            values = self.signals[match.group(1)]
            index = int(match.group(2))
            if values.shape[1] > 1 and index < values.shape[1]:
                return [(name, values[:, index])]
        close = difflib.get_close_matches(name, list(self.signals) + self.columns(), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise BadInput(f"{self.path}: error: the log has no signal '{name}'{hint}; "
                       f"its signals: {self.listing()}")

    def cropped(self, start, stop):
        """The samples with start <= t <= stop (either may be None: no bound)."""
        keep = np.ones(len(self.t), dtype=bool)
        if start is not None:
            keep &= self.t >= start - 1e-9 * max(1.0, abs(start))
        if stop is not None:
            keep &= self.t <= stop + 1e-9 * max(1.0, abs(stop))
        if not keep.any():
            raise BadInput(f"{self.path}: error: no samples between {start} and {stop} s "
                           f"(the log has t = {self.t[0]:g} to {self.t[-1]:g} s)")
        return Log(self.path, self.diagram, self.t[keep],
                   {name: values[keep] for name, values in self.signals.items()}, self.units)


def file_stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def read_log(path):
    """Reads a CSV or MAT (v5 or v7.3) log; BadInput if it is missing or not a tandem log."""
    if not os.path.isfile(path):
        raise BadInput(f"{path}: error: no such log file")
    if path.lower().endswith(".mat"):
        return read_mat(path)
    return read_csv(path)


def parse_units(text):
    """The units of a log's columns from `t=s; x.y=rad/s; ...` (a CSV log's `# units:` line, a
    MAT log's tandem_units): column name -> unit."""
    units = {}
    for entry in text.split(";"):
        name, equals, unit = entry.strip().partition("=")
        if equals and name and unit:
            units[name] = unit
    return units


def read_csv(path):
    """A CSV log as tandem writes it: `#` comment lines (`# units: t=s; x.y=m; ...` where the
    blocks declare units), the header `t,name,name[i],...`, then numbers."""
    units = {}
    comments = 0
    try:
        with open(path, newline="", encoding="utf-8") as f:
            line = f.readline()
            while line.startswith("#"):
                if line.startswith("# units:"):
                    units = parse_units(line[len("# units:"):])
                comments += 1
                line = f.readline()
            header = line.strip().split(",")
    except UnicodeDecodeError:
        raise BadInput(f"{path}: error: not a tandem log (not text: a CSV log is UTF-8 text, "
                       "a MAT log ends in .mat)") from None
    if not header or header[0] != "t" or len(header) < 2:
        raise BadInput(f"{path}: error: not a tandem log (the header must be t,block.port,...)")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data": said below
            data = np.loadtxt(path, delimiter=",", skiprows=comments + 1, ndmin=2, dtype=float)
    except ValueError as e:
        raise BadInput(f"{path}: error: not a tandem log: {e}") from None
    if data.shape[0] == 0:
        raise BadInput(f"{path}: error: the log has no rows")
    if data.shape[1] != len(header):
        raise BadInput(f"{path}: error: {data.shape[1]} columns, the header names {len(header)}")
    columns = {}
    for index, column in enumerate(header[1:], start=1):
        match = ELEMENT.match(column)
        columns.setdefault(match.group(1) if match else column, []).append(index)
    signals = {name: data[:, indices] for name, indices in columns.items()}
    return Log(path, file_stem(path), data[:, 0], signals, units)


def read_mat(path):
    """A MAT log: v7.3 (HDF5) with h5py, older versions with scipy.io.loadmat."""
    try:
        import h5py
    except ImportError:
        h5py = None
    if h5py is not None and h5py.is_hdf5(path):
        variables = read_mat_hdf5(path, h5py)
    else:
        variables = read_mat_v5(path)
    return log_from_mat_variables(path, variables)


def read_mat_v5(path):
    """The variables of a version 5 (or 4) MAT file: char arrays as str, numbers as float."""
    import scipy.io
    try:
        raw = scipy.io.loadmat(path, chars_as_strings=True, squeeze_me=False)
    except NotImplementedError:
        raise BadInput(f"{path}: error: a MAT v7.3 (HDF5) file needs h5py "
                       "(apt-get install python3-h5py)") from None
    except Exception as e:  # scipy raises several kinds on a file that is not MAT
        raise BadInput(f"{path}: error: not a MAT file: {e}") from None
    variables = {}
    for name, value in raw.items():
        if name.startswith("__"):
            continue
        value = np.asarray(value)
        if value.dtype.kind == "U":
            variables[name] = "".join(value.ravel().tolist())
        elif value.dtype.kind in "fiub":
            variables[name] = np.atleast_2d(value.astype(float))
    return variables


def read_mat_hdf5(path, h5py):
    """The variables of a MAT v7.3 file. MATLAB writes arrays column-major, so HDF5 holds them
    transposed (an N x w array is a w x N dataset), and char arrays as uint16 code units with
    the attribute MATLAB_class = 'char'."""
    variables = {}
    try:
        with h5py.File(path, "r") as f:
            for name, item in f.items():
                if not isinstance(item, h5py.Dataset):
                    continue  # #refs#, structs
                kind = item.attrs.get("MATLAB_class", b"double")
                kind = kind.decode() if isinstance(kind, bytes) else str(kind)
                empty = bool(item.attrs.get("MATLAB_empty", 0))  # data = its dimensions
                data = np.asarray(item[()])
                if kind == "char":
                    variables[name] = "" if empty else "".join(map(chr, data.T.ravel()))
                elif data.dtype.kind in "fiub":
                    variables[name] = np.zeros((0, 0)) if empty else np.atleast_2d(
                        data.astype(float)).T
    except OSError as e:
        raise BadInput(f"{path}: error: cannot read the MAT (HDF5) file: {e}") from None
    return variables


def log_from_mat_variables(path, variables):
    """The log in a MAT file's variables: t, the signals named by tandem_signals and
    tandem_variables (without them, every other numeric variable under its own name)."""
    t = variables.get("t")
    if not isinstance(t, np.ndarray) or t.size == 0 or min(t.shape) != 1:
        raise BadInput(f"{path}: error: not a tandem log: no time vector t (N x 1)")
    t = t.ravel()
    names_text = variables.get("tandem_signals")
    variables_text = variables.get("tandem_variables")
    if isinstance(names_text, str) and isinstance(variables_text, str):
        names = [s.strip() for s in names_text.split(",") if s.strip()]
        mat_names = [s.strip() for s in variables_text.split(",") if s.strip()]
        if len(names) != len(mat_names):
            raise BadInput(f"{path}: error: tandem_signals names {len(names)} signals, "
                           f"tandem_variables {len(mat_names)}")
    else:
        mat_names = [name for name, value in variables.items()
                     if name != "t" and isinstance(value, np.ndarray)]
        names = list(mat_names)
    signals = {}
    for name, mat_name in zip(names, mat_names):
        values = variables.get(mat_name)
        if not isinstance(values, np.ndarray):
            raise BadInput(f"{path}: error: no variable '{mat_name}' (signal {name})")
        if values.ndim != 2 or values.shape[0] != len(t):
            raise BadInput(f"{path}: error: '{mat_name}' is {' x '.join(map(str, values.shape))}"
                           f", not {len(t)} x width like t")
        signals[name] = values
    if not signals:
        raise BadInput(f"{path}: error: the file has no signals")
    diagram = variables.get("tandem_diagram")
    units = variables.get("tandem_units")
    return Log(path, diagram if isinstance(diagram, str) and diagram else file_stem(path),
               t, signals, parse_units(units) if isinstance(units, str) else {})


def display_available():
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def import_pyplot(window):
    """pyplot, on Agg unless a window is wanted; and whether a window can be opened (a display
    and an interactive backend)."""
    import matplotlib
    if not window:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if window and plt.get_backend().lower() in NON_INTERACTIVE_BACKENDS:
        window = False
    return plt, window


def run_name(log):
    """What a line of `log` is called among several logs: its file's stem (a sweep's
    --log-dir names each log after its run)."""
    return os.path.splitext(os.path.basename(log.path))[0]


def with_unit(logs, name):
    """`name (unit)` where a log says the signal's unit (`motor.speed (rad/s)`), else `name`."""
    unit = next((log.unit(name) for log in logs if log.unit(name)), "")
    return f"{name} ({unit})" if unit else name


def plot_signals(plt, logs, groups, ylabel=None):
    """One panel per group of signals, on a shared time axis; with several logs, each signal
    is a line per log, labelled `RUN: signal`. `ylabel` replaces every panel's y label (the
    signals' names). Returns the figure and its panels as (axes, twin axes or None)."""
    several = len(logs) > 1
    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False, layout="constrained",
                             figsize=(8, min(1.0 + 2.2 * len(groups), 16)))
    axes = axes[:, 0]
    for axis, group in zip(axes, groups):
        for log in logs:
            for name in group:
                for label, values in log.lines(name):
                    axis.plot(log.t, values, linewidth=1,
                              label=f"{run_name(log)}: {label}" if several else label)
        axis.set_ylabel(ylabel if ylabel else ", ".join(with_unit(logs, name) for name in group))
        axis.grid(True, alpha=0.3)
        axis.legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time (s)")
    start = min(log.t[0] for log in logs)
    stop = max(log.t[-1] for log in logs)
    if stop > start:
        axes[-1].set_xlim(start, stop)
    return fig, [(axis, None) for axis in axes]


def plot_figure8(plt, logs):
    """Figure 8 runs: the table's path on the course against the plan, with the robot's base
    path (bird's-eye view, as Figure 12), then for each run alpha and the estimated human force
    over time (as Figure 17)."""
    for log in logs:
        for name in FIGURE8_SIGNALS:
            log.lines(name)  # BadInput if missing
    several = len(logs) > 1
    fig, axes = plt.subplots(1 + len(logs), 1, layout="constrained",
                             figsize=(8, 4.5 + 2.2 * len(logs)),
                             gridspec_kw={"height_ratios": [3] + [1] * len(logs)})
    course = axes[0]
    low, high = 0.0, 8.0  # the course, 8 m x 8 m
    for index, log in enumerate(logs):
        color = f"C{index}"
        run = f" ({log.diagram})" if several else ""
        plan, table = log.signals["plan.pose"], log.signals["table.pose"]
        course.plot(plan[:, 1], plan[:, 2], "k:", linewidth=0.8,
                    label="plan (plan.pose)" if index == 0 else "_nolegend_")
        course.plot(table[:, 1], table[:, 2], color=color, linewidth=1.2,
                    label=f"table (table.pose){run}")
        paths = [table[:, 1:3]]
        if "robot.base_pose" in log.signals:
            base = log.signals["robot.base_pose"]
            course.plot(base[:, 1], base[:, 2], color=color, linestyle="--", linewidth=0.6,
                        label=f"robot base (robot.base_pose){run}")
            paths.append(base[:, 1:3])
        finite = np.concatenate(paths)
        finite = finite[np.isfinite(finite)]
        if finite.size:
            low, high = min(low, finite.min()), max(high, finite.max())
    course.set_xlim(low, high)
    course.set_ylim(low, high)
    course.set_aspect("equal")
    course.set_xlabel("x (m)")
    course.set_ylabel("y (m)")
    course.set_title("path on the course", fontsize="medium")
    course.grid(True, alpha=0.3)
    course.legend(loc="best", fontsize="small")
    panels = [(course, None)]
    for axis, log in zip(axes[1:], logs):
        twin = axis.twinx()
        alpha = axis.plot(log.t, log.signals["role.alpha"][:, 0], color="C0", linewidth=1,
                          label="alpha (role.alpha)")
        force = twin.plot(log.t, log.signals["estimator.human_y"][:, 0], "r--", linewidth=0.5,
                          label="human force, estimated (estimator.human_y)")
        axis.set_ylim(-1.1, 1.1)
        if log.t[-1] > log.t[0]:
            axis.set_xlim(log.t[0], log.t[-1])
        axis.set_ylabel("alpha")
        twin.set_ylabel("u_1,y,est (N)")
        axis.set_xlabel("time (s)")
        axis.grid(True, alpha=0.3)
        if several:
            axis.set_title(log.diagram, fontsize="medium")
        # The legend belongs to the panel: draw the left axes over the twin so it stays on top.
        axis.set_zorder(twin.get_zorder() + 1)
        axis.patch.set_visible(False)
        axis.legend(handles=alpha + force, loc="best", fontsize="small")
        panels.append((axis, twin))
    return fig, panels


def finite_or_none(value):
    value = float(value)
    return value if math.isfinite(value) else None


def describe(fig, panels, title, out, path):
    """Writes the figure as JSON: title, and per panel its labels, legend and lines."""
    first = panels[0][0]
    described = []
    for axis, twin in panels:
        lines = []
        for side, owner in (("left", axis), ("right", twin)):
            if owner is None:
                continue
            for line in owner.get_lines():
                x, y = np.asarray(line.get_xdata()), np.asarray(line.get_ydata())
                lines.append({"label": line.get_label(), "axis": side, "points": int(len(x)),
                              "x_first": finite_or_none(x[0]), "x_last": finite_or_none(x[-1]),
                              "y_first": finite_or_none(y[0]), "y_last": finite_or_none(y[-1])})
        legend = axis.get_legend()
        described.append({
            "title": axis.get_title(), "xlabel": axis.get_xlabel(), "ylabel": axis.get_ylabel(),
            "ylabel_right": twin.get_ylabel() if twin is not None else None,
            "shares_x_with_first": bool(axis.get_shared_x_axes().joined(first, axis)),
            "legend": [text.get_text() for text in legend.get_texts()] if legend else None,
            "lines": lines})
    with open(path, "w") as f:
        json.dump({"title": title, "output": out, "script": os.path.abspath(__file__),
                   "panels": described}, f, indent=2)
        f.write("\n")


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        prog=os.environ.get("TANDEM_PLOT_PROG", "tandem_plot.py"),
        usage="%(prog)s LOG [LOG ...] [SIGNAL ...] [--panel A,B]... [--out FILE.png|svg|pdf] "
              "[--from S]\n       [--to S] [--title TEXT] [--ylabel TEXT] [--preset figure8] "
              "[--describe FILE.json]",
        description="Plots a tandem log (CSV or MAT): one panel per signal by default.",
        epilog="Exit codes: 0 ok, 2 bad input, 1 failure while plotting.")
    # LOG is checked below: argparse's own message would call SIGNAL required too.
    parser.add_argument("log", metavar="LOG", nargs="?",
                        help="the log: CSV as tandem writes it, or MAT (.mat, v5 or 7.3)")
    parser.add_argument("signals", nargs="*", metavar="SIGNAL",
                        help="signals to plot, one panel each: block.port or block.port[i] "
                             "(default: all); with --preset figure8, more logs")
    parser.add_argument("--panel", action="append", default=[], metavar="A,B",
                        help="one panel with these signals (comma-separated); repeatable")
    parser.add_argument("--out", metavar="FILE", help="write the figure to FILE.png, .svg or .pdf")
    parser.add_argument("--from", dest="start", type=float, metavar="S", help="start time, s")
    parser.add_argument("--to", dest="stop", type=float, metavar="S", help="end time, s")
    parser.add_argument("--preset", choices=["figure8"],
                        help="figure8: the table's path on the course and alpha over time")
    parser.add_argument("--describe", metavar="FILE.json",
                        help="write the figure's panels, lines and labels as JSON")
    parser.add_argument("--title", metavar="TEXT", help="the figure's title (default: the "
                        "diagram's name)")
    parser.add_argument("--ylabel", metavar="TEXT",
                        help="every panel's y label (default: its signals' names)")
    args = parser.parse_intermixed_args(argv)
    if args.log is None:
        parser.error("the following argument is required: LOG")
    if args.out and not args.out.lower().endswith(FORMATS):
        parser.error(f"--out {args.out}: the file must end in .png, .svg or .pdf")
    if args.start is not None and args.stop is not None and args.start >= args.stop:
        parser.error(f"--from {args.start:g} must be before --to {args.stop:g}")
    if args.preset and args.panel:
        parser.error(f"--preset {args.preset} chooses the panels; give no --panel")
    return args


def run(argv):
    args = parse_arguments(argv)
    if args.preset == "figure8":
        paths = [args.log] + args.signals
        for path in args.signals:
            if not os.path.isfile(path):
                raise BadInput(f"{path}: error: no such log file (with --preset figure8, "
                               "every argument is a Figure 8 log)")
        logs = [read_log(path).cropped(args.start, args.stop) for path in paths]
        title = logs[0].diagram if len(logs) == 1 else "Figure 8: " + ", ".join(
            log.diagram for log in logs)
        plot = lambda plt: plot_figure8(plt, logs)  # noqa: E731
    else:
        # Several logs, then signals: `tandem plot logs/*.csv motor.speed` (one line per log).
        extra = []
        while args.signals and os.path.isfile(args.signals[0]):
            extra.append(args.signals.pop(0))
        logs = [read_log(p).cropped(args.start, args.stop) for p in [args.log] + extra]
        log = logs[0]
        groups = []
        for panel in args.panel:
            names = [name.strip() for name in panel.split(",") if name.strip()]
            if not names:
                raise BadInput(f"tandem plot: error: --panel '{panel}' names no signal")
            groups.append(names)
        groups += [[name] for name in args.signals]
        if not groups:
            groups = [[name] for name in log.signals]
        for group in groups:
            for name in group:
                for each in logs:
                    each.lines(name)  # BadInput before any figure is made
        title = log.diagram if len(logs) == 1 else f"{log.diagram}: {len(logs)} runs"
        plot = lambda plt: plot_signals(plt, logs, groups, args.ylabel)  # noqa: E731

    out = args.out
    plt, window = import_pyplot(out is None and display_available())
    try:
        fig, panels = plot(plt)
    except BadInput:
        raise
    except Exception:  # a display that the GUI cannot open (no X server behind $DISPLAY)
        if not window:
            raise
        plt.switch_backend("Agg")
        window = False
        fig, panels = plot(plt)
    if args.title:
        title = args.title
    fig.suptitle(title)
    if out is None and not window:
        out = os.path.splitext(args.log)[0] + ".png"
    if args.describe:
        describe(fig, panels, title, out, args.describe)
    if out is None:
        plt.show()
        return EXIT_OK
    fig.savefig(out, dpi=100)
    print(f"{'no display: ' if args.out is None else ''}wrote {out}")
    return EXIT_OK


def main(argv=None):
    """Runs `tandem plot` with `argv` (default: the command line); returns the exit code."""
    try:
        return run(sys.argv[1:] if argv is None else argv)
    except BadInput as e:
        print(e, file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as e:  # a failure while plotting or writing the figure
        print(f"tandem plot: error: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_FAILURE


if __name__ == "__main__":
    sys.exit(main())
