#pragma once
/// Helpers that the sweep stage's files share (internal to the stage), declared once here: the
/// up-front check and the runner must see the same runs of a shard.

#include <vector>

#include "tandem/embed/sweep.hpp"

namespace tandem::sweep_detail {

/// The runs of `options`' shard, in run order: run I is of shard (I mod N) + 1 of N, so that a
/// shard's runs come from all over the sweep.
std::vector<const SweepRun*> shard_runs(const SweepSpec& sweep, const SweepOptions& options);

}  // namespace tandem::sweep_detail
