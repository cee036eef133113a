#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "tandem/error.hpp"
#include "yaml_location.hpp"

namespace tandem {
namespace {

/// Line and column (from 1) of byte `offset` of `text`.
SourceLocation position(const std::string& file, const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;  // count characters, not continuation bytes
    }
  }
  return {file, line, column};
}

/// The offset of the first byte that is not part of well-formed UTF-8, or npos.
std::size_t invalid_utf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int length = 0;
    unsigned minimum = 0;
    if (byte < 0x80) {
      ++i;
      continue;
    } else if ((byte & 0xE0) == 0xC0) {
      length = 2;
      minimum = 0x80;
    } else if ((byte & 0xF0) == 0xE0) {
      length = 3;
      minimum = 0x800;
    } else if ((byte & 0xF8) == 0xF0) {
      length = 4;
      minimum = 0x10000;
    } else {
      return i;
    }
    if (i + static_cast<std::size_t>(length) > text.size()) return i;
    unsigned code = byte & (0xFF >> (length + 1));
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next & 0xC0) != 0x80) return i;
      code = (code << 6) | (next & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    if (code < minimum || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return i;
    i += static_cast<std::size_t>(length);
  }
  return std::string::npos;
}

/// The offset where flow brackets (`[`, `{`) first nest deeper than `max_depth`, or npos.
/// yaml-cpp parses flow collections recursively; this keeps it away from its own limits.
std::size_t too_deep_flow(const std::string& text, int max_depth) {
  int depth = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (comment) {
      comment = ch != '\n';
      continue;
    }
    if (quote != 0) {
      if (ch == '\\' && quote == '"') {
        ++i;
      } else if (ch == quote) {
        quote = 0;
      }
      continue;
    }
    if (ch == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      comment = true;
    } else if ((ch == '"' || ch == '\'') &&
               (i == 0 || std::string(" \t\n[{,:").find(text[i - 1]) != std::string::npos)) {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      if (++depth > max_depth) return i;
    } else if ((ch == ']' || ch == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

/// A plain scalar's kind and number, as YAML's core schema (and yaml-cpp) read it.
Value plain_scalar(const std::string& text) {
  static const char* const kTrue[] = {"y",    "Y",    "yes", "Yes", "YES", "true",
                                      "True", "TRUE", "on",  "On",  "ON"};
  static const char* const kFalse[] = {"n",     "N",     "no",  "No",  "NO", "false",
                                       "False", "FALSE", "off", "Off", "OFF"};
  if (text.empty()) return Value::scalar(Value::Kind::kNull, text);
  // A decimal number: read by from_chars (correctly rounded, as the stream yaml-cpp uses is).
  std::string_view digits(text);
  if (digits.front() == '+') digits.remove_prefix(1);
  if (!digits.empty() && digits.find_first_not_of("0123456789.eE+-") == std::string_view::npos &&
      digits.find_first_of("0123456789") != std::string_view::npos) {
    double number = 0.0;
    const auto end = digits.data() + digits.size();
    const auto parsed = std::from_chars(digits.data(), end, number);
    if (parsed.ptr == end &&
        (parsed.ec == std::errc() || parsed.ec == std::errc::result_out_of_range)) {
      if (parsed.ec == std::errc::result_out_of_range)
        number = std::strtod(std::string(digits).c_str(), nullptr);  // inf or a denormal
      return Value::scalar(Value::Kind::kNumber, text, false, number);
    }
  }
  for (const char* word : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
    if (text == word)
      return Value::scalar(Value::Kind::kNumber, text, false,
                           std::numeric_limits<double>::infinity());
  for (const char* word : {"-.inf", "-.Inf", "-.INF"})
    if (text == word)
      return Value::scalar(Value::Kind::kNumber, text, false,
                           -std::numeric_limits<double>::infinity());
  for (const char* word : {".nan", ".NaN", ".NAN"})
    if (text == word)
      return Value::scalar(Value::Kind::kNumber, text, false,
                           std::numeric_limits<double>::quiet_NaN());
  for (const char* word : kTrue)
    if (text == word) return Value::scalar(Value::Kind::kBool, text, false, 1.0);
  for (const char* word : kFalse)
    if (text == word) return Value::scalar(Value::Kind::kBool, text, false, 0.0);
  return Value::scalar(Value::Kind::kString, text);
}

/// Walks the parser's events once: checks the nesting depth, the expanded size and duplicate
/// keys, and builds the first document's value tree.
class DocumentReader : public YAML::EventHandler {
 public:
  DocumentReader(std::shared_ptr<const ValueSource> source, const YamlLimits& limits,
                 const std::string& text)
      : source_(std::move(source)), file_(source_->name), limits_(limits), text_(text) {}

  /// The first document's root (null for an empty text).
  Value take_root() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark& mark) override {
    // yaml-cpp 0.7 does not consume a ',' outside a flow collection (`, a`, or `[a],` after a
    // document): it returns an empty document there, again and again, without moving on, so
    // the loop over documents never ended (found by fuzzing). A document that starts where
    // the previous one did is that loop.
    const bool comma = mark.pos >= 0 && static_cast<std::size_t>(mark.pos) < text_.size() &&
                       text_[static_cast<std::size_t>(mark.pos)] == ',';
    if (documents_++ > 0 && (mark.pos == last_start_ || comma))
      fail(mark, "malformed YAML: ',' outside a flow collection ([a, b] or {a: 1, b: 2})");
    // A second document would be ignored: say so rather than drop it.
    if (documents_ > 1)
      fail(mark, "a second YAML document ('---'): a diagram, sweep or value is one document");
    last_start_ = mark.pos;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    leaf(mark, anchor, "~", 1, Value::scalar(Value::Kind::kNull, ""));
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // Counted before anything is taken from the anchor: the alias bomb is refused at the alias
    // that crosses the limit, whatever the size it would have expanded to.
    const auto it = sizes_.find(anchor);
    const std::size_t size = it == sizes_.end() ? 1 : it->second;
    if (size > limits_.max_alias_nodes - std::min(alias_nodes_, limits_.max_alias_nodes))
      fail(mark, "the aliases expand to more than " + std::to_string(limits_.max_alias_nodes) +
                     " nodes: an alias bomb?");
    alias_nodes_ += size;
    const auto anchored = anchored_.find(anchor);
    leaf(mark, 0, "*alias", size, anchored == anchored_.end() ? Value() : anchored->second, false);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    // A merge key would be taken as a key named "<<" and its entries lost; refuse it (a quoted
    // "<<" is that name).
    if (value == "<<" && tag != "!" && !stack_.empty() && stack_.back().map &&
        stack_.back().expect_key)
      fail(mark,
           "YAML merge keys ('<<:') are not supported: write the keys out (a diagram can "
           "reuse another with extends:)");
    // Tag "!" is a quoted (or explicitly non-specific) scalar: always a string.
    leaf(mark, anchor, value, 1,
         tag == "!" ? Value::scalar(Value::Kind::kString, value, true) : plain_scalar(value));
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;
    YAML::anchor_t anchor = 0;
    YAML::Mark mark;
    std::size_t size = 1;  ///< nodes below and including this one, aliases expanded
    /// The keys seen so far and where: searched in turn while few (most maps of a diagram
    /// have one to four keys), through an index once there are many (`blocks:`).
    std::vector<std::pair<std::string, YAML::Mark>> keys;
    std::unordered_map<std::string, std::size_t> key_index;
    std::string last_key;  ///< the key whose value comes next (maps)
    std::string name;      ///< the key this collection is the value of
    Value::List elements;  ///< a list's elements so far
    Value::Map entries;    ///< a map's entries so far
    Value key;             ///< a map's key whose value comes next

    /// Where key `text` was first seen in this map, or nullptr.
    const YAML::Mark* seen(const std::string& text) const {
      if (!key_index.empty()) {
        const auto it = key_index.find(text);
        return it == key_index.end() ? nullptr : &keys[it->second].second;
      }
      for (const auto& [key, where] : keys)
        if (key == text) return &where;
      return nullptr;
    }
    void add_key(const std::string& text, const YAML::Mark& mark) {
      keys.emplace_back(text, mark);
      if (keys.size() == kIndexFrom) {
        for (std::size_t k = 0; k < keys.size(); ++k) key_index.emplace(keys[k].first, k);
      } else if (keys.size() > kIndexFrom) {
        key_index.emplace(text, keys.size() - 1);
      }
    }
    static constexpr std::size_t kIndexFrom = 16;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw DiagramError(location_of(file_, mark), message);
  }

  /// Counts `size` nodes (one, or an alias's expansion, already checked) into the collection
  /// being read, so that an anchor on it knows how many nodes an alias of it adds.
  void add(std::size_t size) {
    if (!stack_.empty()) stack_.back().size += size;
  }

  /// `value` is complete: the root, a list's element, or a map's key or value.
  void place(Value value) {
    if (documents_ > 1) return;  // only the first document is read
    if (stack_.empty()) {
      root_ = std::move(value);
      return;
    }
    Frame& frame = stack_.back();
    if (!frame.map) {
      frame.elements.push_back(std::move(value));
    } else if (frame.expect_key) {
      frame.key = std::move(value);
    } else {
      frame.entries.push_back({std::move(frame.key), std::move(value)});
      frame.key = Value();
    }
  }

  /// A node in the current collection is complete: in a map, a key or a value.
  void completed() {
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = !stack_.back().expect_key;
  }

  Value located(Value value, const YAML::Mark& mark) const {
    return std::move(value).at(source_, mark.line + 1, mark.column + 1);
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& text,
            std::size_t size, Value value, bool relocate = true) {
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key) {
      Frame& frame = stack_.back();
      const YAML::Mark* seen = frame.seen(text);
      if (seen == nullptr) {
        frame.add_key(text, mark);
      } else if (text != "*alias") {
        const std::string first = " (first at line " + std::to_string(seen->line + 1) +
                                  ", column " + std::to_string(seen->column + 1) + ")";
        // A block defined twice is said so; any other key twice is a duplicate key.
        if (stack_.size() == 2 && frame.name == "blocks")
          fail(mark, "block '" + text + "' is defined twice" + first);
        fail(mark, "duplicate key '" + text + "'" + first);
      }
      frame.last_key = text;
      // A key must be a name: a list or map as a key has no text to look it up by.
      if (!relocate && !value.is_scalar() && !value.is_null())
        fail(mark, "a key must be a name, not an alias of a list or map");
    }
    if (relocate) value = located(std::move(value), mark);
    if (anchor != 0) {
      sizes_[anchor] = size;
      anchored_[anchor] = value;
    }
    add(size);
    place(std::move(value));
    completed();
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth)
      fail(mark,
           "maps and lists nest more than " + std::to_string(limits_.max_depth) + " levels deep");
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key)
      fail(mark, "a key must be a name, not a list or map");
    Frame frame;
    frame.map = map;
    frame.anchor = anchor;
    frame.mark = mark;
    if (!stack_.empty() && stack_.back().map) frame.name = stack_.back().last_key;
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame done = std::move(stack_.back());
    stack_.pop_back();
    Value value = done.map ? Value(std::move(done.entries)) : Value(std::move(done.elements));
    value = located(std::move(value), done.mark);
    if (done.anchor != 0) {
      sizes_[done.anchor] = done.size;
      anchored_[done.anchor] = value;
    }
    if (!stack_.empty()) stack_.back().size += done.size;
    place(std::move(value));
    completed();
  }

  std::shared_ptr<const ValueSource> source_;
  std::string file_;
  YamlLimits limits_;
  const std::string& text_;  ///< the text parsed (outlives the reader)
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::map<YAML::anchor_t, Value> anchored_;
  std::size_t alias_nodes_ = 0;  ///< nodes the aliases so far added
  int documents_ = 0;            ///< documents started
  int last_start_ = 0;           ///< where the last one started (byte offset)
  Value root_;
};

}  // namespace

Value load_yaml_document(const std::string& text, std::shared_ptr<const ValueSource> source,
                         const YamlLimits& limits, PhaseClock* clock) {
  const std::string file = source->name;
  if (text.size() > limits.max_bytes)
    throw DiagramError({file, 0, 0},
                       "the file has " + std::to_string(text.size()) + " bytes, more than the " +
                           std::to_string(limits.max_bytes) + " a diagram or sweep may have");
  if (const auto bad = invalid_utf8(text); bad != std::string::npos)
    throw DiagramError(
        position(file, text, bad), "the text is not UTF-8 (byte 0x" + [&] {
          std::ostringstream hex;
          hex << std::hex << static_cast<int>(static_cast<unsigned char>(text[bad]));
          return hex.str();
        }() + ")");
  if (const auto deep = too_deep_flow(text, limits.max_depth); deep != std::string::npos)
    throw DiagramError(
        position(file, text, deep),
        "maps and lists nest more than " + std::to_string(limits.max_depth) + " levels deep");
  lap(clock, "yaml: size, UTF-8, flow depth");
  try {
    // One scan: the parser's events are checked and built into the value tree at once.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentReader reader(std::move(source), limits, text);
    while (parser.HandleNextDocument(reader)) {
    }
    lap(clock, "yaml: one scan (checks and value tree)");
    return reader.take_root();
  } catch (const YAML::ParserException& e) {
    throw DiagramError(location_of(file, e.mark), "malformed YAML: " + e.msg);
  }
}

Value load_yaml_document(const std::string& text, const std::string& file, const YamlLimits& limits,
                         PhaseClock* clock) {
  return load_yaml_document(text, std::make_shared<const ValueSource>(ValueSource{file, {}, 0, 0}),
                            limits, clock);
}

}  // namespace tandem
