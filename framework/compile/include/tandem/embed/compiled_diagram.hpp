#pragma once
/// The result of compilation: built blocks in execution order, their resolved rates and widths,
/// and the layout of the contiguous signal and state buffers.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tandem/block.hpp"
#include "tandem/embed/diagram_spec.hpp"
#include "tandem/embed/name_index.hpp"
#include "tandem/parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem {

/// A block's rate after inheritance is resolved.
enum class Rate { kContinuous, kDiscrete, kConstant };

/// One built block and where its values live.
struct CompiledBlock {
  std::string name;
  std::string type;
  /// Where the block was written (its parameters keep it, compactly).
  SourceLocation location() const { return parameters.block_location(); }
  /// The block as the compiler built it (its prototype: runs that share the diagram build
  /// their own from `entry` and `parameters`, see instantiate_blocks()).
  std::unique_ptr<Block> block;
  /// The registered type it was built by, and the checked parameters it was built from.
  const BlockRegistry::Entry* entry = nullptr;
  Parameters parameters;
  // Spans of CompiledDiagram::port_table (one array for every block's lists), read like
  // vectors.
  std::span<const int> input_offsets;  ///< offset of each input's driver slice in the signal buffer
  std::span<const int> input_widths;
  std::span<const int> output_offsets;  ///< offset of each output in the signal buffer
  std::span<const int> output_widths;
  int state_offset = 0;     ///< into the continuous state vector
  int discrete_offset = 0;  ///< into the discrete state vector
  Rate rate = Rate::kContinuous;
  std::int64_t period_ticks = 1;  ///< kDiscrete: runs when tick % period_ticks == 0
  /// Where `period:` was given (line 0 if it was not).
  SourceLocation period_location() const {
    return parameters.has("period") ? parameters.location("period") : SourceLocation{};
  }
  /// (parameter, value as written) for the parameters given as a formula or with a `$name`
  /// (`parameters` holds them resolved): for the lists of evaluated parameters.
  std::vector<std::pair<std::string, std::string>> formulas;
};

/// One parameter as a diagram was compiled with it (evaluated_parameters.hpp lists them).
struct EvaluatedParameter {
  /// `stiffness` (a diagram parameter), `motor.j` (one of subsystem instance `motor`), or
  /// `plant.k` (parameter `k` of block `plant`).
  std::string name;
  bool of_block = false;          ///< a block's parameter, else a diagram parameter
  Value value;                    ///< its value, every formula in it evaluated
  std::string formula;            ///< as written, if it was a formula or named a diagram parameter
  bool declared_default = false;  ///< a block parameter not given: its type's default
  /// CompiledDiagram::diagram_parameters only: the value as written, and `value` resolved but
  /// not yet evaluated (evaluated_parameters() does both when it lists them).
  Value written;
};

/// A signal named in the diagram's `log:` section (or found by find_signal()), resolved to its
/// slice of the signal buffer.
struct LoggedSignal {
  std::string name;  ///< block.port, or block.port[i] for one element
  int offset = 0;
  int width = 1;
  /// Its unit as the block declares it (PortDeclaration::unit_text: one, or one per element
  /// separated by ", "), the element's for one element; "" where unknown.
  std::string unit{};  // {}: aggregate initialisations without it stay warning-free
};

/// A wire of the flattened diagram, resolved to ports: output `from_port` of block
/// `from_block` drives input `to_port` of block `to_block` (indices into CompiledDiagram::blocks
/// and into their blocks' outputs() and inputs()).
struct CompiledWire {
  int from_block = -1, from_port = -1, to_block = -1, to_port = -1;
};

/// A diagram ready to run. Constant once compiled: runs share it (std::shared_ptr<const
/// CompiledDiagram>) and keep their own state (Simulator).
struct CompiledDiagram {
  /// The diagram's settings, parameters, metrics and log as loaded, and its subsystems (for
  /// signal paths through them); not its other blocks or wires, nor any node of the YAML
  /// document, which is freed when the DiagramSpec it was compiled from is.
  DiagramSpec spec;
  std::vector<CompiledBlock> blocks;  ///< in the order of the diagram file
  std::vector<int> order;             ///< execution order (indices into blocks)
  /// The widths and offsets of every block's ports, which CompiledBlock::input_widths ...
  /// are spans of (filled by the compiler; a CompiledDiagram is moved, never copied).
  std::vector<int> port_table;
  int signal_size = 0;
  int state_size = 0;
  int discrete_state_size = 0;
  double step = 1.0e-3;  ///< base step, s
  std::vector<LoggedSignal> logged;
  /// The wires of the flattened diagram, in the order of the files: subsystems replaced by
  /// their blocks (full names such as `role.sharing`), their exposed ports by the inner ports.
  std::vector<CompiledWire> wires;
  /// Remarks that do not stop the run (diagram parameters nothing uses).
  std::vector<DiagramWarning> warnings;
  /// The diagram parameters of the diagram and of each subsystem instance, evaluated (the
  /// blocks' are listed from their parameters: evaluated_parameters.hpp).
  std::vector<EvaluatedParameter> diagram_parameters;

  /// "block.port" of each output slice, for messages (outputs in signal-buffer order).
  std::string signal_name(int offset) const;

  /// Index of block `name`, or -1.
  int find_block(const std::string& name) const;
  /// Block name -> index into `blocks` (filled by the compiler; find_block uses it).
  NameIndex block_index;
};

/// The blocks of one run, in the order of CompiledDiagram::blocks.
using BlockInstances = std::vector<std::unique_ptr<Block>>;

/// What one run of a shared compiled diagram has of its own: blocks built from its parameters
/// (with the run's overrides) and its settings (the outline of its spec: name, duration,
/// solver, log and the diagram parameters as the run sets them).
struct RunInstance {
  BlockInstances blocks;
  DiagramSpec settings;
};

}  // namespace tandem
