// A program that embeds tandem: the mass-spring-damper built in code, compiled once, and run
// for five spring constants without compiling again. Prints k and x at the end of each run.

#include <cstdio>
#include <memory>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/diagram_builder.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/simulator.hpp"

int main() {
  tandem::DiagramBuilder b("msd");
  b.rate(1000).duration(5).solver("ode4");
  b.parameter("m", 2.0).parameter("k", 50.0).parameter("c", 1.0);
  b.block("force", "step", {{"time", 1.0}, {"after", 1.0}});
  b.block("accel", "sum", {{"signs", "+--"}});
  b.block("inv_m", "gain", {{"k", "1/$m"}});
  b.block("v", "integrator", {{"x0", 0.0}});
  b.block("x", "integrator", {{"x0", 0.0}});
  b.block("spring", "gain", {{"k", "$k"}});
  b.block("damper", "gain", {{"k", "$c"}});
  b.wire("force.y", "accel.u1").wire("spring.y", "accel.u2").wire("damper.y", "accel.u3");
  b.wire("accel.y", "inv_m.u").wire("inv_m.y", "v.u").wire("v.y", "x.u");
  b.wire("x.y", "spring.u").wire("v.y", "damper.u");
  b.metric("x_end", "x.y", "final");

  try {
    const tandem::DiagramSpec spec = b.build();  // every mistake, located at its call
    const auto compiled = std::make_shared<const tandem::CompiledDiagram>(tandem::compile(spec));
    tandem::SimulatorOptions options;
    options.write_log = false;
    for (double k : {25.0, 50.0, 100.0, 200.0, 400.0}) {
      tandem::DiagramSpec stiffer = spec;
      tandem::apply_override(stiffer, "k", k);
      // The run's own blocks on the shared compiled diagram; nothing if k changed its structure.
      std::optional<tandem::RunInstance> run = tandem::instantiate(*compiled, stiffer);
      tandem::Simulator simulator(compiled, options, std::move(run));
      simulator.run();
      std::printf("k = %g N/m: x(5 s) = %.6f m\n", k, simulator.report().at(0).values.at(0));
    }
  } catch (const tandem::DiagramError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
