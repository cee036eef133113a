#include "fmu_instance.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "tandem/value.hpp"

namespace tandem::fmu {

namespace {

std::vector<int> first_positions(std::size_t count) {
  std::vector<int> positions(count);
  for (std::size_t i = 0; i < count; ++i) positions[i] = static_cast<int>(i);
  return positions;
}

}  // namespace

VariableGroup::VariableGroup(const std::vector<const Variable*>& variables)
    : VariableGroup(variables, first_positions(variables.size())) {}

VariableGroup::VariableGroup(const std::vector<const Variable*>& variables,
                             const std::vector<int>& positions)
    : size_(variables.size()) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const Variable* variable = variables[i];
    Part* part = nullptr;
    for (auto& existing : parts_)
      if (existing.type == variable->type) part = &existing;
    if (part == nullptr) {
      parts_.push_back({variable->type, {}, {}, {}, {}});
      part = &parts_.back();
    }
    part->references.push_back(variable->value_reference);
    part->positions.push_back(positions[i]);
    part->variables.push_back(variable);
  }
  for (auto& part : parts_) part.storage.assign(part.references.size(), 0);
}

FmuInstance::FmuInstance(std::shared_ptr<const FmuArchive> archive, Interface interface,
                         std::string block)
    : archive_(std::move(archive)),
      model_(archive_->model()),
      interface_(interface),
      block_(std::move(block)) {}

namespace {

/// `value` as integer type T; throws when it is not finite or outside T's range.
template <class T>
T to_integer(double value, const Variable& variable, double time) {
  const double rounded = std::nearbyint(value);
  const auto [low, high] = integer_range(variable.type);
  const bool fits = std::isfinite(value) && rounded >= low && rounded <= high;
  if (!fits)
    throw std::runtime_error("input '" + variable.name + "' is " + format_number(value) +
                             " at t = " + format_number(time) + " s, outside the range of " +
                             variable_type_name(variable.type) + " [" + format_number(low) + ", " +
                             format_number(high) + "]");
  return static_cast<T>(rounded);
}

template <class T>
T* typed(std::vector<std::uint64_t>& storage) {
  return reinterpret_cast<T*>(storage.data());
}

}  // namespace

void FmuInstance::set(VariableGroup& group, const double* values, double time) {
  ensure_usable("fmiSet", time);
  for (auto& part : group.parts()) {
    const std::size_t n = part.references.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double value = values[part.positions[i]];
      const Variable& variable = *part.variables[i];
      switch (part.type) {
        case VariableType::kFloat64:
          typed<double>(part.storage)[i] = value;
          break;
        case VariableType::kFloat32: {
          if (std::isfinite(value) && std::abs(value) > std::numeric_limits<float>::max())
            throw std::runtime_error("input '" + variable.name + "' is " + format_number(value) +
                                     " at t = " + format_number(time) +
                                     " s, outside the range of Float32");
          typed<float>(part.storage)[i] = static_cast<float>(value);
          break;
        }
        case VariableType::kInt8:
          typed<std::int8_t>(part.storage)[i] = to_integer<std::int8_t>(value, variable, time);
          break;
        case VariableType::kUInt8:
          typed<std::uint8_t>(part.storage)[i] = to_integer<std::uint8_t>(value, variable, time);
          break;
        case VariableType::kInt16:
          typed<std::int16_t>(part.storage)[i] = to_integer<std::int16_t>(value, variable, time);
          break;
        case VariableType::kUInt16:
          typed<std::uint16_t>(part.storage)[i] = to_integer<std::uint16_t>(value, variable, time);
          break;
        case VariableType::kInt32:
          typed<std::int32_t>(part.storage)[i] = to_integer<std::int32_t>(value, variable, time);
          break;
        case VariableType::kUInt32:
          typed<std::uint32_t>(part.storage)[i] = to_integer<std::uint32_t>(value, variable, time);
          break;
        case VariableType::kInt64:
          typed<std::int64_t>(part.storage)[i] = to_integer<std::int64_t>(value, variable, time);
          break;
        case VariableType::kUInt64:
          typed<std::uint64_t>(part.storage)[i] = to_integer<std::uint64_t>(value, variable, time);
          break;
        case VariableType::kBoolean:
          if (boolean_is_int())
            typed<int>(part.storage)[i] = value != 0.0 ? 1 : 0;
          else
            typed<bool>(part.storage)[i] = value != 0.0;
          break;
        case VariableType::kString:
        case VariableType::kOther:
          throw std::logic_error("a port of a String or binary variable");
      }
    }
    check(set_raw(part.type, part.references.data(), n, part.storage.data()),
          model_.fmi_version == 2 ? "fmi2Set" : "fmi3Set", time);
  }
}

void FmuInstance::get(VariableGroup& group, double* values, double time) {
  ensure_usable("fmiGet", time);
  for (auto& part : group.parts()) {
    const std::size_t n = part.references.size();
    check(get_raw(part.type, part.references.data(), n, part.storage.data()),
          model_.fmi_version == 2 ? "fmi2Get" : "fmi3Get", time);
    for (std::size_t i = 0; i < n; ++i) {
      double& value = values[part.positions[i]];
      switch (part.type) {
        case VariableType::kFloat64:
          value = typed<double>(part.storage)[i];
          break;
        case VariableType::kFloat32:
          value = typed<float>(part.storage)[i];
          break;
        case VariableType::kInt8:
          value = typed<std::int8_t>(part.storage)[i];
          break;
        case VariableType::kUInt8:
          value = typed<std::uint8_t>(part.storage)[i];
          break;
        case VariableType::kInt16:
          value = typed<std::int16_t>(part.storage)[i];
          break;
        case VariableType::kUInt16:
          value = typed<std::uint16_t>(part.storage)[i];
          break;
        case VariableType::kInt32:
          value = typed<std::int32_t>(part.storage)[i];
          break;
        case VariableType::kUInt32:
          value = typed<std::uint32_t>(part.storage)[i];
          break;
        case VariableType::kInt64:
          value = static_cast<double>(typed<std::int64_t>(part.storage)[i]);
          break;
        case VariableType::kUInt64:
          value = static_cast<double>(typed<std::uint64_t>(part.storage)[i]);
          break;
        case VariableType::kBoolean:
          value = boolean_is_int() ? (typed<int>(part.storage)[i] != 0 ? 1.0 : 0.0)
                                   : (typed<bool>(part.storage)[i] ? 1.0 : 0.0);
          break;
        case VariableType::kString:
        case VariableType::kOther:
          throw std::logic_error("a port of a String or binary variable");
      }
    }
  }
}

void FmuInstance::check(int status, const char* call, double t, bool discard_fails) {
  // 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal (FMI 2 and 3 alike).
  if (status <= 1 || (status == 2 && !discard_fails)) return;
  static const char* const kNames[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
  const char* name = status >= 0 && status <= 5 ? kNames[status] : "an unknown status";
  broken_ = true;
  if (status == 4) mark_fatal();
  std::string message = std::string(call) + " returned " + name + " at t = " + format_number(t) +
                        " s (FMU " + archive_->path() + ")";
  if (!last_message_.empty()) message += ": the FMU logged \"" + last_message_ + "\"";
  throw std::runtime_error(message);
}

void FmuInstance::ensure_usable(const char* call, double t) const {
  if (!broken()) return;
  throw std::runtime_error(std::string("cannot call ") + call + " at t = " + format_number(t) +
                           " s: the FMU " + archive_->path() + " returned Error or Fatal before" +
                           (last_message_.empty() ? "" : " (\"" + last_message_ + "\")"));
}

void FmuInstance::log(int status, const char* category, const char* message) noexcept try {
  const std::string text = message != nullptr ? message : "";
  if (status >= 1) last_message_ = text;
  const std::string line =
      "FMU '" + block_ + "' [" + (category != nullptr ? category : "") + "]: " + text;
  if (status >= 3)
    spdlog::error("{}", line);
  else if (status >= 1)
    spdlog::warn("{}", line);
  else
    spdlog::debug("{}", line);
} catch (...) {
  // Out of memory while logging: the message is lost, the FMU's call goes on.
}

// Each in its own file, over its version's functions.
std::unique_ptr<FmuInstance> make_fmi2_instance(std::shared_ptr<const FmuArchive> archive,
                                                Interface interface, const std::string& block);
std::unique_ptr<FmuInstance> make_fmi3_instance(std::shared_ptr<const FmuArchive> archive,
                                                Interface interface, const std::string& block);

std::unique_ptr<FmuInstance> make_instance(std::shared_ptr<const FmuArchive> archive,
                                           Interface interface, const std::string& block) {
  const int version = archive->model().fmi_version;
  return version == 2 ? make_fmi2_instance(std::move(archive), interface, block)
                      : make_fmi3_instance(std::move(archive), interface, block);
}

}  // namespace tandem::fmu
