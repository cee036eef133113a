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
        self.assertEqual(list(results.index), list(analysis.MEASURES))
        self.assertTrue((results["n"] == 18).all())
        text = analysis.markdown_table(results)
        self.assertEqual(len(text.strip().splitlines()), 2 + len(analysis.MEASURES))
        self.assertIn("WPRA–DPRA ***", text.splitlines()[2])       # completion time
        histograms = analysis.alpha_histograms(runs)
        np.testing.assert_allclose(histograms.sum(axis=1), 1.0, atol=1e-3)
        self.assertGreater(histograms.loc["CRA", "alpha_histogram[10]"], 0.9)  # alpha = 0


class CommandLine(unittest.TestCase):
    def test_writes_table_and_figures(self):
        with tempfile.TemporaryDirectory() as out:
            table = os.path.join(out, "results.md")
            done = subprocess.run(
                ["/usr/bin/python3", os.path.join(ROOT, "tools", "analyze-study"), FIXTURE,
                 "--out", out, "--table", table], capture_output=True, text=True, check=True)
            self.assertIn("1 failed run", done.stdout)
            with open(table) as f:
                self.assertIn("| completion time (s) |", f.read())
            for name in ("figure13", "figure14", "figure15", "figure16", "figure18"):
                for ext in ("png", "svg"):
                    self.assertTrue(os.path.getsize(os.path.join(out, f"{name}.{ext}")) > 0)
            self.assertIn("figure 7: skipped", done.stdout)


if __name__ == "__main__":
    unittest.main()
