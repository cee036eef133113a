#pragma once
// Explicit Runge-Kutta methods as Butcher tables: the fixed-step solvers ode1 to ode5, named and
// chosen as Simulink's fixed-step solvers are (the same method for each name). arkode-erk runs
// ARKODE's own tables through the same loop (arkode_erk_table.hpp).

#include <array>
#include <string_view>

namespace tandem {

/// An explicit Runge-Kutta method with at most kMaxStages stages: stage i is evaluated at
/// t + c[i] h with state x + h sum_{j<i} a[i][j] k_j, and the step is x + h sum_i b[i] k_i.
struct ButcherTable {
  static constexpr int kMaxStages = 13;  ///< Fehlberg's order-8 table, ARKODE's largest
  std::string_view name;                 ///< the solver method that selects it, e.g. "ode4"
  int stages = 0;
  int order = 0;
  std::array<std::array<double, kMaxStages>, kMaxStages> a{};
  std::array<double, kMaxStages> b{};
  std::array<double, kMaxStages> c{};
};

/// ode1: forward Euler, order 1.
inline constexpr ButcherTable kEuler{"ode1", 1, 1, {{{0}}}, {1.0}, {0.0}};

/// ode2: Heun's method (explicit trapezoidal rule), order 2.
inline constexpr ButcherTable kHeun{"ode2", 2, 2, {{{0}, {1.0}}}, {0.5, 0.5}, {0.0, 1.0}};

/// ode3: Bogacki-Shampine, the third-order solution of the 3(2) pair (1989), without its
/// error-estimating fourth stage.
inline constexpr ButcherTable kBogackiShampine{
    "ode3", 3, 3, {{{0}, {0.5}, {0.0, 0.75}}}, {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0}, {0.0, 0.5, 0.75}};

/// ode4: the classical fourth-order Runge-Kutta method.
inline constexpr ButcherTable kClassicRk4{"ode4",
                                          4,
                                          4,
                                          {{{0}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}}},
                                          {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
                                          {0.0, 0.5, 0.5, 1.0}};

/// ode5: Dormand-Prince, the fifth-order solution of the 5(4) pair (1980). Its seventh stage
/// only estimates the error (b7 = 0), so a fixed step needs six.
inline constexpr ButcherTable kDormandPrince{
    "ode5",
    6,
    5,
    {{{0},
      {1.0 / 5.0},
      {3.0 / 40.0, 9.0 / 40.0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0}}},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
    {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0}};

/// The fixed-step methods by name, ode1 to ode5.
inline constexpr std::array<const ButcherTable*, 5> kFixedStepTables = {
    &kEuler, &kHeun, &kBogackiShampine, &kClassicRk4, &kDormandPrince};

/// The table of method `name` (ode1..ode5), or nullptr.
inline const ButcherTable* find_butcher_table(std::string_view name) {
  for (const ButcherTable* table : kFixedStepTables)
    if (table->name == name) return table;
  return nullptr;
}

}  // namespace tandem
