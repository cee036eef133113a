#include "harness.hpp"

#include "tandem/compiler.hpp"
#include "tandem/loader.hpp"

namespace tandem::testing {

std::unique_ptr<Simulator> simulate(const std::string& yaml) {
  SimulatorOptions options;
  options.write_log = false;
  auto simulator =
      std::make_unique<Simulator>(compile(load_diagram_text(yaml, "test.yaml")), options);
  simulator->initialize();
  return simulator;
}

std::string compile_error(const std::string& yaml) {
  try {
    compile(load_diagram_text(yaml, "test.yaml"));
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

}  // namespace tandem::testing
