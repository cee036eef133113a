#pragma once
/// tandem's own value tree: what a diagram, a subsystem, a sweep and a block's parameters are
/// made of once read, whichever way they were written (a YAML file, the C++ builder, a `--set`).
/// A value is null, a boolean, a number, a string, a list or a map, and it carries where it was
/// written, so that a message about it points at the text (or the builder call) that gave it.
///
/// Values are immutable and cheap to copy: a list or a map shares its elements with its copies,
/// so one parsed document can be handed to many runs and threads without copying or locking.

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "tandem/error.hpp"

namespace tandem {

/// A source of values: a file, or a builder call, and the file that included it (a subsystem's
/// diagram is included from its parent's `file:`), so that the chain of files can be told.
struct ValueSource {
  std::string name;  ///< the file name as given, or "builder NAME"
  /// The source this one was included from, and where in it (null for a top-level file).
  std::shared_ptr<const ValueSource> included_from;
  int included_line = 0, included_column = 0;
};

/// One value of the tree (see the file comment). Scalars keep the text they were written as:
/// a string read where a number belongs is a formula (`1/$tau`), and messages quote the text.
class Value {
 public:
  enum class Kind : std::uint8_t { kNull, kBool, kNumber, kString, kList, kMap };
  struct Entry;
  using List = std::vector<Value>;
  using Map = std::vector<Entry>;

  /// Null, without a location.
  Value() = default;
  Value(std::nullptr_t) {}  // NOLINT: a null converts implicitly, like the others
  Value(bool flag);         // NOLINT
  Value(double number);     // NOLINT
  /// Any integer type (int, long, std::size_t, ...) is a number.
  template <
      class Integer,
      std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  Value(Integer number) : Value(static_cast<double>(number)) {}  // NOLINT
  Value(const char* text);                                       // NOLINT
  Value(std::string text);                                       // NOLINT
  Value(List elements);                                          // NOLINT
  Value(Map entries);                                            // NOLINT
  /// A list of numbers, the common parameter value.
  Value(const std::vector<double>& numbers);  // NOLINT
  Value(std::initializer_list<double> numbers) : Value(std::vector<double>(numbers)) {}

  /// A scalar as a reader found it: `text` as written, of kind `kind`, `quoted` when it was a
  /// quoted string (then `$name` is literal text, not a reference). `number` for kNumber.
  static Value scalar(Kind kind, std::string text, bool quoted = false, double number = 0.0);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::kNull; }
  /// A boolean, number or string (not null, as in YAML).
  bool is_scalar() const {
    return kind_ == Kind::kBool || kind_ == Kind::kNumber || kind_ == Kind::kString;
  }
  bool is_list() const { return kind_ == Kind::kList; }
  bool is_map() const { return kind_ == Kind::kMap; }
  bool is_number() const { return kind_ == Kind::kNumber; }
  bool is_string() const { return kind_ == Kind::kString; }
  bool is_bool() const { return kind_ == Kind::kBool; }
  /// Whether this scalar was a quoted string.
  bool quoted() const { return quoted_; }

  /// A scalar's (or null's) text as written ("" for a list or map); a number given in code is
  /// written in its shortest form that reads back (format_number).
  const std::string& text() const { return text_; }
  /// A kNumber's value (may be inf or nan where the text said so); 0 for other kinds.
  double number() const { return number_; }
  /// A kBool's value; false for other kinds.
  bool boolean() const { return boolean_; }

  /// Elements of a list or entries of a map (0 for scalars).
  std::size_t size() const;
  /// Element `i` of a list (a null value if out of range or not a list).
  const Value& operator[](std::size_t i) const;
  const List& elements() const;
  const Map& entries() const;
  /// The value of `key` in a map, or nullptr.
  const Value* find(std::string_view key) const;
  /// This map with `key` set to `value` (replaced in place if present, else appended); the
  /// other entries are shared. A null or scalar becomes a map first.
  void set(const Value& key, Value value);
  void set(std::string key, Value value);
  /// Appends to a list (a null becomes an empty list first).
  void push_back(Value value);

  /// Where the value was written (line 0 if nowhere in particular).
  SourceLocation location() const;
  const std::shared_ptr<const ValueSource>& source() const { return source_; }
  /// The same value marked as written at `line`:`column` of `source`.
  Value& at(std::shared_ptr<const ValueSource> source, int line, int column) &;
  Value&& at(std::shared_ptr<const ValueSource> source, int line, int column) &&;
  /// A copy of this value with it and everything in it marked as written at `line`:`column`
  /// of `source` (an override is located at its `--set`, a built value at its builder call).
  Value placed(const std::shared_ptr<const ValueSource>& source, int line = 0,
               int column = 0) const;
  /// The files this value's file was included from, innermost first ("" file names skipped).
  std::vector<SourceLocation> included_from() const;

  /// The value written in YAML flow style (`2`, `fast`, `[1, 2]`, `{kind: mean, from: 1}`),
  /// numbers as written; strings quoted where plain text would read back as something else.
  std::string flow_text() const;

 private:
  Kind kind_ = Kind::kNull;
  bool quoted_ = false;
  bool boolean_ = false;
  int line_ = 0, column_ = 0;
  double number_ = 0.0;
  std::string text_;
  std::shared_ptr<const List> list_;
  std::shared_ptr<const Map> map_;
  std::shared_ptr<const ValueSource> source_;
};

/// One entry of a map: its key (a string value, located where the key was written) and value.
struct Value::Entry {
  Value key;
  Value value;
};

/// The value of a number or a formula: a kNumber's (finite) value, or a string such as `2*pi`
/// or `1/(4)` evaluated (parameter_expression.hpp). Nothing, with the reason in `error` where
/// there is one ("" for a plain word such as `fast`, a list or a map), if it is neither.
std::optional<double> scalar_value(const Value& value, std::string& error);

/// A number as written in messages and docs: shortest form that reads back ("2", "1.5",
/// "1e-06", "0.1").
std::string format_number(double value);

}  // namespace tandem
