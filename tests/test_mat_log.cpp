// MAT-file logs: the same values as the CSV log, read back with libmatio; the variables'
// names and the tandem_* metadata; version 5 (kept in memory, bounded); the rows before a
// failure; write failures; `tandem sweep --log-format mat`.

#include <gtest/gtest.h>
#include <matio.h>
#include <sys/resource.h>

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/mat_logger.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

/// A CSV log: its header and its rows, each number read back exactly.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The values of column `name`.
  std::vector<double> column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    std::vector<double> values;
    if (it == header.end()) return values;
    const auto c = static_cast<std::size_t>(it - header.begin());
    for (const auto& row : rows) values.push_back(row.at(c));
    return values;
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::istringstream in(testing::read_file(path));
  std::string line;
  std::getline(in, line);
  std::istringstream names(line);
  for (std::string name; std::getline(names, name, ',');) csv.header.push_back(name);
  while (std::getline(in, line)) {
    std::vector<double> row;
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    while (p < end) {
      double value = 0;
      const auto result = std::from_chars(p, end, value);
      EXPECT_EQ(result.ec, std::errc()) << line;
      row.push_back(value);
      p = result.ptr + (result.ptr < end ? 1 : 0);
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

/// One numeric variable of a MAT file: rows x columns, column-major.
struct Matrix {
  std::size_t rows = 0, columns = 0;
  std::vector<double> values;
  /// Column c.
  std::vector<double> column(std::size_t c) const {
    return {values.begin() + static_cast<std::ptrdiff_t>(c * rows),
            values.begin() + static_cast<std::ptrdiff_t>((c + 1) * rows)};
  }
};

/// A MAT file opened for reading with libmatio.
class MatFile {
 public:
  explicit MatFile(const std::string& path) : mat_(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {}
  ~MatFile() {
    if (mat_ != nullptr) Mat_Close(mat_);
  }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;
  bool is_open() const { return mat_ != nullptr; }
  mat_ft version() const { return Mat_GetVersion(mat_); }

  /// The names of the variables in the file.
  std::set<std::string> names() const {
    std::size_t n = 0;
    char** dir = Mat_GetDir(mat_, &n);
    std::set<std::string> result;
    for (std::size_t i = 0; i < n; ++i) result.insert(dir[i]);
    return result;
  }

  /// Variable `name`, a double matrix (ADD_FAILURE and empty if it is not one).
  Matrix matrix(const std::string& name) const {
    Matrix matrix;
    matvar_t* variable = Mat_VarRead(mat_, name.c_str());
    if (variable == nullptr) {
      ADD_FAILURE() << "no variable " << name;
      return matrix;
    }
    EXPECT_EQ(variable->rank, 2) << name;
    matrix.rows = variable->dims[0];
    matrix.columns = variable->dims[1];
    if (matrix.rows * matrix.columns > 0) {
      EXPECT_EQ(variable->class_type, MAT_C_DOUBLE) << name;
      const auto* data = static_cast<const double*>(variable->data);
      matrix.values.assign(data, data + matrix.rows * matrix.columns);
    }
    Mat_VarFree(variable);
    return matrix;
  }

  /// Variable `name`, a char row vector (of ASCII text).
  std::string text(const std::string& name) const {
    matvar_t* variable = Mat_VarRead(mat_, name.c_str());
    if (variable == nullptr) {
      ADD_FAILURE() << "no variable " << name;
      return "";
    }
    std::string text;
    if (variable->class_type == MAT_C_CHAR && variable->data != nullptr) {
      const std::size_t n = variable->nbytes / static_cast<std::size_t>(variable->data_size);
      for (std::size_t i = 0; i < n; ++i)
        text += variable->data_size == 2
                    ? static_cast<char>(static_cast<const std::uint16_t*>(variable->data)[i])
                    : static_cast<const char*>(variable->data)[i];
    } else {
      EXPECT_EQ(variable->dims[0] * variable->dims[1], 0u) << name << " is not text";
    }
    Mat_VarFree(variable);
    return text;
  }

 private:
  mat_t* mat_;
};

/// A mass-spring-damper whose log has a vector signal (both.y) and a block whose name does
/// not start with a letter; 10 s at 1 kHz: 10001 rows, two full chunks of 4096 and a part.
const std::string kDiagram = R"(name: mat_check
duration: 10
solver: {method: arkode-erk, order: 4}
parameters: {m: 2.0, k: 50.0, course: [[1.5, 1.2], [3, 4]]}
blocks:
  force: {type: step, time: 1.0, after: 1.0}
  accel: {type: sum, signs: "+--"}
  inv_m: {type: gain, k: 1/$m}
  v: {type: integrator}
  x: {type: integrator}
  spring: {type: gain, k: $k}
  damper: {type: gain, k: 1}
  both: {type: mux, widths: [1, 1]}
  _odd: {type: gain, k: 3}
wires:
  - force.y -> accel.u1
  - spring.y -> accel.u2
  - damper.y -> accel.u3
  - accel.y -> inv_m.u
  - inv_m.y -> v.u
  - v.y -> x.u
  - x.y -> spring.u
  - v.y -> damper.u
  - x.y -> both.u1
  - v.y -> both.u2
  - x.y -> _odd.u
log: {signals: [x.y, both.y, _odd.y]}
)";

/// Runs `yaml` to its end (or failure) with its log at `path`; returns the failure's message.
std::string run_logged(const std::string& yaml, const std::string& path) {
  SimulatorOptions options;
  options.log_file = path;
  try {
    Simulator sim(compile(load_diagram_text(yaml, "mat_check.yaml")), options);
    sim.run();
  } catch (const RuntimeFailure& failure) {
    return failure.what();
  }
  return "";
}

/// EXPECTs `mat` to equal column `name` of `csv`, bit for bit.
void expect_same(const std::vector<double>& mat, const std::vector<double>& csv,
                 const std::string& name) {
  ASSERT_EQ(mat.size(), csv.size()) << name;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < mat.size(); ++i)
    if (std::memcmp(&mat[i], &csv[i], sizeof(double)) != 0 && differing++ < 3)
      ADD_FAILURE() << name << " row " << i << ": MAT " << mat[i] << ", CSV " << csv[i];
  EXPECT_EQ(differing, 0u) << name;
}

TEST(MatLog, HoldsTheValuesOfTheCsvLogAndItsMetadata) {
  const fs::path dir = testing::scratch_folder();
  ASSERT_EQ(run_logged(kDiagram, (dir / "run.csv").string()), "");
  ASSERT_EQ(run_logged(kDiagram, (dir / "run.mat").string()), "");
  const Csv csv = read_csv((dir / "run.csv").string());
  ASSERT_EQ(csv.rows.size(), 10001u);
  EXPECT_EQ(csv.header, (std::vector<std::string>{"t", "x.y", "both.y[0]", "both.y[1]", "_odd.y"}));

  const MatFile mat((dir / "run.mat").string());
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.version(), MAT_FT_MAT73);
  EXPECT_EQ(testing::read_file((dir / "run.mat").string()).rfind("MATLAB 7.3 MAT-file", 0), 0u);
  EXPECT_EQ(mat.names(), (std::set<std::string>{"t", "x_y", "both_y", "s_odd_y", "tandem_diagram",
                                                "tandem_signals", "tandem_variables",
                                                "tandem_solver", "tandem_parameters"}));
  const Matrix t = mat.matrix("t"), x = mat.matrix("x_y"), both = mat.matrix("both_y"),
               odd = mat.matrix("s_odd_y");
  EXPECT_EQ(t.columns, 1u);
  EXPECT_EQ(x.columns, 1u);
  EXPECT_EQ(both.columns, 2u);  // a vector signal is one N x width variable
  EXPECT_EQ(odd.columns, 1u);
  expect_same(t.values, csv.column("t"), "t");
  expect_same(x.values, csv.column("x.y"), "x.y");
  expect_same(both.column(0), csv.column("both.y[0]"), "both.y[0]");
  expect_same(both.column(1), csv.column("both.y[1]"), "both.y[1]");
  expect_same(odd.values, csv.column("_odd.y"), "_odd.y");
  EXPECT_GT(x.values.back(), 0.01);  // the step moved the mass: not all zeros

  EXPECT_EQ(mat.text("tandem_diagram"), "mat_check");
  EXPECT_EQ(mat.text("tandem_signals"), "x.y,both.y,_odd.y");
  EXPECT_EQ(mat.text("tandem_variables"), "x_y,both_y,s_odd_y");
  EXPECT_EQ(mat.text("tandem_solver"), "arkode-erk order 4");
  EXPECT_EQ(mat.text("tandem_parameters"), "m=2.0;k=50.0;course=[[1.5, 1.2], [3, 4]]");
}

TEST(MatLog, ChosenByTheExtensionOnly) {
  EXPECT_TRUE(is_mat_log_path("run.mat"));
  EXPECT_TRUE(is_mat_log_path("logs/RUN.MAT"));
  EXPECT_FALSE(is_mat_log_path("run.csv"));
  EXPECT_FALSE(is_mat_log_path("run.mat.csv"));
  EXPECT_FALSE(is_mat_log_path("mat"));
  // A diagram's `log: {file: x.mat}` writes MAT too.
  const fs::path dir = testing::scratch_folder();
  std::string yaml = kDiagram;
  yaml.replace(yaml.find("log: {"), 6, "log: {file: " + (dir / "own.mat").string() + ", ");
  SimulatorOptions options;
  Simulator sim(compile(load_diagram_text(yaml, "mat_check.yaml")), options);
  sim.run();
  const MatFile mat((dir / "own.mat").string());
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.matrix("t").rows, 10001u);
}

TEST(MatLog, VariableNamesAreValidInMatlabAndUnique) {
  const std::string long_name(70, 'a');
  const std::vector<LoggedSignal> signals = {
      {"a.b.c", 0, 1}, {"a_b.c", 0, 1},          {"tandem.diagram", 0, 1}, {"_x.y", 0, 1},
      {"9.y", 0, 1},   {long_name + ".y", 0, 1}, {long_name + ".z", 0, 1}, {"t.y", 0, 1}};
  const std::vector<std::string> names = mat_variable_names(signals);
  EXPECT_EQ(names[0], "a_b_c");
  EXPECT_EQ(names[1], "a_b_c_2");
  EXPECT_EQ(names[2], "tandem_diagram_2");
  EXPECT_EQ(names[3], "s_x_y");
  EXPECT_EQ(names[4], "s9_y");
  EXPECT_EQ(names[5], std::string(63, 'a'));
  EXPECT_EQ(names[6], std::string(61, 'a') + "_2");
  EXPECT_EQ(names[7], "t_y");
  for (const auto& name : names) EXPECT_LE(name.size(), 63u) << name;
}

TEST(MatLog, SolverAndParametersAsText) {
  SolverSpec cvode;
  cvode.rtol = 1e-8;
  cvode.atol = 1e-10;
  EXPECT_EQ(solver_description(cvode), "cvode-bdf rtol 1e-8 atol 1e-10");
  cvode.max_steps = 500;
  EXPECT_EQ(solver_description(cvode), "cvode-bdf rtol 1e-8 atol 1e-10 max_steps 500");
  SolverSpec erk;
  erk.method = "arkode-erk";
  EXPECT_EQ(solver_description(erk), "arkode-erk order 4");
  erk.substeps = 3;
  EXPECT_EQ(solver_description(erk), "arkode-erk order 4 substeps 3");
  // As written, after --set.
  DiagramSpec spec = load_diagram_text(kDiagram, "mat_check.yaml");
  apply_override(spec, "k=2*$m");
  EXPECT_EQ(parameters_description(spec.parameters), "m=2.0;k=2*$m;course=[[1.5, 1.2], [3, 4]]");
}

TEST(MatLog, Version5KeepsTheRowsAndWritesThemAtClose) {
  const std::string path = (testing::scratch_folder() / "v5.mat").string();
  const std::vector<LoggedSignal> signals = {{"a.y", 2, 1}, {"b.y", 0, 2}};
  MatLoggerOptions options;
  options.version5 = true;
  options.chunk_rows = 7;      // 30 rows: four full chunks and two rows
  options.expected_rows = 10;  // more than expected: chunks are added
  DiagramSpec spec;
  spec.name = "five";
  {
    MatLogger logger(path, signals, spec, options);
    EXPECT_EQ(logger.version(), 5);
    for (int i = 0; i < 30; ++i) {
      const double values[3] = {i + 0.5, -i - 0.25, i * 1e-3};
      logger.write(i * 0.1, values);
    }
    EXPECT_TRUE(logger.close());
  }
  const MatFile mat(path);
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.version(), MAT_FT_MAT5);
  const Matrix t = mat.matrix("t"), a = mat.matrix("a_y"), b = mat.matrix("b_y");
  ASSERT_EQ(t.rows, 30u);
  ASSERT_EQ(b.rows, 30u);
  ASSERT_EQ(b.columns, 2u);
  for (std::size_t i = 0; i < 30; ++i) {
    EXPECT_EQ(t.values[i], static_cast<double>(i) * 0.1) << i;
    EXPECT_EQ(a.values[i], static_cast<double>(i) * 1e-3) << i;
    EXPECT_EQ(b.column(0)[i], static_cast<double>(i) + 0.5) << i;
    EXPECT_EQ(b.column(1)[i], -static_cast<double>(i) - 0.25) << i;
  }
  EXPECT_EQ(mat.text("tandem_diagram"), "five");
  EXPECT_EQ(mat.text("tandem_variables"), "a_y,b_y");
  EXPECT_EQ(mat.text("tandem_parameters"), "");
}

TEST(MatLog, Version5MemoryIsBounded) {
  const std::string path = (testing::scratch_folder() / "bounded.mat").string();
  fs::remove(path);  // a file of an earlier run of this test
  const std::vector<LoggedSignal> signals = {{"a.y", 0, 2}};  // 3 values a row, with t
  MatLoggerOptions options;
  options.version5 = true;
  options.max_values_in_memory = 30;  // 10 rows
  options.expected_rows = 11;
  try {
    MatLogger logger(path, signals, DiagramSpec{}, options);
    FAIL() << "expected a RuntimeFailure: 11 rows do not fit";
  } catch (const RuntimeFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("'" + path + "'"), std::string::npos)
        << failure.what();
    EXPECT_NE(std::string(failure.what()).find("would exceed the 30 values"), std::string::npos)
        << failure.what();
  }
  EXPECT_FALSE(fs::exists(path));  // no half-written file
  // Stepped past the expected rows: the row that does not fit fails, the rows before it stay.
  options.expected_rows = 4;
  {
    MatLogger logger(path, signals, DiagramSpec{}, options);
    const double values[2] = {1.0, 2.0};
    for (int i = 0; i < 10; ++i) logger.write(i, values);
    EXPECT_THROW(logger.write(10, values), RuntimeFailure);
    EXPECT_TRUE(logger.close());
  }
  const MatFile mat(path);
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.matrix("t").rows, 10u);
  EXPECT_EQ(mat.matrix("t").values.back(), 9.0);
}

/// 1/(t - 5) at 1 kHz: not finite at t = 5 s, after one full chunk of 4096 rows.
const std::string kBlowup = R"Y(name: blowup
duration: 10
blocks:
  clock: {type: clock}
  blowup: {type: expression, expr: "1/(u1-5)"}
wires:
  - clock.y -> blowup.u1
log: {signals: [blowup.y, clock.y]}
)Y";

TEST(MatLog, AFailedRunLeavesTheRowsBeforeTheFailure) {
  const fs::path dir = testing::scratch_folder();
  const std::string csv_failure = run_logged(kBlowup, (dir / "blowup.csv").string());
  const std::string mat_failure = run_logged(kBlowup, (dir / "blowup.mat").string());
  EXPECT_NE(mat_failure.find("non-finite signal blowup.y"), std::string::npos) << mat_failure;
  EXPECT_EQ(mat_failure, csv_failure);
  const Csv csv = read_csv((dir / "blowup.csv").string());
  ASSERT_EQ(csv.rows.size(), 5000u);  // t = 0 .. 4.999 s
  const MatFile mat((dir / "blowup.mat").string());
  ASSERT_TRUE(mat.is_open());
  const Matrix t = mat.matrix("t");
  ASSERT_EQ(t.rows, 5000u);
  EXPECT_EQ(t.values.back(), 4.999);
  expect_same(t.values, csv.column("t"), "t");
  expect_same(mat.matrix("blowup_y").values, csv.column("blowup.y"), "blowup.y");
  expect_same(mat.matrix("clock_y").values, csv.column("clock.y"), "clock.y");
  EXPECT_EQ(mat.text("tandem_diagram"), "blowup");
}

TEST(MatLog, AFailureAtTheStartLeavesEmptyVariables) {
  const std::string path = (testing::scratch_folder() / "start.mat").string();
  const std::string failure = run_logged(R"Y(name: start
duration: 1
blocks:
  clock: {type: clock}
  e: {type: expression, expr: "sqrt(u1 - 1)"}
wires:
  - clock.y -> e.u1
log: {signals: [e.y]}
)Y",
                                         path);
  EXPECT_NE(failure.find("non-finite signal e.y"), std::string::npos) << failure;
  const MatFile mat(path);
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.names().count("t"), 1u);
  EXPECT_EQ(mat.names().count("e_y"), 1u);
  EXPECT_EQ(mat.matrix("t").values.size(), 0u);
  EXPECT_EQ(mat.matrix("e_y").values.size(), 0u);
  EXPECT_EQ(mat.text("tandem_signals"), "e.y");
}

TEST(MatLog, AFileThatCannotBeWrittenIsARuntimeFailureNamingIt) {
  const fs::path dir = testing::scratch_folder();
  const std::string missing = (dir / "no_such_folder" / "run.mat").string();
  const std::string failure = run_logged(kDiagram, missing);
  EXPECT_NE(failure.find("'" + missing + "'"), std::string::npos) << failure;

  // Files may grow to 64 KiB only (the run writes 10001 rows of 5 values, 400 kB).
  const std::string path = (dir / "big.mat").string();
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 64 * 1024;
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails (EFBIG)
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string too_big = run_logged(kDiagram, path);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(too_big.find("'" + path + "'"), std::string::npos) << too_big;
}

/// `tandem ARGUMENTS` in the test's scratch folder.
testing::CommandResult tandem(const std::string& arguments) {
  return testing::run_tandem(arguments);
}

TEST(MatLog, SweepWritesMatLogsWithLogFormatMat) {
  const fs::path dir = testing::scratch_folder();
  testing::write_scratch_file("blow.yaml", testing::kFailsAtLimitDiagram);
  const std::string sweep = testing::write_scratch_file(
      "blow_sweep.yaml", "diagram: blow.yaml\ngrid: {limit: [1.0, 0.25]}\n");
  fs::remove_all(dir / "mat");
  fs::remove_all(dir / "csv");
  const auto mat_run =
      tandem("sweep " + sweep + " --out mat.csv --jobs 2 --log-dir mat --log-format mat");
  EXPECT_EQ(mat_run.code, 1) << mat_run.err;  // the second run fails
  const auto csv_run = tandem("sweep " + sweep + " --out csv.csv --jobs 2 --log-dir csv");
  EXPECT_EQ(csv_run.code, 1) << csv_run.err;
  for (const std::string name : {"limit_1.0", "limit_0.25"}) {
    ASSERT_TRUE(fs::exists(dir / "mat" / (name + ".mat"))) << name;
    EXPECT_FALSE(fs::exists(dir / "mat" / (name + ".csv"))) << name;
    const Csv csv = read_csv((dir / "csv" / (name + ".csv")).string());
    const MatFile mat((dir / "mat" / (name + ".mat")).string());
    ASSERT_TRUE(mat.is_open()) << name;
    expect_same(mat.matrix("t").values, csv.column("t"), name + " t");
    expect_same(mat.matrix("e_y").values, csv.column("e.y"), name + " e.y");
  }
  // The failed run's log holds the steps before the failure (t = 0 .. 0.25 s).
  EXPECT_EQ(MatFile((dir / "mat" / "limit_0.25.mat").string()).matrix("t").rows, 251u);
  EXPECT_EQ(MatFile((dir / "mat" / "limit_1.0.mat").string()).matrix("t").rows, 501u);

  const auto unknown = tandem("sweep " + sweep + " --out x.csv --log-dir x --log-format xml");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("--log-format"), std::string::npos) << unknown.err;
  const auto no_dir = tandem("sweep " + sweep + " --out x.csv --log-format mat");
  EXPECT_EQ(no_dir.code, 2);
  EXPECT_NE(no_dir.err.find("--log-dir"), std::string::npos) << no_dir.err;
}

TEST(MatLog, RunWritesTheMatFileItsLogOptionNames) {
  const auto r = tandem("run " + std::string(TANDEM_SOURCE_DIR) +
                        "/diagrams/examples/mass_spring_damper.yaml --duration 1 --log msd.mat");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("log: msd.mat (2 signals)"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");  // no note: this libmatio writes 7.3
  const MatFile mat((testing::scratch_folder() / "msd.mat").string());
  ASSERT_TRUE(mat.is_open());
  EXPECT_EQ(mat.version(), MAT_FT_MAT73);
  EXPECT_EQ(mat.matrix("x_y").rows, 1001u);
  EXPECT_EQ(mat.text("tandem_diagram"), "mass_spring_damper");
}

}  // namespace
}  // namespace tandem
