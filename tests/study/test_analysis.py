#!/usr/bin/python3
"""Tests of tools/study/analysis.py (the user-study statistics) and a smoke test of
tools/analyze-study on the synthetic sweep tests/data/study_fixture.csv (18 subjects x 3
conditions x 3 trials, made-up numbers; run 41, subject 5 CRA trial 2, is failed).

Run: /usr/bin/python3 -m unittest discover -s tests/study
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.anova import AnovaRM

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools", "study"))
import analysis  # noqa: E402
import statements  # noqa: E402

FIXTURE = os.path.join(ROOT, "tests", "data", "study_fixture.csv")

# 4 subjects x 3 conditions. Condition means 3, 4, 8, grand mean 5: SS_cond = 4 (4 + 1 + 9)
# = 56; subject means 5, 4, 6, 5: SS_subj = 3 (0 + 1 + 1 + 0) = 6; SS_total = 14 + 17 + 11 +
# 24 = 66; SS_error = 66 - 56 - 6 = 4. F = (56 / 2) / (4 / 6) = 42 with df (2, 6), and for
# df1 = 2 the F tail is closed form: p = (1 + 2 F / 6)^-3 = 15^-3 = 1 / 3375.
# Partial eta^2 = 56 / (56 + 4).
ANOVA_DATA = np.array([[3, 4, 8], [2, 3, 7], [4, 6, 8], [3, 3, 9]], dtype=float)

# 5 subjects x 3 conditions for Mauchly's test, by hand with the orthonormal contrasts
# (y1 - y2)/sqrt2 and (y1 + y2 - 2 y3)/sqrt6: raw contrasts a = (-1, -1, -2, -2, 0),
# b = (-9, -9, -6, -10, -12); var a = 7/10, var b = 47/10, cov ab = -13/10 (ddof 1), so
# S = [[7/20, -13/(10 sqrt12)], [., 47/60]], det S = 7/20 * 47/60 - 169/1200 = 2/15,
# tr S = 17/15, W = det S / (tr S / 2)^2 = 120/289. chi2 = -(n - 1 - (2*4 + 2 + 2)/12) ln W
# = -3 ln W, df 2. tr S^2 = (441 + 2209 + 1014) / 3600 = 3664/3600, eps_GG = tr^2 / (2 tr
# S^2) = 4624 / 7328; eps_HF = (5 * 2 eps_GG - 2) / (2 (4 - 2 eps_GG)).
MAUCHLY_DATA = np.array([[3, 4, 8], [2, 3, 7], [4, 6, 8], [3, 5, 9], [5, 5, 11]], dtype=float)
EPS_GG = 4624 / 7328


def long_format(y):
    """n x k array -> DataFrame subject, condition, value (for AnovaRM)."""
    n, k = y.shape
    return pd.DataFrame({"subject": np.repeat(np.arange(n), k),
                         "condition": np.tile(np.arange(k), n), "value": y.ravel()})


class RmAnova(unittest.TestCase):
    def test_hand_computed_example(self):
        result = analysis.rm_anova(ANOVA_DATA)
        self.assertAlmostEqual(result["F"], 42.0, places=10)
        self.assertEqual((result["df1"], result["df2"]), (2, 6))
        self.assertAlmostEqual(result["p"], 1 / 3375, places=12)
        self.assertAlmostEqual(result["eta2p"], 56 / 60, places=12)

    def test_matches_statsmodels_anovarm(self):
        runs, _ = analysis.load_study(FIXTURE)
        fixture_table = analysis.subject_table(runs, "human_work").to_numpy()
        for y in (ANOVA_DATA, MAUCHLY_DATA, fixture_table):
            reference = AnovaRM(long_format(y), "value", "subject", within=["condition"]).fit()
            row = reference.anova_table.iloc[0]
            ours = analysis.rm_anova(y)
            self.assertAlmostEqual(ours["F"], row["F Value"], delta=1e-9 * row["F Value"])
            self.assertAlmostEqual(ours["p"], row["Pr > F"], delta=1e-12)
            self.assertEqual((ours["df1"], ours["df2"]), (row["Num DF"], row["Den DF"]))


class Sphericity(unittest.TestCase):
    def test_hand_computed_mauchly(self):
        result = analysis.sphericity(MAUCHLY_DATA)
        self.assertAlmostEqual(result["W"], 120 / 289, places=12)
        self.assertAlmostEqual(result["chi2"], -3 * math.log(120 / 289), places=10)
        self.assertEqual(result["df"], 2)
        self.assertAlmostEqual(result["p"], math.exp(-result["chi2"] / 2), places=12)  # chi2, 2 df
        self.assertAlmostEqual(result["eps_gg"], EPS_GG, places=12)
        self.assertAlmostEqual(result["eps_hf"], (10 * EPS_GG - 2) / (2 * (4 - 2 * EPS_GG)),
                               places=12)

    def test_w_independent_of_contrast_basis(self):
        rng = np.random.default_rng(7)
        y = rng.normal(size=(12, 4)) * [1, 2, 3, 6]
        q, _ = np.linalg.qr(np.column_stack([np.ones(4), rng.normal(size=(4, 3))]))
        s = np.cov(y @ q[:, 1:], rowvar=False)   # another orthonormal basis orthogonal to 1
        expected = np.linalg.det(s) / (np.trace(s) / 3) ** 3
        self.assertAlmostEqual(analysis.sphericity(y)["W"], expected, places=12)
        self.assertLess(expected, 0.9)

    def test_contrasts_orthonormal(self):
        c = analysis.orthonormal_contrasts(5)
        np.testing.assert_allclose(c.T @ c, np.eye(4), atol=1e-15)
        np.testing.assert_allclose(np.ones(5) @ c, np.zeros(4), atol=1e-15)

    def test_huynh_feldt_applied_when_violated(self):
        rng = np.random.default_rng(3)
        noise = rng.normal(size=(18, 3)) * [0.2, 0.2, 5.0]    # very unequal variances
        y = noise + [0.0, 0.5, 2.5]
        row = analysis.analyze_measure(pd.DataFrame(y, columns=analysis.CONDITIONS))
        self.assertLess(row["mauchly_p"], 0.05)
        self.assertTrue(row["corrected"])
        self.assertLess(row["eps_hf"], 1.0)
        self.assertAlmostEqual(row["df1_hf"], 2 * row["eps_hf"])
        self.assertAlmostEqual(row["df2_hf"], 34 * row["eps_hf"])
        self.assertGreater(row["p_report"], row["p"])
        self.assertEqual(row["p_report"], row["p_hf"])


class PostHoc(unittest.TestCase):
    def test_bonferroni_caps_at_one(self):
        np.testing.assert_allclose(analysis.bonferroni([0.01, 0.2, 0.5]), [0.03, 0.6, 1.0])
        np.testing.assert_allclose(analysis.bonferroni([0.4, 0.001, 1.0]), [1.0, 0.003, 1.0])

    def test_pairs_are_corrected_paired_t_tests(self):
        tests = analysis.posthoc(ANOVA_DATA)
        self.assertEqual([(t["a"], t["b"]) for t in tests], [(0, 1), (0, 2), (1, 2)])
        # CRA vs DPRA: differences -5, -5, -4, -6: mean -5, sd sqrt(2/3), t = -5 / (sd / 2)
        self.assertAlmostEqual(tests[1]["t"], -5 / (math.sqrt(2 / 3) / 2), places=10)
        p = 2 * stats.t.sf(abs(tests[1]["t"]), 3)
        self.assertAlmostEqual(tests[1]["p_bonf"], min(1.0, 3 * p), places=12)
        # CRA vs WPRA: differences -1, -1, -2, 0: t = -1 / (sqrt(2/3) / 2), p ~ 0.092 < 1/3
        self.assertAlmostEqual(tests[0]["t"], -1 / (math.sqrt(2 / 3) / 2), places=10)
        p = 2 * stats.t.sf(abs(tests[0]["t"]), 3)
        self.assertAlmostEqual(tests[0]["p_bonf"], 3 * p, places=12)
        self.assertLess(tests[0]["p_bonf"], 1.0)

    def test_large_p_capped(self):
        # CRA vs WPRA: differences -1, 1, -1, 2: mean 1/4, sd 3/2, t = 1/3, p ~ 0.76 -> 1
        y = np.array([[1, 2, 5], [2, 1, 6], [1, 2, 5], [3, 1, 7]], dtype=float)
        first = analysis.posthoc(y)[0]
        self.assertAlmostEqual(first["t"], 1 / 3, places=12)
        self.assertGreater(first["p"], 0.7)
        self.assertEqual(first["p_bonf"], 1.0)


class Loading(unittest.TestCase):
    def test_failed_runs_excluded(self):
        runs, failed = analysis.load_study(FIXTURE)
        self.assertEqual(failed, 1)
        self.assertEqual(len(runs), 161)
        self.assertTrue((runs["status"] == "ok").all())
        raw = pd.read_csv(FIXTURE)
        ok = raw[(raw.subject == 5) & (raw.condition == 0) & (raw.status == "ok")]
        self.assertEqual(len(ok), 2)
        table = analysis.subject_table(runs, "completion_time")
        self.assertEqual(table.shape, (18, 3))
        self.assertAlmostEqual(table.loc[5, "CRA"], ok.completion_time.mean(), places=12)

    def test_results_table(self):
        runs, _ = analysis.load_study(FIXTURE)
        results = analysis.analyze(runs)
        # the fixture predates adi_measured: every measure it has, in MEASURES order
        self.assertEqual(list(results.index), [m for m in analysis.MEASURES if m in runs])
        self.assertTrue((results["n"] == 18).all())
        text = analysis.markdown_table(results)
        self.assertEqual(len(text.strip().splitlines()), 2 + len(results))
        self.assertIn("WPRA–DPRA ***", text.splitlines()[2])       # completion time
        histograms = analysis.alpha_histograms(runs)
        np.testing.assert_allclose(histograms.sum(axis=1), 1.0, atol=1e-3)
        self.assertGreater(histograms.loc["CRA", "alpha_histogram[10]"], 0.9)  # alpha = 0


def completion_time_results(dpra_mean=58.0, cra_dpra_p=0.5):
    """analyze()-like results with only completion_time: CRA 60, WPRA 50, DPRA `dpra_mean` s;
    ANOVA p = 1e-4 without correction; Bonferroni p CRA-WPRA 1e-4, CRA-DPRA `cra_dpra_p`,
    WPRA-DPRA 2e-3."""
    row = {"mean_CRA": 60.0, "mean_WPRA": 50.0, "mean_DPRA": dpra_mean, "F": 20.0, "df1": 2,
           "df2": 34, "df1_hf": 2.0, "df2_hf": 34.0, "p_report": 1e-4, "corrected": False,
           "p_bonf_CRA-WPRA": 1e-4, "p_bonf_CRA-DPRA": cra_dpra_p, "p_bonf_WPRA-DPRA": 2e-3}
    return pd.DataFrame.from_dict({"completion_time": row}, orient="index")


def by_id(rows):
    return {r["id"]: r for r in rows}


class Statements(unittest.TestCase):
    def test_every_statement_of_7_1_1_decided_from_the_results(self):
        rows = by_id(statements.evaluate(completion_time_results()))
        for sid in ("ct_effect", "ct_wpra_cra", "ct_wpra_dpra", "ct_dpra_cra_order",
                    "ct_dpra_cra_ns"):
            self.assertTrue(rows[sid]["holds"], sid)
        self.assertTrue(rows["ct_effect"]["at_level"])             # 1e-4 < 0.001
        self.assertFalse(rows["ct_wpra_dpra"]["at_level"] is None)
        self.assertIn("WPRA 50 vs DPRA 58", rows["ct_wpra_dpra"]["value"])
        # measures the results lack are undecided, not failed
        self.assertIsNone(rows["adi_dpra_cra"]["holds"])
        self.assertIsNone(rows["fig18_wpra_max"]["holds"])

    def test_ordering_and_not_significant_can_differ(self):
        rows = by_id(statements.evaluate(completion_time_results(dpra_mean=62.0,
                                                                 cra_dpra_p=0.01)))
        self.assertFalse(rows["ct_dpra_cra_order"]["holds"])    # DPRA 62 > CRA 60
        self.assertFalse(rows["ct_dpra_cra_ns"]["holds"])       # p = 0.01 is significant
        self.assertTrue(rows["ct_wpra_cra"]["holds"])
        # a significant pair in the wrong direction does not hold
        results = completion_time_results()
        results.loc["completion_time", "mean_WPRA"] = 61.0
        self.assertFalse(by_id(statements.evaluate(results))["ct_wpra_cra"]["holds"])

    def test_figure18_criteria(self):
        towards = [0.0] * 20
        towards[0], towards[15], towards[19] = 0.1, 0.2, 0.7
        self.assertTrue(statements.towards_maximum(towards)[0])
        towards[19], towards[0] = 0.3, 0.5        # most time at alpha = -1
        self.assertFalse(statements.towards_maximum(towards)[0])
        levels = [0.0] * 20
        levels[0], levels[10], levels[19], levels[5] = 0.3, 0.3, 0.3, 0.1
        self.assertTrue(statements.three_states_uniform(levels)[0])
        self.assertTrue(statements.between_states(levels)[0])
        levels[0], levels[10], levels[19], levels[5] = 0.8, 0.1, 0.1, 0.0
        self.assertFalse(statements.three_states_uniform(levels)[0])   # 1/10 < 1/6
        self.assertFalse(statements.between_states(levels)[0])

    def test_table_counts_and_reasons(self):
        rows = statements.evaluate(completion_time_results(dpra_mean=62.0))
        text = statements.markdown_table(rows, {"ct_dpra_cra_order": "the human is slow"})
        self.assertTrue(text.startswith("4 of 5 statements of section 7.1 hold"))
        line = next(l for l in text.splitlines() if "slightly smaller" in l)
        self.assertIn("**differs**", line)
        self.assertIn("the human is slow", line)
        self.assertIn("no reason recorded",
                      statements.markdown_table(rows, {}).split("slightly smaller")[1])
        self.assertEqual(len(statements.STATEMENTS), len({s[0] for s in statements.STATEMENTS}))

    def test_reasons_for_unknown_statements_refused(self):
        with tempfile.TemporaryDirectory() as out:
            path = os.path.join(out, "reasons.yaml")
            with open(path, "w") as f:
                f.write("ct_effect: fine\nno_such_statement: why\n")
            with self.assertRaisesRegex(ValueError, "no_such_statement"):
                statements.load_reasons(path)


class CommandLine(unittest.TestCase):
    def test_writes_table_and_figures(self):
        with tempfile.TemporaryDirectory() as out:
            table = os.path.join(out, "results.md")
            done = subprocess.run(
                ["/usr/bin/python3", os.path.join(ROOT, "tools", "analyze-study"), FIXTURE,
                 "--out", out, "--table", table], capture_output=True, text=True, check=True)
            self.assertIn("1 failed run", done.stdout)
            with open(table) as f:
                text = f.read()
            self.assertIn("| completion time (s) |", text)
            self.assertRegex(text, r"\d+ of 32 statements of section 7.1 hold")
            for name in ("figure13", "figure14", "figure15", "figure16", "figure18"):
                for ext in ("png", "svg"):
                    self.assertTrue(os.path.getsize(os.path.join(out, f"{name}.{ext}")) > 0)
            self.assertIn("figure 7: skipped", done.stdout)


if __name__ == "__main__":
    unittest.main()
