/// hit_crossing: 1 in the base step that holds a crossing of `offset`, with the located time.

#include <algorithm>

#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Watches u cross `offset` (a zero crossing of u - offset, located inside the step). Output
/// `y` is 1 in the base step that holds a crossing (from the crossing to the step's end, and at
/// that tick) and 0 otherwise; `time` is the located time of the latest crossing (0 before the
/// first); `times` holds the located times of the first `keep` crossings (0 until each).
class HitCrossing final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("hit_crossing").summary("1 in the step where u crosses offset, and the located time");
    d.input("u", 1, "the watched signal").no_feedthrough();
    d.output("y", 1, "1 in the base step that holds a crossing, else 0");
    d.output("time", 1, "located time of the latest crossing, s (0 before the first)").unit("s");
    d.output("times", "keep", "located times of the first `keep` crossings, s (0 until each)")
        .unit("s");
    d.number("offset").default_value(0.0).doc("the level watched, in the units of u");
    d.string("direction")
        .one_of({"rising", "falling", "either"})
        .default_value("either")
        .doc("which crossings count");
    d.integer("keep").at_least(1).default_value(3).doc("how many crossing times `times` keeps");
    d.zero_crossing("crossing", CrossingDirection::kEither, "u - offset, in `direction`");
  }

  explicit HitCrossing(const Parameters& p)
      : offset_(p.number("offset")), keep_(p.integer("keep")) {
    p.configure(*this);
    const std::string direction = p.string("direction");
    direction_ = direction == "rising"    ? CrossingDirection::kRising
                 : direction == "falling" ? CrossingDirection::kFalling
                                          : CrossingDirection::kEither;
    set_output_width(2, keep_);
    declare_discrete_state(kTimes + keep_);
    declare_zero_crossings(1);
    set_sample_time(SampleTime::continuous());
  }

  CrossingDirection zero_crossing_direction(int) const override { return direction_; }
  void zero_crossings(const Context& c, double* g) const override {
    g[0] = c.scalar_input(0) - offset_;
  }
  void handle_event(const Context& c, const int*) const override {
    auto s = c.discrete_state();
    s(kHit) = 1.0;
    s(kTime) = c.time();
    const auto count = static_cast<int>(s(kCount));
    if (count < keep_) s(kTimes + count) = c.time();
    s(kCount) = count + 1;
  }
  void output(const Context& c) const override {
    const auto s = c.discrete_state();
    c.scalar_output(0) = s(kHit);
    c.scalar_output(1) = s(kTime);
    c.output(2) = s.segment(kTimes, keep_);
  }
  /// A new step begins: the crossings of the one before are over.
  void update(const Context& c) const override { c.discrete_state()(kHit) = 0.0; }

 private:
  static constexpr int kHit = 0, kTime = 1, kCount = 2, kTimes = 3;  ///< discrete state
  double offset_;
  int keep_;
  CrossingDirection direction_ = CrossingDirection::kEither;
};

TANDEM_REGISTER_BLOCK(HitCrossing)

}  // namespace tandem::blocks
