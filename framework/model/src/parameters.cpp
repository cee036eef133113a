#include "tandem/parameters.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tandem/block.hpp"
#include "tandem/block_declaration.hpp"
#include "tandem/suggest.hpp"

namespace tandem {

namespace {

Parameters::Values pairs_of(const Value& map) {
  Parameters::Values values;
  values.reserve(map.size());
  for (const auto& entry : map.entries()) values.emplace_back(entry.key.text(), entry.value);
  return values;
}

}  // namespace

Parameters::Parameters() : given_(std::make_shared<Given>()) {}

Parameters::Parameters(std::string block_name, const Value& values,
                       std::map<std::string, SourceLocation> locations,
                       SourceLocation block_location)
    : Parameters(std::move(block_name), pairs_of(values), std::move(locations),
                 std::move(block_location)) {}

Parameters::Parameters(std::string block_name, Values values,
                       std::map<std::string, SourceLocation> locations,
                       SourceLocation block_location) {
  // A value the map does not place is at its block, as location() said of a name it lacked.
  std::vector<SourceLocation> in_order;
  in_order.reserve(values.size());
  for (const auto& [name, value] : values) {
    const auto it = locations.find(name);
    in_order.push_back(it != locations.end() ? it->second : block_location);
  }
  *this = Parameters(std::move(block_name), std::move(values), in_order, block_location);
}

Parameters::Parameters(std::string block_name, Values values,
                       const std::vector<SourceLocation>& locations,
                       const SourceLocation& block_location) {
  auto given = std::make_shared<Given>();
  given->block_name = std::move(block_name);
  given->block_location = CompactLocation(block_location);
  // Exactly one per value, the block's where none was given.
  given->locations.assign(values.size(), given->block_location);
  for (std::size_t i = 0; i < locations.size() && i < values.size(); ++i)
    given->locations[i] = CompactLocation(locations[i]);
  given->values = std::move(values);
  given_ = std::move(given);
}

const Value* Parameters::find(const std::string& name) const {
  for (const auto& [key, value] : given_->values)
    if (key == name) return &value;
  return nullptr;
}

std::vector<DiagramError> Parameters::errors_against(
    const BlockDeclaration& declaration, const std::set<std::string>& unresolved) const {
  std::vector<DiagramError> errors;
  const std::string& block_name = given_->block_name;
  for (const auto& [key, value] : given_->values) {
    if (key == "type") continue;
    const ParameterDeclaration* declared = declaration.find(key);
    if (declared == nullptr) {
      errors.emplace_back(location(key), "block '" + block_name + "' (" + declaration.type_name() +
                                             ") has no parameter '" + key + "'" +
                                             did_you_mean(key, declaration.parameter_names()));
      continue;
    }
    if (value.is_null()) continue;
    const std::string error = declared->check(value);
    if (!error.empty())
      errors.emplace_back(location(key),
                          "block '" + block_name + "', parameter '" + key + "': " + error);
  }
  for (const auto& parameter : declaration.parameters())
    if (parameter.required() && !has(parameter.name()) && unresolved.count(parameter.name()) == 0)
      errors.emplace_back(
          block_location(),
          "block '" + block_name + "' is missing required parameter '" + parameter.name() + "'");
  return errors;
}

Parameters Parameters::declared_by(const BlockDeclaration& declaration) const {
  if (declaration_ == &declaration) return *this;  // checked already
  const std::vector<DiagramError> errors = errors_against(declaration);
  if (errors.size() == 1) throw errors.front();
  if (!errors.empty()) throw DiagramError(errors);
  Parameters checked = *this;
  checked.declaration_ = &declaration;
  return checked;
}

bool Parameters::has(const std::string& name) const {
  const Value* value = find(name);
  return value != nullptr && !value->is_null();
}

bool Parameters::absent_optional(const std::string& name) const {
  if (has(name)) return false;
  const ParameterDeclaration* declared =
      declaration_ != nullptr ? declaration_->find(name) : nullptr;
  return declared != nullptr && !declared->required() && !declared->default_node();
}

SourceLocation Parameters::location(const std::string& name) const {
  const Values& values = given_->values;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i].first == name) return given_->locations[i].expanded();
  return given_->block_location.expanded();
}

void Parameters::fail(const std::string& name, const std::string& message) const {
  throw DiagramError(location(name),
                     "block '" + given_->block_name + "', parameter '" + name + "': " + message);
}

const Value& Parameters::value(const std::string& name, ParameterKind wanted) const {
  if (declaration_ == nullptr)
    throw std::logic_error("block '" + given_->block_name + "' reads parameter '" + name +
                           "' from parameters not checked against its type's declaration");
  const ParameterDeclaration* declared = declaration_->find(name);
  if (declared == nullptr)
    throw std::logic_error("block type '" + declaration_->type_name() + "' reads parameter '" +
                           name + "', which its declare() does not declare");
  const bool as_number =
      wanted == ParameterKind::kNumber && declared->kind() == ParameterKind::kInteger;
  const bool as_matrix =
      wanted == ParameterKind::kMatrix && declared->kind() == ParameterKind::kVector;
  if (declared->kind() != wanted && !as_number && !as_matrix)
    throw std::logic_error("block type '" + declaration_->type_name() + "' reads " +
                           parameter_kind_name(declared->kind()) + " parameter '" + name +
                           "' as a " + parameter_kind_name(wanted));
  // Given values were checked by declared_by(), the only way to a declaration.
  if (has(name)) return *find(name);
  if (declared->default_node()) return *declared->default_node();
  if (declared->required())
    throw DiagramError(block_location(), "block '" + given_->block_name +
                                             "' is missing required parameter '" + name + "'");
  throw std::logic_error("block type '" + declaration_->type_name() +
                         "' reads optional parameter '" + name +
                         "' without a default although it is absent (check has() first)");
}

double Parameters::to_number(const std::string& name, const Value& node) const {
  std::string error;
  const auto number = scalar_value(node, error);
  if (!number) fail(name, error.empty() ? "expected a number" : error);
  return *number;
}

double Parameters::number(const std::string& name) const {
  return to_number(name, value(name, ParameterKind::kNumber));
}

int Parameters::integer(const std::string& name) const {
  const double number = to_number(name, value(name, ParameterKind::kInteger));
  if (std::abs(number) > std::numeric_limits<int>::max())
    fail(name, "expected an integer, got " + format_number(number));
  return static_cast<int>(number);
}

bool Parameters::boolean(const std::string& name) const {
  const auto flag = boolean_value(value(name, ParameterKind::kBoolean));
  if (!flag) fail(name, "expected true or false");
  return *flag;
}

std::string Parameters::string(const std::string& name) const {
  return value(name, ParameterKind::kString).text();
}

Eigen::VectorXd Parameters::vector(const std::string& name) const {
  const Value& node = value(name, ParameterKind::kVector);
  if (node.is_scalar()) return Eigen::VectorXd::Constant(1, to_number(name, node));
  Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = to_number(name, node[i]);
  return v;
}

Eigen::MatrixXd Parameters::matrix(const std::string& name) const {
  const Value& node = value(name, ParameterKind::kMatrix);
  if (node.is_scalar()) return Eigen::MatrixXd::Constant(1, 1, to_number(name, node));
  if (node[0].is_scalar()) {
    Eigen::MatrixXd row(1, static_cast<Eigen::Index>(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i)
      row(0, static_cast<Eigen::Index>(i)) = to_number(name, node[i]);
    return row;
  }
  const auto rows = static_cast<Eigen::Index>(node.size());
  const auto cols = static_cast<Eigen::Index>(node[0].size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < cols; ++c)
      m(r, c) = to_number(name, node[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
  return m;
}

std::vector<std::string> Parameters::strings(const std::string& name) const {
  const Value& node = value(name, ParameterKind::kStrings);
  if (node.is_scalar()) return {node.text()};
  std::vector<std::string> names;
  names.reserve(node.size());
  for (const auto& element : node.elements()) names.push_back(element.text());
  return names;
}

Value Parameters::map(const std::string& name) const {
  if (absent_optional(name)) return Value(Value::Map{});
  return value(name, ParameterKind::kMap);
}

void Parameters::configure_block(Block& block, void* self, std::type_index type) const {
  if (declaration_ == nullptr)
    throw std::logic_error("block '" + given_->block_name +
                           "' configured from parameters without its type's declaration");
  block.adopt(*declaration_);
  declaration_->assign(self, type, *this);
}

}  // namespace tandem
