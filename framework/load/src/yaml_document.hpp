#pragma once
/// A YAML document read defensively into tandem's value tree (internal to the loader): the text
/// is checked as it is read, so that hostile input is refused with a located message instead of
/// a hang, an exhausted memory or a silently resolved ambiguity. yaml-cpp is used here and in no
/// header outside the loader.

#include <cstddef>
#include <memory>
#include <string>

#include "tandem/phase_clock.hpp"
#include "tandem/value.hpp"

namespace tandem {

/// Limits on a document tandem reads.
struct YamlLimits {
  std::size_t max_bytes = 32u << 20;  ///< 32 MiB: about 500,000 one-line blocks
  int max_depth = 64;                 ///< nested maps and lists
  /// Nodes that aliases add, each `*name` counting every node of what it names: readers of
  /// the value tree walk an alias as a copy (a `$name` resolved, a `--set` value placed), so a
  /// "billion laughs" document would otherwise expand exponentially. The document's own nodes
  /// are not counted here: max_bytes bounds them, and a large honest diagram has many.
  std::size_t max_alias_nodes = 1u << 20;
};

/// Parses `text` (from `source`, for locations) into a value after checking: its size, that it
/// is UTF-8, the nesting depth, the nodes its aliases add (counted at each alias, before it is
/// expanded), and that no map has a key twice.
/// Every failed check, and malformed YAML, is a DiagramError located in the text (a duplicate
/// key at its second occurrence). Plain scalars are typed as YAML's core schema reads them
/// (null, boolean, number, else string); quoted ones are strings. Only the first document is
/// read (the others are checked). `clock`, if given, gets a lap for the text checks and the scan.
Value load_yaml_document(const std::string& text, std::shared_ptr<const ValueSource> source,
                         const YamlLimits& limits = {}, PhaseClock* clock = nullptr);
/// The same for a top-level file named `file`.
Value load_yaml_document(const std::string& text, const std::string& file,
                         const YamlLimits& limits = {}, PhaseClock* clock = nullptr);

}  // namespace tandem
