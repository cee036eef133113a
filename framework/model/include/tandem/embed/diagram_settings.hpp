#pragma once
/// A diagram's own settings, declared once with the machinery of block parameters (kinds,
/// defaults, units, bounds, docs): the base rate and the duration, and the `solver:` section
/// (the methods tandem has; method, rtol, atol, order, substeps, max_steps). The loader's
/// checks (a file, the builder, `--solver`, `--set solver.KEY`, a sweep's `solver:`), the
/// diagram schema and the MAT header's solver description all read them. The metrics' options
/// are the `metric` block's own declared parameters.

#include <string>
#include <string_view>
#include <vector>

#include "tandem/block_declaration.hpp"
#include "tandem/embed/diagram_spec.hpp"

namespace tandem {

/// One solver method.
struct SolverMethod {
  std::string name;                   ///< as written in `method:`
  std::string doc;                    ///< what it is and when to pick it
  std::vector<std::string> settings;  ///< the settings it reads besides `method`
  std::vector<int> orders;            ///< the orders it has, if it reads `order`
};

/// The methods, in the order the docs list them: ode1..ode5, arkode-erk, arkode-esdirk,
/// cvode-bdf.
const std::vector<SolverMethod>& solver_methods();
/// The method called `name`, or nullptr.
const SolverMethod* find_solver_method(std::string_view name);

/// The diagram's top-level settings as a declaration (type name "diagram"): `rate` (Hz) and
/// `duration` (s), with DiagramSpec's defaults.
const BlockDeclaration& diagram_declaration();

/// The settings of `solver:` as a declaration (type name "solver"); the defaults are
/// SolverSpec's.
const BlockDeclaration& solver_declaration();

/// The solver in words, as a MAT log's header and a run's summary give it: the method and the
/// settings it reads that are not their defaults, e.g. `ode4`, `ode4 substeps 2`,
/// `arkode-erk order 4`, `cvode-bdf rtol 1e-8 atol 1e-10` (exponents without leading zeros).
std::string solver_description(const SolverSpec& solver);

}  // namespace tandem
