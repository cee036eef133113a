/// metric: one measure of one element of a signal over a time window (final value, extremes,
/// mean, RMS, integrals, ITAE, overshoot, rise and settling time, time of the maximum, first
/// crossing), reported at the end of the run.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "running_statistics.hpp"
#include "sample_window.hpp"
#include "step_response.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

namespace {

using metrics::FirstCrossing;
using metrics::RunningStatistics;
using metrics::Sample;
using metrics::SampleWindow;
using metrics::SettlingTime;

enum class Kind {
  kFinal,
  kMin,
  kMax,
  kMaxAbs,
  kMean,
  kRms,
  kIntegral,
  kIntegralAbs,
  kIntegralSquare,
  kItae,
  kOvershoot,
  kRiseTime,
  kSettlingTime,
  kTimeOfMax,
  kFirstCrossing,
};

/// The names of the kinds, in the order of Kind.
constexpr std::array<const char*, 15> kKindNames = {
    "final",     "min",       "max",           "max_abs",         "mean",
    "rms",       "integral",  "integral_abs",  "integral_square", "itae",
    "overshoot", "rise_time", "settling_time", "time_of_max",     "first_crossing"};

std::vector<std::string> kind_names() { return {kKindNames.begin(), kKindNames.end()}; }

Kind kind_named(const std::string& name) {
  const auto it = std::find(kKindNames.begin(), kKindNames.end(), name);
  return static_cast<Kind>(it - kKindNames.begin());  // one_of() checked the name
}

bool needs_target(Kind kind) {
  return kind == Kind::kOvershoot || kind == Kind::kRiseTime || kind == Kind::kSettlingTime;
}

/// The running statistics a kind reads (its result(), below): the others need not be kept.
unsigned statistics_kept(Kind kind) {
  switch (kind) {
    case Kind::kMin:
    case Kind::kMax:
    case Kind::kMaxAbs:
    case Kind::kOvershoot:
    case Kind::kTimeOfMax:
      return RunningStatistics::kKeepExtremes;
    case Kind::kMean:
    case Kind::kIntegral:
      return RunningStatistics::kKeepIntegral;
    case Kind::kRms:
    case Kind::kIntegralSquare:
      return RunningStatistics::kKeepIntegralSquare;
    case Kind::kIntegralAbs:
      return RunningStatistics::kKeepIntegralAbs;
    case Kind::kItae:
      return RunningStatistics::kKeepItae;
    case Kind::kFinal:
    case Kind::kRiseTime:
    case Kind::kSettlingTime:
    case Kind::kFirstCrossing:
      return 0;  // the first and last points only
  }
  return RunningStatistics::kKeepAll;
}

}  // namespace

/// Measures element `element` of its input u over the window [from, to] and reports one number
/// under `report_as` (Block::report) when the run ends.
///
/// The samples are u at every tick of the block (the base step h unless `period:` is given),
/// taken in update() after the tick's outputs, plus the current value when the run ends (so the
/// window reaches the run's last tick). Between samples u is taken as linear: a window edge
/// between two samples is the value interpolated there, and every measure below is of that
/// polyline over [from, to] (to: the end of the run if not given, or the run's end if it comes
/// first). u0 is its first point, u(from). Integrals use the trapezoid rule, second order in h.
///
/// Kinds (units: u's, s for times):
/// - `final`: u at the end of the window. `min`, `max`: the smallest, largest point (the
///   samples and the interpolated window edges); `max_abs` = max |u| over them.
/// - `integral` = int u dt ((units of u) s); `integral_abs` = IAE = int |u| dt ((units of u) s),
///   a sample interval over which u changes sign split at its interpolated zero (so exact for
///   the polyline); `integral_square` = ISE = int u^2 dt ((units of u)^2 s), the trapezoid of
///   u^2; `itae` = int (t - from) |u| dt ((units of u) s^2), split at zeros like IAE.
/// - `mean` = integral / (window length); `rms` = sqrt(ISE / window length).
/// - `overshoot` (%): 100 (max - target) / (target - u0) for a step up (target > u0),
///   100 (target - min) / (u0 - target) for a step down; signed: negative, the shortfall in %
///   of the step, if u never reaches target (-20: it stopped 20 % short). The extreme is the
///   extreme sample (not refined between samples).
/// - `rise_time` (s): from the first time u reaches u0 + 0.1 (target - u0) to the first time it
///   reaches u0 + 0.9 (target - u0), each crossing interpolated linearly between samples.
/// - `settling_time` (s): time from `from` after which u stays within
///   target +- band |target - u0|: the last exit from the band, interpolated linearly at the
///   band's edge; 0 if u never leaves the band.
/// - `time_of_max` (s, simulation time): the vertex of the parabola through the first largest
///   sample and its two neighbours (the sample's own time at an end of the window).
/// - `first_crossing` (s, simulation time): the first time u reaches `level`, interpolated
///   linearly between samples (the window's start if u0 = level).
/// A measure that is undefined reports NaN: an empty window (the run ended before `from`),
/// `mean` and `rms` over a window of zero length, overshoot, rise and settling time when
/// target = u0, a rise or crossing level never reached, a signal outside the band at the end.
///
/// The input is not direct feed-through (the block has no outputs). Discrete; all it
/// accumulates is discrete state, and update() does not allocate.
class Metric final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("metric").summary(
        "one measure of u[element] over the window [from, to] (see kind), reported at the end "
        "of the run; NaN when undefined");
    d.input("u", kInheritedWidth, "measured signal; only element `element` is used")
        .no_feedthrough();
    d.string("kind")
        .one_of(kind_names())
        .doc(
            "what to measure (each defined in blocks/metrics/metric.cpp): final, min, max, "
            "max_abs, mean, rms in the units of u; integral, integral_abs (IAE) in (units of "
            "u) s, integral_square (ISE) in (units of u)^2 s, itae in (units of u) s^2; "
            "overshoot in %; rise_time, settling_time (from `from`), time_of_max, "
            "first_crossing (simulation times) in s");
    d.parameter("element", &Metric::element_)
        .default_value(0)
        .at_least(0)
        .doc("0-based index of the measured element, < width of u");
    d.parameter("report_as", &Metric::report_as_)
        .optional("the block's name")
        .doc("name of the reported result");
    d.parameter("from", &Metric::from_)
        .default_value(0.0)
        .unit("s")
        .non_negative()
        .doc("start of the window");
    d.parameter("to", &Metric::to_)
        .optional("end of the run")
        .unit("s")
        .non_negative()
        .doc("end of the window, >= from");
    d.parameter("target", &Metric::target_)
        .optional("none")
        .doc(
            "final value of the step, in the units of u; required by overshoot, rise_time, "
            "settling_time");
    d.parameter("band", &Metric::band_)
        .default_value(0.02)
        .positive()
        .doc("settling band: half-width as a fraction of |target - u0|; settling_time only");
    d.parameter("level", &Metric::level_)
        .optional("none")
        .doc("level crossed, in the units of u; required by first_crossing");
  }

  explicit Metric(const Parameters& p) {
    p.configure(*this);
    kind_ = kind_named(p.string("kind"));
    if (!p.has("report_as")) report_as_ = p.block_name();
    if (p.has("to") && to_ < from_)
      p.fail("to", "the window ends (" + format_number(to_) +
                       " s) before it starts (from: " + format_number(from_) + " s)");
    const std::string kind = p.string("kind");
    if (needs_target(kind_) && !p.has("target"))
      p.fail("target", "kind '" + kind + "' needs the target (the final value of the step)");
    if (!needs_target(kind_) && p.has("target"))
      p.fail("target", "is used by overshoot, rise_time and settling_time, not by '" + kind + "'");
    if (kind_ != Kind::kSettlingTime && p.has("band"))
      p.fail("band", "is used by settling_time only, not by '" + kind + "'");
    if (kind_ == Kind::kFirstCrossing && !p.has("level"))
      p.fail("level", "kind 'first_crossing' needs the level to cross");
    if (kind_ != Kind::kFirstCrossing && p.has("level"))
      p.fail("level", "is used by first_crossing only, not by '" + kind + "'");
    declare_discrete_state(static_cast<int>(kStateSize));
    set_sample_time(SampleTime::discrete());
  }

  /// The input's width is not determined by anything else; once known, `element` must be
  /// below it.
  bool infer_widths(std::span<int> inputs, std::span<int> outputs) const override {
    (void)outputs;
    return inputs[0] == kInheritedWidth || element_ < inputs[0];
  }
  std::string width_error(std::span<const int> inputs) const override {
    return "measures element " + std::to_string(element_) + " of a signal of width " +
           std::to_string(inputs[0]) + ": out of range (indices start at 0: 0 to " +
           std::to_string(inputs[0] - 1) + ")";
  }

  void initialize(const Context& c) const override { c.discrete_state().setZero(); }

  void output(const Context&) const override {}

  void update(const Context& c) const override {
    add(State(c.discrete_state().data(), kStateSize), {c.time(), c.input(0)(element_)});
  }

  /// The measure over the samples so far and the current value of u, if it is a new sample
  /// (the run's last tick has outputs but no update).
  void report(const Context& c, Report& report) const override {
    std::array<double, kStateSize> state;
    const auto current = c.discrete_state();
    std::copy(current.data(), current.data() + kStateSize, state.begin());
    const State s(state);
    if (SampleWindow::is_new(s.subspan<kWindow, SampleWindow::kSize>(), c.time()))
      add(s, {c.time(), c.input(0)(element_)});
    report.push_back({report_as_, {result(s)}});
  }

 private:
  /// Layout of the discrete state: the window, then each computation's slots.
  static constexpr std::size_t kWindow = 0;
  static constexpr std::size_t kStatistics = kWindow + SampleWindow::kSize;
  static constexpr std::size_t kRise10 = kStatistics + RunningStatistics::kSize;
  static constexpr std::size_t kRise90 = kRise10 + FirstCrossing::kSize;
  static constexpr std::size_t kCrossing = kRise90 + FirstCrossing::kSize;
  static constexpr std::size_t kSettling = kCrossing + FirstCrossing::kSize;
  static constexpr std::size_t kStateSize = kSettling + SettlingTime::kSize;
  using State = std::span<double, kStateSize>;

  /// Feeds one sample to the window and the window's pieces to the computations.
  void add(State s, Sample sample) const {
    RunningStatistics statistics(s.subspan<kStatistics, RunningStatistics::kSize>());
    FirstCrossing rise10(s.subspan<kRise10, FirstCrossing::kSize>());
    FirstCrossing rise90(s.subspan<kRise90, FirstCrossing::kSize>());
    FirstCrossing crossing(s.subspan<kCrossing, FirstCrossing::kSize>());
    SettlingTime settling(s.subspan<kSettling, SettlingTime::kSize>());
    const SampleWindow window(from_, to_);
    window.add(
        s.subspan<kWindow, SampleWindow::kSize>(), sample,
        [&](Sample first) {
          statistics.start(first);
          if (kind_ == Kind::kRiseTime) {
            rise10.start(first, metrics::rise_level(first.u, target_, 0.1));
            rise90.start(first, metrics::rise_level(first.u, target_, 0.9));
          } else if (kind_ == Kind::kFirstCrossing) {
            crossing.start(first, level_);
          } else if (kind_ == Kind::kSettlingTime) {
            settling.start(first, target_, band_);
          }
        },
        [&](Sample a, Sample b) {
          statistics.add(a, b, statistics_kept(kind_));
          if (kind_ == Kind::kRiseTime) {
            rise10.add(a, b);
            rise90.add(a, b);
          } else if (kind_ == Kind::kFirstCrossing) {
            crossing.add(a, b);
          } else if (kind_ == Kind::kSettlingTime) {
            settling.add(a, b);
          }
        });
  }

  /// The measure of kind_ from state `s`.
  double result(State s) const {
    if (!SampleWindow::started(s.subspan<kWindow, SampleWindow::kSize>()))
      return metrics::kUndefined;
    const RunningStatistics statistics(s.subspan<kStatistics, RunningStatistics::kSize>());
    if (needs_target(kind_) && target_ == statistics.initial()) return metrics::kUndefined;
    switch (kind_) {
      case Kind::kFinal:
        return statistics.last();
      case Kind::kMin:
        return statistics.min();
      case Kind::kMax:
        return statistics.max();
      case Kind::kMaxAbs:
        return statistics.max_abs();
      case Kind::kMean:
        return statistics.mean();
      case Kind::kRms:
        return statistics.rms();
      case Kind::kIntegral:
        return statistics.integral();
      case Kind::kIntegralAbs:
        return statistics.integral_abs();
      case Kind::kIntegralSquare:
        return statistics.integral_square();
      case Kind::kItae:
        return statistics.itae();
      case Kind::kOvershoot:
        return metrics::overshoot(statistics.initial(), target_, statistics.min(),
                                  statistics.max());
      case Kind::kRiseTime:
        return FirstCrossing(s.subspan<kRise90, FirstCrossing::kSize>()).time() -
               FirstCrossing(s.subspan<kRise10, FirstCrossing::kSize>()).time();
      case Kind::kSettlingTime:
        return SettlingTime(s.subspan<kSettling, SettlingTime::kSize>()).time();
      case Kind::kTimeOfMax:
        return statistics.time_of_max();
      case Kind::kFirstCrossing:
        return FirstCrossing(s.subspan<kCrossing, FirstCrossing::kSize>()).time();
    }
    return metrics::kUndefined;
  }

  Kind kind_ = Kind::kFinal;
  int element_ = 0;
  std::string report_as_;
  double from_ = 0.0;                                         ///< s
  double to_ = std::numeric_limits<double>::infinity();       ///< s
  double target_ = std::numeric_limits<double>::quiet_NaN();  ///< units of u
  double band_ = 0.02;                                        ///< fraction of |target - u0|
  double level_ = std::numeric_limits<double>::quiet_NaN();   ///< units of u
};

TANDEM_REGISTER_BLOCK(Metric)

}  // namespace tandem::blocks
