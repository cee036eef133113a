/// impedance: the object-centred feedback wrench of eq. 25, K_p (x_d - x) + K_d (v_d - v).

#include <vector>

#include "impedance_control.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Object-centred impedance control (eq. 25):
///   u_c,imp = K_p (x_c,d - x_c) + K_d (x_c,d' - x_c'),
/// with K_p and K_d diagonal and the heading error wrapped to (-pi, pi] (wrap_angle), so that
/// a heading that has turned through a full circle is not pulled back.
///
/// The gains are the paper's (section 5.1). All inputs feed through. Discrete at the base
/// rate.
class Impedance final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("impedance")
        .summary("eq. 25: u_c,imp = K_p (x_d - x) + K_d (v_d - v), heading error wrapped");
    d.input("pose_desired", 3, "desired table pose x_c,d (rad, m, m)");
    d.input("velocity_desired", 3, "desired table velocity x_c,d' (rad/s, m/s, m/s)");
    d.input("pose", 3, "measured table pose x_c (rad, m, m)");
    d.input("velocity", 3, "measured table velocity x_c' (rad/s, m/s, m/s)");
    d.output("wrench", 3, "feedback wrench u_c,imp (N m, N, N), inertial");
    d.vector("stiffness")
        .default_value(std::vector<double>{200.0, 200.0, 200.0})
        .unit("N m/rad, N/m, N/m")
        .size(3)
        .non_negative()
        .doc("diagonal of K_p");
    d.vector("damping")
        .default_value(std::vector<double>{50.0, 50.0, 50.0})
        .unit("N m s/rad, N s/m, N s/m")
        .size(3)
        .non_negative()
        .doc("diagonal of K_d");
  }

  explicit Impedance(const Parameters& p)
      : stiffness_(fixed_vector<3>(p, "stiffness")), damping_(fixed_vector<3>(p, "damping")) {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    c.output(0) =
        impedance_wrench(stiffness_, damping_, c.input(0), c.input(1), c.input(2), c.input(3));
  }

 private:
  Vector3 stiffness_;  ///< diagonal of K_p
  Vector3 damping_;    ///< diagonal of K_d
};

TANDEM_REGISTER_BLOCK(Impedance)

}  // namespace tandem::phri
