"""Every quantitative statement of section 7.1 of Mörtl et al. (2012), tested on a simulated
study: each ordering, each "significant" and "not significant", and Figure 18's distributions.

STATEMENTS lists them in the paper's order. evaluate() decides each from analysis.analyze()'s
results and analysis.alpha_histograms(), and markdown_table() writes the table of
docs/study-results.md: the paper's words, the simulated value, the test, holds / differs, and
for a statement that differs the reason recorded in tools/study/reasons.yaml (keyed by the
statement's id), or "no reason recorded".

Tests, with ALPHA = 0.05 as in section 7:
- effect: the repeated-measures ANOVA (Huynh-Feldt corrected where Mauchly's test rejects
  sphericity) has p < ALPHA.
- less: mean of `a` below mean of `b`, and their Bonferroni-corrected paired t-test has
  p < ALPHA.
- below: the ordering of the means alone (the paper's "slightly smaller", "highest", no test).
- similar: the Bonferroni-corrected paired t-test has p >= ALPHA.
- Figure 18: see the functions towards_maximum, three_states_uniform, between_states.
The paper's own significance level (p < 0.001 and so on) is shown beside the simulated p; a
statement holds at ALPHA, the column `at the paper's level` says whether it also reaches that.
"""
import os

import yaml

import analysis

ALPHA = analysis.ALPHA
CONDITIONS = analysis.CONDITIONS

# Figure 18's criteria (fractions of a condition's time, or of its time at DPRA's three
# levels), our reading of the paper's words: "almost uniform" as each level's share of the
# time at the levels between half and one and a half times a third (1/6 to 1/2); "towards
# maximum effort" as the top bin the most frequent and more than half the time at alpha >= 0.5;
# "values in between" as more than 1 % of the time outside the three levels' bins.
UNIFORM_LOW, UNIFORM_HIGH = 1.0 / 6.0, 1.0 / 2.0
MAXIMUM_SHARE = 0.5      # WPRA: more than half the time at alpha >= 0.5
BETWEEN_SHARE = 0.01     # DPRA: more than 1 % of the time between the levels

# (id, section, the paper's statement, kind, arguments, the paper's level)
STATEMENTS = [
    ("ct_effect", "7.1.1", "condition has a significant effect on completion time", "effect",
     ("completion_time",), 0.001),
    ("ct_wpra_cra", "7.1.1", "completion time WPRA < CRA, significant", "less",
     ("completion_time", "WPRA", "CRA"), 0.05),
    ("ct_wpra_dpra", "7.1.1", "completion time WPRA < DPRA, significant", "less",
     ("completion_time", "WPRA", "DPRA"), 0.05),
    ("ct_dpra_cra_order", "7.1.1", "completion time slightly smaller in DPRA than in CRA",
     "below", ("completion_time", "DPRA", "CRA"), None),
    ("ct_dpra_cra_ns", "7.1.1", "completion time DPRA vs CRA not significant", "similar",
     ("completion_time", "DPRA", "CRA"), None),
    ("hf_effect", "7.1.2", "condition has a significant effect on the human's wrench",
     "effect", ("human_mean_force",), 0.001),
    ("rf_effect", "7.1.2", "condition has a significant effect on the robot's wrench",
     "effect", ("robot_mean_force",), 0.001),
    ("hf_wpra_cra", "7.1.2", "human's wrench WPRA < CRA, significant", "less",
     ("human_mean_force", "WPRA", "CRA"), 0.001),
    ("hf_wpra_dpra", "7.1.2", "human's wrench WPRA < DPRA, significant", "less",
     ("human_mean_force", "WPRA", "DPRA"), 0.001),
    ("hf_cra_dpra", "7.1.2", "human's wrench DPRA > CRA, significant (highest under DPRA)",
     "less", ("human_mean_force", "CRA", "DPRA"), 0.001),
    ("rf_cra_wpra", "7.1.2", "robot's wrench WPRA > CRA, significant", "less",
     ("robot_mean_force", "CRA", "WPRA"), 0.001),
    ("rf_cra_dpra", "7.1.2", "robot's wrench DPRA > CRA, significant", "less",
     ("robot_mean_force", "CRA", "DPRA"), 0.001),
    ("w1_effect", "7.1.2", "condition has a significant effect on the human's work", "effect",
     ("human_work",), 0.001),
    ("w2_effect", "7.1.2", "condition has a significant effect on the robot's work", "effect",
     ("robot_work",), 0.001),
    ("wt_effect", "7.1.2", "condition has a significant effect on the work on the table",
     "effect", ("table_work",), 0.001),
    ("w1_wpra_cra", "7.1.2", "human's work least under WPRA: WPRA < CRA, significant", "less",
     ("human_work", "WPRA", "CRA"), 0.001),
    ("w1_wpra_dpra", "7.1.2", "human's work least under WPRA: WPRA < DPRA, significant",
     "less", ("human_work", "WPRA", "DPRA"), 0.001),
    ("w1_cra_dpra", "7.1.2", "human's work most under DPRA: DPRA > CRA, significant", "less",
     ("human_work", "CRA", "DPRA"), 0.001),
    ("wt_wpra_cra", "7.1.2", "work on the table WPRA < CRA, significant", "less",
     ("table_work", "WPRA", "CRA"), 0.05),
    ("wt_wpra_dpra", "7.1.2", "work on the table WPRA < DPRA, significant", "less",
     ("table_work", "WPRA", "DPRA"), 0.001),
    ("wt_cra_dpra", "7.1.2", "work on the table largest under DPRA: DPRA > CRA, significant",
     "less", ("table_work", "CRA", "DPRA"), 0.001),
    ("w2_cra_wpra", "7.1.2", "robot's work WPRA > CRA, significant", "less",
     ("robot_work", "CRA", "WPRA"), 0.001),
    ("w2_cra_dpra", "7.1.2", "robot's work DPRA > CRA, significant", "less",
     ("robot_work", "CRA", "DPRA"), 0.001),
    ("w2_wpra_dpra_order", "7.1.2", "robot's work highest in DPRA (DPRA > WPRA)", "below",
     ("robot_work", "WPRA", "DPRA"), None),
    ("w2_wpra_dpra_ns", "7.1.2", "robot's work WPRA vs DPRA not significant", "similar",
     ("robot_work", "WPRA", "DPRA"), None),
    ("adi_effect", "7.1.3", "condition has a significant effect on the amount of disagreement",
     "effect", ("adi",), 0.05),
    ("adi_cra_wpra_ns", "7.1.3", "disagreement similar under CRA and WPRA (not significant)",
     "similar", ("adi", "CRA", "WPRA"), None),
    ("adi_dpra_cra", "7.1.3", "disagreement DPRA < CRA, significant", "less",
     ("adi", "DPRA", "CRA"), 0.001),
    ("adi_dpra_wpra", "7.1.3", "disagreement DPRA < WPRA, significant", "less",
     ("adi", "DPRA", "WPRA"), 0.001),
    ("fig18_wpra_max", "7.1.4", "Figure 18: under WPRA the robot acted towards maximum effort",
     "towards_maximum", ("WPRA",), None),
    ("fig18_dpra_uniform", "7.1.4",
     "Figure 18: under DPRA an almost uniform distribution between the three states",
     "three_states_uniform", ("DPRA",), None),
    ("fig18_dpra_between", "7.1.4",
     "Figure 18: under DPRA values in between the three states (transitions)",
     "between_states", ("DPRA",), None),
]


def format_p(p):
    return analysis.format_p(p)


def bins(histogram):
    """(lower edges, values) of a histogram row over [-1, 1] in equal bins."""
    values = list(histogram)
    width = 2.0 / len(values)
    return [-1.0 + j * width for j in range(len(values))], values


def level_bins(histogram):
    """Indices of the bins holding DPRA's levels -1, 0 and 1 (alpha = 0 is the lower edge of
    its bin, alpha = 1 is in the last)."""
    n = len(histogram)
    return [0, n // 2, n - 1]


def towards_maximum(histogram):
    """(holds, value text, test text): the top bin is the most frequent and more than
    MAXIMUM_SHARE of the time is at alpha >= 0.5."""
    edges, values = bins(histogram)
    top = max(range(len(values)), key=lambda j: values[j])
    high = sum(v for e, v in zip(edges, values) if e >= 0.5 - 1e-12)
    holds = top == len(values) - 1 and high > MAXIMUM_SHARE
    close = "]" if top == len(values) - 1 else ")"
    return holds, (f"most frequent bin [{edges[top]:.1f}, {edges[top] + 2 / len(values):.1f}"
                   f"{close}, {values[top]:.0%}; time at α ≥ 0.5: {high:.0%}"), \
        f"top bin most frequent and time at α ≥ 0.5 > {MAXIMUM_SHARE:.0%}"


def three_states_uniform(histogram):
    """(holds, value text, test text): each of the levels -1, 0, 1 holds between UNIFORM_LOW
    and UNIFORM_HIGH of the time spent at the three levels."""
    shares = [histogram[j] for j in level_bins(histogram)]
    total = sum(shares)
    fractions = [s / total if total > 0 else 0.0 for s in shares]
    holds = total > 0 and all(UNIFORM_LOW <= f <= UNIFORM_HIGH for f in fractions)
    text = ", ".join(f"α = {level}: {f:.0%}" for level, f in zip((-1, 0, 1), fractions))
    return holds, f"of the time at the levels: {text}", \
        "each level's share of the time at the levels in [1/6, 1/2]"


def between_states(histogram):
    """(holds, value text, test text): more than BETWEEN_SHARE of the time outside the three
    level bins."""
    levels = set(level_bins(histogram))
    between = sum(v for j, v in enumerate(histogram) if j not in levels)
    return between > BETWEEN_SHARE, f"time between the levels: {between:.1%}", \
        f"time outside the level bins > {BETWEEN_SHARE:.0%}"


HISTOGRAM_TESTS = {"towards_maximum": towards_maximum,
                   "three_states_uniform": three_states_uniform,
                   "between_states": between_states}


def pair_p(row, a, b):
    """Bonferroni-corrected p of the pair (a, b) in either order."""
    key = f"p_bonf_{a}-{b}"
    return row[key] if key in row else row[f"p_bonf_{b}-{a}"]


def evaluate(results, histograms=None):
    """One dict per statement of STATEMENTS: id, section, statement, value, test, holds
    (True/False, None when its measure is missing), paper_level (text) and at_level (whether
    the simulated p also reaches the paper's level; None where there is no level)."""
    rows = []
    for sid, section, text, kind, args, level in STATEMENTS:
        row = {"id": sid, "section": section, "statement": text, "holds": None,
               "value": "not in the study", "test": "", "at_level": None,
               "paper_level": f"p < {level:g}" if level else ""}
        if kind in HISTOGRAM_TESTS:
            condition = args[0]
            if histograms is not None and condition in histograms.index:
                holds, value, test = HISTOGRAM_TESTS[kind](list(histograms.loc[condition]))
                row.update(holds=bool(holds), value=value, test=test)
            rows.append(row)
            continue
        measure = args[0]
        if measure not in results.index:
            rows.append(row)
            continue
        r = results.loc[measure]
        if kind == "effect":
            p = r["p_report"]
            df = (f"{r['df1_hf']:.2f}, {r['df2_hf']:.2f}" if r["corrected"]
                  else f"{r['df1']:.0f}, {r['df2']:.0f}")
            row.update(holds=bool(p < ALPHA), value=f"F({df}) = {r['F']:.2f}, p {pval(p)}",
                       test="RM ANOVA p < 0.05")
            row["at_level"] = bool(p < level) if level else None
        else:
            a, b = args[1], args[2]
            mean_a, mean_b = r[f"mean_{a}"], r[f"mean_{b}"]
            p = pair_p(r, a, b)
            value = f"{a} {mean_a:.3g} vs {b} {mean_b:.3g}, Bonferroni p {pval(p)}"
            if kind == "less":
                row.update(holds=bool(mean_a < mean_b and p < ALPHA), value=value,
                           test=f"{a} < {b} and Bonferroni p < 0.05")
                row["at_level"] = bool(mean_a < mean_b and p < level) if level else None
            elif kind == "below":
                row.update(holds=bool(mean_a < mean_b), value=value,
                           test=f"mean {a} < mean {b}")
            elif kind == "similar":
                row.update(holds=bool(p >= ALPHA), value=value, test="Bonferroni p ≥ 0.05")
            else:
                raise ValueError(f"statement {sid}: unknown kind {kind}")
        rows.append(row)
    return rows


def pval(p):
    """'< 0.001' or '= 0.012'."""
    text = format_p(p)
    return text if text.startswith("<") else f"= {text}"


def load_reasons(path):
    """{statement id: reason} from a YAML mapping (an absent file: no reasons)."""
    if not path or not os.path.exists(path):
        return {}
    with open(path) as f:
        reasons = yaml.safe_load(f) or {}
    unknown = sorted(set(reasons) - {s[0] for s in STATEMENTS})
    if unknown:
        raise ValueError(f"{path}: reasons for unknown statements {unknown}")
    return {k: " ".join(str(v).split()) for k, v in reasons.items()}


def count(rows):
    """(number that hold, number decided)."""
    decided = [r for r in rows if r["holds"] is not None]
    return sum(1 for r in decided if r["holds"]), len(decided)


def markdown_table(rows, reasons=None):
    """The Markdown table of evaluate()'s rows with a heading line giving the count that
    holds; a differing row carries its reason from `reasons` (or says none is recorded)."""
    reasons = reasons or {}
    held, decided = count(rows)
    lines = [f"{held} of {decided} statements of section 7.1 hold in the simulation.", "",
             "| # | § | the paper | simulated | test | | paper's level | reason it differs |",
             "|---|---|---|---|---|---|---|---|"]
    for i, r in enumerate(rows, 1):
        verdict = {True: "holds", False: "**differs**", None: "—"}[r["holds"]]
        level = r["paper_level"]
        if r["at_level"] is not None:
            level += " (reached)" if r["at_level"] else " (not reached)"
        reason = ""
        if r["holds"] is False:
            reason = reasons.get(r["id"], "no reason recorded")
        lines.append(f"| {i} | {r['section']} | {r['statement']} | {r['value']} | {r['test']} "
                     f"| {verdict} | {level} | {reason} |")
    return "\n".join(lines) + "\n"
