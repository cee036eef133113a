#include "value_json.hpp"

#include <cmath>

namespace tandem {

nlohmann::ordered_json value_to_json(const Value& value) {
  switch (value.kind()) {
    case Value::Kind::kList: {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& element : value.elements()) array.push_back(value_to_json(element));
      return array;
    }
    case Value::Kind::kMap: {
      nlohmann::ordered_json object = nlohmann::ordered_json::object();
      for (const auto& entry : value.entries())
        object[entry.key.text()] = value_to_json(entry.value);
      return object;
    }
    case Value::Kind::kNumber: {
      const double number = value.number();
      if (!std::isfinite(number)) return value.text();
      if (number == static_cast<double>(static_cast<long long>(number)) &&
          value.text().find_first_of(".eE") == std::string::npos)
        return static_cast<long long>(number);
      return number;
    }
    case Value::Kind::kBool:
      return value.boolean();
    case Value::Kind::kString:
      return value.text();
    default:
      return nullptr;
  }
}

}  // namespace tandem
