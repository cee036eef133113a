#include "tandem/value.hpp"

#include <charconv>
#include <cmath>

#include "tandem/parameter_expression.hpp"

namespace tandem {
namespace {

const Value& null_value() {
  static const Value null;
  return null;
}

const Value::List& no_elements() {
  static const Value::List none;
  return none;
}

const Value::Map& no_entries() {
  static const Value::Map none;
  return none;
}

/// Whether plain `text` would read back as the same string in YAML's flow style.
bool plain_safe(const std::string& text) {
  if (text.empty()) return false;
  if (text.find_first_of(",[]{}#&*!|>'\"%@`") != std::string::npos) return false;
  if (text.find(": ") != std::string::npos || text.back() == ':') return false;
  if (text.front() == ' ' || text.back() == ' ' || text.front() == '-' || text.front() == '?')
    return text.front() == '-' && text.size() > 1 && text[1] != ' ' && text.back() != ' ';
  return true;
}

}  // namespace

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

Value::Value(bool flag) : kind_(Kind::kBool), boolean_(flag), text_(flag ? "true" : "false") {}

Value::Value(double number) : kind_(Kind::kNumber), number_(number), text_(format_number(number)) {}

Value::Value(const char* text) : Value(std::string(text)) {}

Value::Value(std::string text) : kind_(Kind::kString), text_(std::move(text)) {}

Value::Value(List elements)
    : kind_(Kind::kList), list_(std::make_shared<const List>(std::move(elements))) {}

Value::Value(Map entries)
    : kind_(Kind::kMap), map_(std::make_shared<const Map>(std::move(entries))) {}

Value::Value(const std::vector<double>& numbers) : kind_(Kind::kList) {
  List elements;
  elements.reserve(numbers.size());
  for (double number : numbers) elements.emplace_back(number);
  list_ = std::make_shared<const List>(std::move(elements));
}

Value Value::scalar(Kind kind, std::string text, bool quoted, double number) {
  Value value;
  value.kind_ = kind;
  value.text_ = std::move(text);
  value.quoted_ = quoted;
  if (kind == Kind::kNumber) value.number_ = number;
  if (kind == Kind::kBool) value.boolean_ = number != 0.0;
  return value;
}

std::size_t Value::size() const {
  if (kind_ == Kind::kList) return list_->size();
  if (kind_ == Kind::kMap) return map_->size();
  return 0;
}

const Value& Value::operator[](std::size_t i) const {
  if (kind_ != Kind::kList || i >= list_->size()) return null_value();
  return (*list_)[i];
}

const Value::List& Value::elements() const { return kind_ == Kind::kList ? *list_ : no_elements(); }

const Value::Map& Value::entries() const { return kind_ == Kind::kMap ? *map_ : no_entries(); }

const Value* Value::find(std::string_view key) const {
  if (kind_ != Kind::kMap) return nullptr;
  for (const auto& entry : *map_)
    if (entry.key.text_ == key) return &entry.value;
  return nullptr;
}

void Value::set(const Value& key, Value value) {
  Map entries = kind_ == Kind::kMap ? *map_ : Map{};
  bool replaced = false;
  for (auto& entry : entries)
    if (entry.key.text_ == key.text_) {
      entry.value = std::move(value);
      replaced = true;
      break;
    }
  if (!replaced) entries.push_back({key, std::move(value)});
  // The map keeps its own location; a scalar turned map has none of a map.
  if (kind_ != Kind::kMap) {
    text_.clear();
    quoted_ = false;
  }
  kind_ = Kind::kMap;
  map_ = std::make_shared<const Map>(std::move(entries));
}

void Value::set(std::string key, Value value) { set(Value(std::move(key)), std::move(value)); }

void Value::push_back(Value value) {
  List elements = kind_ == Kind::kList ? *list_ : List{};
  elements.push_back(std::move(value));
  kind_ = Kind::kList;
  list_ = std::make_shared<const List>(std::move(elements));
}

SourceLocation Value::location() const {
  if (!source_) return {};
  return {source_->name, line_, column_};
}

Value& Value::at(std::shared_ptr<const ValueSource> source, int line, int column) & {
  source_ = std::move(source);
  line_ = line;
  column_ = column;
  return *this;
}

Value&& Value::at(std::shared_ptr<const ValueSource> source, int line, int column) && {
  return std::move(at(std::move(source), line, column));
}

Value Value::placed(const std::shared_ptr<const ValueSource>& source, int line, int column) const {
  Value copy = *this;
  if (kind_ == Kind::kList) {
    List elements;
    elements.reserve(list_->size());
    for (const auto& element : *list_) elements.push_back(element.placed(source, line, column));
    copy.list_ = std::make_shared<const List>(std::move(elements));
  } else if (kind_ == Kind::kMap) {
    Map entries;
    entries.reserve(map_->size());
    for (const auto& entry : *map_)
      entries.push_back(
          {entry.key.placed(source, line, column), entry.value.placed(source, line, column)});
    copy.map_ = std::make_shared<const Map>(std::move(entries));
  }
  return std::move(copy).at(source, line, column);
}

std::vector<SourceLocation> Value::included_from() const {
  std::vector<SourceLocation> chain;
  for (const ValueSource* source = source_.get(); source && source->included_from;
       source = source->included_from.get())
    chain.push_back({source->included_from->name, source->included_line, source->included_column});
  return chain;
}

std::string Value::flow_text() const {
  switch (kind_) {
    case Kind::kNull:
      return "~";
    case Kind::kList: {
      std::string text = "[";
      for (std::size_t i = 0; i < list_->size(); ++i)
        text += (i ? ", " : "") + (*list_)[i].flow_text();
      return text + "]";
    }
    case Kind::kMap: {
      std::string text = "{";
      for (std::size_t i = 0; i < map_->size(); ++i)
        text += (i ? ", " : "") + (*map_)[i].key.flow_text() + ": " + (*map_)[i].value.flow_text();
      return text + "}";
    }
    case Kind::kString:
      if (!plain_safe(text_)) {
        std::string quoted = "\"";
        for (char ch : text_) {
          if (ch == '"' || ch == '\\') quoted += '\\';
          quoted += ch;
        }
        return quoted + "\"";
      }
      return text_;
    default:
      return text_;
  }
}

std::optional<double> scalar_value(const Value& value, std::string& error) {
  if (value.is_number()) {
    if (std::isfinite(value.number())) return value.number();
    error = "expected a finite number, got '" + value.text() + "'";
    return std::nullopt;
  }
  if (!value.is_scalar() || value.text().empty()) return std::nullopt;
  const std::string& text = value.text();
  // A bare word is a string where a number belongs, not a formula with an unknown name.
  const bool word =
      text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_") ==
      std::string::npos;
  if (word && text != "pi" && text != "e") return std::nullopt;
  return evaluate_parameter_expression(text, error);
}

}  // namespace tandem
