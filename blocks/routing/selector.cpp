/// selector: y[i] = u[indices[i]], picks (and may repeat or reorder) elements of its input.

#include <algorithm>
#include <span>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Picks elements of its input by 0-based index. The input width comes from the wiring; an
/// index at or beyond it is rejected when widths are resolved.
/// Ports: input `u` (w, inherited), output `y` (number of indices).
/// Parameters: `indices` (vector of integers >= 0, required).
class Selector final : public Block {
 public:
  explicit Selector(const Parameters& p)
      : indices_(integer_vector(p, "indices", 0)),
        max_index_(*std::max_element(indices_.begin(), indices_.end())) {
    declare_input("u");
    declare_output("y", static_cast<int>(indices_.size()));
  }

  static BlockInfo info() {
    return {"selector",
            "y[i] = u[indices[i]], 0-based",
            {{"u", "w", "input"}},
            {{"y", "number of indices", "selected elements"}},
            {{"indices", "vector", "", "0-based indices into u, each < width of u"}}};
  }

  /// The input width is not determined by the output; once it is known, every index must be
  /// below it.
  bool infer_widths(std::span<int> inputs, std::span<int> outputs) const override {
    (void)outputs;
    if (inputs[0] == kInheritedWidth) return true;
    return max_index_ < inputs[0];
  }

  void output(const Context& c) const override {
    const auto u = c.input(0);
    auto y = c.output(0);
    for (std::size_t i = 0; i < indices_.size(); ++i) {
      y(static_cast<Eigen::Index>(i)) = u(indices_[i]);
    }
  }

 private:
  std::vector<int> indices_;
  int max_index_;
};

TANDEM_REGISTER_BLOCK(Selector)

}  // namespace tandem::blocks
