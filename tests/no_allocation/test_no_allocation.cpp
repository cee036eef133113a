// No heap allocation after compile: malloc and friends are interposed (glibc's __libc_*
// entry points do the work) and counted while a diagram steps. Its own executable, so that the
// interposition touches no other test.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../free_udp_port.hpp"
#include "figure8_direct.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/mat_logger.hpp"
#include "tandem/embed/realtime_pacer.hpp"
#include "tandem/embed/scope_buffer.hpp"
#include "tandem/embed/simulator.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> g_allocations{0};
bool g_counting = false;
void note() {
  if (g_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;
}
}

namespace tandem {
namespace {

// A MAT log appends a full chunk of rows with libmatio, which allocates (HDF5 does): the loops
// below step fewer rows than a chunk, so that what they count is the step loop itself.
static_assert(kMatLogChunkRows > 3002, "a MAT chunk would be written while counting");

/// True if `path` was written as the log its extension asks for: a MAT 7.3 file or CSV.
bool log_is(const std::string& path, const std::string& extension) {
  std::ifstream in(path, std::ios::binary);
  std::string start(19, '\0');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  // A CSV log begins with its header, or with its units line where its blocks declare units.
  return extension == ".mat" ? start == "MATLAB 7.3 MAT-file"
                             : start.rfind("t,", 0) == 0 || start.rfind("# units: t=s", 0) == 0;
}

/// Steps `yaml` for 2 s (after its first step, which may warm up lazily built solver data)
/// with its log in a file ending in `extension` (.csv or .mat) and returns the number of
/// allocations seen.
long allocations_while_stepping(const std::string& yaml, const std::string& extension = ".csv") {
  SimulatorOptions options;
  options.log_file = (std::filesystem::temp_directory_path() /
                      (std::string("tandem_noalloc_") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + extension))
                         .string();
  Simulator sim(compile(load_diagram_text(yaml, "noalloc.yaml")), options);
  sim.initialize();
  sim.step();
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 2000; ++i) sim.step();
  g_counting = false;
  sim.finish();
  EXPECT_TRUE(log_is(options.log_file, extension));
  return g_allocations.load();
}

const char* kEveryKindOfBlock = R"(
duration: 3
blocks:
  force: {type: step, time: 0.5, after: 1.0}
  wave: {type: sine, amplitude: 0.3, frequency: 2}
  ramp: {type: ramp, slope: 0.1}
  clock: {type: clock}
  both: {type: mux, widths: [1, 1]}
  first: {type: selector, indices: [0]}
  split: {type: demux, widths: [1, 1]}
  accel: {type: sum, signs: "+--++"}
  inv_m: {type: gain, k: 0.5}
  v: {type: integrator}
  x: {type: integrator}
  spring: {type: gain, k: 50}
  damper: {type: gain, k: 1}
  friction: {type: expression, expr: "0.1*tanh(u1/0.01) + 0*t", inputs: 1}
  filter: {type: low_pass, cutoff: 15}
  tf: {type: transfer_function, num: [1], den: [1, 2, 1]}
  ss: {type: state_space, A: [[0, 1], [-1, 0]], B: [[0], [1]], C: [[1, 0]]}
  sat: {type: saturation, lower: -0.01, upper: 0.01}
  dz: {type: dead_zone, lower: -0.001, upper: 0.001}
  prod: {type: product}
  hold: {type: zero_order_hold, period: 0.01}
  delay: {type: unit_delay}
  acc: {type: discrete_integrator, period: 0.005}
  settle: {type: metric, kind: settling_time, target: 0}
  peak: {type: metric, kind: time_of_max, from: 0.5, to: 1.5}
  itae: {type: metric, kind: itae, element: 1}
wires:
  - force.y -> accel.u1
  - spring.y -> accel.u2
  - damper.y -> accel.u3
  - wave.y -> both.u1
  - ramp.y -> both.u2
  - both.y -> split.u
  - split.y1 -> first.u
  - first.y -> accel.u4
  - split.y2 -> friction.u1
  - friction.y -> accel.u5
  - accel.y -> inv_m.u
  - inv_m.y -> v.u
  - v.y -> x.u
  - x.y -> spring.u
  - v.y -> damper.u
  - x.y -> filter.u
  - filter.y -> tf.u
  - tf.y -> ss.u
  - ss.y -> sat.u
  - sat.y -> dz.u
  - dz.y -> prod.u1
  - clock.y -> prod.u2
  - prod.y -> hold.u
  - hold.y -> delay.u
  - delay.y -> acc.u
  - x.y -> settle.u
  - filter.y -> peak.u
  - both.y -> itae.u
log: {signals: [x.y, v.y, filter.y, acc.y, split.y2]}
)";

TEST(NoAllocation, CvodeBdfStepLoopDoesNotAllocate) {
  EXPECT_EQ(allocations_while_stepping(std::string(kEveryKindOfBlock) +
                                       "solver: {method: cvode-bdf, rtol: 1.0e-8}\n"),
            0);
}

TEST(NoAllocation, ArkodeErkStepLoopDoesNotAllocate) {
  EXPECT_EQ(allocations_while_stepping(std::string(kEveryKindOfBlock) +
                                       "solver: {method: arkode-erk, order: 4, substeps: 2}\n"),
            0);
}

TEST(NoAllocation, FixedStepRungeKuttaStepLoopsDoNotAllocate) {
  for (const std::string method : {"ode1", "ode4", "ode5"})
    EXPECT_EQ(allocations_while_stepping(std::string(kEveryKindOfBlock) +
                                         "solver: {method: " + method + ", substeps: 2}\n"),
              0)
        << method;
}

TEST(NoAllocation, ArkodeEsdirkStepLoopDoesNotAllocate) {
  EXPECT_EQ(allocations_while_stepping(std::string(kEveryKindOfBlock) +
                                       "solver: {method: arkode-esdirk, order: 4}\n"),
            0);
}

TEST(NoAllocation, CvodeBdfStepLoopWithMatLogDoesNotAllocate) {
  EXPECT_EQ(
      allocations_while_stepping(
          std::string(kEveryKindOfBlock) + "solver: {method: cvode-bdf, rtol: 1.0e-8}\n", ".mat"),
      0);
}

TEST(NoAllocation, ArkodeErkStepLoopWithMatLogDoesNotAllocate) {
  EXPECT_EQ(allocations_while_stepping(std::string(kEveryKindOfBlock) +
                                           "solver: {method: arkode-erk, order: 4, substeps: 2}\n",
                                       ".mat"),
            0);
}

TEST(NoAllocation, Figure8ClosedLoopDoesNotAllocate) {
  // The paper's controller with plants and simulated human, every role block included; its
  // log to CSV (written by the CSV logger's thread), and to MAT for WPRA.
  for (const std::string condition : {"cra", "wpra", "dpra", "wpra.mat"}) {
    const std::string extension = condition == "wpra.mat" ? ".mat" : ".csv";
    SimulatorOptions options;
    options.log_file = (std::filesystem::temp_directory_path() /
                        ("tandem_noalloc_figure8_" + condition.substr(0, 4) + extension))
                           .string();
    DiagramSpec spec = load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_" +
                                         condition.substr(0, 4) + ".yaml");
    // The three solvers a Figure 8 run may use: CVODE (the diagram's), ode4, arkode-esdirk.
    if (condition == "cra") spec.solver.method = "ode4";
    if (condition == "dpra") spec.solver.method = "arkode-esdirk";
    Simulator sim(compile(spec), options);
    sim.initialize();
    sim.step();
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 3000; ++i) sim.step();
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << condition;
    sim.finish();
    EXPECT_TRUE(log_is(options.log_file, extension)) << condition;
  }
}

TEST(NoAllocation, Figure8WholeCourseDoesNotAllocate) {
  // The whole course under DPRA (unlogged, to stay quick): every leg and its corner, the
  // parking dwells, the human's leg changes (clock and lead reset) and its disagreement
  // episodes, DPRA's switches, and the end of the course.
  SimulatorOptions options;
  options.write_log = false;
  Simulator sim(
      compile(load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_dpra.yaml")),
      options);
  sim.initialize();
  sim.step();
  g_allocations = 0;
  g_counting = true;
  while (sim.tick() < sim.total_ticks() && !sim.stopped_early()) sim.step();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(sim.stopped_early()) << "the course was not complete after " << sim.time() << " s";
}

/// The Figure 8 loop (WPRA) with a scope buffer of `capacity` frames attached to its logged
/// signals and one element of a vector; the allocations while it steps 3000 times, and the
/// frames the buffer took and dropped.
struct ScopedRun {
  long allocations = 0;
  std::uint64_t pushed = 0, dropped = 0;
};
ScopedRun figure8_with_scope(std::size_t capacity) {
  CompiledDiagram diagram =
      compile(load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml"));
  SimulatorOptions options;
  options.write_log = false;
  options.scope_signals = diagram.logged;
  options.scope_signals.push_back(find_signal(diagram, "table.pose[1]", {}));
  std::size_t width = 1;
  for (const auto& signal : options.scope_signals) width += static_cast<std::size_t>(signal.width);
  ScopeBuffer buffer(width, capacity);
  options.scope = &buffer;
  Simulator sim(std::move(diagram), options);
  sim.initialize();
  sim.step();
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 3000; ++i) sim.step();
  g_counting = false;
  return {g_allocations.load(), buffer.pushed(), buffer.dropped()};
}

TEST(NoAllocation, Figure8WithAScopeBufferDoesNotAllocate) {
  const ScopedRun run = figure8_with_scope(8192);
  EXPECT_EQ(run.allocations, 0);
  EXPECT_EQ(run.pushed, 3002u);  // t = 0, the first step and the 3000 counted
  EXPECT_EQ(run.dropped, 0u);
}

TEST(NoAllocation, Figure8WithAFullScopeBufferDropsWithoutAllocating) {
  const ScopedRun run = figure8_with_scope(1000);
  EXPECT_EQ(run.allocations, 0);
  EXPECT_EQ(run.pushed, 1000u);
  EXPECT_EQ(run.dropped, 2002u);
}

TEST(NoAllocation, UdpSendAndReceiveInBothModesDoNotAllocate) {
  // A lockstep pair looped back to itself (each tick waits for, and takes, the packet of the
  // tick before) and a pair in latest mode, every tick sending and receiving.
  const std::string lockstep = std::to_string(tandem::testing::free_udp_port());
  const std::string latest = std::to_string(tandem::testing::free_udp_port());
  const std::string yaml = R"(
duration: 3
blocks:
  wave: {type: sine, amplitude: 1, frequency: 2}
  ramp: {type: ramp, slope: 1}
  tx: {type: udp_send, port: )" +
                           lockstep + R"(, widths: [1, 1], lockstep: true}
  rx: {type: udp_receive, port: )" +
                           lockstep + R"(, widths: [1, 1], lockstep: true}
  tx2: {type: udp_send, port: )" +
                           latest + R"(, widths: [1]}
  rx2: {type: udp_receive, port: )" +
                           latest + R"(, widths: [1], on_missing: zero}
  sum: {type: sum, signs: "++"}
wires:
  - wave.y -> tx.u1
  - ramp.y -> tx.u2
  - rx.y1 -> sum.u1
  - rx.y2 -> sum.u2
  - sum.y -> tx2.u1
log: {signals: [rx.y1, rx2.y1]}
)";
  EXPECT_EQ(allocations_while_stepping(yaml), 0);
}

TEST(NoAllocation, RealtimePacerDoesNotAllocate) {
  RealtimePacer pacer(1e-3, OverrunPolicy::kSkip);
  pacer.start();
  g_allocations = 0;
  g_counting = true;
  for (int k = 1; k <= 300; ++k) {
    pacer.begin_step();
    pacer.end_step(1e-3 * k);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(pacer.statistics().steps, 300);
}

/// Every event block at once, stepping through their events: a bouncing ball (a reset), a
/// saturating integrator, a relay and stick-slip friction.
const char* kEveryEventBlock = R"(
duration: 3
blocks:
  gravity: {type: constant, value: -9.81}
  v: {type: integrator, x0: 0, reset: falling}
  h: {type: integrator, x0: 1}
  rebound: {type: gain, k: -0.7}
  impact: {type: hit_crossing, direction: falling}
  wave: {type: sine, frequency: 2}
  limited: {type: integrator, lower: -0.05, upper: 0.05}
  switch: {type: relay, on: 0.5, off: -0.5}
  pull: {type: ramp, slope: 0.1}
  stretch: {type: sum, signs: "+-"}
  spring: {type: gain, k: 100}
  rub: {type: friction, static: 2, coulomb: 1.5, viscous: 0.1}
  net: {type: sum, signs: "++"}
  mv: {type: integrator}
  mx: {type: integrator}
wires:
  - gravity.y -> v.u
  - v.y -> h.u
  - h.y -> v.reset
  - v.y -> rebound.u
  - rebound.y -> v.x_reset
  - h.y -> impact.u
  - wave.y -> limited.u
  - wave.y -> switch.u
  - pull.y -> stretch.u1
  - mx.y -> stretch.u2
  - stretch.y -> spring.u
  - spring.y -> rub.force
  - mv.y -> rub.v
  - spring.y -> net.u1
  - rub.y -> net.u2
  - net.y -> mv.u
  - mv.y -> mx.u
log: {signals: [h.y, limited.y, switch.y, mx.y]}
)";

TEST(NoAllocation, EventsDoNotAllocate) {
  for (const std::string method : {"ode4", "arkode-esdirk", "cvode-bdf"})
    EXPECT_EQ(allocations_while_stepping(std::string(kEveryEventBlock) +
                                         "solver: {method: " + method + "}\n"),
              0)
        << method;
}

#ifdef TANDEM_TEST_FMU_DIR
TEST(NoAllocation, FmuBlocksDoNotAllocate) {
  // The project's test FMUs allocate nothing while they step, so what is counted is the
  // block's: its inputs, conversions and outputs go through buffers sized at load.
  const std::string dir = TANDEM_TEST_FMU_DIR;
  const std::string yaml =
      "duration: 3\nblocks:\n  u: {type: sine, amplitude: 3, frequency: 1}\n"
      "  cs: {type: fmu, file: " +
      dir +
      "/mass_spring_damper_fmi3.fmu}\n"
      "  me: {type: fmu, file: " +
      dir +
      "/mass_spring_damper_fmi2.fmu, mode: model_exchange}\n"
      "  ball: {type: fmu, file: " +
      dir +
      "/bouncing_ball_fmi3.fmu, mode: model_exchange}\n"
      "  stair: {type: fmu, file: " +
      dir +
      "/stair_fmi2.fmu, mode: model_exchange, "
      "start: {interval: 0.1}}\n"
      "wires: [u.y -> cs.force, u.y -> me.force]\nlog: {signals: [cs.position, me.position]}\n";
  for (const std::string method : {"ode4", "cvode-bdf"})
    EXPECT_EQ(allocations_while_stepping(yaml + "solver: {method: " + method + "}\n"), 0) << method;
}
#endif

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  void* p = std::malloc(64);
  g_counting = false;
  std::free(p);
  EXPECT_EQ(g_allocations.load(), 1);
}

/// The hand-written Figure 8 loop of the benchmarks (tools/bench/figure8_direct.hpp), the floor
/// the framework is measured against: a floor that allocated would not be one.
TEST(NoAllocation, Figure8ByHandDoesNotAllocate) {
  bench::Figure8Direct direct(
      load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml"));
  direct.step();
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 3000; ++i) direct.step();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(direct.time(), 3.0);
}

}  // namespace
}  // namespace tandem
