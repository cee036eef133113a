#pragma once
/// Parameter parsing shared by several blocks of the generic library: the `x0`/`width` pair of
/// the element-wise stateful blocks and vectors of integers (widths, indices).

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tandem/parameters.hpp"

namespace tandem::blocks {

/// A number as written in a message: shortest general form ("2", "1.5", "1e-06").
inline std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// The initial state given by `x0` (vector, default 0) and `width` (integer, default the size
/// of x0). A scalar x0 is broadcast to `width` elements; otherwise its size must be `width`.
inline Eigen::VectorXd initial_state(const Parameters& p) {
  const Eigen::VectorXd x0 = p.vector("x0", Eigen::VectorXd::Zero(1));
  if (x0.size() == 0) p.fail("x0", "must have at least one element");
  const int width = p.integer("width", static_cast<int>(x0.size()));
  if (width < 1) p.fail("width", "must be at least 1, got " + std::to_string(width));
  if (x0.size() == 1) return Eigen::VectorXd::Constant(width, x0(0));
  if (x0.size() != width) {
    p.fail("x0", "has " + std::to_string(x0.size()) + " elements but width is " +
                     std::to_string(width) + " (give one value to broadcast it)");
  }
  return x0;
}

/// A required vector parameter whose elements are all integers >= `minimum`.
inline std::vector<int> integer_vector(const Parameters& p, const std::string& name, int minimum) {
  const Eigen::VectorXd values = p.vector(name);
  if (values.size() == 0) p.fail(name, "must have at least one element");
  std::vector<int> result;
  result.reserve(static_cast<std::size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values(i);
    if (!std::isfinite(v) || v != std::round(v) || v < minimum ||
        v > std::numeric_limits<int>::max()) {
      p.fail(name, "element " + std::to_string(i) + " must be an integer >= " +
                       std::to_string(minimum) + ", got " + format_number(v));
    }
    result.push_back(static_cast<int>(v));
  }
  return result;
}

/// The required interval [`lower`, `upper`] of a limiting block; fails at `lower` if it is
/// empty.
inline std::pair<double, double> read_interval(const Parameters& p) {
  const double lower = p.number("lower"), upper = p.number("upper");
  if (lower > upper)
    p.fail("lower", "lower (" + format_number(lower) + ") must not exceed upper (" +
                        format_number(upper) + ")");
  return {lower, upper};
}

}  // namespace tandem::blocks
