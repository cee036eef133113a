/// mux: y = [u1; u2; ...; un], the concatenation of its inputs.

#include <numeric>
#include <string>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Concatenates its inputs into one vector.
/// Ports: inputs `u1` ... `un` (widths[i] each), output `y` (sum of widths).
/// Parameters: `widths` (vector of positive integers, one per input, required).
class Mux final : public Block {
 public:
  explicit Mux(const Parameters& p) : widths_(integer_vector(p, "widths", 1)) {
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      declare_input("u" + std::to_string(i + 1), widths_[i]);
    }
    declare_output("y", std::accumulate(widths_.begin(), widths_.end(), 0));
  }

  static BlockInfo info() {
    return {"mux",
            "y = concatenation of u1..un",
            {{"u1..un", "widths[i]", "parts"}},
            {{"y", "widths sum", "u1 followed by u2, ..."}},
            {{"widths", "vector", "", "width of each input, positive integers"}}};
  }

  void output(const Context& c) const override {
    auto y = c.output(0);
    Eigen::Index offset = 0;
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      y.segment(offset, widths_[i]) = c.input(static_cast<int>(i));
      offset += widths_[i];
    }
  }

 private:
  std::vector<int> widths_;
};

TANDEM_REGISTER_BLOCK(Mux)

}  // namespace tandem::blocks
