#pragma once
/// What a sweep's rows are of (internal to the sweep stage): fingerprints of the sweep file and
/// of the diagram's files, written as the first line of OUT.partial so that --resume keeps rows
/// only of the same sweep, and can say what changed when they are not.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tandem/embed/diagram_spec.hpp"
#include "tandem/embed/sweep_spec.hpp"

namespace tandem::sweep_detail {

/// The fingerprint of a sweep: FNV-1a hashes of the bytes of its sweep file and of every file
/// its diagram was read from, and its run count.
struct SweepFingerprint {
  std::uint64_t sweep = 0;    ///< the sweep file's bytes (grid, runs, seeds, solver, metrics)
  std::uint64_t diagram = 0;  ///< the diagram's files: paths and bytes, in path order
  std::size_t runs = 0;
  /// The files of `diagram`: the diagram, its subsystems' files, the files it extends.
  std::vector<std::string> diagram_files;

  /// `# tandem resume sweep=HEX diagram=HEX runs=N`, line break included.
  std::string line() const;
  /// The fingerprint a line() wrote (diagram_files empty), or nothing if `line` is not one.
  static std::optional<SweepFingerprint> parse(const std::string& line);
};

/// The fingerprint of `sweep`, whose diagram loaded is `diagram`.
SweepFingerprint sweep_fingerprint(const SweepSpec& sweep, const DiagramSpec& diagram);

}  // namespace tandem::sweep_detail
