// Runs of one compiled diagram: each run's own blocks, built from the parameters they were
// compiled with or from a run's overrides, on the diagram's structure.

#include <algorithm>

#include "passes/passes.hpp"
#include "tandem/embed/compiler.hpp"

namespace tandem {
namespace {

bool same_ports(const std::vector<PortDeclaration>& a, const std::vector<PortDeclaration>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].width != b[i].width ||
        a[i].direct_feedthrough != b[i].direct_feedthrough)
      return false;
  return true;
}

/// Whether `a` and `b` take the same place in a compiled diagram: ports (names, declared
/// widths, feed-through), states, sample time and whether they update.
bool same_shape(const Block& a, const Block& b) {
  const SampleTime sa = a.sample_time(), sb = b.sample_time();
  return same_ports(a.inputs(), b.inputs()) && same_ports(a.outputs(), b.outputs()) &&
         a.continuous_state_size() == b.continuous_state_size() &&
         a.discrete_state_size() == b.discrete_state_size() && sa.kind == sb.kind &&
         sa.period == sb.period && a.has_update() == b.has_update();
}

}  // namespace

BlockInstances instantiate_blocks(const CompiledDiagram& diagram) {
  BlockInstances blocks;
  blocks.reserve(diagram.blocks.size());
  for (const auto& block : diagram.blocks)
    blocks.push_back(passes::build_instance(*block.entry, block.parameters, block.name, block.type,
                                            block.location()));
  return blocks;
}

std::optional<RunInstance> instantiate(const CompiledDiagram& diagram, const DiagramSpec& spec,
                                       BlockRegistry& registry) {
  // The passes that read parameter values, and only those: the ones after them (wiring,
  // widths, rates, order, layout) depend on what same_shape() compares.
  passes::Diagnostics diagnostics;
  passes::FlatDiagram flat = passes::flatten_subsystems(spec, diagnostics);
  passes::add_metric_blocks(spec, flat, diagnostics);
  CompiledDiagram built;
  passes::build_blocks(flat, registry, built, diagnostics);
  diagnostics.throw_if_any();
  if (built.blocks.size() != diagram.blocks.size() || flat.wires.size() != diagram.wires.size() ||
      spec.rate != diagram.spec.rate || spec.duration != diagram.spec.duration)
    return std::nullopt;
  RunInstance run;
  run.blocks.reserve(built.blocks.size());
  for (std::size_t b = 0; b < built.blocks.size(); ++b) {
    const CompiledBlock& mine = built.blocks[b];
    const CompiledBlock& theirs = diagram.blocks[b];
    if (mine.name != theirs.name || mine.type != theirs.type ||
        !same_shape(*mine.block, *theirs.block))
      return std::nullopt;
    // A block may check its parameters against the widths it is wired to (a selector's
    // indices): asked again with the compiled widths, which must stay as they are.
    std::vector<int> inputs(theirs.input_widths.begin(), theirs.input_widths.end());
    std::vector<int> outputs(theirs.output_widths.begin(), theirs.output_widths.end());
    if (!mine.block->infer_widths(inputs, outputs) ||
        !std::ranges::equal(inputs, theirs.input_widths) ||
        !std::ranges::equal(outputs, theirs.output_widths))
      return std::nullopt;
    run.blocks.push_back(std::move(built.blocks[b].block));
  }
  run.settings = passes::outline_spec(spec);
  return run;
}

}  // namespace tandem
