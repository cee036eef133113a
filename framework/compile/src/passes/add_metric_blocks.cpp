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
      // The entry's own values, which keep their places in the file.
      Value::Map parameters = metric.options.entries();
      parameters.push_back({Value("element"), Value(metric.element)});
      parameters.push_back({Value("report_as"), Value(metric.name)});
      block.parameters = Value(std::move(parameters));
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
