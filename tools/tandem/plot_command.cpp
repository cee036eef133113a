#include "plot_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace fs = std::filesystem;

namespace {
constexpr const char* kSystemPython = "/usr/bin/python3";
constexpr const char* kScript = "tandem_plot.py";
}  // namespace

std::vector<fs::path> plot_script_candidates() {
  std::vector<fs::path> candidates;
  std::error_code error;
  const fs::path binary = fs::read_symlink("/proc/self/exe", error);
  if (!error)
    candidates.push_back(
        (binary.parent_path() / TANDEM_BIN_TO_DATA / "tandem" / kScript).lexically_normal());
  candidates.push_back(fs::path(TANDEM_SOURCE_DIR) / "tools" / kScript);
  return candidates;
}

fs::path plot_script_path() {
  for (const auto& candidate : plot_script_candidates()) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
  }
  return {};
}

int plot_command(const std::vector<std::string>& arguments) {
  const fs::path script = plot_script_path();
  if (script.empty()) {
    std::string places;
    for (const auto& candidate : plot_script_candidates())
      places += (places.empty() ? "" : ", ") + candidate.string();
    fmt::print(stderr, "tandem plot: error: {} not found (looked for {})\n", kScript, places);
    return 1;
  }
  std::vector<std::string> words = {"python3", script.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  setenv("TANDEM_PLOT_PROG", "tandem plot", 1);  // the script's usage and messages say so
  std::cout.flush();
  std::fflush(nullptr);
  if (access(kSystemPython, X_OK) == 0) execv(kSystemPython, argv.data());
  execvp("python3", argv.data());
  fmt::print(stderr, "tandem plot: error: cannot run python3: {}\n", std::strerror(errno));
  return 1;
}
