#pragma once
/// A YAML document read defensively (internal to the framework): the text is checked before
/// yaml-cpp builds its nodes, so that hostile input is refused with a located message instead
/// of a hang, an exhausted memory or a silently resolved ambiguity.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

#include "tandem/phase_clock.hpp"

namespace tandem {

/// Limits on a document tandem reads.
struct YamlLimits {
  std::size_t max_bytes = 32u << 20;  ///< 32 MiB: about 500,000 one-line blocks
  int max_depth = 64;                ///< nested maps and lists
  /// Nodes of the document with every alias expanded (aliases are copied where `$name`s are
  /// resolved, so a "billion laughs" document would otherwise expand exponentially).
  std::size_t max_expanded_nodes = 1u << 20;
};

/// Parses `text` (from `file`, for messages) into a node after checking: its size, that it is
/// UTF-8, the nesting depth, the size with aliases expanded, and that no map has a key twice.
/// Every failed check, and malformed YAML, is a DiagramError located in the text (a duplicate
/// key at its second occurrence).
/// `clock`, if given, gets a lap for the text checks, the event pass and the node tree.
YAML::Node load_yaml_document(const std::string& text, const std::string& file,
                              const YamlLimits& limits = {}, PhaseClock* clock = nullptr);

}  // namespace tandem
