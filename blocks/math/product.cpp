/// product: y = u1 * u2 * ... * u_count, element-wise.

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Multiplies its inputs element-wise; all inputs and the output have one width.
class Product final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("product").summary("y = u1 u2 ... u_count, element-wise");
    d.inputs("u", "w", "factors, one per count");
    d.output("y", kInheritedWidth, "element-wise product");
    d.parameter("count", &Product::count_).default_value(2).at_least(1).doc("number of inputs");
  }

  explicit Product(const Parameters& p) {
    p.configure(*this);
    declare_input_family(count_);
  }

  void output(const Context& c) const override {
    if (c.input_width(0) == 1) {
      double y = c.scalar_input(0);
      for (int i = 1; i < count_; ++i) y *= c.scalar_input(i);
      c.scalar_output(0) = y;
      return;
    }
    auto y = c.output(0);
    y = c.input(0);
    for (int i = 1; i < count_; ++i) y.array() *= c.input(i).array();
  }

  bool scalar_operation(ScalarOperation& operation) const override {
    operation.kind = ScalarOperation::Kind::kProduct;
    operation.input_count = count_;
    return true;
  }

 private:
  int count_ = 2;
};

TANDEM_REGISTER_BLOCK(Product)

}  // namespace tandem::blocks
