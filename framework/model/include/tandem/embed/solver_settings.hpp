#pragma once
/// The `solver:` section's settings, declared once: the methods tandem has, and the settings
/// (method, rtol, atol, order, substeps, max_steps) declared as block parameters are, with
/// their kinds, defaults, bounds and docs. The loader's checks (`solver:`, `--solver`,
/// `--set solver.KEY`, a sweep's `solver:`), the diagram schema, `tandem blocks`-style docs and
/// the MAT header's solver description all read them.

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

/// The settings of `solver:` as a declaration (type name "solver"); the defaults are
/// SolverSpec's.
const BlockDeclaration& solver_declaration();

/// The solver in words, as a MAT log's header and a run's summary give it: the method and the
/// settings it reads that are not their defaults, e.g. `ode4`, `ode4 substeps 2`,
/// `arkode-erk order 4`, `cvode-bdf rtol 1e-8 atol 1e-10` (exponents without leading zeros).
std::string solver_description(const SolverSpec& solver);

}  // namespace tandem
