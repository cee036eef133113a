/// demux: splits u into consecutive parts y1, y2, ..., yn.

#include <numeric>
#include <string>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Splits its input into consecutive parts: y1 is the first widths[0] elements, and so on.
/// Ports: input `u` (sum of widths), outputs `y1` ... `yn` (widths[i] each).
/// Parameters: `widths` (vector of positive integers, one per output, required).
class Demux final : public Block {
 public:
  explicit Demux(const Parameters& p) : widths_(integer_vector(p, "widths", 1)) {
    declare_input("u", std::accumulate(widths_.begin(), widths_.end(), 0));
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      declare_output("y" + std::to_string(i + 1), widths_[i]);
    }
  }

  static BlockInfo info() {
    return {"demux",
            "splits u into y1..yn of the given widths",
            {{"u", "widths sum", "input"}},
            {{"y1..yn", "widths[i]", "consecutive parts of u"}},
            {{"widths", "vector", "", "width of each output, positive integers"}}};
  }

  void output(const Context& c) const override {
    const auto u = c.input(0);
    Eigen::Index offset = 0;
    for (std::size_t i = 0; i < widths_.size(); ++i) {
      c.output(static_cast<int>(i)) = u.segment(offset, widths_[i]);
      offset += widths_[i];
    }
  }

 private:
  std::vector<int> widths_;
};

TANDEM_REGISTER_BLOCK(Demux)

}  // namespace tandem::blocks
