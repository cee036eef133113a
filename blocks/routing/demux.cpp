/// demux: splits u into consecutive parts y1, y2, ..., yn.

#include <numeric>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Splits its input into consecutive parts: y1 is the first widths[0] elements, and so on.
class Demux final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("demux").summary("splits u into y1..yn of the given widths");
    d.input("u", "widths sum", "input");
    d.outputs("y", "widths[i]", "consecutive parts of u, y1 first");
    d.vector("widths").at_least(1).min_size(1).doc("width of each output, positive integers");
  }

  explicit Demux(const Parameters& p) : widths_(integer_vector(p, "widths")) {
    p.configure(*this);
    set_input_width(0, std::accumulate(widths_.begin(), widths_.end(), 0));
    declare_output_family(static_cast<int>(widths_.size()));
    for (std::size_t i = 0; i < widths_.size(); ++i)
      set_output_width(static_cast<int>(i), widths_[i]);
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
