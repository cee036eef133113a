#include "live_scope.hpp"

#include <filesystem>
#include <string>

#include "tandem/embed/optional_library.hpp"
#include "tandem/error.hpp"

namespace tandem_cli {

namespace fs = std::filesystem;

namespace {
/// The folder of the running program (`bin/`), or the working folder if it cannot be read.
fs::path program_folder() {
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : program.parent_path();
}
}  // namespace

std::string scope_asset_folder() {
  const fs::path folder = program_folder() / TANDEM_SCOPE_RELATIVE_TO_BIN;
  for (const char* file : {"scope.html", "scope.js", "uplot.iife.min.js", "uplot.min.css"})
    if (!fs::exists(folder / file))
      throw tandem::RuntimeFailure(
          "the scope's page is not installed: '" + (folder / file).lexically_normal().string() +
          "' is missing (uPlot is installed by tools/install-dependencies.sh into "
          "tools/scope/node_modules; then rebuild)");
  return folder.lexically_normal().string();
}

std::unique_ptr<LiveScope> start_live_scope(tandem::ScopeBuffer& buffer, ScopeSettings settings) {
  static tandem::OptionalLibrary module(
      (program_folder() / TANDEM_BIN_TO_LIB / "libtandem_scope.so").lexically_normal().string(),
      "the live scope (--scope)");
  using Start = LiveScope* (*)(tandem::ScopeBuffer*, const ScopeSettings*);
  const auto start = module.function<Start>("tandem_start_live_scope");
  return std::unique_ptr<LiveScope>(start(&buffer, &settings));
}

}  // namespace tandem_cli
