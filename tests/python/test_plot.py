"""Tests of tools/auvsim_plot.py (stdlib unittest; Debian's numpy and matplotlib).

Run from the repository root:
    /usr/bin/python3 -m unittest discover -s tests/python -v

Each figure is drawn and written at most once per run of this suite (saving a figure as PNG and
SVG is what costs time); the tests inspect the files and the Figure objects of that one
drawing. A check in tearDownModule fails the run if a figure was drawn twice.

Fixture mode (the default): the tool runs on a synthetic results folder written by
make_fixture.py. One in-process run of the tool with the default FIGDIR (DIR/figures) draws and
writes every figure. The bad-input tests run the tool on mirrors of the fixture (symbolic
links) with something broken: a failing run must draw nothing, and the few successful partial
runs (`--only`) get a blank stand-in for the drawing step, which the full run has checked.
The tool's main() runs in this process; two bad-command-line tests run it as a separate
process, for the exit status the shell sees.

Real-results mode: set AUVSIM_RESULTS_DIR to a folder written by `auvsim reproduce --out DIR`.
Only the checks that depend on the data run: every figure is built once from DIR and what it
plots is compared with the CSV files, and one representative figure (REAL_RENDERED) is written
by the tool to a temporary folder (DIR is only read). The checks that do not depend on the data
(layout, labels, bad input) are covered by the fixture run and are skipped here. A value that
is not a folder is an error, not a skip.
"""

from __future__ import annotations

import collections
import contextlib
import csv
import io
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import traceback
import unittest
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Tuple
from unittest import mock

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
TOOL = REPO / "tools" / "auvsim_plot.py"
PYTHON = "/usr/bin/python3" if Path("/usr/bin/python3").exists() else sys.executable

sys.path.insert(0, str(REPO / "tools"))
sys.path.insert(0, str(HERE))
import auvsim_plot  # noqa: E402  (chooses the Agg backend before pyplot is imported)
import make_fixture  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
FIGURE_NAMES = auvsim_plot.FIGURE_NAMES
CONTROLLERS = auvsim_plot.CONTROLLERS

REAL_DIR = os.environ.get("AUVSIM_RESULTS_DIR", "")
# The figure the tool writes in real-results mode (every kind is written in fixture mode). Its
# drawing depends on the data the most: zoom insets placed in head-room above the data.
REAL_RENDERED = ("fig11_rudder_case1",)

fixture_only = unittest.skipIf(
    bool(REAL_DIR), "independent of the data: checked on the synthetic fixture run")

TRACKING_FIGURES = {1: "fig10_tracking_case1", 2: "fig10_tracking_case2",
                    3: "fig10_tracking_case3", 4: "fig13_tracking_case4"}
FIN_FIGURES = (  # name, case, column, zoom windows
    ("fig11_rudder_case1", 1, "rudder_deg", auvsim_plot.RUDDER_INSETS_CASE1),
    ("fig12_elevator_case1", 1, "elevator_deg", auvsim_plot.ELEVATOR_INSETS_CASE1),
    ("fig14_rudder_case4", 4, "rudder_deg", ()),
    ("fig15_elevator_case4", 4, "elevator_deg", ()),
)


# ---- running the tool ----------------------------------------------------------------------


@dataclass
class Outcome:
    returncode: int
    stdout: str
    stderr: str


def run_tool(*args) -> Outcome:
    """The tool as a separate process (its exit status as the shell sees it)."""
    r = subprocess.run([PYTHON, str(TOOL), *map(str, args)], capture_output=True, text=True,
                       timeout=600)
    return Outcome(r.returncode, r.stdout, r.stderr)


def run_main(*args) -> Outcome:
    """The tool's main() in this process, its output captured."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = auvsim_plot.main([str(a) for a in args])
    return Outcome(rc, out.getvalue(), err.getvalue())


# Every real drawing step (FigureSpec.draw) is counted and its Figure kept while this module runs.
_DRAW_COUNT: collections.Counter = collections.Counter()
_DRAWN: Dict[str, Tuple[Figure, List[str]]] = {}
_ORIGINAL_DRAW = {}


def _counted(name, draw):
    def counted_draw(data, notes):
        _DRAW_COUNT[name] += 1
        fig = draw(data, notes)
        _DRAWN[name] = (fig, notes)
        return fig

    return counted_draw


@contextlib.contextmanager
def blank_drawing():
    """Within this context each figure's drawing step returns a blank 1 x 1 inch figure (cheap
    to save) and appends the figure's name to the list it yields; reading and checking the
    inputs, writing and the progress lines are the tool's own."""
    drawn: List[str] = []

    def blank(name):
        def draw(data, notes):
            drawn.append(name)
            return Figure(figsize=(1, 1))

        return draw

    with contextlib.ExitStack() as stack:
        for name, spec in auvsim_plot.FIGURES.items():
            stack.enter_context(mock.patch.object(spec, "draw", blank(name)))
        yield drawn


# ---- the one drawing of each figure, shared by all tests -------------------------------------

_TMP: Optional[Path] = None


def tmp_root() -> Path:
    global _TMP
    if _TMP is None:
        _TMP = Path(tempfile.mkdtemp(prefix="auvsim_plot_test_"))
    return _TMP


_SOURCE: Optional[Path] = None


def source() -> Path:
    """The results folder under test: AUVSIM_RESULTS_DIR, or the fixture (written once)."""
    global _SOURCE
    if _SOURCE is None:
        if REAL_DIR:
            src = Path(REAL_DIR).resolve()
            if not src.is_dir():
                raise AssertionError(f"AUVSIM_RESULTS_DIR={REAL_DIR} is not a folder")
            _SOURCE = src
        else:
            _SOURCE = make_fixture.make_fixture(tmp_root() / "results")
    return _SOURCE


@dataclass
class Session:
    src: Path
    figdir: Path  # where the tool wrote its figures
    rendered: Tuple[str, ...]  # the figures it wrote, in order
    run: Outcome  # of that tool run
    figures: Dict[str, Figure]  # every figure, as drawn once
    notes: Dict[str, List[str]]


_SESSION = None  # a Session, or the message of the failure building it


def session() -> Session:
    global _SESSION
    if _SESSION is None:
        try:
            _SESSION = _build_session()
        except Exception:  # reported by every test that needs it, built only once
            _SESSION = "drawing the figures failed:\n" + traceback.format_exc()
    if isinstance(_SESSION, str):
        raise AssertionError(_SESSION)
    return _SESSION


def _build_session() -> Session:
    src = source()
    if REAL_DIR:
        figdir = tmp_root() / "figs"
        rendered = REAL_RENDERED
        args = (src, "--out", figdir, "--only", ",".join(rendered))
    else:
        figdir = src / "figures"  # the default FIGDIR: the full run checks the default too
        rendered = FIGURE_NAMES
        args = (src,)
    _DRAWN.clear()
    run = run_main(*args)
    if run.returncode != 0:
        raise AssertionError(f"tool failed ({run.returncode}):\nstdout:\n{run.stdout}\n"
                             f"stderr:\n{run.stderr}")
    figures, notes = {}, {}
    for name in rendered:
        figures[name], notes[name] = _DRAWN[name]
    res = auvsim_plot.Results(src)  # shared: each file is read once
    for name in FIGURE_NAMES:
        if name not in figures:
            notes[name] = []
            figures[name] = auvsim_plot.build_figure(name, res, notes[name])
    return Session(src, figdir, tuple(rendered), run, figures, notes)


def setUpModule():
    for name, spec in auvsim_plot.FIGURES.items():
        _ORIGINAL_DRAW[name] = spec.draw
        spec.draw = _counted(name, spec.draw)


def tearDownModule():
    for name, draw in _ORIGINAL_DRAW.items():
        auvsim_plot.FIGURES[name].draw = draw
    auvsim_plot.plt.close("all")
    if _TMP is not None:
        shutil.rmtree(_TMP, ignore_errors=True)
    twice = {n: k for n, k in _DRAW_COUNT.items() if k > 1}
    if twice:
        raise AssertionError(f"figures drawn more than once: {twice} (inspect session().figures "
                             "instead of drawing again; use blank_drawing() for partial runs)")


# ---- reading the inputs independently of the tool --------------------------------------------


class CsvFile:
    """A CSV file read independently of the tool: header with the csv module, values with
    numpy's own parser (np.loadtxt, one column at a time: other columns may hold empty
    values), each column once."""

    def __init__(self, path: Path):
        self.path = path
        with open(path, newline="") as f:
            self.header = next(csv.reader(f))
        self._columns: Dict[str, np.ndarray] = {}

    def column(self, name: str) -> np.ndarray:
        if name not in self._columns:
            self._columns[name] = np.loadtxt(self.path, delimiter=",", skiprows=1, comments=None,
                                             usecols=[self.header.index(name)], ndmin=1)
        return self._columns[name]


_CSV: Dict[Path, CsvFile] = {}


def read_csv_column(path: Path, name: str) -> np.ndarray:
    """The column as floats, read independently of the tool's own reader; each file once."""
    if path not in _CSV:
        _CSV[path] = CsvFile(path)
    return _CSV[path].column(name)


def trace_column(src: Path, case: int, controller: str, name: str) -> np.ndarray:
    return read_csv_column(src / "runs" / f"case{case}" / controller / "trace.csv", name)


def lines_by_gid(fig_or_ax):
    axes = fig_or_ax.axes if isinstance(fig_or_ax, Figure) else [fig_or_ax]
    return {ln.get_gid(): ln for ax in axes for ln in ax.get_lines() if ln.get_gid()}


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


# ---- the files the tool wrote (fixture: all figures; real results: REAL_RENDERED) -----------


class WrittenFiguresTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = session()

    def test_every_figure_written_once_with_progress(self):
        s = self.s
        expected = {f"{n}.{ext}" for n in s.rendered for ext in ("png", "svg")}
        self.assertEqual({p.name for p in s.figdir.iterdir()}, expected)  # no temporary files
        lines = s.run.stdout.strip().splitlines()
        self.assertEqual(len(lines), len(s.rendered))
        for i, (name, line) in enumerate(zip(s.rendered, lines), 1):
            self.assertEqual(line.split(" (")[0],
                             f"[{i}/{len(s.rendered)}] {name}: wrote {s.figdir / name}.png, .svg")

    def test_png_valid_and_sized(self):
        for name in self.s.rendered:
            with self.subTest(name=name):
                w, h = png_size(self.s.figdir / f"{name}.png")
                self.assertEqual((w, h), auvsim_plot.figure_pixel_size(name))
                self.assertEqual(auvsim_plot.figure_pixel_size(name),
                                 tuple(round(v * 150) for v in auvsim_plot.FIGURES[name].size))

    def test_svg_parses(self):
        for name in self.s.rendered:
            with self.subTest(name=name):
                root = ET.parse(self.s.figdir / f"{name}.svg").getroot()
                self.assertTrue(root.tag.endswith("svg"), root.tag)


# ---- what is plotted equals the CSV files (both modes) --------------------------------------


class PlottedDataTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = session()
        cls.src = cls.s.src

    def assert_series(self, actual, expected, what):
        a, e = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
        if a.shape != e.shape:
            self.fail(f"{what}: {a.size} points plotted, {e.size} in the CSV")
        bad = np.flatnonzero(a != e)
        if bad.size:
            k = bad[0]
            self.fail(f"{what}: {bad.size} points differ, the first at index {k}: "
                      f"plotted {a[k]!r}, CSV {e[k]!r}")

    def assert_line(self, line, x, y, what):
        self.assert_series(line.get_xdata(), x, what + " (x)")
        self.assert_series(line.get_ydata(), y, what + " (y)")

    def col(self, case, controller, name):
        return trace_column(self.src, case, controller, name)

    def test_tracking_series_equal_trace_columns(self):
        for case, name in TRACKING_FIGURES.items():
            lines = lines_by_gid(self.s.figures[name])
            self.assertEqual(set(lines), {"heading:ref", "depth:ref"}
                             | {f"{q}:{c}" for q in ("heading", "depth") for c in CONTROLLERS})
            for c in CONTROLLERS:
                with self.subTest(name=name, controller=c):
                    t = self.col(case, c, "time_s")
                    self.assert_line(lines[f"heading:{c}"], t, self.col(case, c, "psi_deg"),
                                     f"{name} heading:{c}")
                    self.assert_line(lines[f"depth:{c}"], t, self.col(case, c, "z_m"),
                                     f"{name} depth:{c}")
            with self.subTest(name=name, line="references"):  # drawn from the BC run
                t = self.col(case, "bc", "time_s")
                self.assert_line(lines["heading:ref"], t, self.col(case, "bc", "psi_ref_deg"),
                                 f"{name} heading:ref")
                self.assert_line(lines["depth:ref"], t, self.col(case, "bc", "z_ref_m"),
                                 f"{name} depth:ref")

    def test_fin_series_equal_trace_columns(self):
        for name, case, column, _ in FIN_FIGURES:
            lines = lines_by_gid(self.s.figures[name])
            gid = column.split("_")[0]
            # The servo's angle limit, from the runs' summary.json, as two dotted lines.
            limit = json.loads((self.src / "runs" / f"case{case}" / "bc" /
                                "summary.json").read_text())["fin_limit_deg"]
            for sign in "+-":
                ys = lines.pop(f"saturation:{sign}").get_ydata()
                self.assertEqual(list(ys), [float(f"{sign}1") * limit] * 2, name)
            self.assertEqual(set(lines), {f"{gid}:{c}" for c in CONTROLLERS})
            for c in CONTROLLERS:
                with self.subTest(name=name, controller=c):
                    self.assert_line(lines[f"{gid}:{c}"], self.col(case, c, "time_s"),
                                     self.col(case, c, column), f"{name} {gid}:{c}")

    def test_fin_insets_zoom_on_the_windows(self):
        for name, case, column, windows in FIN_FIGURES:
            with self.subTest(name=name):
                main_ax = lines_by_gid(self.s.figures[name])[f"{column.split('_')[0]}:bismc"].axes
                insets = main_ax.child_axes
                self.assertEqual([tuple(a.get_xlim()) for a in insets], [tuple(w) for w in windows])
                for k, (ins, (t0, t1)) in enumerate(zip(insets, windows)):
                    lines = lines_by_gid(ins)
                    self.assertEqual(set(lines), {f"inset{k}:{c}" for c in CONTROLLERS})
                    for c in CONTROLLERS:
                        # A contiguous piece of the trace that covers the window.
                        x = np.asarray(lines[f"inset{k}:{c}"].get_xdata())
                        t, y = self.col(case, c, "time_s"), self.col(case, c, column)
                        self.assertLessEqual(x[0], t0)
                        self.assertGreaterEqual(x[-1], t1)
                        i0 = int(np.searchsorted(t, x[0]))
                        self.assert_line(lines[f"inset{k}:{c}"], t[i0:i0 + x.size],
                                         y[i0:i0 + x.size], f"{name} inset{k}:{c}")

    def test_turning_scaled_by_length(self):
        turn_dir = self.src / "turn"
        summary = json.loads((turn_dir / "turn_summary.json").read_text())
        entries = [e for v in summary.values() if isinstance(v, list)
                   for e in v if isinstance(e, dict) and "rudder_deg" in e]
        self.assertTrue(entries, "turn_summary.json lists no rudder angles")
        length = summary["length_m"] if "length_m" in summary else entries[0]["length_m"]
        for e in entries:
            self.assertEqual(e.get("length_m", length), length)
        lines = lines_by_gid(self.s.figures["fig08_turning"])
        self.assertEqual(set(lines), {f"turn:{e['rudder_deg']:g}" for e in entries})
        for e in entries:
            angle = e["rudder_deg"]
            with self.subTest(rudder_deg=angle):
                path = turn_dir / e.get("trace", f"turn_{angle:g}deg.csv")
                self.assert_line(lines[f"turn:{angle:g}"],
                                 read_csv_column(path, "y_m") / length,
                                 read_csv_column(path, "x_m") / length, f"turn:{angle:g}")

    def test_trajectory_series_equal_trace_columns(self):
        for case in auvsim_plot.CASES:
            name = f"trajectory_case{case}"
            lines = lines_by_gid(self.s.figures[name])
            self.assertEqual(set(lines),
                             {f"{v}:{c}" for v in ("plan", "side") for c in CONTROLLERS})
            for c in CONTROLLERS:
                with self.subTest(name=name, controller=c):
                    x, y, z = (self.col(case, c, n) for n in ("x_m", "y_m", "z_m"))
                    self.assert_line(lines[f"plan:{c}"], y, x, f"{name} plan:{c}")
                    self.assert_line(lines[f"side:{c}"], x, z, f"{name} side:{c}")

    def test_current_speed_equals_trace_column(self):
        lines = lines_by_gid(self.s.figures["fig09_current_speed"])
        t = {c: self.col(4, c, "time_s") for c in CONTROLLERS}
        u = {c: self.col(4, c, "current_speed_mps") for c in CONTROLLERS}
        identical = all(t[c].shape == t["bc"].shape and np.allclose(t[c], t["bc"])
                        and np.allclose(u[c], u["bc"], atol=1e-9) for c in CONTROLLERS)
        if identical:  # one line for the three runs
            self.assertEqual(set(lines), {"current:all"})
            self.assert_line(lines["current:all"], t["bc"], u["bc"], "current:all")
        else:
            self.assertEqual(set(lines), {f"current:{c}" for c in CONTROLLERS})
            for c in CONTROLLERS:
                self.assert_line(lines[f"current:{c}"], t[c], u[c], f"current:{c}")


# ---- layout and labels (independent of the data: fixture only) -------------------------------


@fixture_only
class FigureLayoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = session()

    def test_expected_figure_names(self):
        self.assertEqual(set(FIGURE_NAMES), {
            "fig08_turning", "fig09_current_speed",
            "fig10_tracking_case1", "fig10_tracking_case2", "fig10_tracking_case3",
            "fig11_rudder_case1", "fig12_elevator_case1",
            "fig13_tracking_case4", "fig14_rudder_case4", "fig15_elevator_case4",
            "trajectory_case1", "trajectory_case2", "trajectory_case3", "trajectory_case4",
        })

    def test_every_axis_labelled(self):
        for name in FIGURE_NAMES:
            fig = self.s.figures[name]
            self.assertTrue(fig.axes, name)
            for ax in fig.axes:  # zoom insets are child axes, not in fig.axes
                with self.subTest(name=name):
                    self.assertRegex(ax.get_ylabel(), r"\[.+\]")
                    if ax.get_xlabel():
                        self.assertRegex(ax.get_xlabel(), r"\[.+\]")

    def test_controller_lines_labelled_and_coloured(self):
        for name in FIGURE_NAMES:
            fig = self.s.figures[name]
            inset_lines = {g: ln for a in fig.axes for ins in a.child_axes
                           for g, ln in lines_by_gid(ins).items()}
            for gid, line in (lines_by_gid(fig) | inset_lines).items():
                c = gid.split(":")[1]
                if c not in CONTROLLERS:
                    continue
                with self.subTest(name=name, gid=gid):
                    self.assertEqual(line.get_color(), auvsim_plot.CONTROLLER_COLORS[c])
                    if gid not in inset_lines:
                        self.assertEqual(line.get_label(), auvsim_plot.CONTROLLER_LABELS[c])

    def test_reference_dashed(self):
        for name in TRACKING_FIGURES.values():
            lines = lines_by_gid(self.s.figures[name])
            for gid in ("heading:ref", "depth:ref"):
                with self.subTest(name=name, gid=gid):
                    self.assertEqual(lines[gid].get_linestyle(), "--")
                    self.assertEqual(lines[gid].get_label(), "reference")

    def test_depth_axes_inverted_and_ned(self):
        for name, gid in ([(n, "depth:smc") for n in TRACKING_FIGURES.values()]
                          + [(f"trajectory_case{k}", "side:smc") for k in auvsim_plot.CASES]):
            with self.subTest(name=name):
                ax = lines_by_gid(self.s.figures[name])[gid].axes
                self.assertTrue(ax.yaxis_inverted(), "depth axis must be inverted (down is down)")
                self.assertIn("NED", ax.get_ylabel())
        heading_ax = lines_by_gid(self.s.figures["fig13_tracking_case4"])["heading:smc"].axes
        self.assertFalse(heading_ax.yaxis_inverted())

    def test_no_notes_on_the_fixture(self):
        # The fixture's traces cover every zoom window and share one reference.
        self.assertEqual({n: v for n, v in self.s.notes.items() if v}, {})


# ---- bad input (independent of the data: fixture only) --------------------------------------


@fixture_only
class BadInputTest(unittest.TestCase):
    """Broken mirrors of the fixture; main() runs in this process with blank_drawing()."""

    @classmethod
    def setUpClass(cls):
        cls.src = source()

    def scratch(self, name):
        d = Path(tempfile.mkdtemp(prefix=name + "_", dir=tmp_root()))
        return mirror(self.src, d / "results"), d / "figs"

    def run_blank(self, *args):
        with blank_drawing() as drawn:
            r = run_main(*args)
        return r, drawn

    def assert_no_figures(self, figdir: Path):
        if figdir.exists():
            self.assertEqual(list(figdir.iterdir()), [], "a failed run left files behind")

    def assert_failed_before_drawing(self, r, drawn, figs):
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(drawn, [], "inputs must be checked before the first figure is drawn")
        self.assertEqual(r.stdout, "")
        self.assert_no_figures(figs)

    def assert_wrote(self, r, drawn, figs, names):
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(drawn, list(names))
        self.assertEqual(sorted(p.name for p in figs.iterdir()),
                         sorted(f"{n}.{e}" for n in names for e in ("png", "svg")))
        self.assertEqual(len(r.stdout.strip().splitlines()), len(names))

    def test_missing_trace_file(self):
        results, figs = self.scratch("missing_file")
        (results / "runs" / "case2" / "smc" / "trace.csv").unlink()
        r, drawn = self.run_blank(results, "--out", figs)
        self.assert_failed_before_drawing(r, drawn, figs)
        self.assertIn("missing file", r.stderr)
        self.assertIn(str(Path("runs", "case2", "smc", "trace.csv")), r.stderr)

    def test_missing_column_needed_only_by_last_figure(self):
        # x_m of case 4 is read only by trajectory_case4, the last figure: nothing may be drawn.
        results, figs = self.scratch("missing_column")
        rewrite_csv(results / "runs" / "case4" / "bismc" / "trace.csv", drop_column="x_m")
        r, drawn = self.run_blank(results, "--out", figs)
        self.assert_failed_before_drawing(r, drawn, figs)
        self.assertIn("'x_m'", r.stderr)
        self.assertIn(str(Path("case4", "bismc", "trace.csv")), r.stderr)
        # The figures that do not need x_m can still be drawn on request.
        r, drawn = self.run_blank(results, "--out", figs, "--only", "fig13_tracking_case4")
        self.assert_wrote(r, drawn, figs, ["fig13_tracking_case4"])

    def test_non_numeric_value(self):
        results, figs = self.scratch("bad_value")
        rewrite_csv(results / "runs" / "case1" / "bc" / "trace.csv", replace=("psi_deg", 5, "abc"))
        r, drawn = self.run_blank(results, "--out", figs)
        self.assert_failed_before_drawing(r, drawn, figs)
        self.assertIn("trace.csv:7", r.stderr)  # header is line 1, data row 5 is line 7
        self.assertIn("'psi_deg'", r.stderr)

    def test_missing_turn_summary_and_only(self):
        results, figs = self.scratch("missing_turn")
        (results / "turn" / "turn_summary.json").unlink()
        r, drawn = self.run_blank(results, "--out", figs)
        self.assert_failed_before_drawing(r, drawn, figs)
        self.assertIn(str(Path("turn", "turn_summary.json")), r.stderr)
        r, drawn = self.run_blank(results, "--out", figs, "--only",
                                  "fig09_current_speed,trajectory_case1",
                                  "--only", "fig10_tracking_case2")
        # --only lists are merged and drawn in the tool's order.
        self.assert_wrote(r, drawn, figs,
                          ["fig09_current_speed", "fig10_tracking_case2", "trajectory_case1"])

    def test_missing_turn_csv(self):
        results, figs = self.scratch("missing_turn_csv")
        victim = max(make_fixture.TURN_ANGLES, key=abs)  # the last one the tool reads
        (results / "turn" / f"turn_{victim:g}deg.csv").unlink()
        r, drawn = self.run_blank(results, "--out", figs, "--only", "fig08_turning")
        self.assert_failed_before_drawing(r, drawn, figs)
        self.assertIn("missing file", r.stderr)
        self.assertIn(f"turn_{victim:g}deg.csv", r.stderr)

    def test_unknown_figure_name(self):
        r = run_tool(self.src, "--out", tmp_root() / "unused", "--only", "fig99_nothing")
        self.assertEqual(r.returncode, 2)
        self.assertIn("fig99_nothing", r.stderr)
        self.assertFalse((tmp_root() / "unused").exists())

    def test_missing_results_folder(self):
        r = run_tool(tmp_root() / "does_not_exist", "--out", tmp_root() / "unused2")
        self.assertEqual(r.returncode, 2)
        self.assertIn("does_not_exist", r.stderr)
        self.assertFalse((tmp_root() / "unused2").exists())

    def test_failed_run_keeps_previous_figures(self):
        results, figs = self.scratch("keep_previous")
        figs.mkdir()
        s = session()
        previous = {}
        for ext in ("png", "svg"):
            shutil.copy(s.figdir / f"fig09_current_speed.{ext}", figs)
            previous[ext] = (figs / f"fig09_current_speed.{ext}").read_bytes()
        (results / "runs" / "case4" / "bc" / "trace.csv").unlink()
        r, drawn = self.run_blank(results, "--out", figs)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(drawn, [])
        self.assertEqual(sorted(p.name for p in figs.iterdir()),
                         ["fig09_current_speed.png", "fig09_current_speed.svg"])
        for ext, data in previous.items():
            self.assertEqual((figs / f"fig09_current_speed.{ext}").read_bytes(), data)

    def test_write_failure_leaves_no_partial_file(self):
        _, figs = self.scratch("write_failure")
        formats = []

        def failing_savefig(fig, fname, *args, **kwargs):
            formats.append(kwargs.get("format"))
            if kwargs.get("format") == "svg":
                fname.write(b"<svg partial")
                raise OSError("disk full (simulated)")
            fname.write(PNG_SIGNATURE + b"stand-in")

        with blank_drawing() as drawn, \
                mock.patch.object(Figure, "savefig", failing_savefig), \
                contextlib.redirect_stdout(io.StringIO()):
            with self.assertRaises(OSError):
                auvsim_plot.main([str(self.src), "--out", str(figs), "--only",
                                  "fig09_current_speed"])
        self.assertEqual(drawn, ["fig09_current_speed"])
        self.assertEqual(formats, ["png", "svg"])  # the PNG was complete, then the SVG failed
        self.assertEqual(list(figs.iterdir()), [])


if __name__ == "__main__":
    unittest.main()
