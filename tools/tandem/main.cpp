// The `tandem` command line: run, check, graph and list block diagrams; document block types,
// print the diagram schema for editors, plot logs; `run --scope` plots signals live in a
// browser.
// Exit codes: 0 success, 2 bad input (diagram or arguments), 1 failure while running.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "fmu_command.hpp"
#include "live_scope.hpp"
#include "output_guard.hpp"
#include "plot_command.hpp"
#include "sweep_command.hpp"
#include "tandem/embed/block_catalog.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/crash_report.hpp"
#include "tandem/embed/diagram_schema.hpp"
#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/evaluated_parameters.hpp"
#include "tandem/embed/graph_writer.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/plugin_loader.hpp"
#include "tandem/embed/realtime_scheduling.hpp"
#include "tandem/embed/run_summary.hpp"
#include "tandem/embed/scope_buffer.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/suggest.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitRunFailure = 1;

/// Options shared by the commands that read a diagram.
struct DiagramOptions {
  std::string path;
  std::vector<std::string> overrides;
  std::string solver;  ///< --solver METHOD
};

tandem::DiagramSpec load(const DiagramOptions& options) {
  tandem::DiagramSpec spec = tandem::load_diagram_file(options.path);
  if (!options.solver.empty()) {
    // Located at the option as the user typed it.
    const auto source = std::make_shared<const tandem::ValueSource>(
        tandem::ValueSource{"--solver " + options.solver, {}, 0, 0});
    tandem::apply_override(spec, "solver.method", tandem::Value(options.solver).placed(source));
  }
  for (const auto& assignment : options.overrides) tandem::apply_override(spec, assignment);
  return spec;
}

/// Compiles `spec` and prints its warnings (unused diagram parameters) on stderr.
tandem::CompiledDiagram compile_with_warnings(const tandem::DiagramSpec& spec) {
  tandem::CompiledDiagram diagram = tandem::compile(spec);
  for (const auto& warning : diagram.warnings) fmt::print(stderr, "{}\n", warning.text());
  return diagram;
}

const char* rate_text(tandem::Rate rate) {
  switch (rate) {
    case tandem::Rate::kContinuous:
      return "continuous";
    case tandem::Rate::kDiscrete:
      return "discrete";
    case tandem::Rate::kConstant:
      return "constant";
  }
  return "?";
}

/// 0, or, if SIGINT/SIGTERM came while the outputs were written (they are complete: nothing
/// polls while writing them), its one line and 128 + signal.
int exit_if_interrupted(const char* phase) {
  const int signal = tandem::interruption_signal();
  if (signal == 0) return 0;
  fmt::print(stderr, "tandem: interrupted by {} while {}; the outputs were completed first\n",
             signal == SIGINT ? "SIGINT" : "SIGTERM", phase);
  return tandem::interruption_exit_code(signal);
}

int check(const DiagramOptions& options, bool parameters) {
  const tandem::InterruptionPhase phase("checking the diagram; nothing was written");
  const tandem::CompiledDiagram diagram = compile_with_warnings(load(options));
  fmt::print("{}: {} blocks, {} continuous states, {} discrete states, base step {} s, solver {}\n",
             diagram.spec.name, diagram.blocks.size(), diagram.state_size,
             diagram.discrete_state_size, diagram.step, diagram.spec.solver.method);
  if (parameters) {
    // The values the diagram runs with, each with its formula as written.
    fmt::memory_buffer list;
    bool blocks = false;
    fmt::format_to(std::back_inserter(list), "diagram parameters:\n");
    for (const auto& parameter : tandem::evaluated_parameters(diagram)) {
      if (parameter.of_block && !blocks) {
        fmt::format_to(std::back_inserter(list), "block parameters:\n");
        blocks = true;
      }
      fmt::format_to(std::back_inserter(list), "  {}\n", tandem::parameter_line(parameter));
    }
    std::fwrite(list.data(), 1, list.size(), stdout);
    return 0;
  }
  // One write for the whole table: a diagram may have 10^5 blocks.
  fmt::memory_buffer table;
  fmt::format_to(std::back_inserter(table), "{:>5}  {:<24} {:<20} {}\n", "order", "block", "type",
                 "sample time");
  int position = 1;
  for (int b : diagram.order) {
    const auto& block = diagram.blocks[b];
    std::string rate = rate_text(block.rate);
    if (block.rate == tandem::Rate::kDiscrete)
      rate +=
          fmt::format(" {} s (every {} ticks)",
                      diagram.step * static_cast<double>(block.period_ticks), block.period_ticks);
    fmt::format_to(std::back_inserter(table), "{:>5}  {:<24} {:<20} {}\n", position++, block.name,
                   block.type, rate);
  }
  std::fwrite(table.data(), 1, table.size(), stdout);
  return 0;
}

int graph(const DiagramOptions& options, const std::string& output) {
  std::optional<tandem::InterruptionPhase> phase(
      std::in_place, "loading and compiling the diagram; nothing was written");
  const std::string dot = tandem::to_dot(compile_with_warnings(load(options)));
  phase.reset();  // the output is written whole, then the signal is answered
  if (output.empty()) {
    std::cout << dot;
  } else {
    tandem::write_file_durably(output, dot);
  }
  return exit_if_interrupted("writing the graph");
}

struct RunOptions {
  double duration = -1.0;
  bool duration_given = false;
  std::string log;
  std::string summary;
  bool realtime = false;
  std::string overrun = "continue";  ///< --overrun: what a paced run does with a late step
  int rt_priority = 0;               ///< --rt-priority: SCHED_FIFO priority, 0: not asked
  bool rt_require = false;           ///< --rt-require: fail if real-time scheduling is refused
  bool no_log = false;
  int scope_port = -1;  ///< -1: no scope; 0: any free port
  std::vector<std::string> scope_signals;
  double scope_window = 5.0;
  bool scope_hold = false;
};

/// Frames the scope's buffer holds: 16 s at 1 kHz, enough for the drain thread to fall behind
/// by a long pause (a run without --realtime that outpaces it drops frames, counted).
constexpr std::size_t kScopeBufferFrames = 16384;

/// The scope's signals: those named by --scope-signals, or the diagram's `log:` signals.
std::vector<tandem::LoggedSignal> scope_signals(const tandem::CompiledDiagram& diagram,
                                                const std::vector<std::string>& names) {
  const tandem::SourceLocation where{"--scope-signals", 0, 0};
  if (names.empty()) {
    if (diagram.logged.empty())
      throw tandem::DiagramError(where,
                                 "the diagram logs no signals; name the scope's with "
                                 "--scope-signals block.port,block.port[i]");
    return diagram.logged;
  }
  std::vector<tandem::LoggedSignal> signals;
  for (const auto& name : names) signals.push_back(tandem::find_signal(diagram, name, where));
  return signals;
}

int run(const DiagramOptions& options, const RunOptions& run_options) {
  // Loading and compiling write nothing and poll nothing: a signal ends the process at once.
  const tandem::InterruptionPhase loading("loading and compiling the diagram; nothing was written");
  tandem::DiagramSpec spec = load(options);
  if (run_options.duration_given) {
    // CLI11's NonNegativeNumber lets nan through; a duration must be a finite number.
    if (!std::isfinite(run_options.duration) || run_options.duration < 0)
      throw tandem::DiagramError({"--duration", 0, 0},
                                 "expected a finite, non-negative number of seconds");
    spec.duration = run_options.duration;
    spec.duration_location = {"--duration " + fmt::format("{}", run_options.duration), 0, 0};
  }
  if (!run_options.no_log) {
    // A log that cannot be created is bad input where it was named, found before the run.
    const bool from_command_line = !run_options.log.empty();
    const std::string path = from_command_line ? run_options.log : spec.log.file;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!path.empty() && !folder.empty() && !std::filesystem::is_directory(folder))
      throw tandem::DiagramError(
          from_command_line ? tandem::SourceLocation{"--log " + path, 0, 0} : spec.log.location,
          "the log's folder '" + folder.string() + "' does not exist");
  }
  // Nothing written may destroy what the run reads, or another of its outputs.
  const std::string log_path =
      run_options.no_log ? "" : tandem::log_file_of(spec.name, spec.log.file, run_options.log);
  tandem::refuse_overwrite({log_path, "--log"}, {{options.path, "the diagram"}});
  tandem::refuse_overwrite({run_options.summary, "--summary"},
                           {{options.path, "the diagram"}, {log_path, "the log"}});
  tandem::SimulatorOptions simulator_options;
  simulator_options.log_file = run_options.log;
  simulator_options.write_log = !run_options.no_log;
  simulator_options.realtime = run_options.realtime;
  simulator_options.overrun = tandem::overrun_policy_from_name(run_options.overrun);
  tandem::CompiledDiagram compiled = compile_with_warnings(spec);

  // The scope: the loop pushes into the buffer, the server drains it (both outlive the run).
  std::unique_ptr<tandem::ScopeBuffer> scope_buffer;
  std::unique_ptr<tandem_cli::LiveScope> scope;
  if (run_options.scope_port >= 0) {
    tandem_cli::ScopeSettings settings;
    settings.diagram = compiled.spec.name;
    settings.signals = scope_signals(compiled, run_options.scope_signals);
    settings.rate = compiled.spec.rate;
    settings.window = run_options.scope_window;
    settings.port = run_options.scope_port;
    settings.asset_folder = tandem_cli::scope_asset_folder();
    std::size_t width = 1;
    for (const auto& signal : settings.signals) width += static_cast<std::size_t>(signal.width);
    // A diagram with events has the scope mark them.
    for (const auto& block : compiled.blocks)
      settings.events |= block.block->zero_crossing_count() > 0;
    if (settings.events) width += 2;
    scope_buffer = std::make_unique<tandem::ScopeBuffer>(width, kScopeBufferFrames);
    simulator_options.scope = scope_buffer.get();
    simulator_options.scope_signals = settings.signals;
    simulator_options.scope_events = settings.events;
    scope = tandem_cli::start_live_scope(*scope_buffer, settings);
    fmt::print("scope: {}\n", scope->url());
    std::fflush(stdout);  // a program that started tandem reads the URL while it runs
  }
  // From the log's creation on, a signal only asks: the run stops at its step, the log whole.
  tandem::InterruptionPhase running(nullptr);
  tandem::Simulator simulator(std::move(compiled), simulator_options);

  // Real-time scheduling last, for the thread that steps (the scope's threads stay normal).
  std::optional<tandem::RealtimeScheduling> scheduling;
  if (run_options.rt_priority > 0) {
    scheduling = tandem::request_realtime_scheduling(run_options.rt_priority);
    for (const auto& refusal : scheduling->refusals)
      fmt::print(stderr, "tandem: {}{}\n", refusal,
                 run_options.rt_require ? "" : "; going on without it");
    if (run_options.rt_require && !scheduling->granted())
      throw tandem::RuntimeFailure("real-time scheduling was refused (--rt-require): " +
                                   scheduling->summary());
    fmt::print("real-time scheduling: {}\n", scheduling->summary());
    std::fflush(stdout);
  }

  const auto start = std::chrono::steady_clock::now();
  simulator.run();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (scope) scope->finish();
  // run() closed the log. Summing up a large diagram takes a while and writes nothing: unless
  // the run was interrupted (a summary is what that signal asked for), a signal ends it now.
  if (!simulator.interrupted())
    running.become("summing up the run; its log is complete, no summary was written");
  tandem::RunSummary summary = tandem::summarize(simulator, wall, !run_options.no_log);
  summary.scheduling = scheduling;
  if (scope) {
    const auto figures = scope->statistics();
    summary.scope = tandem::ScopeFigures{
        static_cast<std::int64_t>(figures.frames), static_cast<std::int64_t>(figures.points),
        static_cast<std::int64_t>(figures.batches), static_cast<std::int64_t>(figures.pages),
        static_cast<std::int64_t>(figures.dropped)};
  }
  const std::string json = run_options.summary.empty() ? "" : summary.json();
  running.become(nullptr);  // the summary is written whole, then a signal is answered
  fmt::print("{}", summary.text());
  if (!run_options.summary.empty()) tandem::write_file_durably(run_options.summary, json);
  if (simulator.interrupted()) {
    const int signal = simulator.interruption();
    std::string kept;
    if (!summary.log_file.empty())
      kept = fmt::format("; the log {} keeps its {} whole rows", summary.log_file,
                         simulator.tick() + 1);
    fmt::print(stderr, "tandem: interrupted by {} at t = {} s{}{}\n", summary.interrupted,
               summary.simulated_time, kept,
               run_options.summary.empty() ? "" : "; summary " + run_options.summary);
    return tandem::interruption_exit_code(signal);
  }
  if (scope && run_options.scope_hold) {
    fmt::print("scope: {} stays open until Ctrl-C\n", scope->url());
    std::fflush(stdout);
    while (tandem::interruption_signal() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return 0;
  }
  const int code = exit_if_interrupted("writing the log and the summary");
  // Freeing a large run's memory takes a while, and the outputs are complete: not waited for.
  if (code == 0) running.become("freeing the run's memory; its outputs are complete");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  tandem::install_interruption_handlers();
  tandem::install_crash_handlers();  // a plugin's segfault names its block, hook and time
  // Until a command says otherwise, nothing is written: a signal ends the process at once.
  const tandem::InterruptionPhase starting("starting; nothing was written");
  CLI::App app{"tandem: block diagrams from YAML, compiled and run at a fixed base rate"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tandem 0.1.0");

  DiagramOptions diagram;
  RunOptions run_options;
  std::string graph_output;
  bool json = false;
  bool markdown = false;

  auto add_diagram = [&](CLI::App* command) {
    command->add_option("diagram", diagram.path, "diagram file (YAML)")->required();
    command->add_option("--set", diagram.overrides,
                        "override a diagram parameter (NAME=VALUE) or a block parameter "
                        "(BLOCK.PARAMETER=VALUE) or a solver setting (solver.KEY=VALUE); "
                        "repeatable");
    command->add_option("--solver", diagram.solver,
                        "the solver method (ode1..ode5, arkode-erk, arkode-esdirk, cvode-bdf), "
                        "as solver.method=METHOD");
  };
  // An empty value ("") is not taken as a default: `--log ""` would write NAME.csv, and
  // `--duration ""` would run 0 s.
  const CLI::Validator non_empty(
      [](const std::string& value) {
        return value.empty() ? std::string("must not be empty") : std::string();
      },
      "NOT EMPTY");
  CLI::App* run_command = app.add_subcommand("run", "run a diagram and print its summary");
  add_diagram(run_command);
  CLI::Option* duration_option =
      run_command->add_option("--duration", run_options.duration, "simulated time, s")
          ->check(non_empty);
  run_command
      ->add_option("--log", run_options.log,
                   "file for the logged signals: CSV, or a MATLAB MAT file if it ends in .mat")
      ->check(non_empty);
  run_command->add_flag("--no-log", run_options.no_log, "do not write the log");
  run_command->add_option("--summary", run_options.summary, "write a JSON summary to FILE")
      ->check(non_empty);
  CLI::Option* realtime_flag = run_command->add_flag("--realtime", run_options.realtime,
                                                     "pace major steps to the wall clock");
  run_command
      ->add_option("--overrun", run_options.overrun,
                   "a paced step computed after it was due: continue (catch up), skip (drop the "
                   "missed periods) or abort (fail the run)")
      ->check(CLI::IsMember({"continue", "skip", "abort"}))
      ->needs(realtime_flag);
  CLI::Option* priority_option =
      run_command
          ->add_option("--rt-priority", run_options.rt_priority,
                       "run the loop SCHED_FIFO at priority N (1-99), memory locked; says what "
                       "the system refused and goes on at normal priority")
          ->check(CLI::Range(1, 99));
  run_command
      ->add_flag("--rt-require", run_options.rt_require,
                 "with --rt-priority: fail (exit code 1) if the system refuses it")
      ->needs(priority_option);
  CLI::Option* scope_option =
      run_command
          ->add_option("--scope", run_options.scope_port,
                       "plot signals live on http://127.0.0.1:PORT/ (0: any free port)")
          ->expected(0, 1)
          ->default_str("8765")
          ->check(CLI::Range(0, 65535));
  run_command
      ->add_option("--scope-signals", run_options.scope_signals,
                   "what the scope plots: block.port or block.port[i], comma-separated "
                   "(default: the diagram's log: signals)")
      ->delimiter(',')
      ->needs(scope_option);
  run_command
      ->add_option("--scope-window", run_options.scope_window,
                   "simulated seconds of history the scope shows, 0.001 to 86400")
      ->check(CLI::Validator(
          [](const std::string& value) {
            char* end = nullptr;
            const double seconds = std::strtod(value.c_str(), &end);
            const bool ok = !value.empty() && *end == '\0' && std::isfinite(seconds) &&
                            seconds >= 0.001 && seconds <= 86400.0;
            return ok ? std::string() : "must be a number of seconds from 0.001 to 86400";
          },
          "SECONDS"))
      ->needs(scope_option);
  run_command
      ->add_flag("--scope-hold", run_options.scope_hold,
                 "keep serving the scope after the run, until Ctrl-C")
      ->needs(scope_option);
  CLI::App* check_command =
      app.add_subcommand("check", "check a diagram and print its execution order");
  add_diagram(check_command);
  bool check_parameters = false;
  check_command->add_flag("--parameters", check_parameters,
                          "list every diagram and block parameter, evaluated, with its formula "
                          "(instead of the execution order)");
  CLI::App* graph_command = app.add_subcommand("graph", "print the wiring as Graphviz DOT");
  add_diagram(graph_command);
  graph_command->add_option("-o,--output", graph_output, "write DOT to FILE instead of stdout");
  CLI::App* blocks_command = app.add_subcommand("blocks", "list the registered block types");
  CLI::Option* json_flag = blocks_command->add_flag("--json", json, "as JSON");
  blocks_command
      ->add_flag("--markdown", markdown, "as the Markdown block reference (docs/blocks.md)")
      ->excludes(json_flag);
  std::vector<std::string> block_types;
  blocks_command->add_option("type", block_types, "only these block types (all if none)");
  SweepCommandOptions sweep_options;
  CLI::App* sweep_app = app.add_subcommand(
      "sweep", "run many variants of a diagram in parallel, one CSV row per run");
  sweep_app->add_option("sweep", sweep_options.sweep_file, "sweep file (YAML)");
  sweep_app->add_option("--out", sweep_options.out, "CSV of the runs")
      ->required()
      ->check(non_empty);
  sweep_app->add_option("--jobs,-j", sweep_options.jobs, "parallel runs (default: all cores)")
      ->check(CLI::PositiveNumber);
  sweep_app->add_option(
      "--shard", sweep_options.shard,
      "run only the K-th of N slices, K/N, or slurm (K from SLURM_ARRAY_TASK_ID)");
  sweep_app->add_option("--shards", sweep_options.shards,
                        "N of --shard slurm: the sweep's shard count (the array's size)");
  sweep_app->add_option("--shard-base", sweep_options.shard_base,
                        "--shard slurm: the task id of shard 1 (default 0: --array=0-N-1)");
  sweep_app->add_flag("--resume", sweep_options.resume,
                      "keep the finished rows of an interrupted sweep with this --out (in "
                      "OUT.partial) and run only the others");
  sweep_app->add_flag("--isolate", sweep_options.isolate,
                      "each run in a process of its own: a run that crashes fails its row");
  sweep_app->add_option("--merge", sweep_options.merge, "join these shard CSVs instead");
  CLI::Option* log_dir_option = sweep_app->add_option(
      "--log-dir", sweep_options.log_dir,
      "write each run's log (the diagram's log: signals) to DIR/<run name>.csv (or .mat)");
  sweep_app
      ->add_option("--log-format", sweep_options.log_format,
                   "format of the --log-dir logs: csv (default) or mat (MATLAB MAT file)")
      ->check(CLI::IsMember({"csv", "mat"}))
      ->needs(log_dir_option);
  // `tandem plot` passes everything after it to tools/tandem_plot.py, --help included.
  CLI::App* plot_app = app.add_subcommand(
      "plot", "plot a log (CSV or MAT) with matplotlib; tandem plot --help for its options");
  plot_app->prefix_command();
  plot_app->set_help_flag();
  plot_app->allow_extras();
  CLI::App* fmu_app = app.add_subcommand("fmu", "inspect FMUs (FMI 2.0 and 3.0)");
  fmu_app->require_subcommand(1);
  CLI::App* fmu_info_app =
      fmu_app->add_subcommand("info", "list an FMU's interfaces and variables, for its block");
  std::string fmu_file;
  bool fmu_json = false;
  fmu_info_app->add_option("fmu", fmu_file, "the .fmu file")->required();
  fmu_info_app->add_flag("--json", fmu_json, "as JSON");
  CLI::App* schema_command = app.add_subcommand(
      "schema", "print the JSON Schema of diagram files, for editors (YAML language servers)");
  // Block authors document and validate their own blocks with the built-in ones.
  std::vector<std::string> extra_plugins;
  for (CLI::App* command : {blocks_command, schema_command})
    command->add_option("--plugin", extra_plugins,
                        "also load the blocks of this plugin (path, or name on "
                        "TANDEM_PLUGIN_PATH); repeatable");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // `tandem frobnicate`: name what was not understood and the commands there are.
    std::string commands;
    bool known = false;
    for (const CLI::App* command : app.get_subcommands({})) {
      commands += (commands.empty() ? "" : ", ") + command->get_name();
      known = known || (argc > 1 && command->get_name() == argv[1]);
    }
    if (argc > 1 && argv[1][0] != '-' && !known) {
      std::cerr << "tandem: unknown command '" << argv[1] << "'; the commands are: " << commands
                << " (tandem --help)\n";
      return kExitBadInput;
    }
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    run_options.duration_given = duration_option->count() > 0;
    if (*plot_app) return plot_command(plot_app->remaining());
    if (*run_command) return run(diagram, run_options);
    if (*sweep_app) return sweep_command(sweep_options);
    if (*check_command) return check(diagram, check_parameters);
    if (*fmu_info_app) return tandem::fmu_info_command(fmu_file, fmu_json);
    if (*graph_command) return graph(diagram, graph_output);
    for (const auto& plugin : extra_plugins) {
      tandem::PluginSpec spec;
      spec.path = plugin;
      spec.location = {"--plugin", 0, 0};
      tandem::load_plugin(spec, tandem::BlockRegistry::instance());
    }
    if (*blocks_command) {
      const auto& registry = tandem::BlockRegistry::instance();
      if (!block_types.empty()) {
        if (json || markdown)
          throw tandem::DiagramError({"tandem blocks", 0, 0},
                                     "--json and --markdown list every type; give no TYPE");
        std::vector<std::string> known;
        for (const auto& [type, entry] : registry.entries()) known.push_back(type);
        for (const auto& type : block_types) {
          const auto* entry = registry.find(type);
          if (entry == nullptr)
            throw tandem::DiagramError({"tandem blocks", 0, 0},
                                       "unknown block type '" + type + "'" +
                                           tandem::did_you_mean(type, known) +
                                           " (tandem blocks lists them; a plugin's types "
                                           "are listed with --plugin PLUGIN)");
          std::cout << tandem::block_type_text(entry->declaration);
        }
        return 0;
      }
      std::cout << (json       ? tandem::block_catalog_json(registry)
                    : markdown ? tandem::block_catalog_markdown(registry)
                               : tandem::block_catalog_text(registry));
      return 0;
    }
    if (*schema_command) {
      std::cout << tandem::diagram_schema_json(tandem::BlockRegistry::instance(),
                                               !extra_plugins.empty());
      return 0;
    }
  } catch (const tandem::DiagramError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const tandem::RuntimeFailure& e) {
    std::cerr << (diagram.path.empty() ? std::string("tandem") : diagram.path)
              << ": error: " << e.what() << "\n";
    return kExitRunFailure;
  } catch (const std::exception& e) {
    std::cerr << (diagram.path.empty() ? std::string("tandem") : diagram.path)
              << ": error: " << e.what() << "\n";
    return kExitRunFailure;
  }
  return 0;
}
