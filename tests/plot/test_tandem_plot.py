#!/usr/bin/python3
"""Tests of `tandem plot` (tools/tandem_plot.py, run by the tandem binary) on logs of the shipped
diagrams: the mass-spring-damper example and 5 s of diagrams/figure8_wpra.yaml, run into a
temporary folder. The figure is checked through `--describe FILE.json` (its panels, their lines'
labels and first and last points, its axis labels); the MAT reader on v5 (scipy.io.savemat) and
v7.3 (HDF5, written with h5py as MATLAB does) files made from the Figure 8 CSV log.

Run: TANDEM_BINARY=build/bin/tandem /usr/bin/python3 -m unittest discover -s tests/plot
(ctest -L plot sets TANDEM_BINARY, and TANDEM_CMAKE and TANDEM_BUILD_DIR for the install test.)
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import h5py
import numpy as np
import scipy.io

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import tandem_plot  # noqa: E402

TANDEM = os.environ.get("TANDEM_BINARY", os.path.join(ROOT, "build", "bin", "tandem"))
MSD = os.path.join(ROOT, "diagrams", "examples", "mass_spring_damper.yaml")
FIGURE8 = os.path.join(ROOT, "diagrams", "figure8_wpra.yaml")
FIGURE8_SIGNALS = ["table.pose", "table.velocity", "plan.pose", "plan.progress", "human.force",
                   "sensor.wrench", "estimator.human_y", "role.expected", "role.alpha",
                   "robot.base_pose", "robot.reach"]
# Their y labels: the units the blocks declare, which the log's `# units:` line carries.
FIGURE8_LABELS = ["table.pose (rad, m, m)", "table.velocity (rad/s, m/s, m/s)",
                  "plan.pose (rad, m, m)", "plan.progress (m)", "human.force", "sensor.wrench",
                  "estimator.human_y (N)", "role.expected", "role.alpha",
                  "robot.base_pose (rad, m, m)", "robot.reach (m)"]

work = None  # the temporary folder of this module's logs and figures


def environment(**changes):
    """The environment of a headless run: no display, Agg; `changes` set (None: removed)."""
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    env["MPLBACKEND"] = "Agg"
    for key, value in changes.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = value
    return env


def run(command, env=None):
    return subprocess.run(command, capture_output=True, text=True, env=env or environment(),
                          timeout=100)


def plot(*arguments, env=None, binary=TANDEM):
    return run([binary, "plot", *arguments], env=env)


def path(name):
    return os.path.join(work, name)


def read_csv_columns(file):
    """The log's columns with the csv module (independently of tandem_plot); `#` lines (the
    units line) skipped."""
    with open(file, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return rows[0], np.array([[float(x) for x in row] for row in rows[1:]])


def setUpModule():
    global work
    work = tempfile.mkdtemp(prefix="tandem_plot_test.")
    for diagram, log, extra in ((MSD, "msd.csv", []),
                                (FIGURE8, "figure8_wpra.csv", ["--duration", "5"])):
        result = run([TANDEM, "run", diagram, "--log", path(log), *extra])
        if result.returncode != 0:
            raise RuntimeError(f"tandem run {diagram} failed:\n{result.stderr}")


def tearDownModule():
    shutil.rmtree(work, ignore_errors=True)


class PlotTestCase(unittest.TestCase):
    def plot_ok(self, *arguments, env=None, binary=TANDEM):
        """Runs tandem plot with --describe; asserts exit 0; returns the description."""
        description = path(f"describe_{self.id().split('.')[-1]}.json")
        result = plot(*arguments, "--describe", description, env=env, binary=binary)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.last_stdout = result.stdout
        with open(description) as f:
            return json.load(f)

    def assert_png(self, file):
        with open(file, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", file)
        import matplotlib.image
        height, width = matplotlib.image.imread(file).shape[:2]
        self.assertGreater(width, 100)
        self.assertGreater(height, 100)

    def assert_svg(self, file):
        root = ElementTree.parse(file).getroot()
        self.assertEqual(root.tag, "{http://www.w3.org/2000/svg}svg")

    def assert_pdf(self, file):
        with open(file, "rb") as f:
            content = f.read()
        self.assertTrue(content.startswith(b"%PDF-"), file)
        self.assertTrue(content.rstrip().endswith(b"%%EOF"), file)

    def legends(self, description):
        return [panel["legend"] for panel in description["panels"]]


class CsvPlots(PlotTestCase):
    def test_default_is_one_panel_per_signal_on_a_shared_time_axis(self):
        out = path("msd.png")
        d = self.plot_ok(path("msd.csv"), "--out", out)
        self.assert_png(out)
        self.assertIn(f"wrote {out}", self.last_stdout)
        self.assertEqual(d["title"], "msd")  # the log's file name
        self.assertEqual([p["ylabel"] for p in d["panels"]], ["x.y", "v.y"])
        self.assertEqual(self.legends(d), [["x.y"], ["v.y"]])
        self.assertEqual(d["panels"][-1]["xlabel"], "time (s)")
        self.assertTrue(all(p["shares_x_with_first"] for p in d["panels"]))
        for panel in d["panels"]:
            self.assertEqual(panel["lines"][0]["points"], 10001)  # 10 s at 1 kHz, t = 0 and 10
            self.assertEqual(panel["lines"][0]["x_first"], 0.0)
            self.assertAlmostEqual(panel["lines"][0]["x_last"], 10.0)

    def test_title_and_ylabel_replace_the_defaults(self):
        d = self.plot_ok(path("msd.csv"), "x.y", "--title", "Step response", "--ylabel",
                         "position (m)", "--out", path("titled.png"))
        self.assertEqual(d["title"], "Step response")
        self.assertEqual([p["ylabel"] for p in d["panels"]], ["position (m)"])

    def test_several_logs_draw_one_line_each_named_after_the_run(self):
        for k in (20, 80):
            result = run([TANDEM, "run", MSD, "--set", f"k={k}", "--log", path(f"k={k}.csv")])
            self.assertEqual(result.returncode, 0, result.stderr)
        d = self.plot_ok(path("k=20.csv"), path("k=80.csv"), "x.y", "--out", path("runs.png"))
        self.assertEqual(len(d["panels"]), 1)
        self.assertEqual(self.legends(d), [["k=20: x.y", "k=80: x.y"]])
        lines = d["panels"][0]["lines"]
        self.assertNotEqual(lines[0]["y_last"], lines[1]["y_last"])  # the two runs differ

    def test_a_vector_signal_is_one_panel_of_its_elements(self):
        out = path("figure8_default.svg")
        d = self.plot_ok(path("figure8_wpra.csv"), "--out", out)
        self.assert_svg(out)
        self.assertEqual([p["ylabel"] for p in d["panels"]], FIGURE8_LABELS)
        legends = self.legends(d)
        self.assertEqual(legends[0], ["table.pose[0]", "table.pose[1]", "table.pose[2]"])
        self.assertEqual(legends[4], ["human.force[0]", "human.force[1]"])
        self.assertEqual(legends[8], ["role.alpha"])

    def test_signals_choose_panels_and_an_element_is_one_line(self):
        header, data = read_csv_columns(path("figure8_wpra.csv"))
        d = self.plot_ok(path("figure8_wpra.csv"), "role.alpha", "table.pose[2]",
                         "--out", path("chosen.png"))
        self.assertEqual([p["ylabel"] for p in d["panels"]], ["role.alpha", "table.pose[2] (m)"])
        line = d["panels"][1]["lines"][0]
        self.assertEqual(line["label"], "table.pose[2]")
        column = data[:, header.index("table.pose[2]")]
        self.assertEqual((line["y_first"], line["y_last"]), (column[0], column[-1]))
        self.assertEqual(line["points"], len(column))

    def test_units_from_the_block_declarations_label_the_axes(self):
        # The log says which units its blocks declare; a log without any has no such line and
        # its labels are the names alone.
        with open(path("figure8_wpra.csv")) as f:
            first = f.readline()
        self.assertTrue(first.startswith("# units: t=s; table.pose[0]=rad; table.pose[1]=m; "
                                         "table.pose[2]=m; table.velocity[0]=rad/s;"), first)
        with open(path("msd.csv")) as f:
            self.assertEqual(f.readline(), "t,x.y,v.y\n")
        d = self.plot_ok(path("figure8_wpra.csv"), "--panel", "table.pose[1],plan.progress",
                         "robot.reach[0]", "role.alpha", "--out", path("units.png"))
        self.assertEqual([p["ylabel"] for p in d["panels"]],
                         ["table.pose[1] (m), plan.progress (m)", "robot.reach[0] (m)",
                          "role.alpha"])
        # A MAT log carries them as tandem_units.
        mat = path("units.mat")
        result = run([TANDEM, "run", FIGURE8, "--duration", "0.1", "--log", mat])
        self.assertEqual(result.returncode, 0, result.stderr)
        log = tandem_plot.read_log(mat)
        self.assertEqual(log.unit("table.velocity"), "rad/s, m/s, m/s")
        self.assertEqual(log.unit("estimator.human_y"), "N")
        self.assertEqual(log.unit("role.alpha"), "")
        d = self.plot_ok(mat, "plan.progress", "--out", path("units_mat.png"))
        self.assertEqual([p["ylabel"] for p in d["panels"]], ["plan.progress (m)"])

    def test_panel_option_groups_signals(self):
        out = path("panels.pdf")
        d = self.plot_ok(path("msd.csv"), "--panel", "x.y,v.y", "--panel", "v.y", "--out", out)
        self.assert_pdf(out)
        self.assertEqual(self.legends(d), [["x.y", "v.y"], ["v.y"]])
        self.assertEqual([p["ylabel"] for p in d["panels"]], ["x.y, v.y", "v.y"])

    def test_from_and_to_crop_the_time_axis(self):
        d = self.plot_ok(path("msd.csv"), "--from", "2", "--to", "3.5", "--out", path("crop.png"))
        for panel in d["panels"]:
            line = panel["lines"][0]
            self.assertAlmostEqual(line["x_first"], 2.0, delta=1e-9)
            self.assertAlmostEqual(line["x_last"], 3.5, delta=1e-9)
            self.assertEqual(line["points"], 1501)

    def test_an_unknown_signal_is_bad_input_listing_the_logs_signals(self):
        out = path("never.png")
        result = plot(path("msd.csv"), "x.y", "nope.y", "--out", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("nope.y", result.stderr)
        self.assertIn("x.y, v.y", result.stderr)
        self.assertFalse(os.path.exists(out))
        result = plot(path("figure8_wpra.csv"), "--panel", "role.alpha,table.pose[3]")
        self.assertEqual(result.returncode, 2)
        self.assertIn("table.pose[3]", result.stderr)
        self.assertIn("table.pose (width 3)", result.stderr)

    def test_bad_input_exits_2(self):
        with open(path("msd.csv")) as f, open(path("header_only.csv"), "w") as out:
            out.write(f.readline())
        for arguments, message in (([path("missing.csv")], "no such log file"),
                                   ([path("header_only.csv")], "the log has no rows"),
                                   ([], "required: LOG"),
                                   ([path("msd.csv"), "--bogus"], "unrecognized arguments"),
                                   ([path("msd.csv"), "--out", path("x.jpg")], ".png, .svg"),
                                   ([path("msd.csv"), "--from", "3", "--to", "1"], "before"),
                                   ([path("msd.csv"), "--from", "20"], "no samples"),
                                   ([path("msd.csv"), "--preset", "nope"], "invalid choice"),
                                   ([MSD], "not a tandem log")):
            with self.subTest(arguments=arguments):
                result = plot(*arguments)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(message, result.stderr)

    def test_a_failure_while_writing_exits_1(self):
        result = plot(path("msd.csv"), "--out", path("no/such/folder/x.png"))
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("tandem plot: error:", result.stderr)

    def test_without_display_writes_png_next_to_the_log(self):
        folder = path("headless")
        os.makedirs(folder, exist_ok=True)
        log = os.path.join(folder, "run.csv")
        shutil.copy(path("msd.csv"), log)
        result = plot(log)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(f"no display: wrote {os.path.join(folder, 'run.png')}", result.stdout)
        self.assert_png(os.path.join(folder, "run.png"))

    def test_a_display_without_a_server_falls_back_to_a_file(self):
        folder = path("no_server")
        os.makedirs(folder, exist_ok=True)
        log = os.path.join(folder, "run.csv")
        shutil.copy(path("msd.csv"), log)
        result = plot(log, env=environment(DISPLAY=":97", MPLBACKEND=None))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("no display: wrote", result.stdout)
        self.assert_png(os.path.join(folder, "run.png"))

    def test_help_comes_from_the_script(self):
        result = plot("--help")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(result.stdout.startswith("usage: tandem plot"), result.stdout)
        self.assertIn("--preset", result.stdout)


class Figure8Preset(PlotTestCase):
    def test_course_and_alpha_panels_all_with_legends(self):
        out = path("figure8.png")
        d = self.plot_ok(path("figure8_wpra.csv"), "--preset", "figure8", "--out", out)
        self.assert_png(out)
        self.assertEqual(d["title"], "figure8_wpra")
        course, alpha = d["panels"]
        self.assertEqual((course["xlabel"], course["ylabel"]), ("x (m)", "y (m)"))
        self.assertEqual(course["legend"], ["plan (plan.pose)", "table (table.pose)",
                                            "robot base (robot.base_pose)"])
        self.assertEqual(alpha["legend"], ["alpha (role.alpha)",
                                           "human force, estimated (estimator.human_y)"])
        self.assertEqual(alpha["xlabel"], "time (s)")
        self.assertEqual(alpha["ylabel_right"], "u_1,y,est (N)")
        self.assertEqual([line["axis"] for line in alpha["lines"]], ["left", "right"])

    def test_several_runs_and_cropping(self):
        d = self.plot_ok(path("figure8_wpra.csv"), path("figure8_wpra.csv"), "--preset",
                         "figure8", "--to", "2", "--out", path("figure8_two.png"))
        self.assertEqual(len(d["panels"]), 3)
        self.assertEqual(d["panels"][0]["legend"].count("table (table.pose) (figure8_wpra)"), 2)
        for panel in d["panels"][1:]:
            self.assertEqual(len(panel["legend"]), 2)
            self.assertAlmostEqual(panel["lines"][0]["x_last"], 2.0, delta=1e-9)

    def test_a_log_without_the_signals_is_bad_input(self):
        result = plot(path("msd.csv"), "--preset", "figure8")
        self.assertEqual(result.returncode, 2)
        self.assertIn("plan.pose", result.stderr)
        self.assertIn("x.y, v.y", result.stderr)
        result = plot(path("figure8_wpra.csv"), "role.alpha", "--preset", "figure8")
        self.assertEqual(result.returncode, 2)
        self.assertIn("every argument is a Figure 8 log", result.stderr)

    def test_plot_figure8_script_is_the_preset(self):
        out = path("wrapper.png")
        description = path("wrapper.json")
        result = run(["/usr/bin/python3", os.path.join(ROOT, "tools", "plot_figure8.py"),
                      path("figure8_wpra.csv"), "--out", out, "--describe", description])
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_png(out)
        with open(description) as f:
            self.assertEqual(len(json.load(f)["panels"]), 2)


def write_mat_v73(file, variables):
    """A MAT v7.3 file as MATLAB writes it: HDF5 after a 512-byte MATLAB header, arrays
    transposed (MATLAB is column-major), doubles with MATLAB_class 'double', chars as uint16 with
    MATLAB_class 'char', an empty char array as its dimensions with MATLAB_empty = 1."""
    with h5py.File(file, "w", userblock_size=512) as f:
        for name, value in variables.items():
            if isinstance(value, str) and not value:
                dataset = f.create_dataset(name, data=np.array([0, 0], dtype=np.uint64))
                dataset.attrs["MATLAB_empty"] = np.uint8(1)
                dataset.attrs["MATLAB_class"] = np.bytes_("char")
            elif isinstance(value, str):
                codes = np.array([[ord(c)] for c in value], dtype=np.uint16)  # 1 x n -> n x 1
                dataset = f.create_dataset(name, data=codes)
                dataset.attrs["MATLAB_class"] = np.bytes_("char")
                dataset.attrs["MATLAB_int_decode"] = np.int32(2)
            else:
                dataset = f.create_dataset(name, data=np.ascontiguousarray(value.T))
                dataset.attrs["MATLAB_class"] = np.bytes_("double")
    header = (b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Dec 14 12:00:00 2026 "
              b"HDF5 schema 1.00 .")
    with open(file, "r+b") as f:
        f.write(header.ljust(116) + bytes(8) + b"\x00\x02" + b"IM")


class MatReader(PlotTestCase):
    @classmethod
    def setUpClass(cls):
        header, data = read_csv_columns(path("figure8_wpra.csv"))
        cls.t = data[:, 0]
        cls.expected = {}  # signal -> N x width, from the csv module
        for name in FIGURE8_SIGNALS:
            columns = [i for i, column in enumerate(header)
                       if column == name or column.startswith(name + "[")]
            cls.expected[name] = data[:, columns]
        names = list(reversed(FIGURE8_SIGNALS))  # not the CSV's order: the file's order counts
        mat_names = [name.replace(".", "_") for name in names]
        variables = {"t": cls.t[:, None]}
        for name, mat_name in sorted(zip(names, mat_names), key=lambda pair: pair[1]):
            variables[mat_name] = cls.expected[name]
        variables.update(tandem_diagram="figure8_wpra", tandem_signals=",".join(names),
                         tandem_variables=",".join(mat_names), tandem_solver="cvode-bdf",
                         tandem_parameters="")
        cls.order = names
        cls.v5 = path("run_v5.mat")
        scipy.io.savemat(cls.v5, variables, format="5")
        cls.v73 = path("run_v73.mat")
        write_mat_v73(cls.v73, variables)

    def assert_same_as_csv(self, log):
        self.assertEqual(log.diagram, "figure8_wpra")  # tandem_diagram, not the file name
        self.assertEqual(list(log.signals), self.order)
        np.testing.assert_array_equal(log.t, self.t)
        for name in FIGURE8_SIGNALS:
            np.testing.assert_array_equal(log.signals[name], self.expected[name], err_msg=name)

    def test_the_fixtures_are_what_they_claim(self):
        self.assertFalse(h5py.is_hdf5(self.v5))
        self.assertTrue(h5py.is_hdf5(self.v73))
        with self.assertRaises(NotImplementedError):  # scipy: "use HDF reader for v7.3"
            scipy.io.loadmat(self.v73)
        with h5py.File(self.v73) as f:
            self.assertEqual(f["table_pose"].shape, (3, len(self.t)))  # transposed

    def test_csv_reader_matches_the_csv_module(self):
        log = tandem_plot.read_log(path("figure8_wpra.csv"))
        self.assertEqual(list(log.signals), FIGURE8_SIGNALS)
        np.testing.assert_array_equal(log.t, self.t)
        for name in FIGURE8_SIGNALS:
            np.testing.assert_array_equal(log.signals[name], self.expected[name], err_msg=name)

    def test_v5_gives_the_csv_data(self):
        self.assert_same_as_csv(tandem_plot.read_log(self.v5))

    def test_v73_gives_the_csv_data(self):
        self.assert_same_as_csv(tandem_plot.read_log(self.v73))

    def test_tandem_plot_of_mat_files_is_the_plot_of_the_csv(self):
        def lines(description):
            return [[(line["label"], line["points"], line["x_first"], line["x_last"],
                      line["y_first"], line["y_last"]) for line in panel["lines"]]
                    for panel in description["panels"]]
        signals = ["table.pose", "role.alpha", "human.force[1]"]
        csv_plot = self.plot_ok(path("figure8_wpra.csv"), *signals, "--out", path("csv.png"))
        for mat in (self.v5, self.v73):
            with self.subTest(mat=mat):
                out = path(os.path.basename(mat) + ".png")
                d = self.plot_ok(mat, *signals, "--out", out)
                self.assert_png(out)
                self.assertEqual(d["title"], "figure8_wpra")
                self.assertEqual(lines(d), lines(csv_plot))
                self.assertEqual([p["ylabel"] for p in d["panels"]], signals)

    def test_unknown_signal_in_a_mat_file_is_bad_input(self):
        result = plot(self.v73, "nope.y")
        self.assertEqual(result.returncode, 2)
        self.assertIn("robot.reach (width 2)", result.stderr)


class Installed(PlotTestCase):
    def test_installed_tandem_runs_the_installed_script(self):
        cmake, build = os.environ.get("TANDEM_CMAKE"), os.environ.get("TANDEM_BUILD_DIR")
        if not (cmake and build):
            self.skipTest("TANDEM_CMAKE and TANDEM_BUILD_DIR not set (ctest sets them)")
        prefix = path("prefix")
        result = run([cmake, "--install", build, "--prefix", prefix])
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        script = os.path.join(prefix, "share", "tandem", "tandem_plot.py")
        self.assertTrue(os.path.isfile(script))
        d = self.plot_ok(path("msd.csv"), "--out", path("installed.png"),
                         binary=os.path.join(prefix, "bin", "tandem"))
        self.assertEqual(os.path.realpath(d["script"]), os.path.realpath(script))
        self.assertEqual(len(d["panels"]), 2)
        # The build tree's tandem has no share/tandem beside it: it runs the source's script.
        d = self.plot_ok(path("msd.csv"), "--out", path("build_tree.png"))
        self.assertEqual(os.path.realpath(d["script"]),
                         os.path.realpath(os.path.join(ROOT, "tools", "tandem_plot.py")))


if __name__ == "__main__":
    unittest.main()
