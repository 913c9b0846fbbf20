"""Tests of tools/auvsim_campaign_plot.py on a synthetic runs.csv (stdlib unittest)."""
import contextlib
import io
import os
import shutil
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
sys.path.insert(0, str(REPO / "tools"))
import auvsim_campaign_plot as plot  # noqa: E402

METRICS = ["heading_IAE", "heading_AVE", "heading_ITAE", "heading_ASSE", "depth_IAE",
           "depth_AVE", "depth_ITAE", "depth_ASSE", "rudder_TV", "rudder_saturated",
           "rudder_hf_share", "elevator_TV", "elevator_saturated", "elevator_hf_share"]


def write_runs(folder: Path, with_parameter: bool = True, diverged_sample: int = 3) -> None:
    header = ["sample", "arm", "status"] + (["current.speed_mps"] if with_parameter else []) + METRICS
    lines = [",".join(header)]
    for sample in range(20):
        for k, arm in enumerate(["bc", "smc", "bismc"]):
            status = "diverged" if (sample == diverged_sample and arm == "smc") else "ok"
            speed = [f"{0.04 * sample}"] if with_parameter else []
            values = [] if status != "ok" else [f"{(k + 1) * (10 + sample) + m}" for m in range(14)]
            values = values or [""] * 14
            lines.append(",".join([str(sample), arm, status] + speed + values))
    (folder / "runs.csv").write_text("\n".join(lines) + "\n")


@unittest.skipIf(os.environ.get("AUVSIM_RESULTS_DIR"), "synthetic: runs once, in python.plot_fixture")
class CampaignPlotTest(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="auvsim-campaign-plot-"))

    def tearDown(self):
        shutil.rmtree(self.dir)

    def run_main(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = plot.main([str(a) for a in args])
        return status, out.getvalue(), err.getvalue()

    def test_every_figure_is_written_as_png_and_svg(self):
        write_runs(self.dir)
        status, out, _ = self.run_main(self.dir)
        self.assertEqual(status, 0)
        for name in ("ecdf", "box", "paired", "parameters"):
            for ext in ("png", "svg"):
                path = self.dir / "figures" / f"{name}.{ext}"
                self.assertTrue(path.is_file() and path.stat().st_size > 1000, path)
        self.assertIn("[4/4] parameters", out)

    def test_without_varied_parameters_there_is_no_parameters_figure(self):
        write_runs(self.dir, with_parameter=False)
        status, out, _ = self.run_main(self.dir, "--out", self.dir / "f")
        self.assertEqual(status, 0)
        self.assertFalse((self.dir / "f" / "parameters.png").exists())
        self.assertTrue((self.dir / "f" / "ecdf.png").is_file())

    def test_figures_share_bins_palette_units_and_scales(self):
        write_runs(self.dir)
        (self.dir / "report.json").write_text(
            '{"parameters": [{"name": "current.speed_mps", "unit": "m/s", "meaning": "U_C"}]}')
        data, parameters, arms, metrics = plot.read_runs(self.dir / "runs.csv")
        # Paired differences: every arm's bars on the same bins.
        fig = plot.figure_paired(data, arms, metrics)
        try:
            ax = fig.axes[0]
            edges = [[round(bar.get_x(), 9) for bar in bars.patches] for bars in ax.containers]
            self.assertEqual(len(edges), 2)  # bc − bismc and smc − bismc
            self.assertEqual(edges[0], edges[1])
        finally:
            plot.plt.close(fig)
        # The paper figures' colours for bc, smc, bismc.
        self.assertEqual(plot.arm_colors(["bc", "smc", "bismc", "x"])["smc"],
                         plot.CONTROLLER_COLORS["smc"])
        # The parameter's axis carries its unit.
        fig = plot.figure_parameters(data, parameters, arms, metrics,
                                     plot.parameter_labels(self.dir, parameters))
        try:
            self.assertEqual(fig.axes[0].get_xlabel(), "current.speed_mps [m/s]")
        finally:
            plot.plt.close(fig)
        # A metric over more than two decades goes on a log scale, with zeros on symlog.
        fig, ax = plot.plt.subplots()
        try:
            plot.set_scale(ax, "y", [[1.0, 1000.0]])
            self.assertEqual(ax.get_yscale(), "log")
            plot.set_scale(ax, "x", [[0.0, 0.01, 50.0]])
            self.assertEqual(ax.get_xscale(), "symlog")
            ax2 = fig.add_subplot(2, 1, 2)
            plot.set_scale(ax2, "y", [[10.0, 20.0]])
            self.assertEqual(ax2.get_yscale(), "linear")
        finally:
            plot.plt.close(fig)

    def test_a_missing_or_foreign_file_is_a_clear_error(self):
        status, _, err = self.run_main(self.dir)
        self.assertEqual(status, 2)
        self.assertIn("runs.csv is missing", err)
        (self.dir / "runs.csv").write_text("a,b\n1,2\n")
        status, _, err = self.run_main(self.dir)
        self.assertEqual(status, 2)
        self.assertIn("not a campaign runs.csv", err)


if __name__ == "__main__":
    unittest.main()
