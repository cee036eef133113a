/// effort_metrics: the quantitative measures of the paper's user study (section 6.1), reported
/// at the end of a run: completion time, mean forces, work of each agent and on the table,
/// amount of disagreement (ADI) and the histogram of the policy parameter alpha.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Accumulates the measures of section 6.1 over a trial and reports them (Block::report).
///
/// Each sample k (at the block's period h, time t_k) stands for the interval [t_k, t_k + h)
/// (rectangle rule). The forces (human, robot measured, robot applied) are first low-pass
/// filtered, first order at `cutoff`,
/// discretised exactly for a held input: y[k] = p y[k-1] + (1 - p) u[k], p = exp(-2 pi cutoff
/// h), with y[0] = u[0] (no start-up transient). Velocities and alpha are used unfiltered.
/// Samples with t_k < `discard` (the first 300 ms) and from the first sample at which `done` is
/// nonzero on are not accumulated; the accumulated time T_acc is the sum of h over the rest.
///
/// Reported entries:
/// - `completion_time` (s): t_k of the first sample with `done` nonzero, else the end of the
///   last sample seen (t_last + h, i.e. the time the run reached).
/// - `human_mean_force`, `robot_mean_force` (N): (1 / T_acc) sum |f_i| h with f_1 the human's
///   force and f_2 the robot's planar force (fx, fy) (section 6.1.2).
/// - `human_work`, `robot_work` (J): W_i = sum |f_i . x_i'| h with x_i' the planar velocity of
///   agent i's grasp point, G_i^T x_c' (eq. 5); the robot's torque is not an applied wrench
///   component (B_2 = [0 1 0; 0 0 1]) and does not count.
/// - `table_work` (J): sum |u_c . x_c'| h with u_c = G_1 f_1 + G_2 u_2,m (eq. 3; G_2 the full
///   grasp matrix, the measured wrench includes the torque the grasp transmits).
/// - `adi` (N s): the amount of disagreement of section 6.1.3, on the partners' *applied*
///   wrenches (6.1.3 writes u~_1,y^C and u~_2,y^C without the subscript m of the measured
///   wrenches of 6.1.2, and 7.1.3 "we consider only the signs of the applied wrenches"):
///   sum |u_I| h, u_I from u_1,y^C = (R^T f_1)_y and u_2,y^C = (R^T a_2)_y with a_2 the
///   robot's applied force u~_2 of its effort-role behaviour (input `robot_applied`; section 4:
///   "the robot's applied wrench u~_2 reflects the robot's voluntary contribution to the task
///   effort"); when their signs differ |u_I| = min(|u_1,y^C|, |u_2,y^C|), else 0; |u_I| below
///   `disagreement_threshold` counts as 0. The human's applied force is its force at the
///   handle, which the paper measured with a wrench sensor there; the `human` input is both.
/// - `adi_measured` (N s): the same sum with the robot's measured wrench f_2 (input `robot`)
///   for a_2. Not the paper's measure: under minimum robot effort (alpha = -1, u~_2,y^C = 0)
///   the measured wrench is the robot's rendered admittance -(M_r x_2'' + D_r x_2') (eq. 21),
///   which opposes every motion and so counts as disagreement.
/// - `alpha_histogram` (`bins` values): fraction of T_acc that alpha spent in each of `bins`
///   equal bins over [-1, 1] (bin j = [-1 + j w, -1 + (j + 1) w), w = 2 / bins; alpha = 1 and
///   values outside [-1, 1] go to the end bins); sums to 1.
/// With T_acc = 0 the means and the histogram are 0.
///
/// None of the inputs is direct feed-through (the block has no outputs). Discrete at the base
/// rate; every accumulator is discrete state.
class EffortMetrics final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("effort_metrics")
        .summary("section 6.1 measures: completion time, mean forces, work, ADI, alpha histogram");
    d.input("human", 2, "human's measured force u_1,m (N), inertial").no_feedthrough();
    d.input("robot", 3, "robot's measured wrench u_2,m (N m, N, N), inertial").no_feedthrough();
    d.input("pose", 3, "table pose x_c (rad, m, m)").no_feedthrough();
    d.input("velocity", 3, "table velocity x_c' (rad/s, m/s, m/s)").no_feedthrough();
    d.input("alpha", 1, "policy parameter alpha in [-1, 1]").no_feedthrough();
    d.input("done", 1, "nonzero once the task is complete").no_feedthrough();
    d.input("robot_applied", 2, "robot's applied force u~_2 of the effort-role behaviour (N)")
        .no_feedthrough();
    declare_grasp_human(d);
    declare_grasp_robot(d);
    d.parameter("cutoff", &EffortMetrics::cutoff_)
        .default_value(15.0)
        .unit("Hz")
        .positive()
        .doc("cutoff of the first-order force filter");
    d.parameter("discard", &EffortMetrics::discard_)
        .default_value(0.3)
        .unit("s")
        .non_negative()
        .doc("data before this time is not accumulated");
    d.parameter("disagreement_threshold", &EffortMetrics::threshold_)
        .default_value(1.0)
        .unit("N")
        .non_negative()
        .doc("|u_I| below this is no disagreement");
    d.parameter("bins", &EffortMetrics::bins_)
        .default_value(20)
        .at_least(1)
        .doc("number of bins of the alpha histogram over [-1, 1]");
  }

  explicit EffortMetrics(const Parameters& p)
      : grasp_human_(read_grasp_human(p)), grasp_robot_(read_grasp_robot(p)) {
    p.configure(*this);
    declare_discrete_state(kHistogram + bins_);
    set_sample_time(SampleTime::discrete());
  }

  void initialize(const Context& c) const override { c.discrete_state().setZero(); }

  void output(const Context&) const override {}

  void update(const Context& c) const override {
    auto s = c.discrete_state();
    const double t = c.time();
    const double h = c.period();
    // Filter the forces.
    if (s(kStarted) == 0.0) {
      s.segment<2>(kHumanFilter) = c.input(0);
      s.segment<3>(kRobotFilter) = c.input(1);
      s.segment<2>(kAppliedFilter) = c.input(6);
      s(kStarted) = 1.0;
    } else {
      const double gain = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_ * h);
      s.segment<2>(kHumanFilter) += gain * (c.input(0) - s.segment<2>(kHumanFilter));
      s.segment<3>(kRobotFilter) += gain * (c.input(1) - s.segment<3>(kRobotFilter));
      s.segment<2>(kAppliedFilter) += gain * (c.input(6) - s.segment<2>(kAppliedFilter));
    }
    s(kLastTime) = t + h;
    if (s(kDone) != 0.0) return;
    if (c.input(5)(0) != 0.0) {
      s(kDone) = 1.0;
      s(kCompletion) = t;
      return;
    }
    if (t < discard_ - 1.0e-6 * h) return;

    const Vector2 human = s.segment<2>(kHumanFilter);
    const Vector3 robot = s.segment<3>(kRobotFilter);
    const Vector2 robot_force = robot.tail<2>();
    const Vector2 robot_applied = s.segment<2>(kAppliedFilter);
    const Vector3 pose = c.input(2);
    const Vector3 velocity = c.input(3);
    const double phi = pose(0);

    const Vector2 human_velocity = grasp_velocity(pose, velocity, grasp_human_).tail<2>();
    const Vector2 robot_velocity = grasp_velocity(pose, velocity, grasp_robot_).tail<2>();
    const Vector3 external = partial_grasp_matrix(phi, grasp_human_) * human +
                             full_grasp_matrix(phi, grasp_robot_) * robot;

    const Matrix2 rt = rotation(phi).transpose();
    const double human_y = (rt * human)(1);
    const double interactive = interactive_force(human_y, (rt * robot_applied)(1));
    const double interactive_measured = interactive_force(human_y, (rt * robot_force)(1));

    const double alpha = c.input(4)(0);
    const int bin =
        std::clamp(static_cast<int>(std::floor((alpha + 1.0) / 2.0 * bins_)), 0, bins_ - 1);

    s(kDuration) += h;
    s(kHumanForce) += human.norm() * h;
    s(kRobotForce) += robot_force.norm() * h;
    s(kHumanWork) += std::abs(human.dot(human_velocity)) * h;
    s(kRobotWork) += std::abs(robot_force.dot(robot_velocity)) * h;
    s(kTableWork) += std::abs(external.dot(velocity)) * h;
    s(kAdi) += interactive * h;
    s(kAdiMeasured) += interactive_measured * h;
    s(kHistogram + bin) += h;
  }

  void report(const Context& c, Report& report) const override {
    const auto s = c.discrete_state();
    const double duration = s(kDuration);
    const double scale = duration > 0.0 ? 1.0 / duration : 0.0;
    report.push_back({"completion_time", {s(kDone) != 0.0 ? s(kCompletion) : s(kLastTime)}});
    report.push_back({"human_mean_force", {s(kHumanForce) * scale}});
    report.push_back({"robot_mean_force", {s(kRobotForce) * scale}});
    report.push_back({"human_work", {s(kHumanWork)}});
    report.push_back({"robot_work", {s(kRobotWork)}});
    report.push_back({"table_work", {s(kTableWork)}});
    report.push_back({"adi", {s(kAdi)}});
    report.push_back({"adi_measured", {s(kAdiMeasured)}});
    ReportEntry histogram{"alpha_histogram", std::vector<double>(static_cast<std::size_t>(bins_))};
    for (int j = 0; j < bins_; ++j)
      histogram.values[static_cast<std::size_t>(j)] = s(kHistogram + j) * scale;
    report.push_back(std::move(histogram));
  }

 private:
  /// Layout of the discrete state.
  enum Slot : int {
    kHumanFilter = 0,     ///< 2: filtered human force, N
    kRobotFilter = 2,     ///< 3: filtered robot wrench, N m, N, N
    kStarted = 5,         ///< 1 once the filter holds a sample
    kDone = 6,            ///< 1 once `done` was nonzero
    kCompletion = 7,      ///< time `done` first was nonzero, s
    kLastTime = 8,        ///< end of the last sample seen, s
    kDuration = 9,        ///< accumulated time T_acc, s
    kHumanForce = 10,     ///< integral of |f_1|, N s
    kRobotForce = 11,     ///< integral of |f_2|, N s
    kHumanWork = 12,      ///< J
    kRobotWork = 13,      ///< J
    kTableWork = 14,      ///< J
    kAdi = 15,            ///< N s, on the applied wrenches
    kAdiMeasured = 16,    ///< N s, on the robot's measured wrench
    kAppliedFilter = 17,  ///< 2: filtered robot applied force, N
    kHistogram = 19,      ///< bins: time alpha spent in each bin, s
  };

  static int sign(double v) { return (v > 0.0) - (v < 0.0); }

  /// |u_I| of section 6.1.3 for the partners' forces along y^C (N): the smaller magnitude
  /// when their signs differ, else 0; below the threshold, 0.
  double interactive_force(double human_y, double robot_y) const {
    if (sign(human_y) == sign(robot_y)) return 0.0;
    const double magnitude = std::min(std::abs(human_y), std::abs(robot_y));
    return magnitude < threshold_ ? 0.0 : magnitude;
  }

  Vector2 grasp_human_;  ///< r_1c, m
  Vector2 grasp_robot_;  ///< r_2c, m
  double cutoff_;        ///< Hz
  double discard_;       ///< s
  double threshold_;     ///< N
  int bins_;
};

TANDEM_REGISTER_BLOCK(EffortMetrics)

}  // namespace tandem::phri
