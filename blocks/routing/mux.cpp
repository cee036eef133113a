/// mux: y = [u1; u2; ...; un], the concatenation of its inputs.

#include <numeric>
#include <string>
#include <vector>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Concatenates its inputs into one vector.
class Mux final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("mux").summary("y = concatenation of u1..un");
    d.inputs("u", "widths[i]", "parts, u1 first");
    d.output("y", "widths sum", "u1 followed by u2, ...");
    d.vector("widths").at_least(1).min_size(1).doc("width of each input, positive integers");
  }

  explicit Mux(const Parameters& p) : widths_(integer_vector(p, "widths")) {
    p.configure(*this);
    declare_input_family(static_cast<int>(widths_.size()));
    for (std::size_t i = 0; i < widths_.size(); ++i)
      set_input_width(static_cast<int>(i), widths_[i]);
    set_output_width(0, std::accumulate(widths_.begin(), widths_.end(), 0));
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
