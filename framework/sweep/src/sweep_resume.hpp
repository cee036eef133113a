#pragma once
/// What --resume reads back from an earlier sweep that wrote the same OUT (internal to the
/// sweep stage): the rows it finished, in its OUT.partial or, once complete, in OUT itself.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sweep_fingerprint.hpp"
#include "sweep_table.hpp"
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
  /// is to be written anew: the fingerprint line, the header, then `rows` (read from a complete
  /// OUT, or none).
  std::size_t partial_end = 0;
};

/// This sweep, as --resume compares an earlier one's rows with it.
struct ResumedSweep {
  const SweepSpec& sweep;
  const Columns& columns;
  const SweepFingerprint& fingerprint;       ///< OUT.partial's first line must be its line()
  const std::string& header;                 ///< this sweep's, shard line included
  std::size_t status_field;                  ///< the status column's index
  const std::vector<const SweepRun*>& mine;  ///< the shard's runs, in run order
};

/// Reads back the finished rows of `resumed.mine` from `file`'s OUT.partial as an earlier
/// sweep left it (DurableFile::Existing::keep) or, if that is empty, from a complete `out`.
/// OUT.partial must start with this sweep's fingerprint line (the same sweep file and diagram
/// files, byte for byte); a complete OUT, which has none, must be newer than the sweep file
/// and the diagram's files. The rows must follow the header, each with its field count, of a
/// run of the shard (same index and name) with the run's labels, seed and overrides. Else
/// DiagramError located in the file read, saying what differs and what to do; OUT.partial is
/// then kept as it was if it held rows, and removed (by `file`'s destructor) if it was empty,
/// so that a refused --resume leaves nothing behind. Rows of another status (`interrupted`)
/// are left to be run again; of a run's rows, the first counts.
FinishedRows read_finished_rows(DurableFile& file, const std::string& out,
                                const ResumedSweep& resumed);

}  // namespace tandem::sweep_detail
