#pragma once
// `tandem plot`: plots a log (CSV or MAT) with matplotlib. The plotting is tools/tandem_plot.py;
// this runs it with Python, passing the command line through.

#include <filesystem>
#include <string>
#include <vector>

/// The places `tandem plot` looks for tandem_plot.py, in order: `<prefix>/share/tandem/` of the
/// installed binary (found from /proc/self/exe), then the source tree's tools/ (the build tree).
std::vector<std::filesystem::path> plot_script_candidates();

/// The first of plot_script_candidates() that exists, or an empty path if none does.
std::filesystem::path plot_script_path();

/// Runs tandem_plot.py with `arguments` (everything after `tandem plot`), replacing this process
/// with /usr/bin/python3 (or `python3` on PATH if that does not exist), so the script's exit code
/// is tandem's: 0 ok, 2 bad input, 1 failure while plotting. Returns only when the script is
/// missing or Python cannot be started: 1, after saying why on stderr.
int plot_command(const std::vector<std::string>& arguments);
