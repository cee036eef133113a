#include "yaml_json.hpp"

#include "tandem/parameter_declaration.hpp"

namespace tandem {

nlohmann::ordered_json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& element : node) array.push_back(yaml_to_json(element));
      return array;
    }
    case YAML::NodeType::Map: {
      nlohmann::ordered_json object = nlohmann::ordered_json::object();
      for (auto it = node.begin(); it != node.end(); ++it)
        object[it->first.Scalar()] = yaml_to_json(it->second);
      return object;
    }
    case YAML::NodeType::Scalar: {
      if (node.Tag() != "!") {  // a quoted scalar stays a string
        if (const auto number = yaml_number(node)) {
          const double value = *number;
          if (value == static_cast<double>(static_cast<long long>(value)) &&
              node.Scalar().find_first_of(".eE") == std::string::npos)
            return static_cast<long long>(value);
          return value;
        }
        bool flag = false;
        if (YAML::convert<bool>::decode(node, flag)) return flag;
      }
      return node.Scalar();
    }
    default:
      return nullptr;
  }
}

}  // namespace tandem
