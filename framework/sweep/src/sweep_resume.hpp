#pragma once
/// What --resume reads back from an earlier sweep that wrote the same OUT (internal to the
/// sweep stage): the rows it finished, in its OUT.partial or, once complete, in OUT itself.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/sweep.hpp"

namespace tandem::sweep_detail {

/// The finished rows (ok or failed) of an earlier sweep, per run of the shard.
struct FinishedRows {
  /// None finished, of `runs` runs.
  explicit FinishedRows(std::size_t runs) : rows(runs), failed(runs, false) {}
  /// Per run of the shard (indexed as its runs): its row as written, line break included.
  std::vector<std::optional<std::string>> rows;
  std::vector<bool> failed;  ///< per run of the shard: its row's status is `failed`
  int kept = 0;              ///< rows in `rows`
  /// When the rows were read from OUT.partial: where its last whole row ends, the partial file
  /// to be kept up to there (a row cut short by a crash goes) and appended to. 0 when OUT.partial
  /// is to be written anew: the header, then `rows` (read from a complete OUT, or none).
  std::size_t partial_end = 0;
};

/// Reads back the finished rows of `mine` (the shard's runs, in run order) from `file`'s
/// OUT.partial as an earlier sweep left it (DurableFile::Existing::keep) or, if that is empty,
/// from a complete `out`. The rows must follow `header` (this sweep's, shard line included),
/// each with the header's field count and of a run of `mine` (same index and name), else
/// DiagramError located in the file read, with OUT.partial kept as it was for another look.
/// Rows of another status (`interrupted`) are left to be run again; of a run's rows, the first
/// counts. `status_field` is the status column's index.
FinishedRows read_finished_rows(DurableFile& file, const std::string& out,
                                const std::string& header, std::size_t status_field,
                                const std::vector<const SweepRun*>& mine);

}  // namespace tandem::sweep_detail
