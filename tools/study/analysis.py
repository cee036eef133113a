"""Statistics of the simulated user study (sections 6-7 of Mörtl et al. 2012).

Input is the CSV of `tandem sweep`: one row per run with the columns `subject`, `trial`,
`condition` (0 CRA, 1 WPRA, 2 DPRA), `status` ("ok" or "failed") and the measures of section
6.1 (see MEASURES) and `alpha_histogram[0]` ... `alpha_histogram[19]`; other columns are
ignored. Each measure is averaged over a subject's trials per condition, and the subject x
condition table is tested with a one-way repeated-measures ANOVA, Mauchly's test of
sphericity (Huynh-Feldt correction where it is violated) and Bonferroni-corrected paired
t-tests, as in section 7.
"""
import itertools
import math

import numpy as np
import pandas as pd
from scipy import stats

CONDITIONS = ("CRA", "WPRA", "DPRA")  # index = value of the `condition` column

# column -> (label, unit); the order is that of the paper's Figures 13-16
MEASURES = {
    "completion_time": ("completion time", "s"),
    "human_mean_force": ("human mean wrench", "N"),
    "robot_mean_force": ("robot mean wrench", "N"),
    "human_work": ("human work W1", "J"),
    "robot_work": ("robot work W2", "J"),
    "table_work": ("work on table W_table", "J"),
    "adi": ("ADI, applied wrenches (the paper's)", "N s"),
    "adi_measured": ("ADI, robot's measured wrench", "N s"),
}

ALPHA = 0.05
SPHERICITY_ALPHA = 0.05
PAIRS = tuple(itertools.combinations(range(len(CONDITIONS)), 2))


def load_study(path):
    """Reads a sweep CSV; returns (the successful runs as a DataFrame, number of failed runs).

    A run is failed when `status` is not "ok" (a missing `status` column counts every row as
    ok). The `condition` column is required and mapped to a `condition_name` column.
    """
    frame = pd.read_csv(path)
    for column in ("subject", "condition"):
        if column not in frame:
            raise ValueError(f"{path}: no `{column}` column")
    ok = frame["status"].astype(str).str.strip().eq("ok") if "status" in frame else \
        pd.Series(True, index=frame.index)
    runs = frame[ok].copy()
    runs["condition"] = runs["condition"].astype(int)
    unknown = sorted(set(runs["condition"]) - set(range(len(CONDITIONS))))
    if unknown:
        raise ValueError(f"{path}: unknown condition values {unknown}")
    runs["condition_name"] = [CONDITIONS[c] for c in runs["condition"]]
    return runs, int((~ok).sum())


def subject_table(runs, measure):
    """Subject x condition table of `measure`: the mean over each subject's trials (NaN values
    skipped), columns in CONDITIONS order; subjects lacking a condition are dropped."""
    table = runs.pivot_table(index="subject", columns="condition_name", values=measure,
                             aggfunc="mean")
    return table.reindex(columns=list(CONDITIONS)).dropna()


def rm_anova(y):
    """One-way repeated-measures ANOVA of an n x k array (subjects x conditions).

    Returns dict F, df1 = k - 1, df2 = (n - 1)(k - 1), p and partial eta squared
    SS_cond / (SS_cond + SS_error), with SS_error the condition x subject interaction.
    """
    y = np.asarray(y, dtype=float)
    n, k = y.shape
    grand = y.mean()
    ss_cond = n * ((y.mean(axis=0) - grand) ** 2).sum()
    ss_subj = k * ((y.mean(axis=1) - grand) ** 2).sum()
    ss_error = ((y - grand) ** 2).sum() - ss_cond - ss_subj
    df1, df2 = k - 1, (n - 1) * (k - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = (ss_cond / df1) / (ss_error / df2)
        eta = ss_cond / (ss_cond + ss_error)
    return {"F": f, "df1": df1, "df2": df2, "p": stats.f.sf(f, df1, df2), "eta2p": eta}


def orthonormal_contrasts(k):
    """k x (k - 1) matrix whose columns are orthonormal and orthogonal to the ones vector
    (normalised Helmert contrasts)."""
    c = np.zeros((k, k - 1))
    for j in range(1, k):
        c[:j, j - 1] = 1.0
        c[j, j - 1] = -j
        c[:, j - 1] /= math.sqrt(j * (j + 1))
    return c


def sphericity(y):
    """Mauchly's test and the sphericity epsilons of an n x k array (subjects x conditions).

    With S the sample covariance (ddof 1) of the orthonormal contrasts Y C, p = k - 1:
    W = det S / (tr S / p)^p, chi2 = -(n - 1 - (2p^2 + p + 2) / (6p)) ln W with
    p(p + 1)/2 - 1 degrees of freedom; Greenhouse-Geisser eps = (tr S)^2 / (p tr S^2);
    Huynh-Feldt eps = (n p eps_GG - 2) / (p (n - 1 - p eps_GG)), capped at 1.
    Returns dict W, chi2, df, p, eps_gg, eps_hf.
    """
    y = np.asarray(y, dtype=float)
    n, k = y.shape
    p = k - 1
    s = np.atleast_2d(np.cov(y @ orthonormal_contrasts(k), rowvar=False))
    trace = np.trace(s)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.linalg.det(s) / (trace / p) ** p
        chi2 = -(n - 1 - (2 * p * p + p + 2) / (6 * p)) * np.log(w)
        eps_gg = trace ** 2 / (p * np.trace(s @ s))
        eps_hf = min(1.0, (n * p * eps_gg - 2) / (p * (n - 1 - p * eps_gg)))
    df = p * (p + 1) // 2 - 1
    p_value = stats.chi2.sf(chi2, df) if df > 0 else 1.0
    return {"W": w, "chi2": chi2, "df": df, "p": p_value, "eps_gg": eps_gg, "eps_hf": eps_hf}


def bonferroni(p_values):
    """Bonferroni-corrected p values: each p times the number of tests, capped at 1."""
    p_values = np.asarray(p_values, dtype=float)
    return np.minimum(p_values * len(p_values), 1.0)


def posthoc(y):
    """Paired t-tests (scipy.stats.ttest_rel) of every pair of columns of an n x k array.

    Returns a list of dicts a, b (column indices), t, p and p_bonf (Bonferroni over PAIRS).
    """
    y = np.asarray(y, dtype=float)
    tests = [stats.ttest_rel(y[:, a], y[:, b]) for a, b in PAIRS]
    corrected = bonferroni([t.pvalue for t in tests])
    return [{"a": a, "b": b, "t": t.statistic, "p": t.pvalue, "p_bonf": pb}
            for (a, b), t, pb in zip(PAIRS, tests, corrected)]


def analyze_measure(table):
    """All statistics of one subject x condition table (DataFrame, columns CONDITIONS) as a
    flat dict: n, mean/se per condition (se = sd / sqrt(n) across subjects), the ANOVA, the
    sphericity test, `corrected` (Mauchly p < SPHERICITY_ALPHA), the Huynh-Feldt df1_hf,
    df2_hf, p_hf, `p_report` (p_hf if corrected else p) and p_bonf/t per pair."""
    y = table.to_numpy()
    n = len(y)
    row = {"n": n}
    for j, name in enumerate(CONDITIONS):
        row[f"mean_{name}"] = y[:, j].mean()
        row[f"se_{name}"] = y[:, j].std(ddof=1) / math.sqrt(n)
    anova = rm_anova(y)
    row.update(anova)
    sph = sphericity(y)
    row.update({"mauchly_W": sph["W"], "mauchly_chi2": sph["chi2"], "mauchly_df": sph["df"],
                "mauchly_p": sph["p"], "eps_gg": sph["eps_gg"], "eps_hf": sph["eps_hf"]})
    row["corrected"] = bool(sph["p"] < SPHERICITY_ALPHA)
    row["df1_hf"] = anova["df1"] * sph["eps_hf"]
    row["df2_hf"] = anova["df2"] * sph["eps_hf"]
    row["p_hf"] = stats.f.sf(anova["F"], row["df1_hf"], row["df2_hf"])
    row["p_report"] = row["p_hf"] if row["corrected"] else anova["p"]
    for test in posthoc(y):
        pair = f"{CONDITIONS[test['a']]}-{CONDITIONS[test['b']]}"
        row[f"t_{pair}"] = test["t"]
        row[f"p_bonf_{pair}"] = test["p_bonf"]
    return row


def analyze(runs, measures=tuple(MEASURES)):
    """Statistics of every measure present in `runs` (successful runs, see load_study) with
    at least 3 complete subjects: a DataFrame indexed by measure with the columns of
    analyze_measure."""
    tables = {m: subject_table(runs, m) for m in measures if m in runs}
    rows = {m: analyze_measure(t) for m, t in tables.items() if len(t) >= 3}
    return pd.DataFrame.from_dict(rows, orient="index")


def stars(p):
    """Significance mark of a p value: *** < 0.001, ** < 0.01, * < 0.05, else ""."""
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < ALPHA else ""


def format_p(p):
    """p value for a table: "< 0.001" or three decimals."""
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def markdown_table(results):
    """Markdown table of analyze()'s results: measure, mean ± SE per condition, Mauchly's W
    with its p, F with its degrees of freedom (Huynh-Feldt corrected where sphericity is
    violated, marked with the HF epsilon), p (corrected likewise), and the pairs whose
    Bonferroni-corrected paired t-test is significant, with stars."""
    head = ["measure", *(f"{c} mean ± SE" for c in CONDITIONS), "Mauchly W (p)", "F (df)",
            "p", "significant pairs (Bonferroni)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for measure, r in results.iterrows():
        label, unit = MEASURES.get(measure, (measure, ""))
        cells = [f"{label} ({unit})" if unit else label]
        cells += [f"{r[f'mean_{c}']:.3g} ± {r[f'se_{c}']:#.2g}" for c in CONDITIONS]
        cells.append(f"{r['mauchly_W']:.2f} ({format_p(r['mauchly_p'])})")
        if r["corrected"]:
            cells.append(f"{r['F']:.2f} ({r['df1_hf']:.2f}, {r['df2_hf']:.2f}), "
                         f"HF ε = {r['eps_hf']:.2f}")
        else:
            cells.append(f"{r['F']:.2f} ({r['df1']:.0f}, {r['df2']:.0f})")
        cells.append(format_p(r["p_report"]) + (" " + stars(r["p_report"])).rstrip())
        pairs = [f"{a}–{b} {stars(r[f'p_bonf_{a}-{b}'])}"
                 for a, b in ((CONDITIONS[i], CONDITIONS[j]) for i, j in PAIRS)
                 if stars(r[f"p_bonf_{a}-{b}"])]
        cells.append(", ".join(pairs) or "none")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def histogram_columns(runs):
    """Names of the `alpha_histogram[j]` columns in bin order."""
    columns = [c for c in runs.columns if c.startswith("alpha_histogram[")]
    return sorted(columns, key=lambda c: int(c[len("alpha_histogram["):-1]))


def alpha_histograms(runs):
    """Mean alpha histogram per condition: the mean over subjects of each subject's mean over
    trials. A DataFrame indexed by condition name (CONDITIONS present), one column per bin."""
    columns = histogram_columns(runs)
    per_subject = runs.groupby(["condition_name", "subject"])[columns].mean()
    means = per_subject.groupby(level="condition_name").mean()
    return means.reindex([c for c in CONDITIONS if c in means.index])
