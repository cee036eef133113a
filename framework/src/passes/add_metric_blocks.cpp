// Pass 1b: the `metrics:` section as blocks: one `metric` block per entry, wired from the
// measured signal, named `metrics.NAME` and reporting under NAME.

#include "passes.hpp"

namespace tandem::passes {
namespace {

/// The flat output a measured `a.b.port` stands for (the same rule as logged signals).
Endpoint measured_output(const DiagramSpec& spec, const MetricSpec& metric) {
  const DiagramSpec* level = &spec;
  std::string prefix, rest = metric.block;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const BlockSpec& block = local_block(*level, prefix, rest.substr(0, dot), metric.of_location);
    if (block.subsystem.empty()) break;
    prefix += block.name + ".";
    level = &block.subsystem.front();
    rest = rest.substr(dot + 1);
  }
  return resolve_output(*level, prefix, rest, metric.port, metric.of_location);
}

}  // namespace

void add_metric_blocks(const DiagramSpec& spec, FlatDiagram& flat, Diagnostics& diagnostics) {
  for (const auto& metric : spec.metrics) {
    const std::string name = "metrics." + metric.name;
    try {
      for (const auto& block : flat.blocks)
        if (block.spec.name == name)
          throw DiagramError(metric.location, "metric '" + metric.name + "': its block name '" +
                                                  name + "' is taken by a block of the diagram");
      const Endpoint source = measured_output(spec, metric);
      BlockSpec block;
      block.name = name;
      block.type = "metric";
      block.location = metric.location;
      block.type_location = metric.location;
      // A new map holding the entry's own nodes, which keep their places in the file.
      block.parameters = YAML::Node(YAML::NodeType::Map);
      for (auto it = metric.options.begin(); it != metric.options.end(); ++it)
        block.parameters[it->first] = it->second;
      block.parameters["element"] = metric.element;
      block.parameters["report_as"] = metric.name;
      flat.blocks.push_back({block, &flat.scopes.front(), ""});
      flat.wires.push_back({source.block, source.port, name, "u", metric.of_location, source.where,
                            metric.of_location});
    } catch (const DiagramError& e) {
      diagnostics.add(e);
    }
  }
}

}  // namespace tandem::passes
