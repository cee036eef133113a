/// path_plan: the shared plan x_c,d of the dyad (paper section 3.4, Figure 8 "shared plan"),
/// a course through parking configurations whose reference advances with the table.

#include "course_progress.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The plan as a reference for inverse dynamics (eq. 24) and impedance (eq. 25): the course
/// point closest to the table, with the planned speed profile applied there (DESIGN.md,
/// "Progress"). Each leg ends in a parking configuration where the plan waits `dwell` s.
/// Ports: input `pose` (3: measured table pose phi rad, x m, y m); outputs `pose` (3: x_c,d),
/// `velocity` (3: rad/s, m/s), `acceleration` (3: rad/s^2, m/s^2), `progress` (1: m along the
/// course), `leg` (1: index of the current leg), `done` (1: 1 once the course is complete).
/// Parameters: `parking` (matrix, rows x m, y m, phi rad: start, the parking configurations
/// and back), `speed` (m/s), `acceleration` (m/s^2), `start_speed` (m/s), `dwell` (s),
/// `tolerance` (m).
class PathPlan final : public Block {
 public:
  explicit PathPlan(const Parameters& p) : path_(read_course(p)) {
    profile_.speed = p.number("speed", 0.5);
    profile_.acceleration = p.number("acceleration", 0.3);
    profile_.start_speed = p.number("start_speed", 0.05);
    dwell_ = p.number("dwell", 1.0);
    tolerance_ = p.number("tolerance", 0.03);
    if (profile_.speed <= 0) p.fail("speed", "must be positive");
    if (profile_.acceleration <= 0) p.fail("acceleration", "must be positive");
    if (profile_.start_speed <= 0 || profile_.start_speed > profile_.speed)
      p.fail("start_speed", "must be positive and at most speed");
    if (tolerance_ <= 0) p.fail("tolerance", "must be positive");
    if (dwell_ < 0) p.fail("dwell", "must not be negative");
    declare_input("pose", 3);
    declare_output("pose", 3);
    declare_output("velocity", 3);
    declare_output("acceleration", 3);
    declare_output("progress", 1);
    declare_output("leg", 1);
    declare_output("done", 1);
    declare_discrete_state(CourseProgress::kSize);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"path_plan",
            "shared plan through parking configurations, advancing with the table",
            {{"pose", "3", "measured table pose (phi, x, y)"}},
            {{"pose", "3", "desired pose x_c,d"},
             {"velocity", "3", "desired velocity"},
             {"acceleration", "3", "desired acceleration"},
             {"progress", "1", "distance along the course, m"},
             {"leg", "1", "current leg (0-based)"},
             {"done", "1", "1 once the course is complete"}},
            {{"parking", "matrix", "", "rows (x m, y m, phi rad): start, parkings, end"},
             {"speed", "number", "0.5", "cruise speed, m/s"},
             {"acceleration", "number", "0.3", "acceleration and deceleration, m/s^2"},
             {"start_speed", "number", "0.05", "planned speed when a leg starts, m/s"},
             {"dwell", "number", "1.0", "wait in each parking configuration, s"},
             {"tolerance", "number", "0.03", "distance to a leg's end that completes it, m"}}};
  }

  void initialize(const Context& c) const override { c.discrete_state().setZero(); }

  void output(const Context& c) const override {
    const auto state = c.discrete_state();
    const Vector3 pose = c.input(0);
    const auto r = CourseProgress::reference(path_, profile_, state, pose.tail<2>());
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
  double dwell_ = 1.0;
  double tolerance_ = 0.03;
};

TANDEM_REGISTER_BLOCK(PathPlan)

}  // namespace tandem::phri
