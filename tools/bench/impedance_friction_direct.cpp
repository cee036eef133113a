#include "impedance_friction_direct.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::bench {

namespace {
double number_parameter(const DiagramSpec& spec, const std::string& name) {
  for (const auto& parameter : spec.parameters)
    if (parameter.name == name && parameter.value.is_number()) return parameter.value.number();
  throw std::invalid_argument("impedance_friction: no diagram parameter '" + name + "'");
}
}  // namespace

ImpedanceFrictionDirect::ImpedanceFrictionDirect(const DiagramSpec& spec)
    : m_(number_parameter(spec, "m")),
      b_(number_parameter(spec, "b")),
      coulomb_(number_parameter(spec, "Fc")),
      velocity_scale_(number_parameter(spec, "vs")),
      stiffness_(number_parameter(spec, "K")),
      damping_(number_parameter(spec, "D")),
      amplitude_(number_parameter(spec, "A")),
      frequency_(number_parameter(spec, "f")) {}

void ImpedanceFrictionDirect::initialize() {
  x_ = 0.0;
  v_ = 0.0;
  tick_ = 0;
}

double ImpedanceFrictionDirect::acceleration(double v, double held_force) const {
  return (held_force - coulomb_ * std::tanh(v * (1.0 / velocity_scale_)) - b_ * v) * (1.0 / m_);
}

void ImpedanceFrictionDirect::step() {
  const double t = time();
  const double pi = 3.14159265358979323846;
  const double w = 2.0 * pi * frequency_;
  const double x_desired = amplitude_ * std::sin(w * t);
  const double v_desired = w * amplitude_ * std::sin(w * t + pi / 2);
  const double control = stiffness_ * (x_desired - x_) + damping_ * (v_desired - v_);
  const double push = t < kPushTime - 1.0e-9 ? 0.0 : kPush;
  const double held = control + push;
  const double h = kStep;
  const double k1x = v_, k1v = acceleration(v_, held);
  const double k2x = v_ + 0.5 * h * k1v, k2v = acceleration(v_ + 0.5 * h * k1v, held);
  const double k3x = v_ + 0.5 * h * k2v, k3v = acceleration(v_ + 0.5 * h * k2v, held);
  const double k4x = v_ + h * k3v, k4v = acceleration(v_ + h * k3v, held);
  x_ += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
  v_ += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  ++tick_;
}

}  // namespace tandem::bench
