"""Figures of the simulated user study, after Figures 7 and 12-18 of Mörtl et al. (2012).

Every function draws one figure and saves it as NAME.png and NAME.svg in an output folder.
Time-series inputs are DataFrames of `tandem run` logs (`t`, then `block.port[i]` columns);
the bar charts take analysis.analyze()'s results.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

import analysis  # noqa: E402

GREYS = {"CRA": "0.85", "WPRA": "0.55", "DPRA": "0.25"}   # bar fill per condition
TABLE_SIZE = (0.85, 1.7)   # m along x^C and y^C (the grasp points sit on the y^C axis)
COURSE_SIZE = 8.0          # m, side of the square lab area
BAR_LABELS = {"human_mean_force": "human", "robot_mean_force": "robot",
              "human_work": "W₁ (human)", "robot_work": "W₂ (robot)", "table_work": "W_table",
              "adi": "applied wrenches\n(the paper's)", "adi_measured": "robot's measured\nwrench"}

plt.rcParams.update({"font.size": 9, "axes.spines.top": False, "axes.spines.right": False,
                     "svg.hashsalt": "tandem", "svg.fonttype": "none"})


def save(fig, out, name):
    """Writes `fig` as OUT/NAME.png (150 dpi) and OUT/NAME.svg, closes it, returns the paths."""
    os.makedirs(out, exist_ok=True)
    paths = [os.path.join(out, f"{name}.{ext}") for ext in ("png", "svg")]
    fig.savefig(paths[0], dpi=150, bbox_inches="tight")
    fig.savefig(paths[1], bbox_inches="tight", metadata={"Date": None})  # reproducible SVG
    plt.close(fig)
    return paths


def column(log, *names):
    """The first of `names` that is a column of `log` (a time-series DataFrame); KeyError
    listing the candidates if none is."""
    for name in names:
        if name in log:
            return log[name]
    raise KeyError(f"none of the columns {', '.join(names)}")


def alpha_and_force(axis, log, force_names, force_label):
    """Draws alpha (solid, left axis, [-1, 1]) and a force (dashed, right axis, N) of `log`
    over its `t` column on `axis`; returns the right axis."""
    axis.plot(log["t"], column(log, "role.alpha", "wpra.alpha", "dpra.alpha"), "k-",
              linewidth=1.2, label="α")
    axis.set_ylim(-1.1, 1.1)
    axis.set_ylabel("α")
    axis.set_xlim(log["t"].iloc[0], log["t"].iloc[-1])
    twin = axis.twinx()
    twin.plot(log["t"], column(log, *force_names), "--", color="0.45", linewidth=0.8,
              label=force_label)
    twin.set_ylabel(f"{force_label} (N)")
    twin.spines["right"].set_visible(True)
    limit = 1.1 * max(1.0, float(column(log, *force_names).abs().max()))
    twin.set_ylim(-limit, limit)   # zero force at alpha = 0
    axis.axhline(0.0, color="0.7", linewidth=0.5)
    return twin


def figure7(wpra, dpra, out):
    """Figure 7: alpha of WPRA (a) and DPRA (b) driven by the scripted human force (the
    figure7_wpra/dpra.yaml logs: `t`, `human.y`, `role.alpha`)."""
    fig, axes = plt.subplots(2, 1, figsize=(6.5, 4.5), sharex=True)
    for axis, log, title in zip(axes, (wpra, dpra), ("(a) WPRA", "(b) DPRA")):
        alpha_and_force(axis, log, ("human.y",), "ũ₁,y (scripted)")
        axis.set_title(title, loc="left")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    return save(fig, out, "figure7")


def pose_polygon(x, y, phi, size=TABLE_SIZE):
    """Corners of a size[0] x size[1] rectangle centred at (x, y), rotated by phi."""
    c, s = math.cos(phi), math.sin(phi)
    half = ((-1, -1), (1, -1), (1, 1), (-1, 1))
    return [(x + c * hx * size[0] / 2 - s * hy * size[1] / 2,
             y + s * hx * size[0] / 2 + c * hy * size[1] / 2) for hx, hy in half]


def figure12(course, grasp_human, grasp_robot, logs, out, obstacles=()):
    """Figure 12: bird's-eye view of the 8 m x 8 m course. `course`: rows (x, y, phi) of the
    parking configurations (start, p1..p4, back to start); the table is drawn there as a
    1.7 m x 0.85 m rectangle with the human's (circle) and robot's (square) grasp points at
    `grasp_human`, `grasp_robot` (r_ic of eq. 4: from the grasp to the origin, x^C, y^C, m).
    `logs`: {label: log} of sample trials whose plan (`plan.pose[1..2]`, dotted, from the
    first log) and table path (`table.pose[1..2]`) are drawn. `obstacles`: boxes
    (x_min, y_min, x_max, y_max), drawn grey."""
    fig, axis = plt.subplots(figsize=(5.5, 5.5))
    axis.add_patch(Rectangle((0, 0), COURSE_SIZE, COURSE_SIZE, fill=False, linewidth=1.5))
    for x_min, y_min, x_max, y_max in obstacles:
        axis.add_patch(Rectangle((x_min, y_min), x_max - x_min, y_max - y_min, facecolor="0.6",
                                 edgecolor="none", zorder=2))
    for i, (x, y, phi) in enumerate(course[:-1] if course[0] == course[-1] else course):
        axis.add_patch(Polygon(pose_polygon(x, y, phi), closed=True, facecolor="0.9",
                               edgecolor="k", linewidth=0.8, zorder=3))
        for grasp, marker in ((grasp_human, "o"), (grasp_robot, "s")):
            # r_ic points from the grasp to the table's origin (eq. 4): x_i = x_c - R r_ic.
            gx = x - (math.cos(phi) * grasp[0] - math.sin(phi) * grasp[1])
            gy = y - (math.sin(phi) * grasp[0] + math.cos(phi) * grasp[1])
            axis.plot(gx, gy, marker, color="k", markersize=5, zorder=4)
        axis.annotate("start" if i == 0 else f"p{i}", (x, y), xytext=(12, 0),
                      textcoords="offset points", va="center", fontweight="bold", zorder=5)
    if logs:
        first = next(iter(logs.values()))
        axis.plot(first["plan.pose[1]"], first["plan.pose[2]"], "k:", linewidth=1.2,
                  label="plan")
        for label, log in logs.items():
            axis.plot(log["table.pose[1]"], log["table.pose[2]"], linewidth=0.9,
                      label=f"table, {label}")
    axis.plot([], [], "ko", markersize=5, label="human's grasp")
    axis.plot([], [], "ks", markersize=5, label="robot's grasp")
    axis.set_xlim(-0.2, COURSE_SIZE + 0.2)
    axis.set_ylim(-0.2, COURSE_SIZE + 0.2)
    axis.set_aspect("equal")
    axis.set_xlabel("x (m)")
    axis.set_ylabel("y (m)")
    axis.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    return save(fig, out, "figure12")


def significance_brackets(axis, positions, tops, row):
    """Brackets with stars over the bars at `positions` (x, per condition) whose tops
    (mean + SE) are `tops`, for each significant Bonferroni pair in `row` (analyze())."""
    span = max(tops) if max(tops) > 0 else 1.0
    level = max(tops) + 0.06 * span
    for a, b in analysis.PAIRS:
        mark = analysis.stars(row[f"p_bonf_{analysis.CONDITIONS[a]}-{analysis.CONDITIONS[b]}"])
        if not mark:
            continue
        xa, xb = positions[a], positions[b]
        axis.plot([xa, xa, xb, xb], [level - 0.02 * span, level, level, level - 0.02 * span],
                  "k-", linewidth=0.7)
        axis.text((xa + xb) / 2, level, mark, ha="center", va="bottom")
        level += 0.09 * span
    return level


def bar_figure(results, measures, ylabel, name, out):
    """Bars of the condition means of `measures` (rows of analyze()'s `results`), grouped by
    measure, with standard errors across subjects and brackets for the significant
    Bonferroni pairs (* p < .05, ** p < .01, *** p < .001); after Figures 13-16."""
    width = 0.26
    fig, axis = plt.subplots(figsize=(1.2 + 1.3 * len(measures), 3.2))
    ceiling = 0.0
    for g, measure in enumerate(measures):
        row = results.loc[measure]
        positions = [g + (j - 1) * width for j in range(len(analysis.CONDITIONS))]
        means = [row[f"mean_{c}"] for c in analysis.CONDITIONS]
        errors = [row[f"se_{c}"] for c in analysis.CONDITIONS]
        for x, c, m, e in zip(positions, analysis.CONDITIONS, means, errors):
            axis.bar(x, m, width, yerr=e, color=GREYS[c], edgecolor="k", linewidth=0.6,
                     capsize=3, error_kw={"linewidth": 0.8}, label=c if g == 0 else None)
        tops = [m + e for m, e in zip(means, errors)]
        ceiling = max(ceiling, significance_brackets(axis, positions, tops, row))
    axis.set_ylim(0, ceiling * 1.05)
    axis.set_xticks(range(len(measures)))
    axis.set_xticklabels([BAR_LABELS.get(m, "") for m in measures])
    axis.set_ylabel(ylabel)
    axis.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return save(fig, out, name)


def bar_figures(results, out):
    """Figures 13-16 from analyze()'s results: completion time; mean wrenches of human and
    robot; work W1, W2, W_table; ADI on the applied wrenches (section 6.1.3, the paper's)
    and, when the study has it, beside it on the robot's measured wrench. A figure whose
    (first) measures are missing is skipped.
    Returns {figure name: paths}."""
    specs = (("figure13", ("completion_time",), "completion time (s)"),
             ("figure14", ("human_mean_force", "robot_mean_force"), "mean applied wrench (N)"),
             ("figure15", ("human_work", "robot_work", "table_work"), "work (J)"),
             ("figure16", ("adi", "adi_measured"), "amount of disagreement ADI (N s)"))
    figures = {}
    for name, measures, ylabel in specs:
        present = tuple(m for m in measures if m in results.index)
        if present and present[0] == measures[0] and (name == "figure16" or present == measures):
            figures[name] = bar_figure(results, present, ylabel, name, out)
    return figures


def segment_times(log, course, tolerance=1e-3):
    """Times at which the plan (`plan.pose[1..2]`) first reaches p1, p2, ... of `course` in
    turn (the ends of the task segments s1, s2, ...); stops at the first one not reached."""
    times, start = [], 0
    x, y, t = (log[c].to_numpy() for c in ("plan.pose[1]", "plan.pose[2]", "t"))
    for px, py, _ in course[1:]:
        hits = ((x[start:] - px) ** 2 + (y[start:] - py) ** 2 < tolerance ** 2).nonzero()[0]
        if len(hits) == 0:
            break
        start += hits[0]
        times.append(t[start])
        start += 1
    return times


def figure17(logs, course, out):
    """Figure 17: a sample trial per dynamic condition, {"WPRA": log, "DPRA": log} (figure8
    logs with `t`, `role.alpha`, `estimator.human_y`): alpha (solid) and the estimated human
    force ũ_1,y,est^C (dashed); bold vertical lines separate the task segments when the log
    has `plan.pose[1..2]` and `course` is given."""
    fig, axes = plt.subplots(len(logs), 1, figsize=(7, 2.3 * len(logs)), squeeze=False)
    for axis, (label, log) in zip(axes[:, 0], logs.items()):
        alpha_and_force(axis, log, ("estimator.human_y",), "ũ₁,y,est")
        if course and "plan.pose[1]" in log:
            for t in segment_times(log, course)[:-1]:
                axis.axvline(t, color="k", linewidth=2.0)
        axis.set_title(label, loc="left")
    axes[-1, 0].set_xlabel("t (s)")
    fig.tight_layout()
    return save(fig, out, "figure17")


def figure18(histograms, out):
    """Figure 18: the frequency distribution of alpha per condition (analysis.alpha_histograms:
    rows per condition, columns the equal bins over [-1, 1]), in % of the trial time."""
    bins = histograms.shape[1]
    width = 2.0 / bins
    centres = [-1 + width * (j + 0.5) for j in range(bins)]
    fig, axes = plt.subplots(1, len(histograms), figsize=(2.6 * len(histograms), 2.6),
                             sharey=True, squeeze=False)
    for axis, (condition, row) in zip(axes[0], histograms.iterrows()):
        axis.bar(centres, 100 * row.to_numpy(), width * 0.9, color=GREYS[condition],
                 edgecolor="k", linewidth=0.5)
        axis.set_title(condition)
        axis.set_xlim(-1.05, 1.05)
        axis.set_xlabel("α")
    axes[0, 0].set_ylabel("time (%)")
    fig.tight_layout()
    return save(fig, out, "figure18")
