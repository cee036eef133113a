#pragma once
/// Named results that blocks report at the end of a run, such as metrics; the command line
/// writes them to the run summary.

#include <string>
#include <vector>

namespace tandem {

/// One reported result: a number, or a list of numbers (a histogram, say).
struct ReportEntry {
  std::string name;
  std::vector<double> values;
};

/// All results of a run, in the order they were reported.
using Report = std::vector<ReportEntry>;

}  // namespace tandem
