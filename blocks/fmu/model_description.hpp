#pragma once
/// What an FMU's modelDescription.xml says that tandem uses: the FMI version, the model's
/// identifiers per interface, its variables and its continuous states and event indicators.
/// Read from FMI 2.0 and 3.0 files alike into one shape.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tandem::fmu {

/// The type of a variable as the FMU stores it. FMI 2's Real, Integer and Enumeration are
/// kFloat64, kInt32 and kInt32 (an enumeration is its integer).
enum class VariableType {
  kFloat64,
  kFloat32,
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kUInt64,
  kBoolean,
  kString,
  kOther  ///< Binary, Clock: not a port or a parameter
};

/// "Float64", "Int32", ... (FMI 3's names; FMI 2's Real is Float64).
const char* variable_type_name(VariableType type);
/// Whether a double port can carry the type (every numeric type and Boolean).
bool is_numeric(VariableType type);
/// The least and the greatest double a variable of integer `type` holds (for the 64-bit types
/// the greatest double below 2^63 or 2^64, which themselves do not fit); 0 and 1 for Boolean.
std::pair<double, double> integer_range(VariableType type);

/// One variable (ScalarVariable in FMI 2, a typed element in FMI 3).
struct Variable {
  std::string name;
  std::uint32_t value_reference = 0;
  VariableType type = VariableType::kFloat64;
  std::string type_text;    ///< the element as written: Real, Enumeration, Float32, ...
  std::string causality;    ///< parameter, calculatedParameter, input, output, local, ...
  std::string variability;  ///< constant, fixed, tunable, discrete, continuous
  std::string initial;      ///< exact, approx, calculated or "" (not given)
  std::string start;        ///< the start value as written, "" if none
  std::string unit;
  std::string description;
  /// For a derivative: the index (in variables) of the variable it is the derivative of.
  std::optional<std::size_t> derivative_of;
  /// FMI 3 array variables (with Dimension) are not scalars; tandem leaves them out.
  bool is_array = false;
};

/// A dependency list of an output on inputs (ModelStructure): indices into variables, or
/// nullopt when the file does not say (then it may depend on every input).
struct OutputDependencies {
  std::size_t output = 0;
  std::optional<std::vector<std::size_t>> depends_on;
};

/// The parsed description (see the file comment).
struct ModelDescription {
  int fmi_version = 2;  ///< 2 or 3
  std::string model_name;
  std::string token;  ///< FMI 2's guid, FMI 3's instantiationToken
  std::string description;
  std::string generation_tool;
  std::string co_simulation_identifier;   ///< "" when the FMU has no co-simulation
  std::string model_exchange_identifier;  ///< "" when it has no model exchange
  bool can_handle_variable_step = true;   ///< co-simulation's communication step
  std::vector<Variable> variables;
  /// The continuous states, in the FMU's order: (state, derivative) indices into variables.
  std::vector<std::pair<std::size_t, std::size_t>> states;
  int event_indicator_count = 0;
  std::vector<OutputDependencies> outputs;

  /// The variable called `name`, or nullptr.
  const Variable* find(const std::string& name) const;
};

/// Parses the text of modelDescription.xml. Throws std::runtime_error with what is wrong
/// (not well-formed XML and where, no fmiModelDescription root, an FMI version other than 2.x
/// and 3.x, a variable without a name or value reference).
ModelDescription parse_model_description(const std::string& xml_text);

}  // namespace tandem::fmu
