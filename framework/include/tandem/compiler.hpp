#pragma once
/// The compiler: builds the blocks of a DiagramSpec, checks and sorts the wiring, resolves
/// widths and sample times, and lays out the buffers.

#include <cstdint>

#include "tandem/compiled_diagram.hpp"
#include "tandem/diagram_spec.hpp"
#include "tandem/phase_clock.hpp"
#include "tandem/plugin_loader.hpp"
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

/// The slice of the signal buffer that `name` denotes in a compiled diagram: an output
/// `block.port` as `log:` names it (through subsystems: `a.b.port`, or a subsystem's exposed
/// output), or element i of it, `block.port[i]` (width 1). Throws DiagramError at `where` if
/// there is no such output or element.
LoggedSignal find_signal(const CompiledDiagram& diagram, const std::string& name,
                         const SourceLocation& where);

}  // namespace tandem
