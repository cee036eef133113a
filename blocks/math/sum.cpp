/// sum: y = sum of sign_i u_i, one input per character of `signs`.

#include <array>
#include <string>
#include <vector>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Adds and subtracts its inputs element-wise; all inputs and the output have one width.
class Sum final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("sum").summary("y = sum of sign_i u_i, element-wise");
    d.inputs("u", "w", "one input per sign");
    d.output("y", kInheritedWidth, "signed sum");
    d.string("signs").default_value("++").doc("one + or - per input, e.g. \"+-\" for u1 - u2");
  }

  explicit Sum(const Parameters& p) {
    p.configure(*this);
    const std::string signs = p.string("signs");
    if (signs.empty()) p.fail("signs", "must have at least one character (+ or -)");
    for (std::size_t i = 0; i < signs.size(); ++i) {
      if (signs[i] != '+' && signs[i] != '-') {
        p.fail("signs", "may contain only '+' and '-', got '" + std::string(1, signs[i]) +
                            "' at character " + std::to_string(i + 1) + " of \"" + signs + "\"");
      }
      signs_.push_back(signs[i] == '+' ? 1.0 : -1.0);
    }
    declare_input_family(static_cast<int>(signs_.size()));
    count_ = signs_.size();
    for (std::size_t i = 0; i < count_ && i < kInlineSigns; ++i) inline_signs_[i] = signs_[i];
  }

  void output(const Context& c) const override {
    if (c.input_width(0) == 1 && signs_.size() <= kInlineSigns) {
      double y = inline_signs_[0] * c.scalar_input(0);
      for (std::size_t i = 1; i < count_; ++i)
        y += inline_signs_[i] * c.scalar_input(static_cast<int>(i));
      c.scalar_output(0) = y;
    } else {
      output_vector(c);
    }
  }

  bool scalar_operation(ScalarOperation& operation) const override {
    operation.kind = ScalarOperation::Kind::kSignedSum;
    operation.signs = signs_.data();
    operation.input_count = static_cast<int>(signs_.size());
    return true;
  }

 private:
  static constexpr std::size_t kInlineSigns = 8;

  // Out of line, so that the scalar path above needs no register saves of Eigen's loops.
  [[gnu::noinline]] void output_vector(const Context& c) const {
    auto y = c.output(0);
    y = signs_[0] * c.input(0);
    for (std::size_t i = 1; i < signs_.size(); ++i) {
      if (signs_[i] > 0.0) {
        y += c.input(static_cast<int>(i));
      } else {
        y -= c.input(static_cast<int>(i));
      }
    }
  }

  // The step loop's members first, next to the vtable pointer (one cache line).
  /// The first signs, inside the block: a chain of sums then reads no other memory.
  std::array<double, kInlineSigns> inline_signs_{};
  std::size_t count_ = 0;
  std::vector<double> signs_;  ///< +1 or -1 per input
};

TANDEM_REGISTER_BLOCK(Sum)

}  // namespace tandem::blocks
