#pragma once
/// A diagram written in code instead of a YAML file. The builder assembles the same value tree a
/// diagram file is read into and hands it to the same reader (read_diagram()), so a built
/// diagram goes through the same checks, gives the same messages and, compiled, runs the same
/// as the file that says the same. Where there is no file, a message's location names the
/// builder call: `builder 'msd', block 'spring': error: ...`.
///
///   DiagramBuilder b("msd");
///   b.rate(1000).duration(10).parameter("k", 50);
///   b.block("spring", "gain", {{"k", "$k"}});
///   b.wire("x.y", "spring.u");
///   b.log({"x.y"}, "msd.csv");
///   b.metric("peak", "x.y", "max");
///   b.solver("ode4");
///   CompiledDiagram diagram = compile(b.build());

#include <string>
#include <utility>
#include <vector>

#include "tandem/embed/diagram_spec.hpp"
#include "tandem/value.hpp"

namespace tandem {

/// Named values given to a builder call (a block's parameters, a metric's or solver's options),
/// in the order written: `{{"k", 50}, {"x0", {0.0, 1.0}}, {"tau", "1/$rate"}}`.
using Settings = std::vector<std::pair<std::string, Value>>;

/// Builds a DiagramSpec section by section (see the file comment). Every call returns the
/// builder, so calls chain; nothing is checked until build(), which reports every mistake at
/// once, each at the call that made it. A name given twice (a block, a parameter, a metric, a
/// key of one call's settings) is a mistake, as a key written twice in a file is; rate(),
/// duration() and solver() are settings, and a later call replaces an earlier one.
class DiagramBuilder {
 public:
  /// A diagram called `name` (the diagram's `name:`, which names its default log `NAME.csv`).
  explicit DiagramBuilder(std::string name);

  /// Base rate, Hz (default 1000).
  DiagramBuilder& rate(double hertz);
  /// Simulated time, s (default 10).
  DiagramBuilder& duration(double seconds);
  /// A diagram parameter, referred to as `$name` in values; a number, a list, a string or a
  /// formula such as "2*pi".
  DiagramBuilder& parameter(const std::string& name, Value value);
  /// A block of registered type `type` with its parameters.
  DiagramBuilder& block(const std::string& name, const std::string& type, Settings parameters = {});
  /// A subsystem: the diagram file `file` (relative to the working directory) included as block
  /// `name`; `parameters` set its diagram parameters.
  DiagramBuilder& subsystem(const std::string& name, const std::string& file,
                            Settings parameters = {});
  /// A wire from output `from` ("block.port") to input `to` ("block.port").
  DiagramBuilder& wire(const std::string& from, const std::string& to);
  /// Logs `signals` ("block.port"); `file` names the log (default `NAME.csv`; `.mat` for MAT).
  /// A later call replaces the list (and the file, if it gives one).
  DiagramBuilder& log(const std::vector<std::string>& signals, const std::string& file = "");
  /// A metric NAME of signal `of` ("block.port" or "block.port[i]") of kind `kind` (mean, rms,
  /// max, ...), with the kind's options (from, to, target, band, level).
  DiagramBuilder& metric(const std::string& name, const std::string& of, const std::string& kind,
                         Settings options = {});
  /// The solver: `method` (ode1..ode5, arkode-erk, arkode-esdirk, cvode-bdf) and its settings
  /// (rtol, atol, order, substeps, max_steps).
  DiagramBuilder& solver(const std::string& method, Settings options = {});
  /// A plugin (shared library of block types) to load, relative to the working directory.
  DiagramBuilder& plugin(const std::string& path);
  /// For a diagram used as a subsystem: an exposed input feeding `targets` ("block.port").
  DiagramBuilder& input(const std::string& name, const std::vector<std::string>& targets);
  /// For a diagram used as a subsystem: an exposed output standing for `target`.
  DiagramBuilder& output(const std::string& name, const std::string& target);

  /// The diagram as a value tree, as a diagram file would be read.
  Value value() const;
  /// The diagram, checked as a file is: throws DiagramError with every mistake, each located
  /// at its builder call.
  DiagramSpec build() const;
  const std::string& name() const { return name_; }

 private:
  /// A source naming one call, for locations.
  Value located(Value value, const std::string& call) const;
  /// A section's list or map, placed at the section (its elements keep their own places).
  Value section(Value value, const std::string& call) const;
  Value settings(const Settings& settings, const std::string& call);
  /// Sets a top-level setting (rate, duration, solver), replacing an earlier call's.
  void replace(const std::string& key, Value value);
  void add(Value::Map& section, const std::string& key, Value value, const std::string& call);

  std::string name_;
  Value::Map top_;  ///< name, rate, duration, solver, log: set once each
  Value::Map parameters_, blocks_, metrics_, inputs_, outputs_;
  Value::List wires_, plugins_, log_signals_;
  std::string log_file_;
  bool logs_ = false;
  std::vector<DiagramError> errors_;  ///< mistakes only the builder sees (a key given twice)
};

}  // namespace tandem
