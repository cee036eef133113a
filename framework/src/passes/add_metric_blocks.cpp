// Pass 1b: the `metrics:` section as blocks: one `metric` block per entry, wired from the
// measured signal, named `metrics.NAME` and reporting under NAME.

#include <unordered_set>

#include "passes.hpp"

namespace tandem::passes {

void add_metric_blocks(const DiagramSpec& spec, FlatDiagram& flat, Diagnostics& diagnostics) {
  if (spec.metrics.empty()) return;
  std::unordered_set<std::string> taken;
  for (const auto& block : flat.blocks) taken.insert(block.name);
  for (const auto& metric : spec.metrics) {
    const std::string name = "metrics." + metric.name;
    try {
      if (taken.count(name) > 0)
        throw DiagramError(metric.location, "metric '" + metric.name + "': its block name '" +
                                                name + "' is taken by a block of the diagram");
      const Endpoint source =
          resolve_signal_path(spec, metric.block, metric.port, metric.of_location);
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
      flat.added.push_back(std::move(block));
      flat.blocks.push_back({&flat.added.back(), name, &flat.scopes.front(), ""});
      flat.wires.push_back({source.block, source.port, name, "u", metric.of_location, source.where,
                            metric.of_location});
    } catch (const DiagramError& e) {
      diagnostics.add(e);
    }
  }
}

}  // namespace tandem::passes
