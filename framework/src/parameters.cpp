#include "tandem/parameters.hpp"

#include <cmath>
#include <limits>

namespace tandem {
namespace {

const char* kind_name(const YAML::Node& node) {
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

}  // namespace

Parameters::Parameters(std::string block_name, YAML::Node values,
                       std::map<std::string, SourceLocation> locations,
                       SourceLocation block_location)
    : block_name_(std::move(block_name)),
      values_(std::move(values)),
      locations_(std::move(locations)),
      block_location_(std::move(block_location)) {}

bool Parameters::has(const std::string& name) const {
  return values_.IsMap() && values_[name].IsDefined() && !values_[name].IsNull();
}

SourceLocation Parameters::location(const std::string& name) const {
  const auto it = locations_.find(name);
  return it == locations_.end() ? block_location_ : it->second;
}

void Parameters::fail(const std::string& name, const std::string& message) const {
  throw DiagramError(location(name),
                     "block '" + block_name_ + "', parameter '" + name + "': " + message);
}

YAML::Node Parameters::require(const std::string& name) const {
  if (!has(name))
    throw DiagramError(block_location_,
                       "block '" + block_name_ + "' is missing required parameter '" + name + "'");
  return values_[name];
}

double Parameters::to_number(const std::string& name, const YAML::Node& node) const {
  if (!node.IsScalar()) fail(name, std::string("expected a number, got ") + kind_name(node));
  const std::string& text = node.Scalar();
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || text.empty())
    fail(name, "expected a number, got '" + text + "'");
  if (!std::isfinite(value)) fail(name, "expected a finite number, got '" + text + "'");
  return value;
}

double Parameters::number(const std::string& name) const { return to_number(name, require(name)); }

double Parameters::number(const std::string& name, double fallback) const {
  return has(name) ? number(name) : fallback;
}

int Parameters::integer(const std::string& name) const {
  const double value = number(name);
  if (value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max())
    fail(name, "expected an integer, got " + values_[name].Scalar());
  return static_cast<int>(value);
}

int Parameters::integer(const std::string& name, int fallback) const {
  return has(name) ? integer(name) : fallback;
}

bool Parameters::boolean(const std::string& name, bool fallback) const {
  if (!has(name)) return fallback;
  bool value = false;
  const YAML::Node node = values_[name];
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    fail(name, "expected true or false");
  return value;
}

std::string Parameters::string(const std::string& name) const {
  const YAML::Node node = require(name);
  if (!node.IsScalar()) fail(name, std::string("expected a string, got ") + kind_name(node));
  return node.Scalar();
}

std::string Parameters::string(const std::string& name, const std::string& fallback) const {
  return has(name) ? string(name) : fallback;
}

Eigen::VectorXd Parameters::vector(const std::string& name) const {
  const YAML::Node node = require(name);
  if (node.IsScalar()) return Eigen::VectorXd::Constant(1, to_number(name, node));
  if (!node.IsSequence())
    fail(name, std::string("expected a number or a list of numbers, got ") + kind_name(node));
  Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar())
      fail(name, "element " + std::to_string(i) + " is not a number (a matrix was given?)");
    v(static_cast<Eigen::Index>(i)) = to_number(name, node[i]);
  }
  return v;
}

Eigen::VectorXd Parameters::vector(const std::string& name, const Eigen::VectorXd& fallback) const {
  return has(name) ? vector(name) : fallback;
}

Eigen::MatrixXd Parameters::matrix(const std::string& name) const {
  const YAML::Node node = require(name);
  if (node.IsScalar()) return Eigen::MatrixXd::Constant(1, 1, to_number(name, node));
  if (!node.IsSequence() || node.size() == 0) fail(name, "expected a number or a list of rows");
  if (node[0].IsScalar()) return vector(name).transpose();
  const auto rows = static_cast<Eigen::Index>(node.size());
  const auto cols = static_cast<Eigen::Index>(node[0].size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const YAML::Node row = node[static_cast<std::size_t>(r)];
    if (!row.IsSequence() || static_cast<Eigen::Index>(row.size()) != cols)
      fail(name, "row " + std::to_string(r) + " does not have " + std::to_string(cols) +
                     " elements like row 0");
    for (Eigen::Index c = 0; c < cols; ++c)
      m(r, c) = to_number(name, row[static_cast<std::size_t>(c)]);
  }
  return m;
}

Eigen::MatrixXd Parameters::matrix(const std::string& name, const Eigen::MatrixXd& fallback) const {
  return has(name) ? matrix(name) : fallback;
}

}  // namespace tandem
