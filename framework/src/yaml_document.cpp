#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <exception>
#include <future>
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

/// Walks the parser's events once: nesting depth, expanded size, duplicate keys.
class DocumentChecker : public YAML::EventHandler {
 public:
  DocumentChecker(std::string file, const YamlLimits& limits)
      : file_(std::move(file)), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    // yaml-cpp 0.7 does not consume a ',' outside a flow collection (`, a`, or `[a],` after a
    // document): it returns an empty document there, again and again, without moving on, so
    // the loop over documents never ended (found by fuzzing). A document that starts where
    // the previous one did is that loop.
    if (documents_++ > 0 && mark.pos == last_start_)
      fail(mark, "malformed YAML: ',' outside a flow collection ([a, b] or {a: 1, b: 2})");
    last_start_ = mark.pos;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    leaf(mark, anchor, "~", 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = sizes_.find(anchor);
    leaf(mark, 0, "*alias", it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    leaf(mark, anchor, value, 1);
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
    std::size_t size = 1;  ///< nodes below and including this one, aliases expanded
    /// The keys seen so far and where: searched in turn while few (most maps of a diagram
    /// have one to four keys), through an index once there are many (`blocks:`).
    std::vector<std::pair<std::string, YAML::Mark>> keys;
    std::unordered_map<std::string, std::size_t> key_index;
    std::string last_key;  ///< the key whose value comes next (maps)
    std::string name;      ///< the key this collection is the value of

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

  void add(const YAML::Mark& mark, std::size_t size) {
    total_ += size;
    if (total_ > limits_.max_expanded_nodes)
      fail(mark, "the document is too large with its aliases expanded (more than " +
                     std::to_string(limits_.max_expanded_nodes) + " nodes): an alias bomb?");
    if (!stack_.empty()) stack_.back().size += size;
  }

  /// A node in the current collection is complete: in a map, a key or a value.
  void completed() {
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = !stack_.back().expect_key;
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& text,
            std::size_t size) {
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
    }
    if (anchor != 0) sizes_[anchor] = size;
    add(mark, size);
    completed();
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth)
      fail(mark,
           "maps and lists nest more than " + std::to_string(limits_.max_depth) + " levels deep");
    Frame frame;
    frame.map = map;
    frame.anchor = anchor;
    if (!stack_.empty() && stack_.back().map) frame.name = stack_.back().last_key;
    stack_.push_back(std::move(frame));
    total_ += 1;
  }

  void close() {
    const Frame done = std::move(stack_.back());
    stack_.pop_back();
    if (done.anchor != 0) sizes_[done.anchor] = done.size;
    if (!stack_.empty()) stack_.back().size += done.size;
    completed();
  }

  std::string file_;
  YamlLimits limits_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::size_t total_ = 0;
  int documents_ = 0;   ///< documents started
  int last_start_ = 0;  ///< where the last one started (byte offset)
};

/// An upper bound on the nodes of `text`, its aliases not expanded: every node but the first
/// begins after a separator, an opening bracket, a key indicator, a block entry ("- ") or a
/// line break; one character starts at most two nodes (a collection and its first entry, as
/// in `[a` or `- a: b`, or an implicit map in a flow sequence and its key, `[a: b, c: d]`),
/// and a key's value (after ':') or a line's first key (after the line break) one.
std::size_t node_bound(const std::string& text) {
  std::size_t bound = 2;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '[' || ch == '{' || ch == ',' || ch == '?') {
      bound += 2;
    } else if (ch == '-') {
      const char next = i + 1 < text.size() ? text[i + 1] : '\n';
      if (next == ' ' || next == '\t' || next == '\n' || next == '\r' || next == '-') bound += 2;
    } else if (ch == ':' || ch == '\n') {
      bound += 1;
    }
  }
  return bound;
}

/// The event pass: every document of `text` through DocumentChecker.
void check_events(const std::string& text, const std::string& file, const YamlLimits& limits) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentChecker checker(file, limits);
  while (parser.HandleNextDocument(checker)) {
  }
}

/// Documents from this size on are checked and parsed at once, on two threads: each pass is a
/// full scan by yaml-cpp, and for a small document a thread costs more than it saves.
constexpr std::size_t kConcurrentFrom = 256u << 10;

}  // namespace

YAML::Node load_yaml_document(const std::string& text, const std::string& file,
                              const YamlLimits& limits, PhaseClock* clock) {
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
    // yaml-cpp builds its nodes only after the event pass has accepted the text, unless the
    // text is large and has so few nodes, even counted generously, that building them costs
    // at most twice what an accepted document may: then both run at once (yaml-cpp's parse
    // does not expand aliases, and its own depth guard bounds its nesting). The outcome is
    // the sequential one: the event pass's error first, then the parser's.
    if (text.size() >= kConcurrentFrom && node_bound(text) <= 2 * limits.max_expanded_nodes) {
      auto checked = std::async(std::launch::async, [&] { check_events(text, file, limits); });
      YAML::Node root;
      std::exception_ptr parse_error;
      try {
        root = YAML::Load(text);
      } catch (...) {
        parse_error = std::current_exception();
      }
      checked.get();  // rethrows the event pass's error
      lap(clock, "yaml: event pass and node tree, at once");
      if (parse_error) std::rethrow_exception(parse_error);
      return root;
    }
    check_events(text, file, limits);
    lap(clock, "yaml: event pass (checks)");
    YAML::Node root = YAML::Load(text);
    lap(clock, "yaml: node tree (YAML::Load)");
    return root;
  } catch (const YAML::ParserException& e) {
    throw DiagramError(location_of(file, e.mark), "malformed YAML: " + e.msg);
  }
}

}  // namespace tandem
