#include "tandem/embed/compiler.hpp"

#include <cmath>

#include "passes/passes.hpp"
#include "tandem/embed/signal_name.hpp"

namespace tandem {

int CompiledDiagram::find_block(const std::string& name) const {
  if (block_index.size() == blocks.size())
    return block_index.find(name,
                            [&](std::size_t b) -> const std::string& { return blocks[b].name; });
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (blocks[b].name == name) return static_cast<int>(b);
  return -1;
}

std::string CompiledDiagram::signal_name(int offset) const {
  for (const auto& block : blocks)
    for (std::size_t o = 0; o < block.output_offsets.size(); ++o) {
      const int begin = block.output_offsets[o];
      const int width = block.output_widths[o];
      if (offset >= begin && offset < begin + width) {
        const std::string name = tandem::signal_name(block.name, block.block->outputs()[o].name);
        return width > 1 ? element_name(name, offset - begin) : name;
      }
    }
  return "?";
}

CompiledDiagram compile(const DiagramSpec& spec, BlockRegistry& registry, PhaseClock* clock) {
  load_plugins(spec, registry);
  lap(clock, "plugins");
  CompiledDiagram out;
  out.spec = passes::outline_spec(spec);
  lap(clock, "outline of the spec");
  out.step = 1.0 / spec.rate;
  // A bound on the run's length, so that `duration: 1e300` is refused rather than run as a
  // tick count that overflows.
  const double ticks = std::ceil(spec.duration * spec.rate);
  if (!(ticks <= static_cast<double>(kMaxTicks)))
    throw DiagramError(spec.duration_location,
                       "the duration " + format_number(spec.duration) + " s at " +
                           format_number(spec.rate) + " Hz is more than the " +
                           std::to_string(kMaxTicks) +
                           " ticks a run may have (2^40: 35 years at 1 kHz)");
  // A duration that rounds to no step at all (`rate: 1e-300`) is a mistake, not a run.
  if (spec.duration > 0 && std::llround(spec.duration * spec.rate) == 0)
    throw DiagramError(spec.duration_location.file.empty() ? SourceLocation{spec.file, 0, 0}
                                                           : spec.duration_location,
                       "the duration " + format_number(spec.duration) +
                           " s is less than half a "
                           "base step at " +
                           format_number(spec.rate) + " Hz: the run would have no steps");
  // The pipeline; each pass is a file of its own under passes/ (see passes.hpp). The first
  // passes collect every independent error; the run stops after one that found any.
  passes::Diagnostics diagnostics;
  passes::FlatDiagram flat = passes::flatten_subsystems(spec, diagnostics);
  passes::add_metric_blocks(spec, flat, diagnostics);
  lap(clock, "flatten_subsystems");
  passes::build_blocks(flat, registry, out, diagnostics);
  lap(clock, "build_blocks");
  const passes::Connections connections = passes::resolve_wires(flat, out, diagnostics);
  diagnostics.throw_if_any();
  // Every wire drives one input (the others were errors).
  out.wires.resize(flat.wires.size());
  for (std::size_t b = 0; b < connections.driver.size(); ++b)
    for (std::size_t i = 0; i < connections.driver[b].size(); ++i)
      out.wires[static_cast<std::size_t>(connections.wire[b][i])] = {
          connections.driver[b][i].block, connections.driver[b][i].port, static_cast<int>(b),
          static_cast<int>(i)};
  lap(clock, "resolve_wires");
  passes::infer_widths(connections, flat, out, diagnostics);
  diagnostics.throw_if_any();
  lap(clock, "infer_widths");
  passes::resolve_sample_times(connections, out);
  lap(clock, "resolve_sample_times");
  out.order = passes::sort_blocks(connections, out);
  lap(clock, "sort_blocks");
  passes::lay_out_signals(connections, out);
  passes::resolve_logged_signals(spec, out);
  out.warnings = passes::unused_parameters(flat);
  passes::evaluate_diagram_parameters(spec, flat, out);
  lap(clock, "lay_out_signals, logged signals");
  return out;
}

}  // namespace tandem
