#pragma once
/// The compiler's passes (internal to the framework). compile() in compiler.cpp runs them in
/// this order, each reading what the earlier ones produced:
///
///   flatten_subsystems      DiagramSpec          -> FlatDiagram (blocks with full names, wires)
///   add_metric_blocks       DiagramSpec's metrics: -> a metric block and wire per entry
///   build_blocks            FlatDiagram          -> CompiledDiagram::blocks (built, checked)
///   resolve_wires           wires, blocks        -> Connections (the driver of every input)
///   infer_widths            Connections          -> each block's port widths
///   resolve_sample_times    Connections          -> each block's rate and period in ticks
///   sort_blocks             Connections          -> CompiledDiagram::order (no algebraic loop)
///   lay_out_signals         Connections          -> offsets into the signal and state buffers
///   resolve_logged_signals  DiagramSpec's log:   -> CompiledDiagram::logged
///   outline_spec            DiagramSpec          -> CompiledDiagram::spec (no blocks' values)
///
/// The first four collect the independent errors they find in a Diagnostics; compile() stops
/// after a pass that found any. The later ones throw DiagramError at the first.

#include <deque>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "parameter_references.hpp"
#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/diagram_spec.hpp"
#include "tandem/registry.hpp"

namespace tandem::passes {

/// The errors the passes found so far, and the blocks they make unusable: the passes go on
/// past an error where the rest of the diagram can still be checked, but report nothing that
/// follows from an earlier error (a wire to a block that could not be built, say).
struct Diagnostics {
  std::vector<DiagramError> errors;
  std::set<std::string> broken_blocks;  ///< full names of blocks that could not be built
  /// A wire named a sink block or subsystem input that does not exist: which input it was
  /// meant for is a guess, so no input is reported undriven.
  bool wiring_incomplete = false;
  /// Blocks a bad wire was meant to drive: their undriven inputs follow from that error.
  std::set<std::string> miswired_blocks;

  void add(const DiagramError& error) { errors.push_back(error); }
  /// Throws all errors found so far, sorted by location, as one DiagramError.
  void throw_if_any() const {
    if (!errors.empty()) throw DiagramError(errors);
  }
};

/// A port of a built block: (block index, port index).
struct PortRef {
  int block = -1;
  int port = -1;
};

/// A block of the flattened diagram: its spec (in the DiagramSpec, or in FlatDiagram::added),
/// its full name (`role.sharing`), the parameters its `$name` references resolve against, and
/// the subsystems it sits in (for messages).
struct FlatBlock {
  const BlockSpec* spec = nullptr;
  std::string name;
  ParameterScope* scope = nullptr;
  std::string trail;
};

/// An input a subsystem instance exposes, as its user names it (`motor.load`), for messages
/// about the inner input it feeds: the instance, where it is written and the subsystems that
/// instance sits in (a FlatBlock's trail).
struct ExposedInput {
  std::string name;
  std::string instance;
  SourceLocation location;
  std::string trail;
};

/// A diagram with its subsystems replaced by their blocks and their exposed ports by the inner
/// ports. `scopes` holds the diagram's parameters (first) and those of each subsystem
/// instance, which blocks point into; `added` the specs of blocks the compiler adds (metrics).
/// `exposed_inputs` maps an inner input (`motor.inputs_mux.u2`) to the outermost exposed input
/// that feeds it.
struct FlatDiagram {
  std::vector<FlatBlock> blocks;
  std::vector<WireSpec> wires;
  std::deque<ParameterScope> scopes;
  std::deque<BlockSpec> added;
  std::unordered_map<std::string, ExposedInput> exposed_inputs;
};

/// For each input port of each block: the output that drives it and the index of the wire
/// (into FlatDiagram::wires) that connects them.
struct Connections {
  std::vector<std::vector<PortRef>> driver;
  std::vector<std::vector<int>> wire;
};

/// Flattens `spec`: subsystems are replaced by their contents (names prefixed by the
/// subsystem's), their parameters evaluated in the including scope, wires through their
/// exposed ports connected to the inner ports.
FlatDiagram flatten_subsystems(const DiagramSpec& spec, Diagnostics& diagnostics);

/// Adds a `metric` block (blocks/metrics) for each entry of `spec`'s `metrics:` section, named
/// `metrics.NAME`, wired from the measured output and reporting under NAME.
void add_metric_blocks(const DiagramSpec& spec, FlatDiagram& flat, Diagnostics& diagnostics);

/// Builds every block of `flat` with the factories of `registry`, after resolving its `$name`
/// references and checking its parameters against its type's declaration. Appends to
/// `out.blocks` in diagram order; a block that cannot be built is an error in `diagnostics`
/// and one of its broken blocks. Marks the diagram parameters used.
void build_blocks(FlatDiagram& flat, const BlockRegistry& registry, CompiledDiagram& out,
                  Diagnostics& diagnostics);

/// One block built by `entry` from checked `parameters` (the common `period:` applied), its
/// constructor's failures as DiagramErrors at `location`.
std::unique_ptr<Block> build_instance(const BlockRegistry::Entry& entry,
                                      const Parameters& parameters, const std::string& name,
                                      const std::string& type, const SourceLocation& location);

/// A warning for each diagram parameter that no value refers to.
std::vector<DiagramWarning> unused_parameters(const FlatDiagram& flat);

/// Fills CompiledDiagram::diagram_parameters: each scope's diagram parameters, evaluated, named
/// by their subsystem instance. After unused_parameters() (resolving marks them used).
/// `spec` gives the values as written at each subsystem instance.
void evaluate_diagram_parameters(const DiagramSpec& spec, FlatDiagram& flat, CompiledDiagram& out);

/// Connects each wire of `flat` to the ports it names; every input must be driven exactly
/// once. Wires touching a broken block are left out without a word; every other bad wire is an
/// error. An input inside a subsystem is named as the wires name it: an exposed input by its
/// instance's name for it (`motor.load`), located at the instance.
Connections resolve_wires(const FlatDiagram& flat, const CompiledDiagram& diagram,
                          Diagnostics& diagnostics);

/// Gives every port a width: declared widths flow along wires and through the blocks'
/// infer_widths() until nothing changes. Sets CompiledBlock::input_widths/output_widths.
/// Every mismatch is reported, each wire once.
void infer_widths(const Connections& connections, const FlatDiagram& flat, CompiledDiagram& diagram,
                  Diagnostics& diagnostics);

/// Gives every block a rate: its declared sample time, or the combined rate of its drivers
/// for inherited ones. Sets CompiledBlock::rate and period_ticks.
void resolve_sample_times(const Connections& connections, CompiledDiagram& diagram);

/// The execution order: each block after the blocks whose outputs it reads directly (its
/// feed-through inputs); names the loop when there is none.
std::vector<int> sort_blocks(const Connections& connections, const CompiledDiagram& diagram);

/// Places every output in the signal buffer and every state in the state vectors; points each
/// input at its driver's slice.
void lay_out_signals(const Connections& connections, CompiledDiagram& diagram);

/// Fills CompiledDiagram::port_table: each block's widths (`input_widths[b]`, `output_widths[b]`)
/// and room for its offsets (zero until lay_out_signals()), each list a span of the table.
void place_ports(CompiledDiagram& diagram, const std::vector<std::vector<int>>& input_widths,
                 const std::vector<std::vector<int>>& output_widths);
/// The writable slots of `span`, a span of `diagram`'s port table.
int* port_slots(CompiledDiagram& diagram, std::span<const int> span);

/// Resolves the `log:` signals of `spec` (which may name ports inside subsystems) to slices of
/// the signal buffer.
void resolve_logged_signals(const DiagramSpec& spec, CompiledDiagram& diagram);

/// What CompiledDiagram::spec keeps of `spec`: its settings, parameters (their values copied),
/// metrics, log, plugins and exposed ports, and of its blocks only the subsystems (each
/// outlined in turn), with no node of the YAML document.
DiagramSpec outline_spec(const DiagramSpec& spec);

// --- lookups shared by the passes ------------------------------------------------------------

/// A port of the flattened diagram, and where it was named (a wire, or the `inputs:` or
/// `outputs:` entry of the subsystem that exposes it).
struct Endpoint {
  std::string block, port;
  SourceLocation where;
};

/// The block `name` of one level of the diagram (not flattened); `prefix` is that level's.
const BlockSpec& local_block(const DiagramSpec& spec, const std::string& prefix,
                             const std::string& name, const SourceLocation& where);
/// The flat port an output `name.port` of one level stands for.
Endpoint resolve_output(const DiagramSpec& spec, const std::string& prefix, const std::string& name,
                        const std::string& port, const SourceLocation& where);
/// The flat ports an input `name.port` of one level feeds.
std::vector<Endpoint> resolve_inputs(const DiagramSpec& spec, const std::string& prefix,
                                     const std::string& name, const std::string& port,
                                     const SourceLocation& where);
/// The flat output a signal path `a.b.port` of `spec` names (in `log:` or `metrics:`): `a.b`
/// may go down through subsystems and end at a block inside one, or at a subsystem, whose
/// exposed output `port` is then meant.
Endpoint resolve_signal_path(const DiagramSpec& spec, const std::string& block,
                             const std::string& port, const SourceLocation& where);
/// The flat output a signal path `a.b.port` names in a compiled diagram, found as
/// resolve_signal_path() finds it in the full spec, with the same errors: through the
/// subsystems of `diagram.spec` (an outline_spec()), every other name a block of `diagram`.
Endpoint resolve_compiled_signal_path(const CompiledDiagram& diagram, const std::string& block,
                                      const std::string& port, const SourceLocation& where);
/// Index of built block `name`; DiagramError at `where` with a suggestion if there is none.
int find_block(const CompiledDiagram& diagram, const std::string& name,
               const SourceLocation& where);
/// Index of port `port` of `block` among `ports`; DiagramError listing the ports otherwise.
int find_port(const CompiledBlock& block, const std::vector<PortDeclaration>& ports,
              const std::string& port, const char* direction, const SourceLocation& where);
/// Where the value of parameter `it` of block `spec` (in `file`) was written: its `--set`,
/// else the value, else the key, else the block.
SourceLocation value_location(const Value::Entry& entry, const BlockSpec& spec);

}  // namespace tandem::passes
