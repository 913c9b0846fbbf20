"""The claims table of docs/robustness.md (scripts/robustness_claims.py) on reports with known
answers: a claim holds only on a significant win of the same sign (win rate, p, rank-biserial r
and mean difference agree), and a negligible effect is shown as such."""
import importlib.util
import pathlib
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("robustness_claims",
                                              ROOT / "scripts" / "robustness_claims.py")
claims = importlib.util.module_from_spec(spec)
spec.loader.exec_module(claims)


def report(folder: pathlib.Path, means: dict, paired: list) -> pathlib.Path:
    """summary.csv with `means` {arm: mean} and paired.csv rows (a, b, win_a, p, r, diff)."""
    folder.mkdir(parents=True)
    with (folder / "summary.csv").open("w") as f:
        f.write("arm,metric,count,mean,mean_ci_low,mean_ci_high,std,median,p5,p95,worst\n")
        for arm, mean in means.items():
            count = 0 if mean == "" else 100
            f.write(f"{arm},heading_IAE,{count},{mean},,,,,,,\n")
    with (folder / "paired.csv").open("w") as f:
        f.write("arm_a,arm_b,metric,pairs,mean_difference,ci_low,ci_high,win_rate_a,"
                "wilcoxon_p,rank_biserial\n")
        for a, b, win, p, r, diff in paired:
            f.write(f"{a},{b},heading_IAE,100,{diff},,,{win},{p},{r}\n")
    return folder


class Claims(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_a_large_significant_win_holds(self):
        folder = report(self.root / "a", {"bc": 50.0, "bismc": 40.0},
                        [("bc", "bismc", 0.1, 1e-9, -0.8, 10.0)])
        text = claims.verdict(folder, "heading_IAE")
        self.assertTrue(text.startswith("holds ("), text)
        self.assertIn("r = +0.80 (large)", text)
        self.assertIn("Δmean = -20.0 %", text)  # (40 − 50) / 50

    def test_a_win_rate_against_the_effect_sign_fails(self):
        # BISMC wins most samples, significantly, but loses by more where it loses: r and the
        # mean difference point the other way.
        folder = report(self.root / "b", {"bc": 50.0, "bismc": 49.0},
                        [("bismc", "bc", 0.6, 1e-3, -0.2, 1.5)])
        text = claims.verdict(folder, "heading_IAE")
        self.assertTrue(text.startswith("fails: lowest mean, but not a significant win"), text)
        self.assertIn("r = -0.20 (small)", text)

    def test_a_negligible_effect_is_shown_as_such(self):
        folder = report(self.root / "c", {"bc": 50.0, "bismc": 49.9},
                        [("bismc", "bc", 0.52, 1e-3, 0.05, -0.1)])
        text = claims.verdict(folder, "heading_IAE")
        self.assertTrue(text.startswith("holds — negligible against bc"), text)
        self.assertIn("(negligible)", text)

    def test_an_arm_with_no_finished_run_is_not_a_comparison(self):
        folder = report(self.root / "d", {"bc": "", "bismc": 40.0}, [])
        self.assertTrue(claims.verdict(folder, "heading_IAE").startswith("not tested"))


if __name__ == "__main__":
    unittest.main()
