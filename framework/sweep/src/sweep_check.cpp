// The up-front check of a sweep, before anything runs: every run of the shard compiled, not
// simulated, so that a misspelt name or a bad value is reported as bad input of the sweep file
// (located at its entry) instead of as a failed run. check_sweep() is documented in sweep.hpp.

#include <exception>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sweep_detail.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/sweep.hpp"
#include "tandem/embed/sweep_model.hpp"

namespace tandem {
namespace {

/// One `--set` of a run, NAME=VALUE, and where it comes from in the sweep file.
struct Assignment {
  std::string text;
  OverrideSource source;
};

/// A run's overrides and then its seed, in the order run_sweep_entry() applies them.
std::vector<Assignment> assignments_of(const SweepSpec& sweep, const SweepRun& run) {
  std::vector<Assignment> list;
  for (std::size_t i = 0; i < run.overrides.size(); ++i) {
    const auto& [name, value] = run.overrides[i];
    list.push_back({name + "=" + value, i < run.sources.size()
                                            ? run.sources[i]
                                            : OverrideSource{run.location, run.location}});
  }
  if (!sweep.seed_parameter.empty())
    list.push_back({sweep.seed_parameter + "=" + std::to_string(run.seed),
                    {sweep.seed_parameter_location, sweep.seed_parameter_location}});
  return list;
}

/// The bad input compiling `spec` reports, if any. Other failures are left to the run.
std::optional<DiagramError> compile_error(const DiagramSpec& spec) {
  try {
    compile(spec);
  } catch (const DiagramError& e) {
    return e;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// True if `message` says that the name of `assignment` does not exist (as opposed to a bad
/// value): the compiler reports a block parameter that is not declared as "... has no parameter
/// 'NAME'" (apply_override() reports unknown diagram parameters and blocks itself).
bool names_nothing(const std::string& message, const std::string& assignment) {
  const std::string name = assignment.substr(0, assignment.find('='));
  return message.find("no parameter '" + name.substr(name.rfind('.') + 1) + "'") !=
         std::string::npos;
}

/// A message and where it belongs in the sweep file.
using LocatedMessage = std::pair<SourceLocation, std::string>;

/// The bad overrides of one run, located in the sweep file. `base` is the loaded diagram; it is
/// not changed. Without errors this is one copy, the overrides and one compile; each error costs
/// a few compiles more, to find the override that caused it and then look past it.
std::vector<LocatedMessage> check_run(const DiagramSpec& base, const SweepSpec& sweep,
                                      const SweepRun& run) {
  const std::vector<Assignment> list = assignments_of(sweep, run);
  std::vector<bool> active(list.size(), true);
  std::vector<LocatedMessage> errors;
  // The base with the sweep's solver and the active overrides among the first `count`; an
  // override that apply_override() refuses is an error and is left out from then on.
  auto build = [&](std::size_t count) {
    DiagramSpec spec = base;
    apply_sweep_settings(spec, sweep);
    for (std::size_t i = 0; i < count; ++i) {
      if (!active[i]) continue;
      try {
        apply_override(spec, list[i].text);
      } catch (const DiagramError& e) {
        errors.emplace_back(list[i].source.name, e.message());
        active[i] = false;
      }
    }
    return spec;
  };
  for (std::size_t attempt = 0; attempt <= list.size(); ++attempt) {
    std::optional<DiagramError> error = compile_error(build(list.size()));
    if (!error) break;
    // The compiler locates an error in an overridden value at its --set ...
    std::optional<std::size_t> culprit;
    for (std::size_t i = 0; i < list.size() && !culprit; ++i)
      if (active[i] && error->where().line == 0 && error->where().file == "--set " + list[i].text)
        culprit = i;
    // ... or in the diagram (where a `$name` refers to an overridden diagram parameter): then
    // it is the override whose addition makes the compile fail.
    if (!culprit && !compile_error(build(0))) {
      for (std::size_t k = 0; k < list.size() && !culprit; ++k) {
        if (!active[k]) continue;
        if (auto first = compile_error(build(k + 1))) {
          culprit = k;
          error = first;
        }
      }
    }
    if (!culprit) {
      errors.emplace_back(run.location, error->message());
      break;
    }
    const OverrideSource& source = list[*culprit].source;
    // The compiler names the --set a value came from; here that is the sweep's value, where
    // the message is located.
    std::string message = error->message();
    const std::string note = " (the value comes from --set " + list[*culprit].text + ")";
    if (const auto at = message.find(note); at != std::string::npos) message.erase(at, note.size());
    errors.emplace_back(names_nothing(message, list[*culprit].text) ? source.name : source.value,
                        message);
    active[*culprit] = false;
  }
  return errors;
}

}  // namespace

std::vector<DiagramError> check_sweep(const SweepSpec& sweep, const SweepOptions& options) {
  // Loaded once; compiled here first, so that a broken base diagram is reported as itself.
  const DiagramSpec base = load_diagram_file(sweep.diagram);
  compile(base);
  // A run whose overrides leave the structure as it is needs only its blocks built (as the
  // sweep will run it); the others, and any with an error, are checked in full by check_run().
  const SweepModel model(sweep);
  std::optional<CompiledDiagram> structure;
  std::vector<DiagramError> errors;
  std::set<std::string> seen;
  for (const SweepRun* run : sweep_detail::shard_runs(sweep, options)) {
    try {
      const DiagramSpec spec = model.spec_of(*run);
      if (!structure) structure = compile(spec);
      if (instantiate(*structure, spec)) continue;
    } catch (const std::exception&) {
    }
    for (const auto& [where, message] : check_run(base, sweep, *run))
      if (seen.insert(where.str() + "\n" + message).second)
        errors.emplace_back(where, "run " + run->name + ": " + message);
  }
  return errors;
}

}  // namespace tandem
