/// path_plan: the shared plan x_c,d of the dyad (paper section 3.4, Figure 8 "shared plan"),
/// a course through parking configurations whose reference advances with the table.

#include "course_progress.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The plan as a reference for inverse dynamics (eq. 24) and impedance (eq. 25): the course
/// point closest to the table, with the planned speed profile applied there (docs/design.md,
/// "Progress"). Each leg ends in a parking configuration where the plan waits `dwell` s.
/// The input feeds through (the reference depends on where the table is). Discrete at the
/// base rate; the progress along the course is discrete state (CourseProgress).
class PathPlan final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("path_plan")
        .summary("shared plan through parking configurations, advancing with the table");
    d.input("pose", 3, "measured table pose (phi rad, x m, y m)");
    d.output("pose", 3, "desired pose x_c,d (rad, m, m)").unit("rad, m, m");
    d.output("velocity", 3, "desired velocity (rad/s, m/s, m/s)").unit("rad/s, m/s, m/s");
    d.output("acceleration", 3, "desired acceleration (rad/s^2, m/s^2, m/s^2)")
        .unit("rad/s^2, m/s^2, m/s^2");
    d.output("progress", 1, "distance along the course (m)").unit("m");
    d.output("leg", 1, "current leg (0-based)");
    d.output("done", 1, "1 once the course is complete");
    declare_course(d);
  }

  explicit PathPlan(const Parameters& p)
      : path_(read_course(p)),
        profile_(read_speed_profile(p)),
        dwell_(p.number("dwell")),
        tolerance_(p.number("tolerance")) {
    p.configure(*this);
    declare_discrete_state(CourseProgress::kSize);
    set_sample_time(SampleTime::discrete());
  }

  void initialize(const Context& c) const override { c.discrete_state().setZero(); }

  void output(const Context& c) const override {
    const auto state = c.discrete_state();
    const Vector3 pose = c.input(0);
    const auto r = CourseProgress::reference(path_, profile_, state, pose.tail<2>(), c.period());
    c.output(0) = r.pose;
    c.output(1) = r.velocity;
    c.output(2) = r.acceleration;
    c.output(3)(0) = CourseProgress::distance(path_, state);
    c.output(4)(0) = state(CourseProgress::kLeg);
    c.output(5)(0) = state(CourseProgress::kDone);
  }

  void update(const Context& c) const override {
    auto state = c.discrete_state();
    const Vector3 pose = c.input(0);
    CourseProgress::advance(path_, state, pose.tail<2>(), tolerance_, dwell_, c.period());
  }

 private:
  CoursePath path_;
  SpeedProfile profile_;
  double dwell_;      ///< s
  double tolerance_;  ///< m
};

TANDEM_REGISTER_BLOCK(PathPlan)

}  // namespace tandem::phri
