#pragma once
/// The CSV table of a sweep (internal to the sweep stage): its columns, its header and its rows
/// as run_sweep() writes them, and the reader of the records that --resume and --merge read
/// back. sweep_shard_line() and merge_sweep_csv() (sweep.hpp) are defined with them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tandem/embed/sweep.hpp"
#include "tandem/report.hpp"

namespace tandem::sweep_detail {

/// The columns of a sweep's CSV: its overrides (from the sweep file) and metrics (from the base
/// diagram), the same for every shard.
struct Columns {
  std::vector<std::string> overrides;
  std::vector<std::string> metrics;
};

/// FNV-1a, 64 bits, of `bytes`, continuing from `hash`: the fingerprints of sweep files and
/// diagrams, the same on every machine and build (which std::hash is not), so that --merge can
/// tell shards of one sweep apart and --resume the rows of another sweep.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = 0xcbf29ce484222325ull);

/// Column names of a report: a list value becomes name[0], name[1], ...
std::vector<std::string> metric_columns(const Report& report);

/// The header line, line break included: run, name, the labels, seed, status, error,
/// simulated_time, then `columns`' overrides and metrics.
std::string header_text(const SweepSpec& sweep, const Columns& columns);

/// The row of `run` under header_text(), line break included. A run that did not end ok has
/// empty simulated time and metrics, so that a partial result is never read as a value; the
/// seed is empty when the sweep has no `seed_parameter:` (nothing in the diagram gets it).
std::string row_text(const SweepSpec& sweep, const Columns& columns, const SweepRun& run,
                     const SweepResult& result);

/// One CSV record of a text: its bytes [begin, end) with the line break, its first line (1-based)
/// and its fields (unquoted).
struct CsvRecord {
  std::size_t begin = 0, end = 0;
  int line = 1;
  std::vector<std::string> fields;
};

/// The whole records of `text` (quoted fields may hold line breaks). A last record without its
/// line break (cut short) is left out; `whole` is where the last whole record ends.
std::vector<CsvRecord> csv_records(const std::string& text, std::size_t& whole);

}  // namespace tandem::sweep_detail
