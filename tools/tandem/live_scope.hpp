#pragma once
/// The live scope of `tandem run --scope`, as the command sees it: what it shows, its counts,
/// and start_live_scope(), which loads the scope's HTTP server (libtandem_scope, a module of
/// its own with cpp-httplib and OpenSSL behind it) only when a run asks for a scope, so that
/// the other runs do not pay for loading those libraries at every start.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/scope_buffer.hpp"

namespace tandem_cli {

/// What the scope shows and how often.
struct ScopeSettings {
  std::string diagram;                        ///< the diagram's name, the page's title
  std::vector<tandem::LoggedSignal> signals;  ///< in the order of a frame's values (after t)
  /// Frames end with the event count and the latest event's time (SimulatorOptions::
  /// scope_events): the page marks each event.
  bool events = false;
  double rate = 1000.0;              ///< the diagram's base rate, Hz
  double window = 5.0;               ///< simulated seconds the page shows, s
  int port = 8765;                   ///< 0: any free port
  std::string asset_folder;          ///< scope.html, scope.js and uPlot (scope_asset_folder())
  int max_points = 2000;             ///< per signal element in one window
  double updates_per_second = 60.0;  ///< most batches per wall-clock second
};

/// Counts of a scope's life, for the line `tandem run` prints at the end.
struct ScopeStatistics {
  std::uint64_t frames = 0;   ///< frames drained from the buffer
  std::uint64_t dropped = 0;  ///< frames the buffer dropped because it was full
  std::uint64_t points = 0;   ///< frames kept after decimation and sent
  std::uint64_t batches = 0;  ///< batches (Server-Sent Events) published
  std::uint64_t pages = 0;    ///< event streams opened (pages, reloads)
};

/// The folder of the scope's page next to the running program: `../share/tandem/scope` from
/// its `bin/`, both in the build tree and in an install prefix. Throws RuntimeFailure if a file
/// of the page is missing there (uPlot comes from npm: tools/install-dependencies.sh).
std::string scope_asset_folder();

/// A running scope (ScopeServer in scope_server.hpp, behind the module's boundary).
class LiveScope {
 public:
  virtual ~LiveScope() = default;
  /// http://127.0.0.1:PORT with the port actually bound.
  virtual const std::string& url() const = 0;
  /// The run is over: sends what is left and the `end` event, waiting at most `timeout` for
  /// the open pages.
  virtual void finish(std::chrono::milliseconds timeout = std::chrono::seconds(3)) = 0;
  /// Stops serving: closes the event streams and the listening socket.
  virtual void stop() = 0;
  /// The counts so far.
  virtual ScopeStatistics statistics() const = 0;
};

/// Loads the scope's module (libtandem_scope.so beside the framework library, from the
/// program's `bin/`) and starts serving the frames of `buffer`. Throws RuntimeFailure if the
/// module cannot be loaded, the page's files are missing or the port cannot be bound.
std::unique_ptr<LiveScope> start_live_scope(tandem::ScopeBuffer& buffer, ScopeSettings settings);

}  // namespace tandem_cli
