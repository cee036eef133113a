/// impedance: the object-centred feedback wrench of eq. 25, K_p (x_d - x) + K_d (v_d - v).

#include "control_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Object-centred impedance control (eq. 25):
///   u_c,imp = K_p (x_c,d - x_c) + K_d (x_c,d' - x_c'),
/// with K_p and K_d diagonal and the heading error wrapped to (-pi, pi] (wrap_angle), so that
/// a heading that has turned through a full circle is not pulled back.
///
/// Ports: inputs `pose_desired`, `velocity_desired`, `pose`, `velocity` (3 each: rad, m, m and
/// rad/s, m/s, m/s), all direct feed-through; output `wrench` (3: N m, N, N; inertial).
/// Parameters: `stiffness` (diag K_p: N m/rad, N/m, N/m, default [200, 200, 200]), `damping`
/// (diag K_d: N m s/rad, N s/m, N s/m, default [50, 50, 50]); section 5.1. Discrete at the base
/// rate.
class Impedance final : public Block {
 public:
  explicit Impedance(const Parameters& p)
      : stiffness_(non_negative_diagonal(p, "stiffness", Vector3::Constant(200.0))),
        damping_(non_negative_diagonal(p, "damping", Vector3::Constant(50.0))) {
    declare_input("pose_desired", 3);
    declare_input("velocity_desired", 3);
    declare_input("pose", 3);
    declare_input("velocity", 3);
    declare_output("wrench", 3);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"impedance",
            "eq. 25: u_c,imp = K_p (x_d - x) + K_d (v_d - v), heading error wrapped",
            {{"pose_desired", "3", "desired table pose x_c,d (rad, m, m)"},
             {"velocity_desired", "3", "desired table velocity x_c,d' (rad/s, m/s, m/s)"},
             {"pose", "3", "measured table pose x_c (rad, m, m)"},
             {"velocity", "3", "measured table velocity x_c' (rad/s, m/s, m/s)"}},
            {{"wrench", "3", "feedback wrench u_c,imp (N m, N, N), inertial"}},
            {{"stiffness", "vector", "[200, 200, 200]", "diagonal of K_p: N m/rad, N/m, N/m"},
             {"damping", "vector", "[50, 50, 50]", "diagonal of K_d: N m s/rad, N s/m, N s/m"}}};
  }

  void output(const Context& c) const override {
    Vector3 error = c.input(0) - c.input(2);
    error(0) = wrap_angle(error(0));
    c.output(0) = stiffness_.cwiseProduct(error) + damping_.cwiseProduct(c.input(1) - c.input(3));
  }

 private:
  Vector3 stiffness_;  ///< diagonal of K_p
  Vector3 damping_;    ///< diagonal of K_d
};

TANDEM_REGISTER_BLOCK(Impedance)

}  // namespace tandem::phri
