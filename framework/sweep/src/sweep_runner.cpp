// Running a sweep: runs on worker threads, rows written in run order, shards, merging.

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace tandem {
namespace {

std::string number_text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

/// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

/// Column names of a report: a list value becomes name[0], name[1], ...
std::vector<std::string> metric_columns(const Report& report) {
  std::vector<std::string> columns;
  for (const auto& entry : report) {
    if (entry.values.size() == 1) {
      columns.push_back(entry.name);
    } else {
      for (std::size_t i = 0; i < entry.values.size(); ++i)
        columns.push_back(entry.name + "[" + std::to_string(i) + "]");
    }
  }
  return columns;
}

/// The runs of `options`' shard, in run order.
std::vector<const SweepRun*> shard_runs(const SweepSpec& sweep, const SweepOptions& options) {
  std::vector<const SweepRun*> mine;
  for (const auto& run : sweep.runs)
    if (run.index % options.shards == options.shard - 1) mine.push_back(&run);
  return mine;
}

/// One `--set` of a run, NAME=VALUE, and where it comes from in the sweep file.
struct Assignment {
  std::string text;
  OverrideSource source;
};

/// A run's overrides and then its seed, in the order run_sweep_entry() applies them.
std::vector<Assignment> assignments_of(const SweepSpec& sweep, const SweepRun& run) {
  std::vector<Assignment> list;
  for (std::size_t i = 0; i < run.overrides.size(); ++i) {
    const auto& [name, value] = run.overrides[i];
    list.push_back({name + "=" + value, i < run.sources.size()
                                            ? run.sources[i]
                                            : OverrideSource{run.location, run.location}});
  }
  if (!sweep.seed_parameter.empty())
    list.push_back({sweep.seed_parameter + "=" + std::to_string(run.seed),
                    {sweep.seed_parameter_location, sweep.seed_parameter_location}});
  return list;
}

/// The bad input compiling `spec` reports, if any. Other failures are left to the run.
std::optional<DiagramError> compile_error(const DiagramSpec& spec) {
  try {
    compile(spec);
  } catch (const DiagramError& e) {
    return e;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// True if `message` says that the name of `assignment` does not exist (as opposed to a bad
/// value): the compiler reports a block parameter that is not declared as "... has no parameter
/// 'NAME'" (apply_override() reports unknown diagram parameters and blocks itself).
bool names_nothing(const std::string& message, const std::string& assignment) {
  const std::string name = assignment.substr(0, assignment.find('='));
  return message.find("no parameter '" + name.substr(name.rfind('.') + 1) + "'") !=
         std::string::npos;
}

using LocatedMessage = std::pair<SourceLocation, std::string>;

/// The bad overrides of one run, located in the sweep file. `base` is the loaded diagram; it is
/// not changed. Without errors this is one copy, the overrides and one compile; each error costs
/// a few compiles more, to find the override that caused it and then look past it.
std::vector<LocatedMessage> check_run(const DiagramSpec& base, const SweepSpec& sweep,
                                      const SweepRun& run) {
  const std::vector<Assignment> list = assignments_of(sweep, run);
  std::vector<bool> active(list.size(), true);
  std::vector<LocatedMessage> errors;
  // The base with the sweep's solver and the active overrides among the first `count`; an
  // override that apply_override() refuses is an error and is left out from then on.
  auto build = [&](std::size_t count) {
    DiagramSpec spec = base;
    apply_sweep_settings(spec, sweep);
    for (std::size_t i = 0; i < count; ++i) {
      if (!active[i]) continue;
      try {
        apply_override(spec, list[i].text);
      } catch (const DiagramError& e) {
        errors.emplace_back(list[i].source.name, e.message());
        active[i] = false;
      }
    }
    return spec;
  };
  for (std::size_t attempt = 0; attempt <= list.size(); ++attempt) {
    std::optional<DiagramError> error = compile_error(build(list.size()));
    if (!error) break;
    // The compiler locates an error in an overridden value at its --set ...
    std::optional<std::size_t> culprit;
    for (std::size_t i = 0; i < list.size() && !culprit; ++i)
      if (active[i] && error->where().line == 0 && error->where().file == "--set " + list[i].text)
        culprit = i;
    // ... or in the diagram (where a `$name` refers to an overridden diagram parameter): then
    // it is the override whose addition makes the compile fail.
    if (!culprit && !compile_error(build(0))) {
      for (std::size_t k = 0; k < list.size() && !culprit; ++k) {
        if (!active[k]) continue;
        if (auto first = compile_error(build(k + 1))) {
          culprit = k;
          error = first;
        }
      }
    }
    if (!culprit) {
      errors.emplace_back(run.location, error->message());
      break;
    }
    const OverrideSource& source = list[*culprit].source;
    errors.emplace_back(
        names_nothing(error->message(), list[*culprit].text) ? source.name : source.value,
        error->message());
    active[*culprit] = false;
  }
  return errors;
}

/// Lower case, for names that must differ on case-insensitive file systems too.
std::string folded(std::string text) {
  for (char& ch : text)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return text;
}

}  // namespace

std::vector<std::string> sweep_log_names(const SweepSpec& sweep) {
  std::vector<std::string> wanted;
  std::set<std::string> wanted_folded;
  for (const auto& run : sweep.runs) {
    std::string name = run.name;
    for (char& ch : name) {
      const bool kept = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
                        (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' || ch == '-';
      if (!kept) ch = '_';
    }
    if (name.empty()) name = "run" + std::to_string(run.index);
    wanted_folded.insert(folded(name));
    wanted.push_back(std::move(name));
  }
  // The first run of a name keeps it; later ones get the first free NAME_2, NAME_3, ... that
  // is no other run's name either.
  std::set<std::string> taken;
  std::vector<std::string> names;
  for (const auto& name : wanted) {
    std::string unique = name;
    for (int n = 2; taken.count(folded(unique)) > 0; ++n) {
      unique = name + "_" + std::to_string(n);
      if (wanted_folded.count(folded(unique)) > 0) unique = name;  // keep counting
    }
    taken.insert(folded(unique));
    names.push_back(std::move(unique));
  }
  return names;
}

std::vector<DiagramError> check_sweep(const SweepSpec& sweep, const SweepOptions& options) {
  // Loaded once; compiled here first, so that a broken base diagram is reported as itself.
  const DiagramSpec base = load_diagram_file(sweep.diagram);
  compile(base);
  // A run whose overrides leave the structure as it is needs only its blocks built (as the
  // sweep will run it); the others, and any with an error, are checked in full by check_run().
  const SweepModel model(sweep);
  std::optional<CompiledDiagram> structure;
  std::vector<DiagramError> errors;
  std::set<std::string> seen;
  for (const SweepRun* run : shard_runs(sweep, options)) {
    try {
      const DiagramSpec spec = model.spec_of(*run);
      if (!structure) structure = compile(spec);
      if (instantiate(*structure, spec)) continue;
    } catch (const std::exception&) {
    }
    for (const auto& [where, message] : check_run(base, sweep, *run))
      if (seen.insert(where.str() + "\n" + message).second)
        errors.emplace_back(where, "run " + run->name + ": " + message);
  }
  return errors;
}

SweepResult run_sweep_entry(const SweepSpec& sweep, const SweepRun& run,
                            const std::string& log_file) {
  return SweepModel(sweep).run(run, log_file);
}

namespace {

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char ch : bytes) hash = (hash ^ ch) * 0x100000001b3ull;
  return hash;
}

/// One CSV record of a text: its bytes [begin, end) with the line break, its first line (1-based)
/// and its fields (unquoted).
struct CsvRecord {
  std::size_t begin = 0, end = 0;
  int line = 1;
  std::vector<std::string> fields;
};

/// The whole records of `text` (quoted fields may hold line breaks). A last record without its
/// line break (cut short) is left out; `whole` is where the last whole record ends.
std::vector<CsvRecord> csv_records(const std::string& text, std::size_t& whole) {
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  bool quoted = false;
  int line = 1;
  whole = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      record.fields.push_back(std::move(field));
      field.clear();
    } else if (ch == '\n') {
      record.fields.push_back(std::move(field));
      field.clear();
      record.end = i + 1;
      records.push_back(std::move(record));
      record = CsvRecord{};
      record.begin = i + 1;
      record.line = ++line;
      whole = i + 1;
    } else {
      field += ch;
    }
  }
  return records;
}

/// The columns of a sweep's CSV: its overrides (from the sweep file) and metrics (from the base
/// diagram), the same for every shard.
struct Columns {
  std::vector<std::string> overrides;
  std::vector<std::string> metrics;
};

std::string header_text(const SweepSpec& sweep, const Columns& columns) {
  std::string csv = "run,name";
  for (const auto& label : sweep.label_columns) csv += "," + label;
  csv += ",seed,status,error,simulated_time";
  for (const auto& name : columns.overrides) csv += "," + csv_field(name);
  for (const auto& name : columns.metrics) csv += "," + csv_field(name);
  return csv + "\n";
}

std::string row_text(const SweepSpec& sweep, const Columns& columns, const SweepRun& run,
                     const SweepResult& result) {
  std::string csv = std::to_string(run.index) + "," + csv_field(run.name);
  for (const auto& label : sweep.label_columns) {
    const auto it = run.labels.find(label);
    csv += "," + csv_field(it == run.labels.end() ? "" : it->second);
  }
  csv += "," + std::to_string(run.seed) + "," +
         (result.ok            ? "ok"
          : result.interrupted ? "interrupted"
                               : "failed") +
         "," + csv_field(result.error) + "," +
         (result.ok ? number_text(result.simulated_time) : "");
  for (const auto& name : columns.overrides) {
    const auto it = std::find_if(run.overrides.begin(), run.overrides.end(),
                                 [&](const auto& o) { return o.first == name; });
    csv += "," + csv_field(it == run.overrides.end() ? "" : it->second);
  }
  std::vector<double> values;
  for (const auto& entry : result.metrics)
    values.insert(values.end(), entry.values.begin(), entry.values.end());
  for (std::size_t m = 0; m < columns.metrics.size(); ++m)
    csv += "," + (result.ok && m < values.size() ? number_text(values[m]) : std::string());
  return csv + "\n";
}

// --- isolated runs: a child process per run, its result back through a pipe ---

void put_text(std::string& out, const std::string& text) {
  out += std::to_string(text.size()) + ":" + text;
}

bool get_text(const std::string& in, std::size_t& at, std::string& text) {
  const auto colon = in.find(':', at);
  if (colon == std::string::npos) return false;
  std::size_t size = 0;
  const auto [end, error] = std::from_chars(in.data() + at, in.data() + colon, size);
  if (error != std::errc() || end != in.data() + colon || colon + 1 + size > in.size())
    return false;
  text = in.substr(colon + 1, size);
  at = colon + 1 + size;
  return true;
}

bool get_number(const std::string& in, std::size_t& at, double& value) {
  std::string text;
  if (!get_text(in, at, text)) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

std::string serialized(const SweepResult& result) {
  std::string out;
  put_text(out, result.ok ? "ok" : result.interrupted ? "interrupted" : "failed");
  put_text(out, result.error);
  put_text(out, number_text(result.simulated_time));
  put_text(out, std::to_string(result.metrics.size()));
  for (const auto& entry : result.metrics) {
    put_text(out, entry.name);
    put_text(out, std::to_string(entry.values.size()));
    for (double value : entry.values) put_text(out, number_text(value));
  }
  return out;
}

bool deserialize(const std::string& in, SweepResult& result) {
  std::size_t at = 0;
  std::string status;
  double count = 0;
  if (!get_text(in, at, status) || !get_text(in, at, result.error) ||
      !get_number(in, at, result.simulated_time) || !get_number(in, at, count))
    return false;
  result.ok = status == "ok";
  result.interrupted = status == "interrupted";
  for (int i = 0; i < static_cast<int>(count); ++i) {
    ReportEntry entry;
    double values = 0;
    if (!get_text(in, at, entry.name) || !get_number(in, at, values)) return false;
    entry.values.resize(static_cast<std::size_t>(values));
    for (double& value : entry.values)
      if (!get_number(in, at, value)) return false;
    result.metrics.push_back(std::move(entry));
  }
  return at == in.size();
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
}

/// `model`'s run in a child process. A signal that interrupts the sweep is passed on to it.
SweepResult run_isolated(const SweepModel& model, const SweepRun& run, const std::string& log) {
  SweepResult result;
  const auto start = std::chrono::steady_clock::now();
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot start the run's process: ") + std::strerror(errno);
    return result;
  }
  const pid_t child = ::fork();
  if (child < 0) {
    result.error = std::string("cannot start the run's process: ") + std::strerror(errno);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return result;
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    const std::string bytes = serialized(model.run(run, log));
    const char* data = bytes.data();
    std::size_t size = bytes.size();
    while (size > 0) {
      const ssize_t written = ::write(pipe_fds[1], data, size);
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) ::_exit(3);
      data += written;
      size -= static_cast<std::size_t>(written);
    }
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string bytes;
  bool passed_on = false;
  for (;;) {
    if (!passed_on && interruption_signal() != 0) {
      ::kill(child, interruption_signal());
      passed_on = true;
    }
    pollfd wait_for{pipe_fds[0], POLLIN, 0};
    if (::poll(&wait_for, 1, 100) <= 0) continue;
    char buffer[65536];
    const ssize_t got = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && deserialize(bytes, result)) {
    result.wall_time = wall;
    return result;
  }
  result = SweepResult{};
  result.wall_time = wall;
  if (WIFSIGNALED(status) && passed_on && WTERMSIG(status) == interruption_signal()) {
    result.interrupted = true;
    result.error = "interrupted by " + signal_name(WTERMSIG(status));
  } else if (WIFSIGNALED(status)) {
    result.error = "the run's process was killed by " + signal_name(WTERMSIG(status));
  } else {
    result.error = "the run's process exited with code " + std::to_string(WEXITSTATUS(status)) +
                   " without its result";
  }
  return result;
}

}  // namespace

std::string sweep_shard_line(const SweepSpec& sweep, int shard, int shards) {
  std::ifstream in(sweep.file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(text.str())));
  return "# tandem sweep " + std::string(hash) + " runs=" + std::to_string(sweep.runs.size()) +
         " shard=" + std::to_string(shard) + "/" + std::to_string(shards);
}

int run_sweep(const SweepSpec& sweep, const SweepOptions& options, const std::string& out,
              SweepOutcome* outcome_out) {
  // Compile once here first: it reports a broken base diagram before any thread starts, and
  // loads the diagram's plugins into the registry while nothing else reads it.
  // The metric columns come from the base diagram's report, so that every shard writes the
  // same header even when all of its runs fail.
  Columns columns;
  {
    DiagramSpec base = load_diagram_file(sweep.diagram);
    apply_sweep_settings(base, sweep);
    SimulatorOptions quiet;
    quiet.write_log = false;
    Simulator probe(compile(base), quiet);
    probe.initialize();
    columns.metrics = metric_columns(probe.report());
  }
  for (const auto& run : sweep.runs)
    for (const auto& [name, value] : run.overrides)
      if (std::find(columns.overrides.begin(), columns.overrides.end(), name) ==
          columns.overrides.end())
        columns.overrides.push_back(name);
  const std::vector<const SweepRun*> mine = shard_runs(sweep, options);
  // Each run's log has a file of its own, named the same whatever the jobs or shard.
  std::vector<std::string> logs(sweep.runs.size());
  if (options.log_format != "csv" && options.log_format != "mat")
    throw DiagramError({"--log-format " + options.log_format, 0, 0},
                       "the log format is csv or mat");
  if (!options.log_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.log_dir, error);
    if (error)
      throw RuntimeFailure("cannot create the log directory '" + options.log_dir +
                           "': " + error.message());
    const std::vector<std::string> names = sweep_log_names(sweep);
    for (std::size_t i = 0; i < sweep.runs.size(); ++i)
      logs[i] =
          (std::filesystem::path(options.log_dir) / (names[i] + "." + options.log_format)).string();
  }

  // A shard's CSV starts with the line that tells --merge which sweep and shard it is.
  const std::string header =
      (options.shards > 1 ? sweep_shard_line(sweep, options.shard, options.shards) + "\n" : "") +
      header_text(sweep, columns);
  std::size_t whole = 0;
  const std::size_t fields = csv_records(header, whole).back().fields.size();
  const std::size_t status_field = 3 + sweep.label_columns.size();
  std::map<int, std::size_t> position;  // run index -> position in `mine`
  for (std::size_t i = 0; i < mine.size(); ++i) position[mine[i]->index] = i;

  SweepOutcome outcome;
  std::vector<std::optional<std::string>> rows(mine.size());  // finished rows (ok or failed)
  std::vector<bool> failed(mine.size(), false);
  DurableFile file(out,
                   options.resume ? DurableFile::Existing::keep : DurableFile::Existing::discard);
  std::string previous, previous_name = file.partial_path();
  bool from_partial = true;
  if (options.resume && !file.in_place()) {
    previous = file.contents();
    if (previous.empty() && std::filesystem::is_regular_file(out)) {
      std::ifstream in(out, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      previous = text.str();
      previous_name = out;
      from_partial = false;
    }
    if (!previous.empty() && previous.size() < header.size() &&
        header.compare(0, previous.size(), previous) == 0)
      previous.clear();  // killed while writing the header: nothing kept
    if (!previous.empty()) {
      if (previous.compare(0, header.size(), header) != 0) {
        file.keep_partial();
        throw DiagramError({previous_name, 1, 1},
                           "--resume: these rows are not of this sweep (their header differs "
                           "from this sweep's); remove the file or give another --out");
      }
      const std::vector<CsvRecord> records = csv_records(previous, whole);
      for (const auto& record : records) {
        if (record.begin < header.size()) continue;
        if (record.fields.size() != fields) {
          file.keep_partial();
          throw DiagramError({previous_name, record.line, 1},
                             "--resume: a row with " + std::to_string(record.fields.size()) +
                                 " fields, the header has " + std::to_string(fields));
        }
        long index = -1;
        std::from_chars(record.fields[0].data(), record.fields[0].data() + record.fields[0].size(),
                        index);
        const auto it = position.find(static_cast<int>(index));
        if (it == position.end() || mine[it->second]->name != record.fields[1]) {
          file.keep_partial();
          throw DiagramError({previous_name, record.line, 1},
                             "--resume: run " + record.fields[0] + " '" + record.fields[1] +
                                 "' is not a run of this sweep or shard");
        }
        const std::string& status = record.fields[status_field];
        if ((status != "ok" && status != "failed") || rows[it->second]) continue;
        rows[it->second] = previous.substr(record.begin, record.end - record.begin);
        failed[it->second] = status == "failed";
        ++outcome.kept;
      }
    }
  }
  if (previous.empty() || !from_partial) {
    file.truncate(0);
    file.write(header.data(), header.size());
    if (!from_partial)
      for (const auto& row : rows)
        if (row) file.write(row->data(), row->size());
  } else {
    file.truncate(whole);  // a row cut short by a crash goes
  }
  file.sync();

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (!rows[i]) todo.push_back(i);
  // Loaded once, compiled once per structure and shared by the threads (a forked child of
  // --isolate compiles in its own process: what it compiles dies with it).
  const SweepModel model(sweep);
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  std::exception_ptr write_failure;
  std::atomic<bool> stop{false};
  int done = 0;
  auto worker = [&] {
    for (std::size_t t = next++; t < todo.size(); t = next++) {
      if (stop || interruption_signal() != 0) break;
      const std::size_t i = todo[t];
      const std::string& log = logs[static_cast<std::size_t>(mine[i] - sweep.runs.data())];
      const SweepResult result =
          options.isolate ? run_isolated(model, *mine[i], log) : model.run(*mine[i], log);
      std::string row = row_text(sweep, columns, *mine[i], result);
      const std::lock_guard<std::mutex> lock(report_mutex);
      ++outcome.ran;
      if (!file.in_place() && !stop) {
        // Whole and synced: a crash from now on keeps this row.
        try {
          file.write(row.data(), row.size());
          file.sync();
        } catch (...) {
          write_failure = std::current_exception();
          stop = true;
        }
      }
      if (result.interrupted) {
        ++outcome.interrupted;
      } else {
        rows[i] = std::move(row);
        failed[i] = !result.ok;
      }
      ++done;
      if (options.on_done) options.on_done(*mine[i], result, done, static_cast<int>(todo.size()));
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  if (write_failure) {
    file.keep_partial();
    std::rethrow_exception(write_failure);
  }

  for (std::size_t i = 0; i < mine.size(); ++i) {
    outcome.complete += rows[i] ? 1 : 0;
    outcome.failed += rows[i] && failed[i] ? 1 : 0;
  }
  outcome.signal = interruption_signal();
  if (outcome.complete < static_cast<int>(mine.size())) {
    // Interrupted: the finished rows stay in OUT.partial for --resume.
    outcome.interrupted = static_cast<int>(mine.size()) - outcome.complete;
    file.keep_partial();
  } else {
    std::string content = file.in_place() ? "" : header;
    for (const auto& row : rows) content += *row;
    file.commit_replacing(content);
  }
  if (outcome_out != nullptr) *outcome_out = outcome;
  return outcome.failed;
}

void merge_sweep_csv(const std::vector<std::string>& inputs, const std::string& out) {
  std::vector<DiagramError> errors;
  std::string identity, header, first_input;
  int total = -1, shards = 0;
  std::map<long, std::pair<std::string, std::string>> rows;  // run -> row, "FILE:LINE"
  std::size_t fields = 0;
  for (const auto& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    if (!in) {
      errors.emplace_back(SourceLocation{input, 0, 0}, "cannot open the shard CSV");
      continue;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::size_t whole = 0;
    const std::vector<CsvRecord> records = csv_records(text, whole);
    if (whole < text.size()) {
      int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + whole, '\n'));
      errors.emplace_back(SourceLocation{input, line, 1}, "a row cut short (no end of line)");
    }
    char hash[17] = {};
    int runs = 0, k = 0, n = 0;
    const std::string first = records.empty() ? "" : records[0].fields[0];
    if (records.size() < 2 ||
        std::sscanf(first.c_str(), "# tandem sweep %16s runs=%d shard=%d/%d", hash, &runs, &k,
                    &n) != 4 ||
        n < 1 || k < 1 || k > n || runs < 0) {
      errors.emplace_back(SourceLocation{input, 1, 1},
                          "not a shard of a sweep: its first line is not '# tandem sweep "
                          "FINGERPRINT runs=N shard=K/M' (as tandem sweep --shard K/M writes)");
      continue;
    }
    const std::string its_identity =
        std::string(hash) + " runs=" + std::to_string(runs) + " of " + std::to_string(n);
    const std::string its_header = text.substr(records[1].begin, records[1].end - records[1].begin);
    if (identity.empty()) {
      identity = its_identity;
      header = its_header;
      first_input = input;
      total = runs;
      shards = n;
      fields = records[1].fields.size();
    } else if (its_identity != identity) {
      errors.emplace_back(SourceLocation{input, 1, 1},
                          "a shard of another sweep than '" + first_input + "' (sweep " +
                              its_identity + ", not " + identity + ")");
      continue;
    } else if (its_header != header) {
      errors.emplace_back(SourceLocation{input, 2, 1},
                          "other columns than '" + first_input + "' (another sweep)");
      continue;
    }
    // run,name,LABELS...,seed,status,...
    const auto& names = records[1].fields;
    const std::size_t status_field =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), "seed") - names.begin()) + 1;
    if (status_field >= fields) {
      errors.emplace_back(SourceLocation{input, 2, 1}, "not the header of a sweep CSV");
      continue;
    }
    for (std::size_t r = 2; r < records.size(); ++r) {
      const CsvRecord& record = records[r];
      const SourceLocation where{input, record.line, 1};
      if (record.fields.size() < fields) {
        errors.emplace_back(where, "a row cut short (" + std::to_string(record.fields.size()) +
                                       " fields, the header has " + std::to_string(fields) + ")");
        continue;
      }
      if (record.fields.size() > fields) {
        errors.emplace_back(where, "a row with " + std::to_string(record.fields.size()) +
                                       " fields, the header has " + std::to_string(fields));
        continue;
      }
      long run = -1;
      const std::string& number = record.fields[0];
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), run);
      if (error != std::errc() || end != number.data() + number.size() || run < 0 || run >= total) {
        errors.emplace_back(where, "not a row of this sweep (run '" + number + "')");
        continue;
      }
      if (run % n != k - 1) {
        errors.emplace_back(where, "run " + number + " is not of shard " + std::to_string(k) + "/" +
                                       std::to_string(n));
        continue;
      }
      if (record.fields[status_field] != "ok" && record.fields[status_field] != "failed") {
        errors.emplace_back(where, "run " + number + " did not finish (status '" +
                                       record.fields[status_field] +
                                       "'); run its shard again with --resume");
        continue;
      }
      const std::string place = input + ":" + std::to_string(record.line);
      const auto [it, fresh] = rows.emplace(
          run, std::make_pair(text.substr(record.begin, record.end - record.begin), place));
      if (!fresh)
        errors.emplace_back(
            where, "run " + number + " appears twice (first at " + it->second.second + ")");
    }
  }
  for (long run = 0; run < total; ++run)
    if (rows.count(run) == 0)
      errors.emplace_back(SourceLocation{"tandem sweep --merge", 0, 0},
                          "run " + std::to_string(run) + " is missing (shard " +
                              std::to_string(run % shards + 1) + "/" + std::to_string(shards) +
                              ")");
  if (!errors.empty()) throw DiagramError(std::move(errors));
  std::string content = header;
  for (const auto& [run, row] : rows) content += row.first;
  write_file_durably(out, content);
}

}  // namespace tandem
