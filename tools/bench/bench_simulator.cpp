// Step-loop speed of the simulator, against baselines measured in the same run:
// - a hand-written RK4 loop of the same mass-spring-damper (the floor: no framework at all);
// - CVODE restarted at every tick versus only when a held input changes (what a restart costs);
// - the Figure 8 loop without and with the live scope's buffer (what `--scope` costs the loop);
// - tandem's fixed-step ode4 against ARKODE's ERKStep and CVODE, on the example and Figure 8;
// - the cost of one scalar block-step in a 10,000-block chain, and an `expression` block
//   against the native block computing the same.
// Run: build/bin/tandem_bench   (items_per_second = base steps per second)

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "figure8_direct.hpp"
#include "impedance_friction_direct.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/scope_buffer.hpp"
#include "tandem/embed/simulator.hpp"

namespace {

const std::string kMsd =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";
constexpr int kSteps = 10000;  // 10 s at 1 kHz

/// kSteps base steps of `spec` per iteration, compiled and initialised outside the timing,
/// with `options` (no log by default); `output` is read at the end, so that nothing is
/// optimised away.
void run_diagram(
    benchmark::State& state, const tandem::DiagramSpec& spec, const std::string& output = "x.y",
    tandem::SimulatorOptions options = [] {
      tandem::SimulatorOptions o;
      o.write_log = false;
      return o;
    }()) {
  for (auto _ : state) {
    state.PauseTiming();
    tandem::Simulator sim(tandem::compile(spec), options);
    sim.initialize();
    state.ResumeTiming();
    for (int i = 0; i < kSteps; ++i) sim.step();
    benchmark::DoNotOptimize(sim.signal(output)(0));
    state.counters["restarts"] = static_cast<double>(sim.solver_resets());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}

tandem::DiagramSpec msd_with_solver(const std::string& solver) {
  tandem::DiagramSpec spec = tandem::load_diagram_file(kMsd);
  spec.solver = tandem::load_diagram_text("blocks: {}\nsolver: " + solver, "solver").solver;
  return spec;
}

/// The example with its step force replaced by a sine sampled and held every `period` s, so
/// that CVODE sees a new held input (and restarts) at that period.
tandem::DiagramSpec msd_with_held_sine(double period) {
  tandem::DiagramSpec spec = msd_with_solver("{method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}");
  for (auto& block : spec.blocks) {
    if (block.name != "force") continue;
    block.type = "zero_order_hold";
    block.parameters = tandem::load_value_text("{period: " + std::to_string(period) + "}", "test");
  }
  tandem::BlockSpec wave;
  wave.name = "wave";
  wave.type = "sine";
  wave.parameters = tandem::load_value_text("{amplitude: 1, frequency: 0.5}", "test");
  spec.blocks.push_back(wave);
  spec.wires.push_back({"wave", "y", "force", "u", {}, {}, {}});
  return spec;
}

void BM_HandWrittenRk4(benchmark::State& state) {
  const double m = 2.0, k = 50.0, c = 1.0, h = 1e-3;
  for (auto _ : state) {
    double x = 0, v = 0;
    for (int i = 0; i < kSteps; ++i) {
      const double f = i >= 1000 ? 1.0 : 0.0;
      auto acc = [&](double xx, double vv) { return (f - k * xx - c * vv) / m; };
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      benchmark::DoNotOptimize(x);
    }
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_HandWrittenRk4)->Unit(benchmark::kMillisecond);

void BM_MsdArkodeErk4(benchmark::State& state) {
  run_diagram(state, msd_with_solver("{method: arkode-erk, order: 4, substeps: 1}"));
}
BENCHMARK(BM_MsdArkodeErk4)->Unit(benchmark::kMillisecond);

/// tandem's own RK4 loop (ode4): compare with BM_HandWrittenRk4, the same method by hand.
void BM_MsdOde4(benchmark::State& state) { run_diagram(state, msd_with_solver("{method: ode4}")); }
BENCHMARK(BM_MsdOde4)->Unit(benchmark::kMillisecond);

/// The example with its CSV log (6 columns), formatted by the logger's writer thread.
void BM_MsdOde4WithCsvLog(benchmark::State& state) {
  tandem::DiagramSpec spec = msd_with_solver("{method: ode4}");
  tandem::SimulatorOptions options;
  options.log_file = "/tmp/tandem_bench_msd.csv";
  for (auto _ : state) {
    state.PauseTiming();
    tandem::Simulator sim(tandem::compile(spec), options);
    sim.initialize();
    state.ResumeTiming();
    for (int i = 0; i < kSteps; ++i) sim.step();
    sim.finish();  // waits for the writer: every row formatted and written
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_MsdOde4WithCsvLog)->Unit(benchmark::kMillisecond);

void BM_MsdCvodeBdf(benchmark::State& state) {
  run_diagram(state, msd_with_solver("{method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}"));
}
BENCHMARK(BM_MsdCvodeBdf)->Unit(benchmark::kMillisecond);

void BM_MsdCvodeBdfHeldInputEveryTick(benchmark::State& state) {
  run_diagram(state, msd_with_held_sine(0.001));
}
BENCHMARK(BM_MsdCvodeBdfHeldInputEveryTick)->Unit(benchmark::kMillisecond);

void BM_MsdCvodeBdfHeldInputEvery10Ticks(benchmark::State& state) {
  run_diagram(state, msd_with_held_sine(0.01));
}
BENCHMARK(BM_MsdCvodeBdfHeldInputEvery10Ticks)->Unit(benchmark::kMillisecond);

/// Who reads the live scope's buffer in a Figure 8 benchmark.
enum class Scope {
  kNone,       ///< no scope: the plain loop
  kUndrained,  ///< a buffer as `tandem run --scope` makes it (16384 frames), nobody reading
  kFull,       ///< a buffer of 64 frames, nobody reading: after 64 steps every push is a drop
  kDrained,    ///< the 16384 frames drained by a thread as the scope server does (every 2 ms)
};

/// The paper's Figure 8 loop (WPRA), 10 s simulated: CVODE BDF (the default for the stiff
/// plant; restarted at every tick because the controller's held outputs change every tick)
/// against fixed-step RK4, which this sensor stiffness (1e6 N/m) still allows. With a scope,
/// each step also copies the diagram's 11 `log:` signals (25 values) and t into the buffer.
void run_figure8(benchmark::State& state, const std::string& solver, Scope scope = Scope::kNone) {
  tandem::DiagramSpec spec =
      tandem::load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml");
  spec.solver = tandem::load_diagram_text("blocks: {}\nsolver: " + solver, "solver").solver;
  constexpr int kFigure8Steps = 10000;
  double dropped = 0;
  for (auto _ : state) {
    state.PauseTiming();
    tandem::CompiledDiagram diagram = tandem::compile(spec);
    tandem::SimulatorOptions options;
    options.write_log = false;
    std::unique_ptr<tandem::ScopeBuffer> buffer;
    if (scope != Scope::kNone) {
      std::size_t width = 1;
      for (const auto& signal : diagram.logged) width += static_cast<std::size_t>(signal.width);
      buffer = std::make_unique<tandem::ScopeBuffer>(width, scope == Scope::kFull ? 64 : 16384);
      options.scope = buffer.get();
      options.scope_signals = diagram.logged;
    }
    tandem::Simulator sim(std::move(diagram), options);
    sim.initialize();
    std::atomic<bool> done{false};
    std::thread drainer;
    if (scope == Scope::kDrained)
      drainer = std::thread([&] {
        std::vector<double> frames(1024 * buffer->frame_width());
        while (!done.load(std::memory_order_acquire)) {
          while (buffer->pop(frames.data(), 1024) == 1024) {
          }
          benchmark::DoNotOptimize(frames.data());
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
      });
    state.ResumeTiming();
    for (int i = 0; i < kFigure8Steps; ++i) sim.step();
    benchmark::DoNotOptimize(sim.signal("table.pose")(1));
    state.PauseTiming();
    done.store(true, std::memory_order_release);
    if (drainer.joinable()) drainer.join();
    if (buffer) dropped = static_cast<double>(buffer->dropped());
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kFigure8Steps);
  if (scope != Scope::kNone) state.counters["dropped"] = dropped;
}

const std::string kFigure8Rk4 = "{method: arkode-erk, order: 4, substeps: 1}";

void BM_Figure8Ode4(benchmark::State& state) { run_figure8(state, "{method: ode4}"); }
BENCHMARK(BM_Figure8Ode4)->Unit(benchmark::kMillisecond);

/// Figure 8's own solver (figure8.yaml: the cheapest within 1e-4 of a tight CVODE).
void BM_Figure8Ode4TwoSubsteps(benchmark::State& state) {
  run_figure8(state, "{method: ode4, substeps: 2}");
}
BENCHMARK(BM_Figure8Ode4TwoSubsteps)->Unit(benchmark::kMillisecond);

void BM_Figure8ArkodeEsdirk4(benchmark::State& state) {
  run_figure8(state, "{method: arkode-esdirk, order: 4}");
}
BENCHMARK(BM_Figure8ArkodeEsdirk4)->Unit(benchmark::kMillisecond);

void BM_Figure8CvodeBdf(benchmark::State& state) {
  run_figure8(state, "{method: cvode-bdf, rtol: 1.0e-6, atol: 1.0e-8}");
}
BENCHMARK(BM_Figure8CvodeBdf)->Unit(benchmark::kMillisecond);

void BM_Figure8ArkodeErk4(benchmark::State& state) { run_figure8(state, kFigure8Rk4); }
BENCHMARK(BM_Figure8ArkodeErk4)->Unit(benchmark::kMillisecond);

/// The live scope's cost on the loop: compare each with BM_Figure8ArkodeErk4 of the same run.
void BM_Figure8ArkodeErk4ScopeUndrained(benchmark::State& state) {
  run_figure8(state, kFigure8Rk4, Scope::kUndrained);
}
BENCHMARK(BM_Figure8ArkodeErk4ScopeUndrained)->Unit(benchmark::kMillisecond);

void BM_Figure8ArkodeErk4ScopeFull(benchmark::State& state) {
  run_figure8(state, kFigure8Rk4, Scope::kFull);
}
BENCHMARK(BM_Figure8ArkodeErk4ScopeFull)->Unit(benchmark::kMillisecond);

void BM_Figure8ArkodeErk4ScopeDrained(benchmark::State& state) {
  run_figure8(state, kFigure8Rk4, Scope::kDrained);
}
BENCHMARK(BM_Figure8ArkodeErk4ScopeDrained)->Unit(benchmark::kMillisecond);

/// A chain of `blocks` scalar blocks driven by a sine: gains (k = 0.5) and two-input sums
/// (previous + sine) in turn, or `expression` blocks computing the same as the gains.
std::string chain_diagram(int blocks, bool expressions) {
  std::string text =
      "rate: 1000\nduration: 10\nblocks:\n  b0: {type: sine, amplitude: 1, frequency: 1}\n";
  std::string wires = "wires:\n";
  for (int i = 1; i < blocks; ++i) {
    const std::string name = "b" + std::to_string(i), previous = "b" + std::to_string(i - 1);
    if (i % 2 == 1) {
      text +=
          "  " + name +
          (expressions ? ": {type: expression, expr: \"0.5*u1\"}\n" : ": {type: gain, k: 0.5}\n");
      wires += "  - " + previous + ".y -> " + name + (expressions ? ".u1\n" : ".u\n");
    } else {
      text += "  " + name + ": {type: sum, signs: \"++\"}\n";
      wires += "  - " + previous + ".y -> " + name + ".u1\n  - b0.y -> " + name + ".u2\n";
    }
  }
  return text + wires;
}

void run_chain(benchmark::State& state, bool expressions) {
  const int blocks = static_cast<int>(state.range(0));
  const tandem::DiagramSpec spec =
      tandem::load_diagram_text(chain_diagram(blocks, expressions), "chain.yaml");
  tandem::SimulatorOptions options;
  options.write_log = false;
  tandem::Simulator sim(tandem::compile(spec), options);
  sim.initialize();
  const std::string last = "b" + std::to_string(blocks - 1) + ".y";
  for (auto _ : state) {
    sim.step();
    if (sim.tick() >= sim.total_ticks()) {
      state.PauseTiming();
      sim.initialize();
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(sim.signal(last)(0));
  // items = block-steps: ns per item is the cost of one block's output() in the loop.
  state.SetItemsProcessed(state.iterations() * blocks);
}

/// Gains and sums: the per-block cost of the step loop (dispatch, spans, the block's work).
void BM_ScalarChain(benchmark::State& state) { run_chain(state, false); }
BENCHMARK(BM_ScalarChain)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);

/// The same chain with each gain replaced by `expression: "0.5*u1"` (muParser's bytecode).
void BM_ScalarChainWithExpressions(benchmark::State& state) { run_chain(state, true); }
BENCHMARK(BM_ScalarChainWithExpressions)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);

// --- The limit: Figure 8 by hand (figure8_direct.hpp) against the framework's ode4 run -------

/// Figure 8 (WPRA) with ode4 as the framework runs it but with the same equations as the
/// hand-written loop: without effort_metrics (a measurement nothing reads) and with the DPRA
/// branch of the role subsystem made a constant (under WPRA the switch discards it). Compare
/// with BM_Figure8Direct: what is left is the framework's own cost.
tandem::DiagramSpec figure8_same_equations() {
  tandem::DiagramSpec spec =
      tandem::load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml");
  spec.solver = tandem::load_diagram_text("blocks: {}\nsolver: {method: ode4}", "solver").solver;
  std::erase_if(spec.blocks, [](const tandem::BlockSpec& b) { return b.name == "metrics"; });
  std::erase_if(spec.wires, [](const tandem::WireSpec& w) { return w.to_block == "metrics"; });
  spec.block_index.clear();  // stale after the erase; lookups then scan
  for (auto& block : spec.blocks)
    if (block.name == "role")
      for (auto& inner : block.subsystem.at(0).blocks)
        if (inner.name == "dpra") {
          inner.type = "role_constant";
          inner.parameters = tandem::load_value_text("{alpha: 0.0}", "test");
        }
  return spec;
}

void BM_Figure8Ode4SameEquations(benchmark::State& state) {
  run_diagram(state, figure8_same_equations(), "table.pose");
}
BENCHMARK(BM_Figure8Ode4SameEquations)->Unit(benchmark::kMillisecond);

/// The Figure 8 loop by hand: the blocks' helper functions called directly, the same RK4 at
/// the same step, 10 s from the same start as BM_Figure8Ode4 (the same trajectory to rounding:
/// tests/test_figure8_direct.cpp).
void BM_Figure8Direct(benchmark::State& state) {
  tandem::DiagramSpec spec =
      tandem::load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml");
  tandem::bench::Figure8Direct direct(spec);
  for (auto _ : state) {
    state.PauseTiming();
    direct.initialize();
    state.ResumeTiming();
    for (int i = 0; i < kSteps; ++i) direct.step();
    benchmark::DoNotOptimize(direct.table_pose()(1));
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_Figure8Direct)->Unit(benchmark::kMillisecond);

/// diagrams/examples/impedance_friction.yaml on ode4 (18 generic blocks and the tracking error,
/// no log): at each RK stage only the plant's blocks are computed; the reference, the
/// controller's holds and the tracking error run once per tick. Arg 0: as written, minor steps
/// pruned and scalar blocks fused into kernels (the defaults); 1: every continuous block at
/// every stage; 2: without its three metrics, which the hand-written loop does not compute (the
/// same equations); 3: as 2, with every block called (no kernels). Compare with
/// BM_ImpedanceFrictionDirect.
void BM_ImpedanceFriction(benchmark::State& state) {
  tandem::DiagramSpec spec = tandem::load_diagram_file(
      std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/impedance_friction.yaml");
  // RK4, as the hand-written loop (the diagram's own solver is ode2).
  spec.solver = tandem::load_diagram_text("blocks: {}\nsolver: {method: ode4}", "solver").solver;
  if (state.range(0) >= 2) spec.metrics.clear();
  tandem::SimulatorOptions options;
  options.write_log = false;
  options.minor_steps_compute_all = state.range(0) == 1;
  options.fuse_scalar_blocks = state.range(0) != 3;
  run_diagram(state, spec, "x.y", options);
}
BENCHMARK(BM_ImpedanceFriction)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

/// The same equations by hand (impedance_friction_direct.hpp), the same RK4 at the same step.
void BM_ImpedanceFrictionDirect(benchmark::State& state) {
  const tandem::DiagramSpec spec = tandem::load_diagram_file(
      std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/impedance_friction.yaml");
  tandem::bench::ImpedanceFrictionDirect direct(spec);
  for (auto _ : state) {
    direct.initialize();
    for (int i = 0; i < kSteps; ++i) direct.step();
    benchmark::DoNotOptimize(direct.position());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_ImpedanceFrictionDirect)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
