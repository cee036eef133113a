#!/usr/bin/python3
"""MAT-file logs as Python reads them: a short Figure 8 run (WPRA, 3 s) logged once to
fig8.mat and once to fig8.csv; the MAT file is loaded with h5py (MAT 7.3, HDF5) or
scipy.io.loadmat (MAT 5) and must hold

- the variables t, one per logged signal (block_port, N x width) and the tandem_* metadata,
  nothing else;
- the CSV's values, bit for bit (the CSV has every number in shortest round-trip form);
- the diagram's name, signals, variables, solver and parameters in tandem_*.

Usage: /usr/bin/python3 test_mat_log.py TANDEM SOURCE_DIR SCRATCH_DIR

Needs Debian's python3-h5py, python3-numpy and python3-scipy (tools/install-dependencies.sh).
"""

import csv
import pathlib
import subprocess
import sys
import unittest

try:
    import h5py
    import numpy
    import scipy.io
    import yaml
except ImportError as error:
    sys.exit(f"{error}: this test needs Debian's python3-h5py, -numpy, -scipy and -yaml "
             f"(tools/install-dependencies.sh) and must run with /usr/bin/python3")

TANDEM, SOURCE, SCRATCH = (pathlib.Path(argument).resolve() for argument in sys.argv[1:4])
DIAGRAM = SOURCE / "diagrams" / "figure8_wpra.yaml"
SIGNALS = ["table.pose", "table.velocity", "plan.pose", "plan.progress", "human.force",
           "sensor.wrench", "estimator.human_y", "role.expected", "role.alpha",
           "robot.base_pose", "robot.reach"]
METADATA = ["tandem_diagram", "tandem_signals", "tandem_variables", "tandem_solver",
            "tandem_parameters", "tandem_units"]


def load_mat(path):
    """The variables of a MAT file: name -> numpy array (N x width) or str."""
    with open(path, "rb") as file:
        header = file.read(128)
    variables = {}
    if header.startswith(b"MATLAB 7.3 MAT-file"):
        assert h5py.is_hdf5(path), "a 7.3 MAT file is HDF5"
        with h5py.File(path, "r") as mat:
            for name, dataset in mat.items():
                matlab_class = dataset.attrs["MATLAB_class"].decode()
                empty = dataset.attrs.get("MATLAB_empty", 0)
                if matlab_class == "char":
                    data = [] if empty else dataset[()].ravel()
                    variables[name] = "".join(chr(code) for code in data)
                else:
                    assert matlab_class == "double", (name, matlab_class)
                    # HDF5 keeps MATLAB's column-major N x width as width x N.
                    variables[name] = (numpy.zeros((0, 0)) if empty else dataset[()].T)
    else:
        for name, value in scipy.io.loadmat(path).items():
            if name.startswith("__"):
                continue
            if value.dtype.kind == "U":
                variables[name] = str(value[0]) if value.size else ""
            else:
                variables[name] = value
    return variables


def exact(values):
    """float64 values as their bits, so that equality is bit for bit (-0.0 is not 0.0)."""
    return numpy.ascontiguousarray(values, dtype=numpy.float64).view(numpy.uint64)


class Figure8MatLog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        SCRATCH.mkdir(parents=True, exist_ok=True)
        cls.runs = {}
        for log in ("fig8.mat", "fig8.csv"):
            (SCRATCH / log).unlink(missing_ok=True)
            cls.runs[log] = subprocess.run(
                [str(TANDEM), "run", str(DIAGRAM), "--duration", "3", "--log", log],
                cwd=SCRATCH, capture_output=True, text=True, timeout=100)
        with open(SCRATCH / "fig8.csv", newline="") as file:
            cls.units_line = file.readline()
            file.seek(0)
            # The `# units:` line (the Figure 8 blocks declare units) is a comment, not a row.
            rows = list(csv.reader(line for line in file if not line.startswith("#")))
        cls.header = rows[0]
        cls.csv = numpy.array([[float(value) for value in row] for row in rows[1:]])
        cls.mat = load_mat(SCRATCH / "fig8.mat")

    def test_runs_succeed_and_name_their_logs(self):
        for log, run in self.runs.items():
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn(f"log: {log} ({len(SIGNALS)} signals)", run.stdout)
        # This libmatio has HDF5: no note about falling back to version 5.
        self.assertNotIn("version 5", self.runs["fig8.mat"].stderr)

    def test_the_file_is_mat_73(self):
        with open(SCRATCH / "fig8.mat", "rb") as file:
            self.assertTrue(file.read(128).startswith(b"MATLAB 7.3 MAT-file"))

    def test_variables_and_their_names(self):
        variables = [signal.replace(".", "_") for signal in SIGNALS]
        self.assertEqual(set(self.mat), {"t", *variables, *METADATA})
        self.assertEqual(self.mat["tandem_signals"], ",".join(SIGNALS))
        self.assertEqual(self.mat["tandem_variables"], ",".join(variables))

    def test_metadata(self):
        self.assertEqual(self.mat["tandem_diagram"], "figure8_wpra")
        # The units the blocks declare, as the CSV log's first line has them.
        self.assertTrue(self.mat["tandem_units"].startswith("t=s; table.pose[0]=rad; "),
                        self.mat["tandem_units"])
        self.assertEqual(self.units_line, "# units: " + self.mat["tandem_units"] + "\n")
        self.assertEqual(self.mat["tandem_solver"], "ode4 substeps 2")
        parameters = dict(entry.split("=", 1)
                          for entry in self.mat["tandem_parameters"].split(";"))
        with open(SOURCE / "diagrams" / "figure8.yaml") as file:
            written = yaml.safe_load(file)["parameters"]
        self.assertEqual(list(parameters), list(written))
        self.assertEqual(parameters["condition"], "1")  # figure8_wpra.yaml's, not figure8's
        self.assertEqual(parameters["human_seed"], "1")
        self.assertEqual(parameters["plan_speed"], "0.5")
        self.assertEqual(parameters["grasp_human"], "[0.0, 0.9]")
        self.assertEqual(yaml.safe_load(parameters["course"]), written["course"])

    def test_values_equal_the_csv_bit_for_bit(self):
        self.assertEqual(self.csv.shape[0], 3001)  # t = 0 .. 3 s at 1 kHz
        t = self.mat["t"]
        self.assertEqual(t.shape, (3001, 1))
        self.assertTrue(numpy.array_equal(exact(t[:, 0]), exact(self.csv[:, 0])))
        self.assertEqual(t[-1, 0], 3.0)
        compared = 1
        for signal in SIGNALS:
            variable = self.mat[signal.replace(".", "_")]
            width = variable.shape[1]
            names = [signal] if width == 1 else [f"{signal}[{i}]" for i in range(width)]
            columns = [self.header.index(name) for name in names]
            self.assertEqual(variable.shape, (3001, width), signal)
            self.assertTrue(numpy.array_equal(exact(variable), exact(self.csv[:, columns])),
                            signal)
            compared += width
        self.assertEqual(compared, len(self.header))  # every CSV column was compared
        self.assertGreater(numpy.abs(self.mat["table_velocity"]).max(), 0.01)  # it moved


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
