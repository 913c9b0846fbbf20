"""Tests of tools/auvsim_plot.py (stdlib unittest; Debian's numpy and matplotlib).

Run from the repository root:
    /usr/bin/python3 -m unittest discover -s tests/python -v

By default the tool runs on a synthetic results folder written by make_fixture.py. Set
AUVSIM_RESULTS_DIR to a folder written by `auvsim reproduce --out DIR` to run the same tests on
real output instead (that folder is only read: figures go to a temporary folder, and the tests
that break inputs work on a mirror of symbolic links).
"""

from __future__ import annotations

import contextlib
import csv
import io
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET
from pathlib import Path
from unittest import mock

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
TOOL = REPO / "tools" / "auvsim_plot.py"
PYTHON = "/usr/bin/python3" if Path("/usr/bin/python3").exists() else sys.executable

sys.path.insert(0, str(REPO / "tools"))
sys.path.insert(0, str(HERE))
import auvsim_plot  # noqa: E402
import make_fixture  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run_tool(*args):
    return subprocess.run([PYTHON, str(TOOL), *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def read_csv_column(path, name):
    """The column as floats, read independently of the tool's own reader."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return [float(row[name]) for row in reader if row]


def mirror(src: Path, dst: Path):
    """dst becomes a tree of symbolic links to the files of src (without src/figures)."""
    for dirpath, dirnames, filenames in os.walk(src):
        rel = Path(dirpath).relative_to(src)
        if rel.parts[:1] == ("figures",):
            dirnames[:] = []
            continue
        (dst / rel).mkdir(parents=True, exist_ok=True)
        for fn in filenames:
            os.symlink(Path(dirpath, fn).resolve(), dst / rel / fn)
    return dst


def rewrite_csv(path: Path, drop_column=None, replace=None):
    """Replaces the (linked) CSV at path by a real file without `drop_column`, or with the
    value of column `replace[0]` in data row `replace[1]` set to `replace[2]`."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    path.unlink()
    header = rows[0]
    if drop_column is not None:
        i = header.index(drop_column)
        rows = [r[:i] + r[i + 1:] for r in rows]
    if replace is not None:
        col, row_index, value = replace
        rows[1 + row_index][header.index(col)] = value
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(rows)


def png_size(path: Path):
    data = path.read_bytes()[:33]
    if data[:8] != PNG_SIGNATURE:
        raise AssertionError(f"{path}: not a PNG (signature {data[:8]!r})")
    length, ctype = struct.unpack(">I4s", data[8:16])
    if ctype != b"IHDR" or length != 13:
        raise AssertionError(f"{path}: first chunk is {ctype!r}, not IHDR")
    return struct.unpack(">II", data[16:24])


class PlotToolTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="auvsim_plot_test_"))
        real = os.environ.get("AUVSIM_RESULTS_DIR")
        if real:
            cls.src = Path(real).resolve()
            if not cls.src.is_dir():
                raise unittest.SkipTest(f"AUVSIM_RESULTS_DIR={real} is not a folder")
        else:
            cls.src = make_fixture.make_fixture(cls.tmp / "results")
        cls.figdir = cls.tmp / "figs"
        cls.result = run_tool(cls.src, "--out", cls.figdir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.assertEqual(self.result.returncode, 0,
                         f"tool failed:\nstdout:\n{self.result.stdout}\nstderr:\n{self.result.stderr}")

    def scratch(self, name):
        d = Path(tempfile.mkdtemp(prefix=name + "_", dir=self.tmp))
        return mirror(self.src, d / "results"), d / "figs"

    # ---- the normal run -------------------------------------------------------------------

    def test_every_figure_written_once_with_progress(self):
        expected = {f"{n}.{ext}" for n in auvsim_plot.FIGURE_NAMES for ext in ("png", "svg")}
        self.assertEqual({p.name for p in self.figdir.iterdir()}, expected)
        lines = self.result.stdout.strip().splitlines()
        self.assertEqual(len(lines), len(auvsim_plot.FIGURE_NAMES))
        for name, line in zip(auvsim_plot.FIGURE_NAMES, lines):
            self.assertIn(name, line)

    def test_expected_figure_names(self):
        self.assertEqual(set(auvsim_plot.FIGURE_NAMES), {
            "fig08_turning", "fig09_current_speed",
            "fig10_tracking_case1", "fig10_tracking_case2", "fig10_tracking_case3",
            "fig11_rudder_case1", "fig12_elevator_case1",
            "fig13_tracking_case4", "fig14_rudder_case4", "fig15_elevator_case4",
            "trajectory_case1", "trajectory_case2", "trajectory_case3", "trajectory_case4",
        })

    def test_png_valid_and_sized(self):
        for name in auvsim_plot.FIGURE_NAMES:
            with self.subTest(name=name):
                w, h = png_size(self.figdir / f"{name}.png")
                self.assertEqual((w, h), auvsim_plot.figure_pixel_size(name))
                self.assertEqual(auvsim_plot.figure_pixel_size(name),
                                 tuple(round(v * 150) for v in auvsim_plot.FIGURES[name].size))

    def test_svg_parses(self):
        for name in auvsim_plot.FIGURE_NAMES:
            with self.subTest(name=name):
                root = ET.parse(self.figdir / f"{name}.svg").getroot()
                self.assertTrue(root.tag.endswith("svg"), root.tag)

    def test_default_out_is_dir_figures(self):
        results, _ = self.scratch("default_out")
        r = run_tool(results, "--only", "fig09_current_speed")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(p.name for p in (results / "figures").iterdir()),
                         ["fig09_current_speed.png", "fig09_current_speed.svg"])

    # ---- what is plotted ------------------------------------------------------------------

    def lines_by_gid(self, fig):
        return {ln.get_gid(): ln for ax in fig.axes for ln in ax.get_lines() if ln.get_gid()}

    def test_heading_series_equals_trace_column(self):
        for case in (1, 2, 3):
            fig = auvsim_plot.build_figure(f"fig10_tracking_case{case}", self.src)
            try:
                lines = self.lines_by_gid(fig)
                for c in auvsim_plot.CONTROLLERS:
                    with self.subTest(case=case, controller=c):
                        trace = self.src / "runs" / f"case{case}" / c / "trace.csv"
                        line = lines[f"heading:{c}"]
                        self.assertEqual(list(line.get_xdata()), read_csv_column(trace, "time_s"))
                        self.assertEqual(list(line.get_ydata()), read_csv_column(trace, "psi_deg"))
                        self.assertEqual(line.get_label(), auvsim_plot.CONTROLLER_LABELS[c])
                        self.assertEqual(line.get_color(), auvsim_plot.CONTROLLER_COLORS[c])
                ref_trace = self.src / "runs" / f"case{case}" / "bc" / "trace.csv"
                self.assertEqual(list(lines["heading:ref"].get_ydata()),
                                 read_csv_column(ref_trace, "psi_ref_deg"))
                self.assertEqual(lines["heading:ref"].get_linestyle(), "--")
            finally:
                auvsim_plot.plt.close(fig)

    def test_depth_series_and_inverted_axis(self):
        fig = auvsim_plot.build_figure("fig13_tracking_case4", self.src)
        try:
            lines = self.lines_by_gid(fig)
            trace = self.src / "runs" / "case4" / "smc" / "trace.csv"
            self.assertEqual(list(lines["depth:smc"].get_ydata()), read_csv_column(trace, "z_m"))
            depth_ax = lines["depth:smc"].axes
            self.assertTrue(depth_ax.yaxis_inverted(), "depth axis must be inverted (down is down)")
            self.assertIn("NED", depth_ax.get_ylabel())
        finally:
            auvsim_plot.plt.close(fig)

    def test_fin_figures_plot_fin_columns_and_insets(self):
        for name, col, windows in (
            ("fig11_rudder_case1", "rudder_deg", auvsim_plot.RUDDER_INSETS_CASE1),
            ("fig12_elevator_case1", "elevator_deg", auvsim_plot.ELEVATOR_INSETS_CASE1),
        ):
            fig = auvsim_plot.build_figure(name, self.src)
            try:
                lines = self.lines_by_gid(fig)
                gid = col.split("_")[0]
                trace = self.src / "runs" / "case1" / "bismc" / "trace.csv"
                self.assertEqual(list(lines[f"{gid}:bismc"].get_ydata()),
                                 read_csv_column(trace, col))
                main_ax = lines[f"{gid}:bismc"].axes
                self.assertEqual([tuple(a.get_xlim()) for a in main_ax.child_axes],
                                 [tuple(w) for w in windows])
            finally:
                auvsim_plot.plt.close(fig)

    def test_every_axis_labelled(self):
        for name in auvsim_plot.FIGURE_NAMES:
            fig = auvsim_plot.build_figure(name, self.src)
            try:
                for ax in fig.axes:
                    if ax in {c for a in fig.axes for c in a.child_axes}:
                        continue  # zoom insets share their parent's labels
                    with self.subTest(name=name):
                        self.assertRegex(ax.get_ylabel(), r"\[.+\]")
                        if ax.get_xlabel():
                            self.assertRegex(ax.get_xlabel(), r"\[.+\]")
            finally:
                auvsim_plot.plt.close(fig)

    def test_turning_scaled_by_length(self):
        fig = auvsim_plot.build_figure("fig08_turning", self.src)
        try:
            length, runs = auvsim_plot.Results(self.src).turn()
            lines = self.lines_by_gid(fig)
            for run in runs:
                line = lines[f"turn:{run.rudder_deg:g}"]
                self.assertEqual(list(line.get_xdata()), list(run.data["y_m"] / length))
                self.assertEqual(list(line.get_ydata()), list(run.data["x_m"] / length))
        finally:
            auvsim_plot.plt.close(fig)

    # ---- bad input ------------------------------------------------------------------------

    def assert_no_figures(self, figdir: Path):
        if figdir.exists():
            self.assertEqual(list(figdir.iterdir()), [], "a failed run left files behind")

    def test_missing_trace_file(self):
        results, figs = self.scratch("missing_file")
        (results / "runs" / "case2" / "smc" / "trace.csv").unlink()
        r = run_tool(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertIn("missing file", r.stderr)
        self.assertIn(str(Path("runs", "case2", "smc", "trace.csv")), r.stderr)
        self.assert_no_figures(figs)
        self.assertEqual(r.stdout, "")

    def test_missing_column_needed_only_by_last_figure(self):
        # x_m of case 4 is read only by trajectory_case4, the last figure: nothing may be drawn.
        results, figs = self.scratch("missing_column")
        trace = results / "runs" / "case4" / "bismc" / "trace.csv"
        rewrite_csv(trace, drop_column="x_m")
        r = run_tool(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertIn("'x_m'", r.stderr)
        self.assertIn(str(Path("case4", "bismc", "trace.csv")), r.stderr)
        self.assert_no_figures(figs)
        # The figures that do not need x_m can still be drawn on request.
        r = run_tool(results, "--out", figs, "--only", "fig13_tracking_case4")
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_non_numeric_value(self):
        results, figs = self.scratch("bad_value")
        rewrite_csv(results / "runs" / "case1" / "bc" / "trace.csv", replace=("psi_deg", 5, "abc"))
        r = run_tool(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertIn("trace.csv:7", r.stderr)  # header is line 1, data row 5 is line 7
        self.assertIn("'psi_deg'", r.stderr)
        self.assert_no_figures(figs)

    def test_missing_turn_summary_and_only(self):
        results, figs = self.scratch("missing_turn")
        (results / "turn" / "turn_summary.json").unlink()
        r = run_tool(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertIn(str(Path("turn", "turn_summary.json")), r.stderr)
        self.assert_no_figures(figs)
        r = run_tool(results, "--out", figs, "--only", "fig09_current_speed,trajectory_case1",
                     "--only", "fig10_tracking_case2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(p.name for p in figs.iterdir()), sorted(
            f"{n}.{e}" for n in ("fig09_current_speed", "trajectory_case1", "fig10_tracking_case2")
            for e in ("png", "svg")))
        self.assertEqual(len(r.stdout.strip().splitlines()), 3)

    def test_missing_turn_csv(self):
        results, figs = self.scratch("missing_turn_csv")
        length, runs = auvsim_plot.Results(self.src).turn()
        victim = runs[-1]
        path = auvsim_plot._turn_csv_path(results / "turn", victim.rudder_deg)
        path.unlink()
        r = run_tool(results, "--out", figs, "--only", "fig08_turning")
        self.assertEqual(r.returncode, 2)
        self.assertIn("missing file", r.stderr)
        self.assertIn(f"turn_{victim.rudder_deg:g}deg.csv", r.stderr)
        self.assert_no_figures(figs)

    def test_unknown_figure_name(self):
        r = run_tool(self.src, "--out", self.tmp / "unused", "--only", "fig99_nothing")
        self.assertEqual(r.returncode, 2)
        self.assertIn("fig99_nothing", r.stderr)
        self.assertFalse((self.tmp / "unused").exists())

    def test_missing_results_folder(self):
        r = run_tool(self.tmp / "does_not_exist", "--out", self.tmp / "unused2")
        self.assertEqual(r.returncode, 2)
        self.assertIn("does_not_exist", r.stderr)

    def test_failed_run_keeps_previous_figures(self):
        results, figs = self.scratch("keep_previous")
        r = run_tool(results, "--out", figs, "--only", "fig09_current_speed")
        self.assertEqual(r.returncode, 0, r.stderr)
        before = (figs / "fig09_current_speed.png").read_bytes()
        (results / "runs" / "case4" / "bc" / "trace.csv").unlink()
        r = run_tool(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(sorted(p.name for p in figs.iterdir()),
                         ["fig09_current_speed.png", "fig09_current_speed.svg"])
        self.assertEqual((figs / "fig09_current_speed.png").read_bytes(), before)

    def test_write_failure_leaves_no_partial_file(self):
        _, figs = self.scratch("write_failure")
        real_savefig = auvsim_plot.plt.Figure.savefig

        def failing_savefig(fig, fname, *args, **kwargs):
            if kwargs.get("format") == "svg":
                fname.write(b"<svg partial")
                raise OSError("disk full (simulated)")
            return real_savefig(fig, fname, *args, **kwargs)

        with mock.patch.object(auvsim_plot.plt.Figure, "savefig", failing_savefig), \
                contextlib.redirect_stdout(io.StringIO()):
            with self.assertRaises(OSError):
                auvsim_plot.main([str(self.src), "--out", str(figs), "--only",
                                  "fig09_current_speed"])
        self.assertEqual(list(figs.iterdir()), [])


if __name__ == "__main__":
    unittest.main()
