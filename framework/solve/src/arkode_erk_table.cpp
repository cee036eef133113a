#include "arkode_erk_table.hpp"

#include <cstdio>

// After <cstdio>: ARKODE's header uses FILE without including it.
#include <arkode/arkode_erkstep.h>

#include "tandem/error.hpp"

namespace tandem {

ButcherTable arkode_erk_table(int order) {
  int id = -1;
  switch (order) {
    case 2:
      id = ERKSTEP_DEFAULT_2;
      break;
    case 3:
      id = ERKSTEP_DEFAULT_3;
      break;
    case 4:
      id = ERKSTEP_DEFAULT_4;
      break;
    case 5:
      id = ERKSTEP_DEFAULT_5;
      break;
    case 6:
      id = ERKSTEP_DEFAULT_6;
      break;
    case 8:
      id = ERKSTEP_DEFAULT_8;
      break;
    default:
      throw RuntimeFailure("ARKODE has no explicit table of order " + std::to_string(order));
  }
  ARKodeButcherTable loaded = ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(id));
  if (loaded == nullptr || loaded->stages > ButcherTable::kMaxStages) {
    ARKodeButcherTable_Free(loaded);
    throw RuntimeFailure("cannot load ARKODE's explicit table of order " + std::to_string(order));
  }
  ButcherTable table;
  table.name = "arkode-erk";
  table.stages = loaded->stages;
  table.order = loaded->q;
  for (int i = 0; i < loaded->stages; ++i) {
    table.b[static_cast<std::size_t>(i)] = loaded->b[i];
    table.c[static_cast<std::size_t>(i)] = loaded->c[i];
    for (int j = 0; j < i; ++j)
      table.a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = loaded->A[i][j];
  }
  ARKodeButcherTable_Free(loaded);
  return table;
}

}  // namespace tandem
