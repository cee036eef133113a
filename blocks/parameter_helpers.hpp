#pragma once
/// Parameter declarations and checks shared by several blocks of the generic library: the
/// `x0`/`width` pair of the element-wise stateful blocks, vectors of integers (widths,
/// indices) and the [lower, upper] interval of the limiting blocks.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tandem/block_declaration.hpp"
#include "tandem/parameters.hpp"

namespace tandem::blocks {

using tandem::format_number;

/// Declares `x0` (the initial state, a vector; one value is broadcast) and `width` (the number
/// of elements, default the size of x0) of an element-wise stateful block.
inline void declare_initial_state(BlockDeclaration& d) {
  d.vector("x0").default_value(0.0).min_size(1).doc("initial state; one value is broadcast");
  d.integer("width").optional("size of x0").at_least(1).doc("number of elements");
}

/// The initial state given by `x0` and `width` (declare_initial_state). A scalar x0 is
/// broadcast to `width` elements; otherwise its size must be `width`.
inline Eigen::VectorXd initial_state(const Parameters& p) {
  const Eigen::VectorXd x0 = p.vector("x0");
  const int width = p.has("width") ? p.integer("width") : static_cast<int>(x0.size());
  if (x0.size() == 1) return Eigen::VectorXd::Constant(width, x0(0));
  if (x0.size() != width) {
    p.fail("x0", "has " + std::to_string(x0.size()) + " elements but width is " +
                     std::to_string(width) + " (give one value to broadcast it)");
  }
  return x0;
}

/// A vector parameter whose elements are integers (declared with at_least and min_size(1)).
inline std::vector<int> integer_vector(const Parameters& p, const std::string& name) {
  const Eigen::VectorXd values = p.vector(name);
  std::vector<int> result;
  result.reserve(static_cast<std::size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values(i);
    if (v != std::round(v) || std::abs(v) > std::numeric_limits<int>::max())
      p.fail(name, "element " + std::to_string(i) + " must be an integer, got " +
                       format_number(v));
    result.push_back(static_cast<int>(v));
  }
  return result;
}

/// Fails at `lower` if the interval [lower, upper] of a limiting block is empty.
inline void check_interval(const Parameters& p, double lower, double upper) {
  if (lower > upper)
    p.fail("lower", "lower (" + format_number(lower) + ") must not exceed upper (" +
                        format_number(upper) + ")");
}

}  // namespace tandem::blocks
