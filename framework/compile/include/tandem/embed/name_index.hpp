#pragma once
/// An index of names to positions in a sequence that keeps the names itself (the blocks of a
/// compiled diagram): an open-addressing table of positions, 4 bytes a slot, instead of a hash
/// map with a node and a copy of the name for every entry (about 70 bytes a block).

#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

namespace tandem {

/// Positions 0..n-1 of a sequence found by name; `name_of(i)` gives the name at position i
/// (the sequence must not change between build() and find()). The first of equal names wins.
class NameIndex {
 public:
  /// Indexes positions 0..count-1.
  template <class NameOf>
  void build(std::size_t count, NameOf name_of) {
    std::size_t slots = 1;
    while (slots < count + count / 2 + 1) slots *= 2;  // at most 2/3 full
    slots_.assign(slots, kEmpty);
    size_ = count;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string_view name = name_of(i);
      for (std::size_t s = hash(name);; s = (s + 1) & (slots_.size() - 1)) {
        if (slots_[s] == kEmpty) {
          slots_[s] = static_cast<int>(i);
          break;
        }
        if (name_of(static_cast<std::size_t>(slots_[s])) == name) break;
      }
    }
  }

  /// The position of `name`, or -1.
  template <class NameOf>
  int find(std::string_view name, NameOf name_of) const {
    if (slots_.empty()) return -1;
    for (std::size_t s = hash(name);; s = (s + 1) & (slots_.size() - 1)) {
      if (slots_[s] == kEmpty) return -1;
      if (name_of(static_cast<std::size_t>(slots_[s])) == name) return slots_[s];
    }
  }

  /// How many positions were indexed.
  std::size_t size() const { return size_; }

 private:
  static constexpr int kEmpty = -1;
  std::size_t hash(std::string_view name) const {
    return std::hash<std::string_view>{}(name) & (slots_.size() - 1);
  }
  std::vector<int> slots_;
  std::size_t size_ = 0;
};

}  // namespace tandem
