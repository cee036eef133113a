// How loading and compiling scale with the size of a diagram: generated chains
// (chain_diagram.hpp) of 10^2 to 10^5 blocks, each size in a fresh child process, the time of
// every phase of load_diagram_file() and compile(), the memory the compiled diagram keeps, and
// `tandem check` on the same file as a user runs it (process start included). A phase whose
// time grows more than tenfold from one size to the next (ratio column) is no longer linear.
//
// Run: build/bin/tandem_scale_bench [--sizes 100,1000,10000,100000] [--repeat R]
//      build/bin/tandem_scale_bench --write BLOCKS FILE   (writes a chain diagram and exits)
//
// Memory, per block of the largest size, measured in the child process:
// - "heap kept": bytes malloc has handed out and not got back (mallinfo2: uordblks + hblkhd)
//   once the diagram is compiled and its DiagramSpec (and YAML document) destroyed, minus the
//   same before loading;
// - "RSS kept": resident set size (/proc/self/statm) at that point, after malloc_trim(0),
//   minus the RSS before loading;
// - "peak RSS": the child's peak resident set size (getrusage) minus its RSS before loading.

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "chain_diagram.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/phase_clock.hpp"

namespace {

/// Gain of the generated chains: k^n stays finite for every size measured.
constexpr double kChainGain = 0.999;

/// Resident set size now, bytes.
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// Bytes malloc has handed out and not got back.
double heap_bytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

/// Peak resident set size of this process, bytes.
double peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

int stages_for(int blocks) { return std::max(0, (blocks - 1) / 2); }
int blocks_of(int stages) { return 1 + 2 * stages; }

std::string write_chain(const std::filesystem::path& path, int stages) {
  std::ofstream(path) << tandem::bench::chain_diagram_yaml(stages, kChainGain);
  return path.string();
}

/// One measurement of a size, in a child process: "name seconds" lines for the phases, then
/// the memory figures, written to `out`.
void measure_in_child(const std::string& path, int blocks, FILE* out) {
  malloc_trim(0);
  const double rss_before = resident_bytes();
  const double heap_before = heap_bytes();
  tandem::PhaseClock load_clock, compile_clock;
  double total = 0.0;
  {
    const auto start = std::chrono::steady_clock::now();
    std::optional<tandem::CompiledDiagram> compiled;
    std::optional<tandem::DiagramSpec> spec;
    spec.emplace(tandem::load_diagram_file(path, &load_clock));
    compile_clock.restart();
    compiled.emplace(tandem::compile(*spec, tandem::BlockRegistry::instance(), &compile_clock));
    compile_clock.restart();
    spec.reset();  // the DiagramSpec, and with it the YAML document
    compile_clock.lap("free the spec and its YAML");
    total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (static_cast<int>(compiled->blocks.size()) != blocks) {
      std::fprintf(stderr, "compiled %zu blocks, expected %d\n", compiled->blocks.size(), blocks);
      std::exit(1);
    }
    malloc_trim(0);
    const double heap_kept = heap_bytes() - heap_before;
    const double rss_kept = resident_bytes() - rss_before;
    for (const auto& [name, seconds] : load_clock.phases())
      std::fprintf(out, "load: %s\t%.9g\n", name.c_str(), seconds);
    for (const auto& [name, seconds] : compile_clock.phases())
      std::fprintf(out, "%s%s\t%.9g\n", name.rfind("free", 0) == 0 ? "" : "compile: ", name.c_str(),
                   seconds);
    std::fprintf(out, "load + compile\t%.9g\n", total);
    std::fprintf(out, "memory:heap_kept\t%.9g\n", heap_kept);
    std::fprintf(out, "memory:rss_kept\t%.9g\n", rss_kept);
    std::fprintf(out, "memory:peak_rss\t%.9g\n", peak_resident_bytes() - rss_before);
  }
}

/// Names of the figures in the order the child wrote them (the pipeline's order).
std::vector<std::string> figure_order;

/// Runs `measure_in_child` in a fresh process and parses what it wrote.
std::map<std::string, double> measure(const std::string& path, int blocks) {
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("pipe");
    std::exit(1);
  }
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    FILE* out = fdopen(fds[1], "w");
    try {
      measure_in_child(path, blocks, out);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      std::_Exit(1);
    }
    std::fclose(out);
    std::_Exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "the measurement of %d blocks failed\n", blocks);
    std::exit(1);
  }
  std::map<std::string, double> figures;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const std::string name = line.substr(0, tab);
    if (std::find(figure_order.begin(), figure_order.end(), name) == figure_order.end())
      figure_order.push_back(name);
    figures[name] = std::stod(line.substr(tab + 1));
  }
  return figures;
}

/// (wall seconds, peak RSS bytes) of `tandem check FILE`, output to /dev/null.
std::pair<double, double> time_tandem_check(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    if (!std::freopen("/dev/null", "w", stdout)) std::_Exit(127);
    execl(TANDEM_BINARY, TANDEM_BINARY, "check", path.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "tandem check %s failed\n", path.c_str());
    std::exit(1);
  }
  return {seconds, static_cast<double>(usage.ru_maxrss) * 1024.0};
}

std::vector<int> parse_sizes(const std::string& text) {
  std::vector<int> sizes;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) sizes.push_back(std::stoi(item));
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{100, 1000, 10000, 100000};
  int repeat = 3;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--sizes" && a + 1 < argc) {
      sizes = parse_sizes(argv[++a]);
    } else if (arg == "--repeat" && a + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++a]));
    } else if (arg == "--write" && a + 2 < argc) {
      const int blocks = std::atoi(argv[a + 1]);
      write_chain(argv[a + 2], stages_for(blocks));
      std::printf("%s: %d blocks\n", argv[a + 2], blocks_of(stages_for(blocks)));
      return 0;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--sizes 100,1000,10000,100000] [--repeat R]\n"
                   "       %s --write BLOCKS FILE\n",
                   argv[0], argv[0]);
      return 2;
    }
  }
  const auto folder =
      std::filesystem::temp_directory_path() / ("tandem_scale_bench." + std::to_string(getpid()));
  std::filesystem::create_directories(folder);

  // figures[size][name]: the minimum over the repeats of each time, the memory of the last.
  std::vector<std::map<std::string, double>> figures;
  std::vector<int> blocks;
  for (int size : sizes) {
    const int stages = stages_for(size);
    blocks.push_back(blocks_of(stages));
    const std::string path =
        write_chain(folder / ("chain_" + std::to_string(size) + ".yaml"), stages);
    std::map<std::string, double> best;
    for (int r = 0; r < repeat; ++r) {
      auto one = measure(path, blocks.back());
      const auto [check_seconds, check_peak] = time_tandem_check(path);
      one["tandem check (process)"] = check_seconds;
      one["memory:check_peak_rss"] = check_peak;
      for (const auto& [name, value] : one) {
        const bool is_memory = name.rfind("memory:", 0) == 0;
        if (!best.count(name) || is_memory || value < best[name]) best[name] = value;
      }
    }
    figures.push_back(best);
    std::filesystem::remove(path);
  }
  std::filesystem::remove_all(folder);

  // The table: one row per phase, times in ms, the ratio of the last two sizes, and the time
  // per block at the largest size.
  std::vector<std::string> ordered;
  for (const auto& name : figure_order)
    if (name.rfind("memory:", 0) != 0) ordered.push_back(name);
  ordered.push_back("tandem check (process)");
  const std::size_t n = sizes.size();
  std::printf(
      "tandem_scale_bench: chains of a step source and gain/sum stages; times in ms,\n"
      "the minimum of %d runs; ratio = time at the largest size / the one before\n\n",
      repeat);
  std::printf("%-46s", "phase \\ blocks");
  for (int b : blocks) std::printf(" %11d", b);
  std::printf(" %7s %10s\n", "ratio", "us/block");
  for (const auto& row : ordered) {
    std::printf("%-46s", row.c_str());
    // A phase a size does not have (the YAML passes run one after the other on a small
    // document, at once on a large one) is shown as "-".
    for (std::size_t s = 0; s < n; ++s) {
      if (figures[s].count(row) > 0) {
        std::printf(" %11.3f", figures[s][row] * 1e3);
      } else {
        std::printf(" %11s", "-");
      }
    }
    if (n >= 2 && figures[n - 2].count(row) > 0 && figures[n - 1].count(row) > 0) {
      std::printf(" %7.1f", figures[n - 1][row] / figures[n - 2][row]);
    } else {
      std::printf(" %7s", "-");
    }
    if (figures[n - 1].count(row) > 0) {
      std::printf(" %10.3f\n", figures[n - 1][row] * 1e6 / blocks[n - 1]);
    } else {
      std::printf(" %10s\n", "-");
    }
  }
  std::printf("\nmemory per block (bytes)\n");
  const std::vector<std::pair<std::string, std::string>> memory = {
      {"memory:heap_kept", "heap kept after compile, spec freed"},
      {"memory:rss_kept", "RSS kept after compile, spec freed"},
      {"memory:peak_rss", "peak RSS of load + compile"}};
  for (const auto& [key, label] : memory) {
    std::printf("%-46s", label.c_str());
    for (std::size_t s = 0; s < n; ++s) std::printf(" %11.0f", figures[s][key] / blocks[s]);
    std::printf("\n");
  }
  std::printf("%-46s", "peak RSS of `tandem check`, MB");
  for (std::size_t s = 0; s < n; ++s)
    std::printf(" %11.1f", figures[s]["memory:check_peak_rss"] / 1e6);
  std::printf("\n");
  return 0;
}
