#pragma once
/// The live scope's server (the module libtandem_scope, loaded by start_live_scope()): an HTTP
/// server on 127.0.0.1 that drains the simulator's ScopeBuffer on a thread of its own, decimates
/// what it drains and streams it to the page (tools/scope/scope.html) as Server-Sent Events.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "live_scope.hpp"
#include "tandem/embed/compiled_diagram.hpp"
#include "tandem/embed/scope_buffer.hpp"

namespace httplib {
class Server;
}

namespace tandem_cli {

/// Serves the scope's page on http://127.0.0.1:PORT/ and streams the frames of `buffer` to it
/// while the run goes on: a drain thread moves them out of the buffer every few milliseconds,
/// keeps every k-th base step (k so that one window holds at most `max_points` per signal)
/// and publishes what it kept as a JSON batch at most `updates_per_second` times a second;
/// each page's event stream sends the batches it has not had yet, so a page opened late starts
/// with the last window and a slow one skips what has scrolled out. The simulation thread
/// only pushes into the buffer.
///
/// Routes: `/` (scope.html), `/scope.js`, `/uplot.iife.min.js`, `/uplot.min.css` and
/// `/events` (text/event-stream: `config` once, then `batch` events, then `end`).
class ScopeServer final : public LiveScope {
 public:
  /// Reads the page's files, binds the port and starts serving. Throws RuntimeFailure if the
  /// files are missing or the port cannot be bound.
  ScopeServer(tandem::ScopeBuffer& buffer, ScopeSettings settings);
  /// Stops serving at once (what finish() has not sent is lost).
  ~ScopeServer() override;
  ScopeServer(const ScopeServer&) = delete;
  ScopeServer& operator=(const ScopeServer&) = delete;

  /// http://127.0.0.1:PORT/ with the port actually bound.
  const std::string& url() const override { return url_; }

  /// The run is over (nothing more will be pushed): drains the buffer, publishes the last
  /// batch and the `end` event, and waits until every open page has been sent them (at most
  /// `timeout`: a page that stopped reading does not hold the program).
  void finish(std::chrono::milliseconds timeout = std::chrono::seconds(3)) override;
  /// Stops serving: closes the event streams and the listening socket.
  void stop() override;
  /// The counts so far.
  ScopeStatistics statistics() const override;

 private:
  struct Batch {
    std::uint64_t sequence = 0;
    double last_time = 0.0;
    std::string text;  ///< the whole event: "event: ...\ndata: ...\n\n"
  };
  struct Stream;

  void drain_loop();
  void drain();
  void keep(const double* frame);
  void publish(bool last);
  std::string config_event() const;

  tandem::ScopeBuffer& buffer_;
  ScopeSettings settings_;
  std::size_t frame_width_ = 1;
  std::size_t signal_end_ = 1;   ///< the values of a frame before its event columns
  std::int64_t decimation_ = 1;  ///< keep base steps whose index is a multiple of this
  std::string page_, script_, uplot_script_, uplot_style_;
  std::string url_;

  // The drain thread's own: frames popped, frames kept since the last batch.
  std::vector<double> popped_;
  std::vector<double> pending_;
  std::vector<std::pair<double, std::int64_t>> pending_events_;  ///< time, count: to mark
  std::int64_t event_count_ = 0;                                 ///< events marked so far
  std::vector<double> last_frame_;
  bool last_frame_kept_ = true;
  std::chrono::steady_clock::time_point last_publish_{};

  mutable std::mutex mutex_;  ///< guards what follows, shared with the page streams
  std::condition_variable changed_;
  std::deque<Batch> history_;  ///< the batches of the last window, oldest first, then `end`
  std::uint64_t next_sequence_ = 0;
  bool ended_ = false;     ///< the `end` event is in history_
  bool stopping_ = false;  ///< streams close
  bool finishing_ = false;
  int open_streams_ = 0;
  ScopeStatistics statistics_;

  std::unique_ptr<httplib::Server> server_;
  std::thread listen_thread_;
  std::thread drain_thread_;
};

}  // namespace tandem_cli
