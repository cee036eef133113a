#include "tandem/embed/diagram_builder.hpp"

#include <memory>

#include "tandem/embed/loader.hpp"

namespace tandem {

DiagramBuilder::DiagramBuilder(std::string name) : name_(std::move(name)) {
  top_.push_back({located("name", "name"), located(Value(name_), "name")});
}

Value DiagramBuilder::located(Value value, const std::string& call) const {
  return value.placed(std::make_shared<const ValueSource>(
      ValueSource{"builder '" + name_ + "', " + call, {}, 0, 0}));
}

Value DiagramBuilder::section(Value value, const std::string& call) const {
  // The section alone: its entries keep the places of the calls that made them.
  return std::move(value).at(std::make_shared<const ValueSource>(
                                 ValueSource{"builder '" + name_ + "', " + call, {}, 0, 0}),
                             0, 0);
}

Value DiagramBuilder::settings(const Settings& settings, const std::string& call) {
  Value::Map map;
  map.reserve(settings.size());
  for (const auto& [key, value] : settings) {
    // As a file's map: each key once.
    for (const auto& entry : map)
      if (entry.key.text() == key)
        errors_.emplace_back(located(Value(key), call).location(), "duplicate key '" + key + "'");
    map.push_back({Value(key), value});
  }
  return located(Value(std::move(map)), call);
}

void DiagramBuilder::add(Value::Map& section, const std::string& key, Value value,
                         const std::string& call) {
  // A second call for the same key is a mistake, as a key written twice in a file is.
  for (auto& entry : section)
    if (entry.key.text() == key) {
      errors_.emplace_back(located(Value(key), call).location(), call + " is given twice");
      return;
    }
  section.push_back({located(Value(key), call), std::move(value)});
}

void DiagramBuilder::replace(const std::string& key, Value value) {
  for (auto& entry : top_)
    if (entry.key.text() == key) {
      entry.value = std::move(value);
      return;
    }
  top_.push_back({located(Value(key), key), std::move(value)});
}

DiagramBuilder& DiagramBuilder::rate(double hertz) {
  replace("rate", located(Value(hertz), "rate"));
  return *this;
}

DiagramBuilder& DiagramBuilder::duration(double seconds) {
  replace("duration", located(Value(seconds), "duration"));
  return *this;
}

DiagramBuilder& DiagramBuilder::parameter(const std::string& name, Value value) {
  const std::string call = "parameter '" + name + "'";
  add(parameters_, name, located(std::move(value), call), call);
  return *this;
}

DiagramBuilder& DiagramBuilder::block(const std::string& name, const std::string& type,
                                      Settings parameters) {
  const std::string call = "block '" + name + "'";
  parameters.insert(parameters.begin(), {"type", Value(type)});
  blocks_.push_back({located(Value(name), call), settings(parameters, call)});
  return *this;
}

DiagramBuilder& DiagramBuilder::subsystem(const std::string& name, const std::string& file,
                                          Settings parameters) {
  const std::string call = "subsystem '" + name + "'";
  parameters.insert(parameters.begin(), {"file", Value(file)});
  parameters.insert(parameters.begin(), {"type", Value("subsystem")});
  blocks_.push_back({located(Value(name), call), settings(parameters, call)});
  return *this;
}

DiagramBuilder& DiagramBuilder::wire(const std::string& from, const std::string& to) {
  const std::string text = from + " -> " + to;
  wires_.push_back(located(Value(text), "wire '" + text + "'"));
  return *this;
}

DiagramBuilder& DiagramBuilder::log(const std::vector<std::string>& signals,
                                    const std::string& file) {
  log_signals_.clear();
  for (const auto& signal : signals)
    log_signals_.push_back(located(Value(signal), "log '" + signal + "'"));
  if (!file.empty()) log_file_ = file;
  logs_ = true;
  return *this;
}

DiagramBuilder& DiagramBuilder::metric(const std::string& name, const std::string& of,
                                       const std::string& kind, Settings options) {
  const std::string call = "metric '" + name + "'";
  options.insert(options.begin(), {"kind", Value(kind)});
  options.insert(options.begin(), {"of", Value(of)});
  add(metrics_, name, settings(options, call), call);
  return *this;
}

DiagramBuilder& DiagramBuilder::solver(const std::string& method, Settings options) {
  options.insert(options.begin(), {"method", Value(method)});
  replace("solver", settings(options, "solver"));
  return *this;
}

DiagramBuilder& DiagramBuilder::plugin(const std::string& path) {
  plugins_.push_back(located(Value(path), "plugin '" + path + "'"));
  return *this;
}

DiagramBuilder& DiagramBuilder::input(const std::string& name,
                                      const std::vector<std::string>& targets) {
  const std::string call = "input '" + name + "'";
  Value::List list;
  for (const auto& target : targets) list.emplace_back(target);
  add(inputs_, name, located(Value(std::move(list)), call), call);
  return *this;
}

DiagramBuilder& DiagramBuilder::output(const std::string& name, const std::string& target) {
  const std::string call = "output '" + name + "'";
  add(outputs_, name, located(Value(target), call), call);
  return *this;
}

Value DiagramBuilder::value() const {
  Value::Map root = top_;
  auto add_section = [&](const char* key, Value value) {
    root.push_back({located(Value(key), key), section(std::move(value), key)});
  };
  if (!parameters_.empty()) add_section("parameters", Value(parameters_));
  add_section("blocks", Value(blocks_));
  if (!wires_.empty()) add_section("wires", Value(wires_));
  if (logs_) {
    Value::Map log;
    if (!log_file_.empty())
      log.push_back({located(Value("file"), "log"), located(log_file_, "log")});
    log.push_back({located(Value("signals"), "log"), section(Value(log_signals_), "log")});
    add_section("log", Value(std::move(log)));
  }
  if (!metrics_.empty()) add_section("metrics", Value(metrics_));
  if (!plugins_.empty()) add_section("plugins", Value(plugins_));
  if (!inputs_.empty()) add_section("inputs", Value(inputs_));
  if (!outputs_.empty()) add_section("outputs", Value(outputs_));
  return Value(std::move(root));
}

DiagramSpec DiagramBuilder::build() const {
  if (!errors_.empty()) {
    // The builder's own mistakes (a name given twice), with the reader's of the rest.
    std::vector<DiagramError> errors = errors_;
    try {
      read_diagram(value(), "builder '" + name_ + "'", "");
    } catch (const DiagramError& e) {
      for (const auto& one : e.errors()) errors.push_back(one);
    }
    throw DiagramError(errors);
  }
  return read_diagram(value(), "builder '" + name_ + "'", "");
}

}  // namespace tandem
