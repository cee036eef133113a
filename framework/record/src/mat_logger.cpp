#include "tandem/embed/mat_logger.hpp"

#include <fcntl.h>
#include <matio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>

#include "tandem/embed/diagram_settings.hpp"
#include "tandem/embed/optional_library.hpp"
#include "tandem/error.hpp"

#if MATIO_VERSION < 1517
#error "tandem needs libmatio 1.5.17 or newer (Mat_VarWriteAppend for MAT 7.3 files)"
#endif

// libmatio with HDF5 (MAT 7.3; CMake defines TANDEM_MATIO_HDF5 when it links HDF5): HDF5's own
// header, for H5dont_atexit() below.
#if defined(TANDEM_MATIO_HDF5) && __has_include(<hdf5.h>)
#include <hdf5.h>
#define TANDEM_CALLS_HDF5 1
#endif

namespace tandem {

namespace {

/// libmatio's functions, from the library loaded the first time a MAT log is opened
/// (OptionalLibrary): a run without a MAT log does not load libmatio, HDF5 and the libraries
/// HDF5 links (curl, TLS, Kerberos), which would cost every start several milliseconds. The
/// types are those of libmatio's own header, so a call that does not fit it does not compile.
struct MatioFunctions {
  decltype(&::Mat_CreateVer) create_ver;
  decltype(&::Mat_Close) close;
  decltype(&::Mat_LogInitFunc) log_init_func;
  decltype(&::Mat_VarCreate) var_create;
  decltype(&::Mat_VarFree) var_free;
  decltype(&::Mat_VarWrite) var_write;
  decltype(&::Mat_VarWriteAppend) var_write_append;
#ifdef TANDEM_CALLS_HDF5
  decltype(&::H5dont_atexit) h5_dont_atexit;  // HDF5's, found through libmatio's dependencies
#endif
};

/// The table, loading libmatio at the first call (TANDEM_MATIO_SONAME, from CMake). Throws
/// RuntimeFailure if it cannot be loaded.
const MatioFunctions& matio() {
  static OptionalLibrary library(TANDEM_MATIO_SONAME, "a MAT-file log");
  static const MatioFunctions functions = [] {
    MatioFunctions f{};
    f.create_ver = library.function<decltype(f.create_ver)>("Mat_CreateVer");
    f.close = library.function<decltype(f.close)>("Mat_Close");
    f.log_init_func = library.function<decltype(f.log_init_func)>("Mat_LogInitFunc");
    f.var_create = library.function<decltype(f.var_create)>("Mat_VarCreate");
    f.var_free = library.function<decltype(f.var_free)>("Mat_VarFree");
    f.var_write = library.function<decltype(f.var_write)>("Mat_VarWrite");
    f.var_write_append = library.function<decltype(f.var_write_append)>("Mat_VarWriteAppend");
#ifdef TANDEM_CALLS_HDF5
    f.h5_dont_atexit = library.function<decltype(f.h5_dont_atexit)>("H5dont_atexit");
#endif
    return f;
  }();
  return functions;
}

/// Every libmatio call of the process is made under this lock: sweeps write several MAT files
/// from several threads, and libmatio keeps its logging state in globals.
std::mutex& matio_mutex() {
  static std::mutex mutex;
  return mutex;
}

/// libmatio's (and, through it, HDF5's) error messages since the last take_messages(); guarded
/// by matio_mutex(). Collected only when something fails, so nothing allocates otherwise.
std::vector<std::string>& matio_messages() {
  static std::vector<std::string> messages;
  return messages;
}

void collect_message(int level, char* message) {
  if (message == nullptr || (level & (MATIO_LOG_LEVEL_ERROR | MATIO_LOG_LEVEL_CRITICAL)) == 0)
    return;
  auto& messages = matio_messages();
  if (messages.size() < 32) messages.emplace_back(message);
}

/// Routes libmatio's messages to collect_message() instead of stderr. HDF5 keeps its error
/// printing per thread, so each thread that writes MAT files does this once. Call with
/// matio_mutex() held.
void capture_matio_messages() {
#ifdef TANDEM_CALLS_HDF5
  // Before HDF5 starts (Mat_LogInitFunc is its first call): no HDF5 clean-up at exit. A file
  // whose close failed (disk full) stays in HDF5's table of open files though it is freed,
  // and the clean-up would crash on it (HDF5 before 1.14.1, CVE-2020-10812). Every MAT file
  // is closed by its MatLogger; nothing is left for the clean-up to do.
  static const bool no_cleanup_at_exit = [] { return matio().h5_dont_atexit() >= 0; }();
  (void)no_cleanup_at_exit;
#endif
  thread_local bool done = false;
  if (done) return;
  matio().log_init_func("tandem", collect_message);
  done = true;
}

/// The collected messages, short: libmatio's own, each once, and of HDF5's error stack the
/// `minor:` line of its deepest entry (the most specific). Clears them. Call with
/// matio_mutex() held.
std::string take_messages() {
  std::vector<std::string> parts;
  std::string deepest;
  for (const auto& message : matio_messages()) {
    const auto minor = message.find("minor: ");
    if (minor != std::string::npos) {
      deepest = message.substr(minor + 7, message.find('\n', minor) - minor - 7);
      continue;
    }
    const std::string part = message.substr(0, message.find('\n'));
    if (!part.empty() && std::find(parts.begin(), parts.end(), part) == parts.end())
      parts.push_back(part);
  }
  if (!deepest.empty()) parts.push_back("HDF5: " + deepest);
  matio_messages().clear();
  std::string text;
  for (const auto& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

/// Writes the char variable `name` = `text` (UTF-8). Returns libmatio's error code.
int write_text(mat_t* mat, const char* name, const std::string& text) {
  // The dimension is in characters; UTF-8 continuation bytes do not start one.
  std::size_t characters = 0;
  for (unsigned char ch : text) characters += (ch & 0xC0) != 0x80 ? 1 : 0;
  std::size_t dims[2] = {characters > 0 ? std::size_t{1} : std::size_t{0}, characters};
  matvar_t* variable = matio().var_create(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                                          text.empty() ? nullptr : const_cast<char*>(text.data()),
                                          MAT_F_DONT_COPY_DATA);
  if (variable == nullptr) return MATIO_E_OUT_OF_MEMORY;
  const int error = matio().var_write(mat, variable, MAT_COMPRESSION_NONE);
  variable->data = nullptr;
  matio().var_free(variable);
  return error;
}

std::once_flag g_version5_note;

}  // namespace

std::vector<std::string> mat_variable_names(const std::vector<LoggedSignal>& signals) {
  constexpr std::size_t kMaxLength = 63;  // MATLAB's namelengthmax
  std::set<std::string> taken = {"t",
                                 "tandem_diagram",
                                 "tandem_signals",
                                 "tandem_variables",
                                 "tandem_solver",
                                 "tandem_parameters",
                                 "tandem_units"};
  std::vector<std::string> names;
  for (const auto& signal : signals) {
    std::string name = signal.name;
    for (char& ch : name) {
      const bool kept = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                        (ch >= '0' && ch <= '9') || ch == '_';
      if (!kept) ch = '_';
    }
    if (name.empty() || !((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z')))
      name = "s" + name;
    if (name.size() > kMaxLength) name.resize(kMaxLength);
    std::string unique = name;
    for (int n = 2; taken.count(unique) > 0; ++n) {
      const std::string suffix = "_" + std::to_string(n);
      unique = name.substr(0, std::min(name.size(), kMaxLength - suffix.size())) + suffix;
    }
    taken.insert(unique);
    names.push_back(std::move(unique));
  }
  return names;
}

std::string parameters_description(const std::vector<DiagramParameter>& parameters) {
  std::string text;
  for (const auto& parameter : parameters) {
    std::string value;
    if (parameter.value.is_scalar()) {
      value = parameter.value.text();
    } else if (!parameter.value.is_null()) {
      value = parameter.value.flow_text();
    }
    text += (text.empty() ? "" : ";") + parameter.name + "=" + value;
  }
  return text;
}

MatLogger::MatLogger(const std::string& path, const std::vector<LoggedSignal>& signals,
                     const DiagramSpec& spec, MatLoggerOptions options)
    : path_(path), options_(options), variables_(mat_variable_names(signals)) {
  if (options_.chunk_rows < 1) options_.chunk_rows = 1;
  const std::int64_t chunk_rows = options_.chunk_rows;
  columns_.push_back({0, 1, 0});
  for (const auto& signal : signals) {
    columns_.push_back({signal.offset, signal.width, width_});
    width_ += signal.width;
  }
  // libmatio (HDF5) says little about why a file cannot be created; fopen does.
  if (std::FILE* probe = std::fopen(partial_path().c_str(), "wb")) {
    std::fclose(probe);
  } else {
    throw RuntimeFailure("cannot open log file '" + path + "': " + std::strerror(errno));
  }

  const std::lock_guard<std::mutex> lock(matio_mutex());
  capture_matio_messages();
  matio_messages().clear();
  if (!options_.version5) mat_ = matio().create_ver(partial_path().c_str(), nullptr, MAT_FT_MAT73);
  if (mat_ == nullptr) {
    const std::string why = take_messages();
    mat_ = matio().create_ver(partial_path().c_str(), nullptr, MAT_FT_MAT5);
    if (mat_ == nullptr) {
      const std::string more = take_messages();
      throw RuntimeFailure("cannot create the MAT log '" + path + "'" +
                           (more.empty() ? std::string() : ": " + more));
    }
    version_ = 5;
    if (!options_.version5)
      std::call_once(g_version5_note, [&] {
        std::fprintf(stderr,
                     "tandem: libmatio cannot write MAT 7.3 (HDF5) files%s; MAT logs are written "
                     "as version 5 (kept in memory until the end of the run, at most %lld "
                     "values)\n",
                     why.empty() ? "" : (" (" + why + ")").c_str(),
                     static_cast<long long>(options_.max_values_in_memory));
      });
  }
  try {
    if (version_ == 5) {
      const std::int64_t expected = std::max<std::int64_t>(options_.expected_rows, 1);
      if (expected > options_.max_values_in_memory / width_)
        fail("a run of " + std::to_string(options_.expected_rows) + " rows of " +
             std::to_string(width_) + " values would exceed the " +
             std::to_string(options_.max_values_in_memory) +
             " values a MAT version 5 log keeps in memory; log to CSV, or use a libmatio with "
             "HDF5 (MAT 7.3)");
      const std::int64_t chunks = (expected + chunk_rows - 1) / chunk_rows;
      chunks_.reserve(static_cast<std::size_t>(chunks));
      for (std::int64_t c = 0; c < chunks; ++c)
        chunks_.emplace_back(static_cast<std::size_t>(chunk_rows * width_), 0.0);
    } else {
      chunks_.emplace_back(static_cast<std::size_t>(chunk_rows * width_), 0.0);
      for (std::size_t k = 0; k < columns_.size(); ++k) {
        std::size_t dims[2] = {static_cast<std::size_t>(chunk_rows),
                               static_cast<std::size_t>(columns_[k].width)};
        matvar_t* variable = matio().var_create(
            k == 0 ? "t" : variables_[k - 1].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
            chunks_[0].data() + columns_[k].first * chunk_rows, MAT_F_DONT_COPY_DATA);
        if (variable == nullptr)
          fail("cannot create the variable of " + std::string(k == 0 ? "t" : signals[k - 1].name));
        matvars_.push_back(variable);
      }
    }
    std::string names, variables;
    for (std::size_t i = 0; i < signals.size(); ++i) {
      names += (i ? "," : "") + signals[i].name;
      variables += (i ? "," : "") + variables_[i];
    }
    const std::pair<const char*, std::string> texts[] = {
        {"tandem_diagram", spec.name},
        {"tandem_signals", names},
        {"tandem_variables", variables},
        {"tandem_solver", solver_description(spec.solver)},
        {"tandem_parameters", parameters_description(spec.parameters)}};
    for (const auto& [name, text] : texts)
      if (write_text(mat_, name, text) != MATIO_E_NO_ERROR)
        fail("cannot write " + std::string(name));
    // The units the blocks declare, as a CSV log's first line has them; only where one is known.
    if (const std::string units = log_units(signals); !units.empty())
      if (write_text(mat_, "tandem_units", units) != MATIO_E_NO_ERROR)
        fail("cannot write tandem_units");
  } catch (...) {
    for (matvar_t* variable : matvars_) {
      variable->data = nullptr;
      matio().var_free(variable);
    }
    matvars_.clear();
    matio().close(mat_);
    mat_ = nullptr;
    std::remove(partial_path().c_str());  // not a log: no half-written file left behind
    throw;
  }
}

MatLogger::~MatLogger() { close(); }

void MatLogger::fail(const std::string& what) {
  failed_ = true;
  const std::string why = take_messages();
  throw RuntimeFailure("cannot write the MAT log '" + path_ + "': " + what +
                       (why.empty() ? std::string() : " (" + why + ")"));
}

void MatLogger::write(double t, const double* signals) {
  if (mat_ == nullptr || failed_)
    throw RuntimeFailure("cannot write the MAT log '" + path_ +
                         (failed_ ? "': an earlier write failed" : "': it is closed"));
  // Version 5 full: the run fails, and close() still writes the rows kept so far.
  if (version_ == 5 && rows_ >= options_.max_values_in_memory / width_)
    throw RuntimeFailure("the MAT log '" + path_ + "' is full: a version 5 file is kept in " +
                         "memory until the end of the run, at most " +
                         std::to_string(options_.max_values_in_memory) + " values (" +
                         std::to_string(rows_) + " rows of " + std::to_string(width_) + ")");
  const std::int64_t chunk_rows = options_.chunk_rows;
  if (row_in_chunk_ == chunk_rows) {  // version 5: on to the next chunk
    // Beyond the expected rows (the run was stepped past its duration): one more chunk.
    if (chunk_ + 1 == chunks_.size())
      chunks_.emplace_back(static_cast<std::size_t>(chunk_rows * width_), 0.0);
    ++chunk_;
    row_in_chunk_ = 0;
  }
  double* const chunk = chunks_[chunk_].data() + row_in_chunk_;
  chunk[0] = t;
  for (std::size_t k = 1; k < columns_.size(); ++k) {
    const Column& column = columns_[k];
    for (int i = 0; i < column.width; ++i)
      chunk[(column.first + i) * chunk_rows] = signals[column.offset + i];
  }
  ++row_in_chunk_;
  ++rows_;
  if (version_ == 73 && row_in_chunk_ == chunk_rows) {
    const std::lock_guard<std::mutex> lock(matio_mutex());
    capture_matio_messages();
    append_chunk(chunk_rows);
    row_in_chunk_ = 0;
  }
}

void MatLogger::append_chunk(std::int64_t rows) {
  const std::int64_t chunk_rows = options_.chunk_rows;
  double* const chunk = chunks_[0].data();
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const Column& column = columns_[k];
    double* const first = chunk + column.first * chunk_rows;
    // A partial chunk (the last one): its columns moved together, as an N x width variable.
    if (rows < chunk_rows)
      for (int i = 1; i < column.width; ++i)
        std::memmove(first + i * rows, first + i * chunk_rows,
                     static_cast<std::size_t>(rows) * sizeof(double));
    matvar_t* const variable = matvars_[k];
    variable->dims[0] = static_cast<std::size_t>(rows);
    variable->nbytes = static_cast<std::size_t>(rows * column.width) * sizeof(double);
    variable->data = first;
    const int error = matio().var_write_append(mat_, variable, MAT_COMPRESSION_NONE, 1);
    // libmatio does not check every HDF5 call it makes (H5Dclose, which writes the data): an
    // error HDF5 reported is a failure too.
    if (error != MATIO_E_NO_ERROR || !matio_messages().empty())
      fail("cannot append to " + std::string(variable->name) +
           (error != MATIO_E_NO_ERROR ? " (libmatio error " + std::to_string(error) + ")" : ""));
  }
}

void MatLogger::write_whole_version5() {
  const std::int64_t chunk_rows = options_.chunk_rows;
  const auto rows = static_cast<std::size_t>(rows_);
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const Column& column = columns_[k];
    std::vector<double> values(rows * static_cast<std::size_t>(column.width));
    for (std::size_t c = 0; c <= chunk_ && c < chunks_.size(); ++c) {
      const std::int64_t in_chunk = c < chunk_ ? chunk_rows : row_in_chunk_;
      const double* const source = chunks_[c].data() + column.first * chunk_rows;
      for (int i = 0; i < column.width; ++i)
        std::copy_n(
            source + i * chunk_rows, in_chunk,
            values.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(i) * rows +
                                                         c * static_cast<std::size_t>(chunk_rows)));
    }
    std::size_t dims[2] = {rows, static_cast<std::size_t>(column.width)};
    const std::string& name = k == 0 ? std::string("t") : variables_[k - 1];
    matvar_t* variable =
        matio().var_create(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                           values.empty() ? nullptr : values.data(), MAT_F_DONT_COPY_DATA);
    if (variable == nullptr) fail("cannot create " + name);
    const int error = matio().var_write(mat_, variable, MAT_COMPRESSION_NONE);
    variable->data = nullptr;
    matio().var_free(variable);
    if (error != MATIO_E_NO_ERROR)
      fail("cannot write " + name + " (libmatio error " + std::to_string(error) + ")");
  }
}

bool MatLogger::close() {
  if (mat_ == nullptr) return !failed_;
  const std::lock_guard<std::mutex> lock(matio_mutex());
  capture_matio_messages();
  bool ok = !failed_;
  try {
    if (!failed_) {
      if (version_ == 5) {
        write_whole_version5();
      } else if (row_in_chunk_ > 0) {
        append_chunk(row_in_chunk_);
      } else if (rows_ == 0) {
        // No row at all (the run failed at t = 0): empty variables, so that the file still
        // has every one of them.
        for (matvar_t* variable : matvars_) {
          variable->dims[0] = 0;
          variable->nbytes = 0;
          variable->data = nullptr;
          if (matio().var_write(mat_, variable, MAT_COMPRESSION_NONE) != MATIO_E_NO_ERROR)
            fail("cannot write " + std::string(variable->name));
        }
      }
    }
  } catch (const std::exception& e) {
    failure_ = e.what();
    ok = false;
  } catch (...) {
    ok = false;
  }
  row_in_chunk_ = 0;
  for (matvar_t* variable : matvars_) {
    variable->data = nullptr;
    matio().var_free(variable);
  }
  matvars_.clear();
  if (matio().close(mat_) != MATIO_E_NO_ERROR) {
    if (failure_.empty())
      failure_ = std::string("closing the MAT file failed: ") + std::strerror(errno);
    ok = false;
  }
  mat_ = nullptr;
  // Like every file tandem writes, the log takes its name only when complete and on the disk
  // (durable_file.hpp): a log that failed (a full disk) is not renamed over the target, where it
  // could not be read; its partial file is removed.
  if (ok) {
    const int fd = ::open(partial_path().c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
      failure_ = std::string("cannot sync it to the disk: ") + std::strerror(errno);
      ok = false;
    }
    if (fd >= 0) ::close(fd);
  }
  if (ok && std::rename(partial_path().c_str(), path_.c_str()) != 0) {
    failure_ = std::string("cannot rename it into place: ") + std::strerror(errno);
    ok = false;
  }
  if (!ok) std::remove(partial_path().c_str());
  matio_messages().clear();
  failed_ = !ok;
  return ok;
}

}  // namespace tandem
