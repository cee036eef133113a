// The fingerprint of a sweep (sweep_fingerprint.hpp): hashes of its files' bytes, so that a
// changed grid value, override, seed, solver setting or diagram line is a different sweep.

#include "sweep_fingerprint.hpp"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "sweep_table.hpp"

namespace tandem::sweep_detail {
namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every file `spec` was read from: the blocks' and wires' files (an extended diagram's blocks
/// are located in its own file) and the subsystems', recursively.
void collect_files(const DiagramSpec& spec, std::set<std::string>& files) {
  if (!spec.file.empty()) files.insert(spec.file);
  for (const SourceLocation* where :
       {&spec.duration_location, &spec.solver.location, &spec.log.location})
    if (!where->file.empty()) files.insert(where->file);
  for (const auto& parameter : spec.parameters)
    if (!parameter.location.file.empty()) files.insert(parameter.location.file);
  for (const auto& wire : spec.wires)
    if (!wire.location.file.empty()) files.insert(wire.location.file);
  for (const auto& block : spec.blocks) {
    if (!block.location.file.empty()) files.insert(block.location.file);
    for (const auto& inner : block.subsystem) collect_files(inner, files);
  }
}

}  // namespace

std::string SweepFingerprint::line() const {
  char text[96];
  std::snprintf(text, sizeof text,
                "# tandem resume sweep=%016" PRIx64 " diagram=%016" PRIx64 " runs=%zu\n", sweep,
                diagram, runs);
  return text;
}

std::optional<SweepFingerprint> SweepFingerprint::parse(const std::string& line) {
  SweepFingerprint fingerprint;
  char end = 0;
  if (std::sscanf(line.c_str(),
                  "# tandem resume sweep=%16" SCNx64 " diagram=%16" SCNx64 " runs=%zu%c",
                  &fingerprint.sweep, &fingerprint.diagram, &fingerprint.runs, &end) != 4 ||
      end != '\n')
    return std::nullopt;
  return fingerprint;
}

SweepFingerprint sweep_fingerprint(const SweepSpec& sweep, const DiagramSpec& diagram) {
  SweepFingerprint fingerprint;
  fingerprint.sweep = fnv1a(file_bytes(sweep.file));
  // The sweep's diagram itself (a diagram that extends another may have no block of its own),
  // and every file its blocks, wires and parameters were read from.
  std::set<std::string> files = {sweep.diagram};
  collect_files(diagram, files);
  // A file that is not one (a diagram built in code: "builder NAME") adds only its name.
  std::uint64_t hash = fnv1a("");
  for (const auto& file : files) {
    hash = fnv1a(file + '\0', hash);
    hash = fnv1a(file_bytes(file) + '\0', hash);
  }
  fingerprint.diagram = hash;
  fingerprint.runs = sweep.runs.size();
  fingerprint.diagram_files.assign(files.begin(), files.end());
  return fingerprint;
}

}  // namespace tandem::sweep_detail
