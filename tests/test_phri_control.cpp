// Tests of the controller blocks of Figure 8 (blocks/phri): inverse dynamics (eq. 24),
// impedance (eq. 25), human input estimator (eq. 20) and admittance (eq. 21), each against its
// equation with numbers typed from the formula, run through the real loader, compiler and
// simulator; the estimator also in a closed loop with a table obeying eq. 1, driven through a
// Context built by hand.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness.hpp"
#include "phri/planar_kinematics.hpp"
#include "phri/table_friction.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/registry.hpp"

namespace {

using tandem::Simulator;
using tandem::testing::compile_error;
using tandem::testing::simulate;

constexpr double kPi = std::numbers::pi;

// A diagram at 1 kHz without continuous states. Each entry of `blocks` is one `name: {...}`
// line and each entry of `wires` one `a.y -> b.u` line.
std::string diagram(std::initializer_list<std::string> blocks,
                    std::initializer_list<std::string> wires) {
  return tandem::testing::diagram_text(blocks, wires);
}

double value(const Simulator& sim, const std::string& port, int index = 0) {
  return sim.signal(port)(index);
}

// A YAML list "[a, b, c]" with full precision.
std::string list(std::initializer_list<double> values) {
  std::string text = "[";
  for (double v : values) {
    if (text.size() > 1) text += ", ";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    text += buffer;
  }
  return text + "]";
}

// One block outside any diagram: built by the registry from YAML parameters, with its inputs,
// outputs and discrete state in buffers of its own and a Context pointing at them.
class Rig {
 public:
  Rig(const std::string& type, const std::string& parameters, double period = 1.0e-3) {
    const auto* entry = tandem::BlockRegistry::instance().find(type);
    if (entry == nullptr) throw std::runtime_error("no block type " + type);
    block_ =
        entry->build(tandem::Parameters(type, tandem::load_value_text(parameters, "test"), {}, {}));
    for (const auto& port : block_->inputs())
      inputs_.emplace_back(static_cast<std::size_t>(port.width), 0.0);
    for (const auto& port : block_->outputs())
      outputs_.emplace_back(static_cast<std::size_t>(port.width), 0.0);
    for (auto& buffer : inputs_)
      input_spans_.push_back({buffer.data(), static_cast<int>(buffer.size())});
    for (auto& buffer : outputs_)
      output_spans_.push_back({buffer.data(), static_cast<int>(buffer.size())});
    discrete_.assign(static_cast<std::size_t>(block_->discrete_state_size()), 0.0);
    context_ = tandem::Context(&point_, input_spans_.data(), output_spans_.data(), 0, 0,
                               {discrete_.data(), static_cast<int>(discrete_.size())}, period);
    block_->initialize(context_);
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  void set_time(double t) { point_.time = t; }
  void set_input(int port, const Eigen::VectorXd& v) {
    Eigen::Map<Eigen::VectorXd>(inputs_[static_cast<std::size_t>(port)].data(), v.size()) = v;
  }
  // Calls output() and returns output `port`.
  Eigen::VectorXd output(int port) {
    block_->output(context_);
    const auto& buffer = outputs_[static_cast<std::size_t>(port)];
    return Eigen::Map<const Eigen::VectorXd>(buffer.data(), static_cast<int>(buffer.size()));
  }

 private:
  std::unique_ptr<tandem::Block> block_;
  std::vector<std::vector<double>> inputs_;
  std::vector<std::vector<double>> outputs_;
  std::vector<tandem::Span> input_spans_;
  std::vector<tandem::Span> output_spans_;
  std::vector<double> discrete_;
  tandem::EvaluationPoint point_;
  tandem::Context context_;
};

// The regularised Coulomb friction of eq. 1 with the default parameters, typed out.
Eigen::Vector3d friction(const Eigen::Vector3d& v) {
  const double speed = std::sqrt(v(1) * v(1) + v(2) * v(2) + 0.01 * 0.01);
  return {13.3 * v(0) / std::sqrt(v(0) * v(0) + 0.01 * 0.01), 14.0 * v(1) / speed,
          14.0 * v(2) / speed};
}

// ---------------------------------------------------------------------------------------------
// inverse dynamics, eq. 24

std::string inverse_dynamics_diagram(const Eigen::Vector3d& pose, const Eigen::Vector3d& v,
                                     const Eigen::Vector3d& a, const std::string& extra = "") {
  return diagram({"p: {type: constant, value: " + list({pose(0), pose(1), pose(2)}) + "}",
                  "v: {type: constant, value: " + list({v(0), v(1), v(2)}) + "}",
                  "a: {type: constant, value: " + list({a(0), a(1), a(2)}) + "}",
                  "id: {type: inverse_dynamics" + extra + "}"},
                 {"p.y -> id.pose", "v.y -> id.velocity", "a.y -> id.acceleration"});
}

TEST(PhriInverseDynamics, TranslationAtHeadingZeroAddsRenderedRobotAndTorqueOfItsGrasp) {
  // phi = 0, x_d' = (0, 0.5, 0), x_d'' = (0, 1, 0). The robot's grasp is 0.9 m along +y^C, so
  // G_2 = [1 -0.9 0; 0 1 0; 0 0 1], x_2' = (0, 0.5, 0), x_2'' = (0, 1, 0), b = 0.
  // Robot: M_r x_2'' + D_r x_2' = (0, 20 + 50, 0); through G_2: (-0.9 * 70, 70, 0).
  // Table: M_c x'' = (0, 44, 0), f_c = (0, 14 * 0.5 / sqrt(0.25 + 1e-4), 0).
  auto sim = simulate(inverse_dynamics_diagram({0.0, 1.0, 2.0}, {0.0, 0.5, 0.0}, {0.0, 1.0, 0.0}));
  EXPECT_NEAR(value(*sim, "id.wrench", 0), -63.0, 1e-12);
  EXPECT_NEAR(value(*sim, "id.wrench", 1), 44.0 + 70.0 + 14.0 * 0.5 / std::sqrt(0.2501), 1e-12);
  EXPECT_NEAR(value(*sim, "id.wrench", 2), 0.0, 1e-12);
}

TEST(PhriInverseDynamics, RotatingTableAtHeadingPointSevenMatchesTheCoupledModel) {
  const double phi = 0.7;
  const Eigen::Vector3d v(0.3, 0.2, -0.1), a(0.5, -0.4, 0.3);
  auto sim = simulate(inverse_dynamics_diagram({phi, -1.0, 0.5}, v, a));

  // R r_2c with r_2c = (0, -0.9): the vector from the table's origin to the robot's grasp is
  // -R r_2c = (-0.9 sin phi, 0.9 cos phi).
  const double rx = 0.9 * std::sin(phi), ry = -0.9 * std::cos(phi);
  // Grasp point x_2 = p_c - R r: x_2' = v - phi' J R r, x_2'' = a - phi'' J R r + phi'^2 R r,
  // J R r = (-ry, rx).
  const Eigen::Vector3d v2(v(0), v(1) + v(0) * ry, v(2) - v(0) * rx);
  const Eigen::Vector3d a2(a(0), a(1) + a(0) * ry + v(0) * v(0) * rx,
                           a(2) - a(0) * rx + v(0) * v(0) * ry);
  const Eigen::Vector3d w(0.4 * a2(0) + 10.0 * v2(0), 20.0 * a2(1) + 100.0 * v2(1),
                          20.0 * a2(2) + 100.0 * v2(2));
  // The robot's wrench on the table about its origin: torque w_0 + (arm x force).
  const Eigen::Vector3d robot(w(0) + ry * w(1) - rx * w(2), w(1), w(2));
  const Eigen::Vector3d expected =
      Eigen::Vector3d(13.5 * a(0), 44.0 * a(1), 44.0 * a(2)) + friction(v) + robot;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(value(*sim, "id.wrench", i), expected(i), 1e-10) << i;
}

TEST(PhriInverseDynamics, UsesItsParameters) {
  // No friction, no robot damping, unit masses, robot grasp at the origin: u = (M_c + M_r) a.
  auto sim = simulate(inverse_dynamics_diagram(
      {0.4, 0, 0}, {0.2, 0.1, 0.3}, {1, 2, 3},
      ", mass: [1, 2, 3], friction_force: 0, friction_torque: 0, grasp_robot: [0, 0], "
      "robot_mass: [0.5, 0.5, 0.5], robot_damping: [0, 0, 0]"));
  EXPECT_NEAR(value(*sim, "id.wrench", 0), 1.5 * 1.0, 1e-12);
  EXPECT_NEAR(value(*sim, "id.wrench", 1), 2.5 * 2.0, 1e-12);
  EXPECT_NEAR(value(*sim, "id.wrench", 2), 3.5 * 3.0, 1e-12);
}

TEST(PhriInverseDynamics, RejectsBadParameters) {
  const auto bad = [](const std::string& extra) {
    return compile_error(inverse_dynamics_diagram({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, extra));
  };
  EXPECT_NE(bad(", mass: [1, 2]").find("mass"), std::string::npos);
  EXPECT_NE(bad(", robot_mass: [1, 0, 1]").find("robot_mass"), std::string::npos);
  EXPECT_NE(bad(", friction_speed: 0").find("friction_speed"), std::string::npos);
  EXPECT_NE(bad(", grasp_robot: [0, 1, 2]").find("grasp_robot"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// impedance, eq. 25

std::string impedance_diagram(std::initializer_list<double> xd, std::initializer_list<double> vd,
                              std::initializer_list<double> x, std::initializer_list<double> v,
                              const std::string& extra = "") {
  return diagram(
      {"xd: {type: constant, value: " + list(xd) + "}",
       "vd: {type: constant, value: " + list(vd) + "}",
       "x: {type: constant, value: " + list(x) + "}", "v: {type: constant, value: " + list(v) + "}",
       "k: {type: impedance" + extra + "}"},
      {"xd.y -> k.pose_desired", "vd.y -> k.velocity_desired", "x.y -> k.pose",
       "v.y -> k.velocity"});
}

TEST(PhriImpedance, SpringAndDamperWithThePapersGains) {
  auto sim = simulate(
      impedance_diagram({0.7, 1.0, 2.0}, {0.1, 0.5, -0.2}, {0.5, 1.25, 1.5}, {0.0, 0.25, 0.1}));
  EXPECT_NEAR(value(*sim, "k.wrench", 0), 200.0 * 0.2 + 50.0 * 0.1, 1e-12);
  EXPECT_NEAR(value(*sim, "k.wrench", 1), 200.0 * -0.25 + 50.0 * 0.25, 1e-12);
  EXPECT_NEAR(value(*sim, "k.wrench", 2), 200.0 * 0.5 + 50.0 * -0.3, 1e-12);
}

TEST(PhriImpedance, HeadingErrorIsWrapped) {
  // x_d - x = 3 - (-3) = 6 rad, i.e. -0.2832 rad the short way round.
  auto sim = simulate(impedance_diagram({3.0, 0, 0}, {0, 0, 0}, {-3.0, 0, 0}, {0, 0, 0}));
  EXPECT_NEAR(value(*sim, "k.wrench", 0), 200.0 * (6.0 - 2.0 * kPi), 1e-12);
  auto back = simulate(impedance_diagram({-3.0, 0, 0}, {0, 0, 0}, {3.0, 0, 0}, {0, 0, 0}));
  EXPECT_NEAR(value(*back, "k.wrench", 0), 200.0 * (2.0 * kPi - 6.0), 1e-12);
}

TEST(PhriImpedance, UsesItsGains) {
  auto sim = simulate(impedance_diagram({1, 2, 3}, {1, 1, 1}, {0, 0, 0}, {0, 0, 0},
                                        ", stiffness: [1, 10, 100], damping: [0, 2, 0]"));
  EXPECT_NEAR(value(*sim, "k.wrench", 0), 1.0, 1e-12);
  EXPECT_NEAR(value(*sim, "k.wrench", 1), 22.0, 1e-12);
  EXPECT_NEAR(value(*sim, "k.wrench", 2), 300.0, 1e-12);
  EXPECT_NE(compile_error(impedance_diagram({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0},
                                            ", damping: [1, -1, 1]"))
                .find("damping"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// human input estimator, eq. 20

std::string estimator_diagram(std::initializer_list<double> pose, std::initializer_list<double> v,
                              std::initializer_list<double> a,
                              std::initializer_list<double> robot) {
  return diagram(
      {"p: {type: constant, value: " + list(pose) + "}",
       "v: {type: constant, value: " + list(v) + "}", "a: {type: constant, value: " + list(a) + "}",
       "r: {type: constant, value: " + list(robot) + "}", "e: {type: human_estimator}"},
      {"p.y -> e.pose", "v.y -> e.velocity", "a.y -> e.acceleration", "r.y -> e.robot"});
}

TEST(PhriEstimator, RecoversAConsistentHumanForceAtHeadingZero) {
  // Human (3, 10) at its grasp 0.9 m along -y^C: G_1 = [0.9 0; 1 0; 0 1], G_1 u_1 =
  // (2.7, 3, 10). Robot (-2, -1, 5): G_2 u_2,m = (-2 + 0.9, -1, 5). Their sum u_c = (1.6, 2, 15)
  // accelerates the table at rest by u_c / M_c (no friction at rest).
  auto sim = simulate(estimator_diagram({0.0, 1.0, 1.0}, {0, 0, 0},
                                        {1.6 / 13.5, 2.0 / 44.0, 15.0 / 44.0}, {-2.0, -1.0, 5.0}));
  EXPECT_NEAR(value(*sim, "e.human", 0), 3.0, 1e-12);
  EXPECT_NEAR(value(*sim, "e.human", 1), 10.0, 1e-12);
  EXPECT_NEAR(value(*sim, "e.human_y"), 10.0, 1e-12);
}

TEST(PhriEstimator, IsTheLeastSquaresSolutionWhenTheTorqueDoesNotFit) {
  // At phi = 0.7, moving: u_c,1 = M_c a + f_c(v) - G_2 u_2,m = r. With G_1 = [g^T; I],
  // g = ((R r_1c)_y, -(R r_1c)_x), the least-squares force is (Sherman-Morrison)
  //   u_1 = r_f + g (r_0 - g . r_f) / (1 + |g|^2).
  const double phi = 0.7;
  const Eigen::Vector3d v(0.2, -0.3, 0.4), a(0.7, 0.1, -0.2), u2(1.5, -4.0, 6.0);
  auto sim = simulate(estimator_diagram({phi, 2.0, -1.0}, {v(0), v(1), v(2)}, {a(0), a(1), a(2)},
                                        {u2(0), u2(1), u2(2)}));
  const double s = std::sin(phi), c = std::cos(phi);
  // R r_2c = (0.9 s, -0.9 c); torque of the robot's force: (R r)_y fx - (R r)_x fy.
  const Eigen::Vector3d robot(u2(0) - 0.9 * c * u2(1) - 0.9 * s * u2(2), u2(1), u2(2));
  const Eigen::Vector3d r =
      Eigen::Vector3d(13.5 * a(0), 44.0 * a(1), 44.0 * a(2)) + friction(v) - robot;
  // R r_1c = (-0.9 s, 0.9 c), so g = (0.9 c, 0.9 s).
  const Eigen::Vector2d g(0.9 * c, 0.9 * s);
  const Eigen::Vector2d rf = r.tail<2>();
  const Eigen::Vector2d expected = rf + g * (r(0) - g.dot(rf)) / (1.0 + g.squaredNorm());
  EXPECT_NEAR(value(*sim, "e.human", 0), expected(0), 1e-10);
  EXPECT_NEAR(value(*sim, "e.human", 1), expected(1), 1e-10);
  // Along y^C = (-sin phi, cos phi).
  EXPECT_NEAR(value(*sim, "e.human_y"), -s * expected(0) + c * expected(1), 1e-10);
}

// A table obeying eq. 1 (defaults of section 5.1), driven by a known human force and robot
// wrench; its true motion feeds the estimator.
struct TableLoop {
  tandem::phri::TableFriction friction;
  Eigen::Vector2d grasp_human{0.0, 0.9};
  Eigen::Vector2d grasp_robot{0.0, -0.9};
  Eigen::Vector3d mass{13.5, 44.0, 44.0};

  static Eigen::Vector2d human(double t) {
    return {15.0 + 10.0 * std::sin(2.0 * kPi * 0.5 * t), 20.0 * std::cos(2.0 * kPi * 0.3 * t)};
  }
  static Eigen::Vector3d robot(double t) {
    return {1.5 * std::sin(3.0 * t), -8.0 + 4.0 * std::cos(2.0 * t), 3.0 + 2.0 * t};
  }
  Eigen::Vector3d acceleration(double t, const Eigen::Vector3d& pose,
                               const Eigen::Vector3d& velocity) const {
    const Eigen::Vector3d u = tandem::phri::partial_grasp_matrix(pose(0), grasp_human) * human(t) +
                              tandem::phri::full_grasp_matrix(pose(0), grasp_robot) * robot(t);
    return (u - friction.wrench(velocity)).cwiseQuotient(mass);
  }
  // One classical Runge-Kutta step of (pose, velocity) over [t, t + h].
  void step(double t, double h, Eigen::Vector3d& pose, Eigen::Vector3d& velocity) const {
    const Eigen::Vector3d k1x = velocity, k1v = acceleration(t, pose, velocity);
    const Eigen::Vector3d k2x = velocity + 0.5 * h * k1v;
    const Eigen::Vector3d k2v = acceleration(t + 0.5 * h, pose + 0.5 * h * k1x, k2x);
    const Eigen::Vector3d k3x = velocity + 0.5 * h * k2v;
    const Eigen::Vector3d k3v = acceleration(t + 0.5 * h, pose + 0.5 * h * k2x, k3x);
    const Eigen::Vector3d k4x = velocity + h * k3v;
    const Eigen::Vector3d k4v = acceleration(t + h, pose + h * k3x, k4x);
    pose += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    velocity += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
};

TEST(PhriEstimator, RecoversAKnownHumanForceFromTheTrueMotionOfATable) {
  // Error budget: with the true acceleration eq. 20 inverts eq. 1 exactly, so only rounding
  // remains: |error| < 1e-9 N over 3 s while the table turns through about half a radian.
  const TableLoop loop;
  Rig estimator("human_estimator", "{}");
  Eigen::Vector3d pose(0.7, 1.0, 2.0), velocity = Eigen::Vector3d::Zero();
  const double h = 1.0e-3;
  double worst = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * h;
    estimator.set_input(0, pose);
    estimator.set_input(1, velocity);
    estimator.set_input(2, loop.acceleration(t, pose, velocity));
    estimator.set_input(3, loop.robot(t));
    const Eigen::Vector2d estimate = estimator.output(0);
    worst = std::max(worst, (estimate - TableLoop::human(t)).norm());
    const double human_y = (tandem::phri::rotation(pose(0)).transpose() * TableLoop::human(t))(1);
    ASSERT_NEAR(estimator.output(1)(0), human_y, 1e-9) << "t = " << t;
    loop.step(t, h, pose, velocity);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(std::abs(pose(0) - 0.7), 0.3) << "the table should have turned";
}

TEST(PhriEstimator, RecoversItFromABackwardDifferenceOfTheVelocityToUnderANewton) {
  // What a robot measuring the velocity at 1 kHz would do: x'' ~ (v[k] - v[k-1]) / h. The error
  // is M_c x''' h / 2 plus the friction's steep slope near rest (14 N / 0.01 m/s): after the
  // first 50 ms about 0.4 N for these smooth forces; asserted below 1 N.
  const TableLoop loop;
  Rig estimator("human_estimator", "{}");
  Eigen::Vector3d pose(0.7, 1.0, 2.0), velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous = velocity;
  const double h = 1.0e-3;
  double worst = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * h;
    estimator.set_input(0, pose);
    estimator.set_input(1, velocity);
    estimator.set_input(2, (velocity - previous) / h);
    estimator.set_input(3, loop.robot(t));
    if (t >= 0.05) worst = std::max(worst, (estimator.output(0) - TableLoop::human(t)).norm());
    previous = velocity;
    loop.step(t, h, pose, velocity);
  }
  EXPECT_LT(worst, 1.0);
}

// ---------------------------------------------------------------------------------------------
// admittance, eq. 21

std::string admittance_diagram(const std::string& extra = "") {
  return diagram(
      {"u: {type: constant, value: [10, -20]}", "m: {type: constant, value: [0.5, 4, 6]}",
       "adm: {type: admittance, x0: [0.1, 1, 2]" + extra + "}"},
      {"u.y -> adm.command", "m.y -> adm.measured"});
}

TEST(PhriAdmittance, StartsAtRestAtItsInitialPose) {
  auto sim = simulate(admittance_diagram());
  EXPECT_DOUBLE_EQ(value(*sim, "adm.pose", 0), 0.1);
  EXPECT_DOUBLE_EQ(value(*sim, "adm.pose", 1), 1.0);
  EXPECT_DOUBLE_EQ(value(*sim, "adm.pose", 2), 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(value(*sim, "adm.velocity", i), 0.0);
}

TEST(PhriAdmittance, VelocityTendsToForceOverDampingWithTimeConstantMassOverDamping) {
  // u_2 - u_2,m = (0 - 0.5, 10 - 4, -20 - 6): v -> (-0.05, 0.06, -0.26) with
  // tau = M_r / D_r = (0.04, 0.2, 0.2) s. Semi-implicit Euler at h = 1 ms gives exactly
  // v[k] = v_inf (1 - (1 - h / tau)^k), within h / tau of the continuous 1 - exp(-k h / tau).
  const Eigen::Vector3d difference(-0.5, 6.0, -26.0), damping(10, 100, 100), mass(0.4, 20, 20);
  const Eigen::Vector3d v_inf = difference.cwiseQuotient(damping);
  const Eigen::Vector3d tau = mass.cwiseQuotient(damping);
  auto sim = simulate(admittance_diagram());
  for (int k : {40, 200, 400}) {
    sim->advance_to(k * 1e-3);
    for (int i = 0; i < 3; ++i) {
      const double discrete = v_inf(i) * (1.0 - std::pow(1.0 - 1e-3 / tau(i), k));
      const double continuous = v_inf(i) * (1.0 - std::exp(-k * 1e-3 / tau(i)));
      EXPECT_NEAR(value(*sim, "adm.velocity", i), discrete, 1e-12) << "k " << k << " i " << i;
      EXPECT_NEAR(value(*sim, "adm.velocity", i), continuous, 0.03 * std::abs(v_inf(i)));
    }
  }
  // One time constant of the translation: 63 % of the final velocity.
  sim = simulate(admittance_diagram());
  sim->advance_to(0.2);
  EXPECT_NEAR(value(*sim, "adm.velocity", 1) / v_inf(1), 1.0 - std::exp(-1.0), 0.005);
  sim->advance_to(3.0);
  // After 15 time constants: within e^-15 = 3e-7 of v_inf.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(value(*sim, "adm.velocity", i), v_inf(i), 1e-6 * std::abs(v_inf(i)));
  // The pose integrates the new velocity: x[k] = x0 + h sum_{j=1..k} v[j]
  //   = x0 + v_inf (t - (tau - h) (1 - q^k)), q = 1 - h / tau,
  // which tends to the continuous x0 + v_inf (t - tau) within v_inf h.
  for (int i = 0; i < 3; ++i) {
    const double x0 = i == 0 ? 0.1 : (i == 1 ? 1.0 : 2.0);
    const double q = 1.0 - 1e-3 / tau(i);
    const double discrete = x0 + v_inf(i) * (3.0 - (tau(i) - 1e-3) * (1.0 - std::pow(q, 3000)));
    EXPECT_NEAR(value(*sim, "adm.pose", i), discrete, 1e-9) << i;
    EXPECT_NEAR(value(*sim, "adm.pose", i), x0 + v_inf(i) * (3.0 - tau(i)),
                2e-3 * std::abs(v_inf(i)))
        << i;
  }
}

TEST(PhriAdmittance, IntegratesAtItsPeriod) {
  auto sim = simulate(admittance_diagram(", period: 0.004"));
  sim->advance_to(0.2);  // 50 updates of 4 ms
  EXPECT_NEAR(value(*sim, "adm.velocity", 1), 0.06 * (1.0 - std::pow(1.0 - 0.004 / 0.2, 50)),
              1e-12);
}

TEST(PhriAdmittance, IsNotDirectFeedThroughSoAFeedbackLoopCompiles) {
  // Measured wrench proportional to the velocity (a viscous environment of 50 N s/m, 5 N m s):
  // M_r v' + (D_r + c) v = u_2 -> v_inf = (0, 10, -20) / (15, 150, 150).
  auto sim =
      simulate(diagram({"u: {type: constant, value: [10, -20]}",
                        "env: {type: gain, k: [[5, 0, 0], [0, 50, 0], [0, 0, 50]]}",
                        "adm: {type: admittance, x0: [0, 0, 0]}"},
                       {"u.y -> adm.command", "adm.velocity -> env.u", "env.y -> adm.measured"}));
  sim->advance_to(3.0);
  EXPECT_NEAR(value(*sim, "adm.velocity", 0), 0.0, 1e-12);
  EXPECT_NEAR(value(*sim, "adm.velocity", 1), 10.0 / 150.0, 1e-9);
  EXPECT_NEAR(value(*sim, "adm.velocity", 2), -20.0 / 150.0, 1e-9);
}

TEST(PhriAdmittance, RequiresItsInitialPose) {
  const std::string error =
      compile_error(diagram({"u: {type: constant, value: [0, 0]}",
                             "m: {type: constant, value: [0, 0, 0]}", "adm: {type: admittance}"},
                            {"u.y -> adm.command", "m.y -> adm.measured"}));
  EXPECT_NE(error.find("x0"), std::string::npos) << error;
}

}  // namespace
