/// fmu: a model from another tool, imported as an FMU (FMI 2.0 or 3.0) and run by
/// co-simulation (the FMU integrates itself, one doStep per period) or by model exchange
/// (tandem's solver integrates the FMU's states; its event indicators, time events and step
/// events go through tandem's event location).

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fmu_archive.hpp"
#include "fmu_instance.hpp"
#include "port_name.hpp"
#include "tandem/error.hpp"
#include "tandem/parameter_declaration.hpp"
#include "tandem/registry.hpp"
#include "tandem/suggest.hpp"

namespace tandem::blocks {

namespace {

/// What a port's documentation says of its variable: type, unit and description.
std::string port_doc(const fmu::Variable& variable) {
  std::string doc = "FMU variable '" + variable.name + "' (" + variable.type_text;
  if (!variable.unit.empty()) doc += ", " + variable.unit;
  doc += ")";
  if (!variable.description.empty()) doc += ": " + variable.description;
  return doc;
}

}  // namespace

/// Ports: one input per input variable and one output per output variable of the FMU (or of
/// `inputs:` and `outputs:`), named after the variables (see port_name_of), each a double.
/// Parameters: file, mode, start, inputs, outputs, logging, and period (the co-simulation
/// communication step, s; the base step by default).
///
/// Co-simulation: the outputs at tick k are the FMU's after the step that ended there; the
/// inputs of tick k go into the step from t_k to t_k + period (no direct feedthrough).
/// Model exchange: the block is continuous; its states are the FMU's continuous states, its
/// zero-crossing functions the FMU's event indicators plus one for time and step events.
class Fmu final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("fmu").summary(
        "a model from another tool: an FMU (FMI 2.0 or 3.0) by co-simulation or model exchange");
    d.input("INPUT", 1,
            "one per input variable of the FMU (or of `inputs`), named after it, a double")
        .only_with("the FMU has inputs");
    d.output("OUTPUT", 1,
             "one per output variable of the FMU (or of `outputs`), named after it, a double")
        .only_with("the FMU has outputs");
    d.string("file").doc(
        "the .fmu file; a relative path is taken from the folder of the diagram that gives it");
    d.string("mode")
        .one_of({"cosimulation", "model_exchange"})
        .optional("co-simulation if the FMU offers it, else model exchange")
        .doc("how the FMU runs: its own solver (cosimulation) or tandem's (model_exchange)");
    d.map("start")
        .optional("the FMU's own start values")
        .doc("start values by variable name: parameters, and starts of inputs and states");
    d.strings("inputs")
        .optional("every input variable of a numeric or Boolean type")
        .doc("the input variables that become input ports");
    d.strings("outputs")
        .optional("every output variable of a numeric or Boolean type")
        .doc("the variables that become output ports (outputs, or any numeric variable)");
    d.boolean("logging").default_value(false).doc(
        "turn the FMU's debug logging on (its messages go to the log at debug level)");
    d.zero_crossing("indicator", CrossingDirection::kEither,
                    "model exchange: each of the FMU's event indicators");
    d.zero_crossing("time_event", CrossingDirection::kRising,
                    "model exchange: the FMU's next time event, or a step event it asked for");
  }

  explicit Fmu(const Parameters& p) : name_(p.block_name()) {
    p.configure(*this);
    try {
      archive_ = fmu::FmuArchive::open(resolve_path(p));
    } catch (const std::runtime_error& e) {
      p.fail("file", e.what());
    }
    const fmu::ModelDescription& model = archive_->model();
    choose_interface(p, model);
    choose_ports(p, model);
    read_starts(p, model);
    try {
      instance_ = fmu::make_instance(archive_, interface_, name_);
    } catch (const std::runtime_error& e) {
      p.fail("file", "the FMU " + archive_->path() + ": " + e.what());
    }
    instance_->enable_logging(p.boolean("logging"));
    try {
      instance_->instantiate();
    } catch (const std::runtime_error& e) {
      p.fail("file", e.what());
    }
    if (interface_ == fmu::Interface::kCoSimulation) {
      set_sample_time(SampleTime::discrete());
    } else {
      states_ = model.states.size();
      indicators_ = static_cast<std::size_t>(model.event_indicator_count);
      declare_continuous_state(static_cast<int>(states_));
      declare_zero_crossings(static_cast<int>(indicators_) + 1);
      set_sample_time(SampleTime::continuous());
    }
  }

  ~Fmu() override {
    if (instance_) instance_->terminate();
  }

  CrossingDirection zero_crossing_direction(int i) const override {
    return static_cast<std::size_t>(i) < indicators_ ? CrossingDirection::kEither
                                                     : CrossingDirection::kRising;
  }

  std::string zero_crossing_name(int i) const override {
    return static_cast<std::size_t>(i) < indicators_ ? "indicator[" + std::to_string(i) + "]"
                                                     : "time_event";
  }

  void initialize(const Context& c) const override {
    instance_->initialize(c.time(), starts_);
    if (interface_ == fmu::Interface::kCoSimulation) {
      instance_->get(outputs_, y_.data(), c.time());
      return;
    }
    follow(instance_->initial_event(), c);
    if (states_ > 0) instance_->get_states(c.initial_continuous_state().data(), states_);
  }

  void output(const Context& c) const override {
    if (interface_ == fmu::Interface::kModelExchange && !ended_) {
      prepare(c);
      instance_->get(outputs_, y_.data(), c.time());
    }
    for (std::size_t i = 0; i < y_.size(); ++i) c.scalar_output(static_cast<int>(i)) = y_[i];
  }

  void derivatives(const Context& c) const override {
    if (states_ == 0) return;
    if (ended_) {  // the FMU asked to terminate: it is not called again; its states hold
      c.derivative().setZero();
      return;
    }
    prepare(c);
    instance_->get_derivatives(c.derivative().data(), states_);
  }

  void zero_crossings(const Context& c, double* g) const override {
    if (ended_) {  // held: no sign changes once the FMU asked to terminate
      for (std::size_t i = 0; i <= indicators_; ++i) g[i] = 1.0;
      return;
    }
    prepare(c);
    if (indicators_ > 0) instance_->get_event_indicators(g, indicators_);
    g[indicators_] = step_event_ ? 1.0 : std::isfinite(next_time_) ? c.time() - next_time_ : -1.0;
  }

  void handle_event(const Context& c, const int*) const override {
    if (ended_) return;
    prepare(c);
    step_event_ = false;
    instance_->enter_event_mode(c.time());
    if (discrete_inputs_.size() > 0) {
      instance_->set(discrete_inputs_, u_.data(), c.time());
      for (std::size_t i = 0; i < discrete_at_.size(); ++i)
        discrete_set_[i] = u_[static_cast<std::size_t>(discrete_at_[i])];
    }
    const fmu::EventOutcome outcome = instance_->leave_event_mode(c.time());
    follow(outcome, c);
    if (outcome.states_changed && states_ > 0)
      instance_->get_states(c.reset_continuous_state().data(), states_);
  }

  void update(const Context& c) const override {
    if (interface_ == fmu::Interface::kCoSimulation) {
      read_inputs(c);
      if (ended_) return;  // the FMU ended the simulation: its outputs hold
      instance_->set(inputs_, u_.data(), c.time());
      if (instance_->do_step(c.time(), c.period())) {
        ended_ = true;
        c.request_stop();
      }
      instance_->get(outputs_, y_.data(), c.time() + c.period());
      return;
    }
    // The step that ended at this tick is accepted; a step event asked for here is handled at
    // this tick, as a jump of the last zero-crossing function.
    if (ended_) return;
    prepare(c);
    bool terminate = false;
    if (instance_->completed_integrator_step(terminate)) step_event_ = true;
    if (terminate) c.request_stop();
    // A discrete input that changed reaches the FMU in an event at this tick.
    for (std::size_t i = 0; i < discrete_at_.size(); ++i)
      if (!(u_[static_cast<std::size_t>(discrete_at_[i])] == discrete_set_[i])) step_event_ = true;
  }

 private:
  std::string resolve_path(const Parameters& p) const {
    namespace fs = std::filesystem;
    const fs::path file = p.string("file");
    if (file.is_absolute()) return file.string();
    const fs::path written_in = p.location("file").file;
    std::error_code error;
    if (!written_in.empty() && fs::is_regular_file(written_in, error))
      return (written_in.parent_path() / file).lexically_normal().string();
    return file.string();
  }

  void choose_interface(const Parameters& p, const fmu::ModelDescription& model) {
    const bool cs = !model.co_simulation_identifier.empty();
    const bool me = !model.model_exchange_identifier.empty();
    if (!p.has("mode")) {
      interface_ = cs ? fmu::Interface::kCoSimulation : fmu::Interface::kModelExchange;
      return;
    }
    const std::string mode = p.string("mode");
    if (mode == "cosimulation" && !cs)
      p.fail("mode", "the FMU " + archive_->path() + " offers model exchange only");
    if (mode == "model_exchange" && !me)
      p.fail("mode", "the FMU " + archive_->path() + " offers co-simulation only");
    interface_ =
        mode == "cosimulation" ? fmu::Interface::kCoSimulation : fmu::Interface::kModelExchange;
  }

  /// The variable `name` of the FMU, or a located error with "did you mean".
  const fmu::Variable& variable_named(const Parameters& p, const std::string& parameter,
                                      const std::string& name, const SourceLocation& where,
                                      const fmu::ModelDescription& model) const {
    if (const fmu::Variable* found = model.find(name)) return *found;
    std::vector<std::string> names;
    for (const auto& variable : model.variables) names.push_back(variable.name);
    throw DiagramError(where, "block '" + p.block_name() + "', " + parameter + ": the FMU " +
                                  archive_->path() + " has no variable '" + name + "'" +
                                  did_you_mean(name, names));
  }

  void choose_ports(const Parameters& p, const fmu::ModelDescription& model) {
    auto listed = [&](const char* parameter, const char* causality) {
      std::vector<const fmu::Variable*> chosen;
      if (p.has(parameter)) {
        for (const std::string& name : p.strings(parameter)) {
          const fmu::Variable& variable =
              variable_named(p, parameter, name, p.location(parameter), model);
          if (!fmu::is_numeric(variable.type) || variable.is_array)
            p.fail(parameter, "variable '" + name + "' is of type " + variable.type_text +
                                  ", which a port cannot carry (a String can only be a start "
                                  "value)");
          if (std::string(causality) == "input" && variable.causality != "input")
            p.fail(parameter, "variable '" + name +
                                  "' is not an input of the FMU (its causality "
                                  "is " +
                                  variable.causality + ")");
          chosen.push_back(&variable);
        }
        return chosen;
      }
      for (const auto& variable : model.variables)
        if (variable.causality == causality && fmu::is_numeric(variable.type) && !variable.is_array)
          chosen.push_back(&variable);
      return chosen;
    };
    const std::vector<const fmu::Variable*> inputs = listed("inputs", "input");
    const std::vector<const fmu::Variable*> outputs = listed("outputs", "output");
    std::vector<std::string> taken;
    auto add = [&](const fmu::Variable& variable, bool input, bool feedthrough) {
      PortDeclaration port;
      port.name = fmu::port_name_of(variable.name);
      for (const auto& name : taken)
        if (name == port.name)
          p.fail(input ? "inputs" : "outputs",
                 "two variables become port '" + port.name + "'; list the ones you want");
      taken.push_back(port.name);
      if (port.name != variable.name)
        spdlog::debug("FMU '{}': variable '{}' is port '{}'", name_, variable.name, port.name);
      port.doc = port_doc(variable);
      port.direct_feedthrough = feedthrough;
      input ? add_input(std::move(port)) : add_output(std::move(port));
    };
    for (const fmu::Variable* variable : inputs)
      add(*variable, true, feeds_through(*variable, outputs, model));
    taken.clear();
    for (const fmu::Variable* variable : outputs) add(*variable, false, false);
    // Model exchange takes a discrete input only in event mode (prepare(), handle_event()).
    std::vector<const fmu::Variable*> continuous, discrete;
    std::vector<int> continuous_at, discrete_at;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const bool held =
          interface_ == fmu::Interface::kModelExchange && inputs[i]->variability != "continuous";
      (held ? discrete : continuous).push_back(inputs[i]);
      (held ? discrete_at : continuous_at).push_back(static_cast<int>(i));
    }
    inputs_ = fmu::VariableGroup(continuous, continuous_at);
    discrete_inputs_ = fmu::VariableGroup(discrete, discrete_at);
    discrete_at_ = discrete_at;
    discrete_set_.assign(discrete.size(), std::numeric_limits<double>::quiet_NaN());
    outputs_ = fmu::VariableGroup(outputs);
    u_.assign(inputs.size(), 0.0);
    y_.assign(outputs.size(), 0.0);
  }

  /// Whether an output reads `input` at once: never by co-simulation; by model exchange, when
  /// the model structure says an output depends on it, or does not say.
  bool feeds_through(const fmu::Variable& input, const std::vector<const fmu::Variable*>& outputs,
                     const fmu::ModelDescription& model) const {
    if (interface_ == fmu::Interface::kCoSimulation) return false;
    const auto input_index = static_cast<std::size_t>(&input - model.variables.data());
    for (const fmu::Variable* output : outputs) {
      const auto output_index = static_cast<std::size_t>(output - model.variables.data());
      bool listed = false;
      for (const auto& dependencies : model.outputs) {
        if (dependencies.output != output_index) continue;
        listed = true;
        if (!dependencies.depends_on) return true;
        for (const std::size_t index : *dependencies.depends_on)
          if (index == input_index) return true;
      }
      if (!listed) return true;
    }
    return false;
  }

  void read_starts(const Parameters& p, const fmu::ModelDescription& model) {
    const Value given = p.map("start");
    for (const auto& entry : given.entries()) {
      const std::string& name = entry.key.text();
      const SourceLocation where =
          entry.key.location().line > 0 ? entry.key.location() : p.location("start");
      const fmu::Variable& variable = variable_named(p, "start", name, where, model);
      auto fail = [&](const std::string& message) {
        throw DiagramError(
            where, "block '" + p.block_name() + "', start value of '" + name + "': " + message);
      };
      const bool settable = variable.causality == "parameter" || variable.causality == "input" ||
                            variable.initial == "exact" || variable.initial == "approx";
      if (!settable || variable.variability == "constant")
        fail("the FMU does not let it be set (causality " + variable.causality + ", variability " +
             variable.variability + ")");
      fmu::StartValue start{&variable, 0.0, {}};
      if (variable.type == fmu::VariableType::kString) {
        start.text = entry.value.text();
      } else if (variable.type == fmu::VariableType::kBoolean) {
        const auto flag = boolean_value(entry.value);
        if (!flag) fail("expected true or false, got '" + entry.value.text() + "'");
        start.number = *flag ? 1.0 : 0.0;
      } else if (fmu::is_numeric(variable.type)) {
        std::string error;
        const auto number = scalar_value(entry.value, error);
        if (!number) fail(error.empty() ? "expected a number" : error);
        const bool integral = variable.type != fmu::VariableType::kFloat64 &&
                              variable.type != fmu::VariableType::kFloat32;
        if (integral && *number != std::floor(*number))
          fail("expected an integer (the variable is " + variable.type_text + "), got " +
               entry.value.text());
        if (integral) {
          const auto [low, high] = fmu::integer_range(variable.type);
          if (*number < low || *number > high)
            fail(entry.value.text() + " is outside the range of " + variable.type_text + " [" +
                 format_number(low) + ", " + format_number(high) + "]");
        }
        start.number = *number;
      } else {
        fail("its type " + variable.type_text + " cannot be given a start value");
      }
      starts_.push_back(std::move(start));
    }
  }

  void read_inputs(const Context& c) const {
    for (std::size_t i = 0; i < u_.size(); ++i) u_[i] = c.scalar_input(static_cast<int>(i));
  }

  /// Model exchange: hands the FMU the context's time, states and inputs.
  void prepare(const Context& c) const {
    instance_->set_time(c.time());
    if (states_ > 0) instance_->set_states(c.continuous_state().data(), states_);
    if (!u_.empty()) {
      read_inputs(c);
      if (inputs_.size() > 0) instance_->set(inputs_, u_.data(), c.time());
    }
  }

  void follow(const fmu::EventOutcome& outcome, const Context& c) const {
    next_time_ = outcome.next_time ? *outcome.next_time : std::numeric_limits<double>::infinity();
    if (outcome.terminate) {
      ended_ = true;
      c.request_stop();
    }
  }

  std::string name_;
  std::shared_ptr<const fmu::FmuArchive> archive_;
  fmu::Interface interface_ = fmu::Interface::kCoSimulation;
  std::vector<fmu::StartValue> starts_;
  std::size_t states_ = 0, indicators_ = 0;
  // Run-time state outside the context's doubles, like a socket's: the FMU instance holds its
  // own, and these are its buffers, sized once here.
  std::unique_ptr<fmu::FmuInstance> instance_;
  /// Inputs set at every evaluation (all of them by co-simulation), inputs set in event mode.
  mutable fmu::VariableGroup inputs_, discrete_inputs_, outputs_;
  std::vector<int> discrete_at_;              ///< the discrete inputs' ports
  mutable std::vector<double> discrete_set_;  ///< their values last set (NaN before the first)
  mutable std::vector<double> u_, y_;
  mutable double next_time_ = std::numeric_limits<double>::infinity();  ///< s
  mutable bool step_event_ = false;
  mutable bool ended_ = false;  ///< the FMU asked to terminate: not called again
};

TANDEM_REGISTER_BLOCK(Fmu)

}  // namespace tandem::blocks
