#include "tandem/parameter_declaration.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "tandem/parameter_expression.hpp"

namespace tandem {
namespace {

const char* node_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "empty";
    default:
      return "a scalar";
  }
}

YAML::Node number_list(const std::vector<double>& values) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (double value : values) node.push_back(value);
  return node;
}

std::string yaml_text(const YAML::Node& node) {
  if (node.IsScalar()) {
    const auto number = yaml_number(node);
    return number ? format_number(*number) : node.Scalar();
  }
  std::string text = "[";
  for (std::size_t i = 0; i < node.size(); ++i) text += (i ? ", " : "") + yaml_text(node[i]);
  return text + "]";
}

}  // namespace

const char* parameter_kind_name(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kNumber:
      return "number";
    case ParameterKind::kInteger:
      return "integer";
    case ParameterKind::kBoolean:
      return "boolean";
    case ParameterKind::kString:
      return "string";
    case ParameterKind::kVector:
      return "vector";
    case ParameterKind::kMatrix:
      return "matrix";
  }
  return "?";
}

std::optional<double> yaml_number(const YAML::Node& value) {
  if (!value.IsScalar() || value.Scalar().empty()) return std::nullopt;
  double number = 0.0;
  if (!YAML::convert<double>::decode(value, number) || !std::isfinite(number)) return std::nullopt;
  return number;
}

std::optional<double> scalar_value(const YAML::Node& value, std::string& error) {
  if (!value.IsScalar() || value.Scalar().empty()) return std::nullopt;
  double number = 0.0;
  // A plain decimal number is read by from_chars (correctly rounded, as the stream yaml-cpp
  // uses is): the same double, without a stringstream per value. Anything else (a sign '+',
  // spaces, .inf, a formula) goes the way it always went.
  const std::string& written = value.Scalar();
  if (written.find_first_not_of("0123456789.eE-") == std::string::npos) {
    const auto end = written.data() + written.size();
    const auto parsed = std::from_chars(written.data(), end, number);
    if (parsed.ec == std::errc() && parsed.ptr == end && std::isfinite(number)) return number;
  }
  if (YAML::convert<double>::decode(value, number)) {
    if (std::isfinite(number)) return number;
    error = "expected a finite number, got '" + value.Scalar() + "'";
    return std::nullopt;
  }
  const std::string& text = value.Scalar();
  // A bare word is a string where a number belongs, not a formula with an unknown name.
  const bool word =
      text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_") ==
      std::string::npos;
  if (word && text != "pi" && text != "e") return std::nullopt;
  return evaluate_parameter_expression(text, error);
}

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

ParameterDeclaration::ParameterDeclaration(std::string name, ParameterKind kind)
    : name_(std::move(name)), kind_(kind) {}

ParameterDeclaration& ParameterDeclaration::doc(std::string text) {
  doc_ = std::move(text);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::unit(std::string unit) {
  unit_ = std::move(unit);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::default_value(double value) {
  if (kind_ != ParameterKind::kNumber && kind_ != ParameterKind::kVector &&
      kind_ != ParameterKind::kMatrix && kind_ != ParameterKind::kInteger)
    throw std::logic_error("parameter '" + name_ + "': a number default for a " +
                           parameter_kind_name(kind_));
  if (kind_ == ParameterKind::kInteger && value != std::floor(value))
    throw std::logic_error("parameter '" + name_ + "': integer default " + format_number(value));
  default_ = YAML::Node(value);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::default_value(int value) {
  return default_value(static_cast<double>(value));
}

ParameterDeclaration& ParameterDeclaration::default_value(bool value) {
  if (kind_ != ParameterKind::kBoolean)
    throw std::logic_error("parameter '" + name_ + "': a boolean default for a " +
                           parameter_kind_name(kind_));
  default_ = YAML::Node(value);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::default_value(const char* value) {
  return default_value(std::string(value));
}

ParameterDeclaration& ParameterDeclaration::default_value(const std::string& value) {
  if (kind_ != ParameterKind::kString)
    throw std::logic_error("parameter '" + name_ + "': a string default for a " +
                           parameter_kind_name(kind_));
  default_ = YAML::Node(value);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::default_value(const std::vector<double>& value) {
  if (kind_ != ParameterKind::kVector && kind_ != ParameterKind::kMatrix)
    throw std::logic_error("parameter '" + name_ + "': a list default for a " +
                           parameter_kind_name(kind_));
  default_ = number_list(value);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::default_value(
    const std::vector<std::vector<double>>& value) {
  if (kind_ != ParameterKind::kMatrix)
    throw std::logic_error("parameter '" + name_ + "': a matrix default for a " +
                           parameter_kind_name(kind_));
  YAML::Node rows(YAML::NodeType::Sequence);
  for (const auto& row : value) rows.push_back(number_list(row));
  default_ = rows;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::optional(std::string meaning) {
  optional_meaning_ = std::move(meaning);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::at_least(double bound) {
  lower_ = bound;
  lower_open_ = false;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::at_most(double bound) {
  upper_ = bound;
  upper_open_ = false;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::greater_than(double bound) {
  lower_ = bound;
  lower_open_ = true;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::less_than(double bound) {
  upper_ = bound;
  upper_open_ = true;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::in(double lower, double upper) {
  return at_least(lower).at_most(upper);
}

ParameterDeclaration& ParameterDeclaration::one_of(std::vector<std::string> choices) {
  choices_ = std::move(choices);
  return *this;
}

ParameterDeclaration& ParameterDeclaration::size(int size) {
  size_ = size;
  return *this;
}

ParameterDeclaration& ParameterDeclaration::min_size(int size) {
  min_size_ = size;
  return *this;
}

std::string ParameterDeclaration::default_text() const {
  if (default_) return yaml_text(*default_);
  return optional_meaning_;
}

std::string ParameterDeclaration::constraint_text() const {
  std::string text;
  if (lower_ && upper_) {
    text = std::string("in ") + (lower_open_ ? "(" : "[") + format_number(*lower_) + ", " +
           format_number(*upper_) + (upper_open_ ? ")" : "]");
  } else if (lower_) {
    text = (lower_open_ ? "> " : ">= ") + format_number(*lower_);
  } else if (upper_) {
    text = (upper_open_ ? "< " : "<= ") + format_number(*upper_);
  }
  if (!choices_.empty()) {
    text = "one of ";
    for (std::size_t i = 0; i < choices_.size(); ++i) text += (i ? ", " : "") + choices_[i];
  }
  auto add = [&](const std::string& part) { text += (text.empty() ? "" : "; ") + part; };
  if (size_ >= 0) add(std::to_string(size_) + (size_ == 1 ? " element" : " elements"));
  if (min_size_ >= 0)
    add("at least " + std::to_string(min_size_) + (min_size_ == 1 ? " element" : " elements"));
  return text;
}

std::string ParameterDeclaration::check_number(double value) const {
  const bool below = lower_ && (lower_open_ ? !(value > *lower_) : !(value >= *lower_));
  const bool above = upper_ && (upper_open_ ? !(value < *upper_) : !(value <= *upper_));
  if (!below && !above) return "";
  std::string bounds = constraint_text();
  if (const auto semicolon = bounds.find(';'); semicolon != std::string::npos)
    bounds.resize(semicolon);
  if (bounds.rfind("in ", 0) == 0) bounds = "in" + bounds.substr(2);
  return "must be " + bounds + (unit_.empty() ? "" : " (" + unit_ + ")") + ", got " +
         format_number(value);
}

std::string ParameterDeclaration::check(const YAML::Node& value) const {
  auto scalar_number = [&](const YAML::Node& node, const std::string& what) -> std::string {
    if (!node.IsScalar()) return "expected " + what + ", got " + node_kind(node);
    std::string error;
    const auto value = scalar_value(node, error);
    if (!value) return error.empty() ? "expected " + what + ", got '" + node.Scalar() + "'" : error;
    const double number = *value;
    if (kind_ == ParameterKind::kInteger && number != std::floor(number))
      return "expected an integer, got " + node.Scalar();
    return check_number(number);
  };
  auto elements = [&](const YAML::Node& list, const std::string& where) -> std::string {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsScalar())
        return where + "element " + std::to_string(i) + " is not a number (a matrix was given?)";
      std::string error = scalar_number(list[i], "a number");
      if (!error.empty()) return where + "element " + std::to_string(i) + ": " + error;
    }
    return "";
  };
  auto count_check = [&](std::size_t count) -> std::string {
    if (size_ >= 0 && count != static_cast<std::size_t>(size_))
      return "must have " + std::to_string(size_) + (size_ == 1 ? " element" : " elements") +
             ", got " + std::to_string(count);
    if (min_size_ >= 0 && count < static_cast<std::size_t>(min_size_))
      return "must have at least " +
             (min_size_ == 1 ? std::string("one element")
                             : std::to_string(min_size_) + " elements") +
             ", got " + std::to_string(count);
    return "";
  };
  switch (kind_) {
    case ParameterKind::kNumber:
      return scalar_number(value, "a number");
    case ParameterKind::kInteger:
      return scalar_number(value, "an integer");
    case ParameterKind::kBoolean: {
      bool flag = false;
      if (!value.IsScalar() || !YAML::convert<bool>::decode(value, flag))
        return "expected true or false";
      return "";
    }
    case ParameterKind::kString: {
      if (!value.IsScalar()) return std::string("expected a string, got ") + node_kind(value);
      if (choices_.empty()) return "";
      for (const auto& choice : choices_)
        if (value.Scalar() == choice) return "";
      return "must be " + constraint_text() + ", got '" + value.Scalar() + "'";
    }
    case ParameterKind::kVector: {
      if (value.IsScalar()) {
        std::string error = scalar_number(value, "a number");
        return error.empty() ? count_check(1) : error;
      }
      if (!value.IsSequence())
        return std::string("expected a number or a list of numbers, got ") + node_kind(value);
      std::string error = elements(value, "");
      return error.empty() ? count_check(value.size()) : error;
    }
    case ParameterKind::kMatrix: {
      if (value.IsScalar()) return scalar_number(value, "a number");
      if (!value.IsSequence() || value.size() == 0) return "expected a number or a list of rows";
      if (value[0].IsScalar()) return elements(value, "");
      const std::size_t cols = value[0].IsSequence() ? value[0].size() : 0;
      for (std::size_t r = 0; r < value.size(); ++r) {
        if (!value[r].IsSequence() || value[r].size() != cols)
          return "row " + std::to_string(r) + " does not have " + std::to_string(cols) +
                 " elements like row 0";
        std::string error = elements(value[r], "row " + std::to_string(r) + ", ");
        if (!error.empty()) return error;
      }
      return "";
    }
  }
  return "";
}

}  // namespace tandem
