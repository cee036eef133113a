#pragma once
// ARKODE's explicit Runge-Kutta tables, as ERKStep picks them by order, for tandem's own
// fixed-step loop: `arkode-erk` gives ERKStep's trajectories (to rounding) without ERKStep's
// per-step overhead and without restarts when held inputs jump.

#include "butcher_table.hpp"

namespace tandem {

/// The table ERKStep uses by default for `order` (2: Heun-Euler, 3: Bogacki-Shampine,
/// 4: Zonneveld, 5: Cash-Karp, 6: Verner, 8: Fehlberg), its method weights b (not the
/// embedding's). Throws RuntimeFailure for an order ARKODE has no table of.
ButcherTable arkode_erk_table(int order);

}  // namespace tandem
