#pragma once
/// A diagram as loaded (from YAML or built in code), before anything is built: plain data with
/// source locations.

#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tandem/error.hpp"
#include "tandem/value.hpp"

namespace tandem {

struct DiagramSpec;

/// One entry of `blocks:`. `parameters` is the block's map as written, `type:` included
/// (`$name` references not yet resolved). A block of type `subsystem` holds the diagram its
/// `file:` names, loaded (one element; a vector because the type is recursive).
struct BlockSpec {
  std::string name;
  std::string type;
  Value parameters;
  SourceLocation location;       ///< the block's name
  SourceLocation type_location;  ///< its `type:` value
  std::vector<DiagramSpec> subsystem;
  /// Parameters set by `--set`, and the override that set each (for messages).
  std::map<std::string, SourceLocation> overridden;
};

/// One entry of `plugins:`: a shared library of blocks, as written (relative to the diagram).
struct PluginSpec {
  std::string path;
  SourceLocation location;
  std::string folder;  ///< where a relative path is taken from ("" for the working directory)
};

/// A port a subsystem exposes (`inputs:` or `outputs:`): its name and the inner block ports it
/// stands for (an input may feed several; an output is one).
struct ExposedPortSpec {
  std::string name;
  std::vector<std::pair<std::string, std::string>> targets;  ///< (block, port)
  SourceLocation location;
};

/// One wire `"from.port -> to.port"`.
struct WireSpec {
  std::string from_block, from_port, to_block, to_port;
  SourceLocation location;
  /// Where each end's port was named: the wire itself, or, for a wire of a flattened diagram
  /// that goes through a subsystem, the subsystem's `outputs:`/`inputs:` entry.
  SourceLocation from_location, to_location;
  /// For a wire of a flattened diagram: its ends as the wire names them, with the full name of
  /// its level (`motor.load` for the inner `motor.inputs_mux.u2`), so that messages name the
  /// ports the user wrote; "" where that is from_block.from_port (to_block.to_port) itself.
  std::string written_from{}, written_to{};
  /// For a wire of a flattened diagram inside a subsystem: the subsystems it sits in, as
  /// build errors give them ("in subsystem 'motor' included at outer.yaml:5:3"); "" at the top.
  std::string trail{};
};

/// The `solver:` section.
struct SolverSpec {
  std::string method = "cvode-bdf";  ///< "cvode-bdf" or "arkode-erk"
  double rtol = 1.0e-6;              ///< cvode-bdf
  double atol = 1.0e-8;              ///< cvode-bdf
  int order = 4;                     ///< arkode-erk: 2, 3, 4, 5, 6 or 8
  int substeps = 1;                  ///< arkode-erk: fixed steps per base step
  int max_steps = 100000;            ///< cvode-bdf: internal steps per base step
  /// Zero crossings (events) are located inside the step; false: handled at the step's end,
  /// for comparing runs with and without location.
  bool locate_events = true;
  double event_tolerance = 1.0e-10;  ///< s: how closely an event's time is located
  int max_events_per_tick = 100;     ///< more events within one tick is chattering: an error
  SourceLocation location;
};

/// One logged signal `block.port`.
struct LogSignalSpec {
  std::string block, port;
  SourceLocation location;
};

/// The `log:` section.
struct LogSpec {
  std::string file;
  std::vector<LogSignalSpec> signals;
  SourceLocation location;
};

/// One entry `NAME: {of: block.port[i], kind: KIND, ...}` of `metrics:`: a measure of one
/// element of a signal, computed during the run by a `metric` block and reported under NAME.
struct MetricSpec {
  std::string name;
  std::string block, port;  ///< the measured output (block may be inside subsystems: a.b)
  int element = 0;          ///< which element of it
  /// The metric block's other parameters as written (kind, from, to, target, band, level).
  Value options;
  SourceLocation location;     ///< the entry's name
  SourceLocation of_location;  ///< its `of:` value
};

/// A diagram parameter of `parameters:`.
struct DiagramParameter {
  std::string name;
  Value value;
  SourceLocation location;
  /// The `--set` (or sweep value) that gave the value, if one did ("" file otherwise): a
  /// message about a block value that uses the parameter names it, since that is where the
  /// value was written.
  SourceLocation set_by{};
};

/// A whole diagram file.
struct DiagramSpec {
  std::string file;
  std::string name;
  double rate = 1000.0;    ///< base rate, Hz
  double duration = 10.0;  ///< simulated time, s
  SourceLocation duration_location;
  SolverSpec solver;
  std::vector<DiagramParameter> parameters;
  std::vector<BlockSpec> blocks;
  /// Block name -> index into `blocks`, filled by the loader (lookups fall back to a scan when
  /// it does not match `blocks`, for specs built by hand).
  std::unordered_map<std::string, std::size_t> block_index;
  std::vector<WireSpec> wires;
  LogSpec log;
  std::vector<MetricSpec> metrics;
  std::vector<PluginSpec> plugins;
  std::vector<ExposedPortSpec> inputs;   ///< for a diagram used as a subsystem
  std::vector<ExposedPortSpec> outputs;  ///< for a diagram used as a subsystem
};

}  // namespace tandem
