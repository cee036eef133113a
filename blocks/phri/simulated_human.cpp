/// simulated_human: the human partner of the dyad, a model that knows the shared plan but has
/// its own preferred speed, a reaction delay, limited force bandwidth, force noise and episodes
/// of disagreement (DESIGN.md, "The simulated human").

#include <cmath>
#include <cstdint>
#include <random>

#include "course_progress.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The human's applied force at its grasp (ũ_1 of eq. 10, inertial frame).
///
/// The human sees the table as it was `reaction_delay` s ago, finds where it is on the course
/// (the same course as the robot's plan) and wants its own grasp point to move along the course
/// at its own preferred speed profile: f = K (x_1,d - x_1)_across + D (x_1,d' - x_1') + noise,
/// with x_1,d the course point's grasp position (eq. 4), x_1,d' its velocity at the human's
/// speed, and (.)_across the component across the course. The intention (x_1,d, x_1,d') comes
/// from the delayed percept; the impedance K, D acts on the hand as it is now, because the
/// arm's stiffness and damping are mechanical and need no reaction time (a delayed stiffness
/// would make the model oscillate, which people carrying a table do not). The force is limited
/// to `max_force` and passed through a first-order low-pass at `bandwidth`. During a disagreement
/// episode (Poisson arrivals at `disagreement_rate`, lasting `disagreement_duration` x U(0.5, 1.5))
/// the human wants to stop: x_1,d' = 0, so it brakes the table against the plan. Determinism: the
/// noise and the episodes come from a generator seeded with `seed` when the run is initialised; it
/// lives in the block (as a mutable member, not in the context's doubles) and is reseeded by every
/// initialize(), so the same seed gives the same run. The course and the speed profile are
/// declared as path_plan's (declare_course), but the profile here is the human's own
/// preferred one. The model is sampled at `rate` (its own period, 1 / rate); a delay is a
/// whole number of those periods, kept in a ring buffer of the discrete state. The inputs
/// act only through the state (no direct feed-through).
class SimulatedHuman final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("simulated_human")
        .summary("human partner: plan-aware impedance with delay, bandwidth, noise, disagreement");
    d.input("pose", 3, "table pose (rad, m, m)").no_feedthrough();
    d.input("velocity", 3, "table velocity (rad/s, m/s, m/s)").no_feedthrough();
    d.output("force", 2, "applied force at the human's grasp (N), inertial");
    declare_course(d);
    d.parameter("reaction_delay", &SimulatedHuman::delay_)
        .default_value(0.15)
        .unit("s")
        .non_negative()
        .doc("age of the percept the intention comes from");
    d.parameter("bandwidth", &SimulatedHuman::bandwidth_)
        .default_value(3.0)
        .unit("Hz")
        .positive()
        .doc("cutoff of the first-order low-pass of the force");
    d.parameter("noise", &SimulatedHuman::noise_)
        .default_value(1.5)
        .unit("N")
        .non_negative()
        .doc("standard deviation of the filtered force noise, per axis");
    d.parameter("stiffness", &SimulatedHuman::stiffness_)
        .default_value(300.0)
        .unit("N/m")
        .doc("arm stiffness K, across the course");
    d.parameter("damping", &SimulatedHuman::damping_)
        .default_value(80.0)
        .unit("N s/m")
        .doc("arm damping D");
    d.parameter("max_force", &SimulatedHuman::max_force_)
        .default_value(80.0)
        .unit("N")
        .positive()
        .doc("limit of the force's magnitude");
    d.parameter("disagreement_rate", &SimulatedHuman::disagreement_rate_)
        .default_value(0.05)
        .unit("1/s")
        .doc("mean number of disagreement episodes per second (Poisson arrivals)");
    d.parameter("disagreement_duration", &SimulatedHuman::disagreement_duration_)
        .default_value(1.5)
        .unit("s")
        .doc("mean length of an episode");
    d.integer("seed").default_value(1).doc("seed of the noise and the episodes");
    d.parameter("rate", &SimulatedHuman::rate_)
        .default_value(1000.0)
        .unit("Hz")
        .positive()
        .doc("sampling rate of the model");
    declare_grasp_human(d);
  }

  explicit SimulatedHuman(const Parameters& p)
      : path_(read_course(p)),
        profile_(read_speed_profile(p)),
        grasp_(read_grasp_human(p)),
        dwell_(p.number("dwell")),
        tolerance_(p.number("tolerance")),
        seed_(static_cast<std::uint64_t>(p.integer("seed"))) {
    p.configure(*this);
    delay_ticks_ = static_cast<int>(std::lround(delay_ * rate_));
    const double step = 1.0 / rate_;
    smoothing_ = 1.0 - std::exp(-2.0 * M_PI * bandwidth_ * step);
    // White noise of this deviation has, after the low-pass, the requested deviation.
    white_noise_ = noise_ * std::sqrt((2.0 - smoothing_) / smoothing_);
    declare_discrete_state(kRing + 6 * (delay_ticks_ + 1));
    set_sample_time(SampleTime::discrete(step));
  }

  void initialize(const Context& c) const override {
    auto state = c.discrete_state();
    state.setZero();
    state(kRingFilled) = 0.0;
    generator_.seed(seed_);
  }

  void output(const Context& c) const override {
    c.output(0) = c.discrete_state().segment<2>(kFilter);
  }

  void update(const Context& c) const override {
    auto state = c.discrete_state();
    const double step = 1.0 / rate_;
    // Push the current observation; read the one delay_ticks_ old.
    const int slots = delay_ticks_ + 1;
    const int head = static_cast<int>(state(kRingHead));
    state.segment<3>(kRing + 6 * head) = c.input(0);
    state.segment<3>(kRing + 6 * head + 3) = c.input(1);
    const int filled = static_cast<int>(state(kRingFilled));
    const int age = std::min(filled, delay_ticks_);
    const int slot = ((head - age) % slots + slots) % slots;
    state(kRingHead) = (head + 1) % slots;
    state(kRingFilled) = std::min(filled + 1, delay_ticks_);
    const Vector3 pose = state.segment<3>(kRing + 6 * slot);

    auto progress = state.segment<CourseProgress::kSize>(kProgress);
    const auto reference =
        CourseProgress::reference(path_, profile_, progress, Vector2(pose.tail<2>()));
    CourseProgress::advance(path_, progress, pose.tail<2>(), tolerance_, dwell_, step);

    // Disagreement episodes.
    if (state(kEpisodeLeft) > 0.0) {
      state(kEpisodeLeft) -= step;
    } else if (uniform() < disagreement_rate_ * step) {
      state(kEpisodeLeft) = disagreement_duration_ * (0.5 + uniform());
    }
    const bool disagreeing = state(kEpisodeLeft) > 0.0;

    // Intention from the delayed percept; the arm's impedance acts on the hand as it is now
    // (muscle stiffness and damping need no reaction time). Only the error across the course
    // is corrected by stiffness: along it, the human drives by speed, through the damping.
    const Vector2 target = grasp_position(reference.pose, grasp_);
    const Vector2 target_velocity =
        disagreeing ? Vector2::Zero()
                    : Vector2(grasp_velocity(reference.pose, reference.velocity, grasp_).tail<2>());
    const Vector3 now_pose = c.input(0);
    const Vector3 now_velocity = c.input(1);
    const Vector2 position = grasp_position(now_pose, grasp_);
    const Vector2 grasp_rate = grasp_velocity(now_pose, now_velocity, grasp_).tail<2>();
    Vector2 error = target - position;
    const double speed = reference.velocity.tail<2>().norm();
    if (speed > 1e-9) {
      const Vector2 along = reference.velocity.tail<2>() / speed;
      error -= error.dot(along) * along;
    }
    Vector2 force = stiffness_ * error + damping_ * (target_velocity - grasp_rate);
    force += white_noise_ * Vector2(gaussian(), gaussian());
    const double magnitude = force.norm();
    if (magnitude > max_force_) force *= max_force_ / magnitude;
    auto filtered = state.segment<2>(kFilter);
    filtered += smoothing_ * (force - Vector2(filtered));
  }

 private:
  enum Layout {
    kProgress = 0,
    kFilter = 4,
    kEpisodeLeft = 6,
    kRingHead = 7,
    kRingFilled = 8,
    kRing = 9
  };

  /// Uniform on [0, 1), from the top 53 bits: the same numbers on every platform.
  double uniform() const { return static_cast<double>(generator_() >> 11) * 0x1.0p-53; }
  /// Standard normal by Box-Muller (written out: std::normal_distribution differs between
  /// standard libraries, and runs must be reproducible everywhere).
  double gaussian() const {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

  CoursePath path_;
  SpeedProfile profile_;
  Vector2 grasp_;
  double dwell_, tolerance_;
  std::uint64_t seed_;
  double rate_, delay_, bandwidth_, noise_, stiffness_, damping_, max_force_;
  double disagreement_rate_, disagreement_duration_;
  int delay_ticks_ = 0;
  double smoothing_ = 1.0, white_noise_ = 0.0;
  mutable std::mt19937_64 generator_;
};

TANDEM_REGISTER_BLOCK(SimulatedHuman)

}  // namespace tandem::phri
