/// product: y = u1 * u2 * ... * u_count, element-wise.

#include <string>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Multiplies its inputs element-wise; all inputs and the output have one width.
/// Ports: inputs `u1` ... `u<count>` (w each), output `y` (w).
/// Parameters: `count` (integer >= 1, default 2).
class Product final : public Block {
 public:
  explicit Product(const Parameters& p) : count_(p.integer("count", 2)) {
    if (count_ < 1) p.fail("count", "must be at least 1, got " + std::to_string(count_));
    for (int i = 0; i < count_; ++i) declare_input("u" + std::to_string(i + 1));
    declare_output("y");
  }

  static BlockInfo info() {
    return {"product",
            "y = u1 u2 ... u_count, element-wise",
            {{"u1..u_count", "w", "factors"}},
            {{"y", "w", "element-wise product"}},
            {{"count", "integer", "2", "number of inputs"}}};
  }

  void output(const Context& c) const override {
    auto y = c.output(0);
    y = c.input(0);
    for (int i = 1; i < count_; ++i) y.array() *= c.input(i).array();
  }

 private:
  int count_;
};

TANDEM_REGISTER_BLOCK(Product)

}  // namespace tandem::blocks
