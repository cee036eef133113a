#include "tandem/embed/run_summary.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "tandem/embed/evaluated_parameters.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {
namespace {

/// printf's formatting of one number.
std::string printed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string values_text(const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? " " : "") + printed("%.6g", values[i]);
  return text;
}

/// A parameter's value as JSON: numbers, booleans and strings as such, lists as arrays, maps
/// as objects.
nlohmann::ordered_json json_of(const Value& value) {
  switch (value.kind()) {
    case Value::Kind::kNull:
      return nullptr;
    case Value::Kind::kBool:
      return value.boolean();
    case Value::Kind::kNumber:
      return value.number();
    case Value::Kind::kString:
      return value.text();
    case Value::Kind::kList: {
      auto list = nlohmann::ordered_json::array();
      for (const auto& element : value.elements()) list.push_back(json_of(element));
      return list;
    }
    case Value::Kind::kMap:
      break;
  }
  auto map = nlohmann::ordered_json::object();
  for (const auto& entry : value.entries()) map[entry.key.text()] = json_of(entry.value);
  return map;
}

}  // namespace

std::string log_file_of(const std::string& diagram_name, const std::string& diagram_log_file,
                        const std::string& given) {
  if (!given.empty()) return given;
  if (!diagram_log_file.empty()) return diagram_log_file;
  return diagram_name + ".csv";
}

RunSummary summarize(const Simulator& simulator, double wall_time, bool log_written) {
  const DiagramSpec& settings = simulator.settings();
  const CompiledDiagram& diagram = simulator.diagram();
  RunSummary summary;
  summary.diagram = settings.name;
  summary.file = settings.file;
  summary.steps = simulator.tick();
  summary.simulated_time = simulator.time();
  summary.wall_time = wall_time;
  summary.duration = settings.duration;
  summary.solver = settings.solver.method;
  summary.continuous_states = diagram.state_size;
  summary.solver_restarts = simulator.solver_resets();
  summary.solver_work = simulator.solver_statistics();
  if (log_written && !diagram.logged.empty()) {
    summary.log_file = simulator.log_path();
    summary.logged_signals = diagram.logged.size();
  }
  if (simulator.paced()) summary.pacing = simulator.pacing();
  summary.stopped_early = simulator.stopped_early();
  if (simulator.interrupted())
    summary.interrupted = simulator.interruption() == SIGTERM ? "SIGTERM" : "SIGINT";
  summary.metrics = simulator.report();
  summary.event_count = simulator.events().count();
  for (const auto& event : simulator.events().records()) {
    const auto& block = diagram.blocks[static_cast<std::size_t>(event.block)];
    const auto& declared = block.entry->declaration.zero_crossings();
    std::string function =
        declared[static_cast<std::size_t>(event.function) % declared.size()].name;
    // An element-wise block repeats its functions per element: name the element.
    if (block.block->zero_crossing_count() > static_cast<int>(declared.size()))
      function += "[" + std::to_string(event.function / static_cast<int>(declared.size())) + "]";
    if (std::string own = block.block->zero_crossing_name(event.function); !own.empty())
      function = std::move(own);
    summary.events.push_back(
        {block.name, function, event.time, event.direction > 0 ? "rising" : "falling"});
  }
  // The compiled diagram's parameters are this run's unless the run has blocks of its own,
  // built with other values (a sweep's run on a shared structure): then they are not known here.
  if (&settings == &diagram.spec) summary.parameters = evaluated_parameters(diagram);
  for (const auto& signal : diagram.logged) {
    const auto value = simulator.value(signal);
    summary.final_values.emplace_back(
        signal.name, std::vector<double>(value.data(), value.data() + value.size()));
  }
  return summary;
}

std::string RunSummary::text() const {
  std::string text = diagram + ": " + std::to_string(steps) + " steps, " +
                     format_number(simulated_time) + " s simulated in " +
                     printed("%.3f", wall_time) + " s wall, real-time factor " +
                     printed("%.1f", realtime_factor()) + "\n";
  text += "solver " + solver + " (" + std::to_string(continuous_states) + " continuous states, " +
          std::to_string(solver_restarts) + " restarts at held-input changes)\n";
  if (solver_work.steps > 0) {
    const double ticks = static_cast<double>(std::max<std::int64_t>(1, steps));
    text += "solver work per tick: " + printed("%.2f", solver_work.steps / ticks) + " steps, " +
            printed("%.2f", solver_work.derivative_evaluations / ticks) + " evaluations of f, " +
            printed("%.2f", solver_work.newton_iterations / ticks) + " Newton iterations, " +
            printed("%.3f", solver_work.jacobian_evaluations / ticks) + " Jacobians, " +
            printed("%.3f", solver_work.factorisations / ticks) + " factorisations\n";
  }
  if (!log_file.empty())
    text += "log: " + log_file + " (" + std::to_string(logged_signals) + " signals)\n";
  if (pacing) {
    const auto us = [](double seconds) { return printed("%.0f", 1e6 * seconds); };
    text += "real time: " + std::to_string(pacing->steps) + " steps, " +
            std::to_string(pacing->overruns) + " overruns (latest " + us(pacing->max_lateness) +
            " us late), longest step " + us(pacing->max_compute) + " us, latest wake-up " +
            us(pacing->max_wake_jitter) + " us after its deadline\n";
    text += "real time: wake-up latency p50 " + us(pacing->wake_p50) + " us, p99 " +
            us(pacing->wake_p99) + " us, p99.9 " + us(pacing->wake_p999) + " us, max " +
            us(pacing->max_wake_jitter) + " us over " + std::to_string(pacing->wakeups) +
            " wake-ups; overrun policy " + overrun_policy_name(pacing->policy) + ", " +
            std::to_string(pacing->skipped_periods) + " periods skipped\n";
  }
  if (scope)
    text += "scope: " + std::to_string(scope->samples) + " samples, " +
            std::to_string(scope->sent) + " sent to " + std::to_string(scope->pages) +
            " page(s) in " + std::to_string(scope->batches) + " batches, " +
            std::to_string(scope->dropped) + " dropped (buffer full)\n";
  if (stopped_early)
    text += "stopped by a block at t = " + format_number(simulated_time) +
            " s (before the duration of " + format_number(duration) + " s)\n";
  if (event_count > 0) {
    text += "events: " + std::to_string(event_count);
    constexpr std::size_t kShown = 5;
    for (std::size_t i = 0; i < events.size() && i < kShown; ++i) {
      char time[32];
      std::snprintf(time, sizeof time, "%.9g", events[i].time);
      text += std::string(i == 0 ? " (" : ", ") + events[i].block + "." + events[i].function +
              " at " + time + " s";
    }
    text += std::string(event_count > static_cast<std::int64_t>(kShown) ? ", ..." : "") + ")\n";
  }
  for (const auto& entry : metrics)
    text += "  " + entry.name + " = " + values_text(entry.values) + "\n";
  for (const auto& [name, values] : final_values)
    text += "  " + name + " = " + values_text(values) + "\n";
  return text;
}

std::string RunSummary::json() const {
  using Json = nlohmann::ordered_json;
  Json summary = {{"diagram", diagram},     {"file", file},
                  {"steps", steps},         {"simulated_time", simulated_time},
                  {"wall_time", wall_time}, {"realtime_factor", realtime_factor()},
                  {"solver", solver},       {"solver_restarts", solver_restarts}};
  summary["solver_work"] = {{"steps", solver_work.steps},
                            {"derivative_evaluations", solver_work.derivative_evaluations},
                            {"newton_iterations", solver_work.newton_iterations},
                            {"jacobian_evaluations", solver_work.jacobian_evaluations},
                            {"factorisations", solver_work.factorisations}};
  if (pacing)
    summary["pacing"] = {{"steps", pacing->steps},
                         {"overruns", pacing->overruns},
                         {"max_lateness", pacing->max_lateness},
                         {"max_compute", pacing->max_compute},
                         {"max_wake_jitter", pacing->max_wake_jitter},
                         {"wakeups", pacing->wakeups},
                         {"wake_p50", pacing->wake_p50},
                         {"wake_p99", pacing->wake_p99},
                         {"wake_p999", pacing->wake_p999},
                         {"overrun_policy", overrun_policy_name(pacing->policy)},
                         {"skipped_periods", pacing->skipped_periods}};
  if (scheduling)
    summary["scheduling"] = {{"priority", scheduling->priority},
                             {"priority_granted", scheduling->priority_granted},
                             {"memory_locked", scheduling->memory_locked},
                             {"stack_prefaulted", scheduling->stack_prefaulted},
                             {"realtime_kernel", scheduling->realtime_kernel},
                             {"kernel", scheduling->kernel},
                             {"refusals", scheduling->refusals}};
  Json finals = Json::object();
  for (const auto& [name, values] : final_values) finals[name] = values;
  summary["final"] = std::move(finals);
  summary["stopped_early"] = stopped_early;
  Json measured = Json::object();
  for (const auto& entry : metrics) {
    if (entry.values.size() == 1) {
      measured[entry.name] = entry.values[0];
    } else {
      measured[entry.name] = entry.values;
    }
  }
  summary["metrics"] = std::move(measured);
  if (event_count > 0) {
    summary["event_count"] = event_count;
    Json list = Json::array();
    for (const auto& event : events)
      list.push_back({{"block", event.block},
                      {"function", event.function},
                      {"time", event.time},
                      {"direction", event.direction}});
    summary["events"] = std::move(list);
  }
  if (scope)
    summary["scope"] = {{"samples", scope->samples},
                        {"sent", scope->sent},
                        {"batches", scope->batches},
                        {"pages", scope->pages},
                        {"dropped", scope->dropped}};
  if (!interrupted.empty()) summary["interrupted"] = interrupted;
  // The values the run had, and the formulas they came from, for the record of the run.
  Json diagram_parameters = Json::object(), block_parameters = Json::object();
  Json formulas = Json::object();
  for (const auto& parameter : parameters) {
    (parameter.of_block ? block_parameters : diagram_parameters)[parameter.name] =
        json_of(parameter.value);
    if (!parameter.formula.empty()) formulas[parameter.name] = parameter.formula;
  }
  if (!parameters.empty()) {
    summary["diagram_parameters"] = std::move(diagram_parameters);
    summary["block_parameters"] = std::move(block_parameters);
    summary["formulas"] = std::move(formulas);
  }
  return summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace tandem
