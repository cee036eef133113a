#pragma once
/// The compiler: builds the blocks of a DiagramSpec, checks and sorts the wiring, resolves
/// widths and sample times, and lays out the buffers.

#include <cstdint>
#include <optional>

#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/diagram_spec.hpp"
#include "tandem/embed/plugin_loader.hpp"
#include "tandem/phase_clock.hpp"
#include "tandem/registry.hpp"

namespace tandem {

/// The most base steps one run may have (2^40, about 35 years at 1 kHz).
inline constexpr std::int64_t kMaxTicks = std::int64_t{1} << 40;

/// Compiles `spec` with the blocks of `registry`, after loading into it the plugins the diagram
/// and its subsystems name (load_plugins()). Throws DiagramError on any bad input: a plugin
/// that cannot be loaded, unknown type, port or parameter, an input driven twice or not at
/// all, a width mismatch, an algebraic loop, a period that is not a multiple of the base step.
/// `clock`, if given, gets a lap for each pass (tools/bench/scale_bench.cpp).
CompiledDiagram compile(const DiagramSpec& spec,
                        BlockRegistry& registry = BlockRegistry::instance(),
                        PhaseClock* clock = nullptr);

/// The blocks of `diagram` built anew from the parameters they were compiled with, for a run
/// of its own (blocks may keep scratch memory or resources such as a socket, so concurrent
/// runs do not share them).
BlockInstances instantiate_blocks(const CompiledDiagram& diagram);

/// A run of `diagram` configured by `spec`, which is the spec `diagram` was compiled from with
/// numeric overrides applied (`--set`, sweep values): the blocks are built from the new values
/// (expressions of overridden parameters re-evaluated) without compiling again. Nothing if the
/// overrides change the structure (a width, a state, a rate, a port, the wiring, a block, the
/// base rate or the duration), or if a block refuses its new values for the widths it is wired
/// to: the caller then compiles `spec` anew (which reports that refusal). Bad values throw
/// DiagramError as compile() would.
std::optional<RunInstance> instantiate(const CompiledDiagram& diagram, const DiagramSpec& spec,
                                       BlockRegistry& registry = BlockRegistry::instance());

/// The slice of the signal buffer that `name` denotes in a compiled diagram: an output
/// `block.port` as `log:` names it (through subsystems: `a.b.port`, or a subsystem's exposed
/// output), or element i of it, `block.port[i]` (width 1). Throws DiagramError at `where` if
/// there is no such output or element.
LoggedSignal find_signal(const CompiledDiagram& diagram, const std::string& name,
                         const SourceLocation& where);

}  // namespace tandem
