#include "scope_server.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tandem/error.hpp"

namespace tandem_cli {

namespace {

namespace fs = std::filesystem;

constexpr auto kDrainInterval = std::chrono::milliseconds(2);
constexpr auto kKeepAlive = std::chrono::milliseconds(500);
constexpr std::size_t kPopChunk = 1024;  ///< frames moved out of the buffer at a time

std::string read_whole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw tandem::RuntimeFailure("the scope's page is incomplete: cannot read '" + path.string() +
                                 "' (uPlot is installed by tools/install-dependencies.sh "
                                 "into tools/scope/node_modules; then rebuild)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// One Server-Sent Event `event: NAME` whose data is `data` as JSON.
std::string sse_event(const char* name, const nlohmann::json& data) {
  return std::string("event: ") + name +
         "\ndata: " + data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n\n";
}

/// `value` to 7 significant digits: what a chart can show, and a short number in the event.
double chart_precision(double value) {
  if (!std::isfinite(value) || value == 0.0) return value;
  const double scale =
      std::pow(10.0, 6 - static_cast<int>(std::floor(std::log10(std::abs(value)))));
  return std::round(value * scale) / scale;
}

}  // namespace

/// One page's event stream: how far it has got.
struct ScopeServer::Stream {
  bool config_sent = false;
  std::uint64_t next = 0;  ///< sequence number of the first batch it has not been sent
};

ScopeServer::ScopeServer(tandem::ScopeBuffer& buffer, ScopeSettings settings)
    : buffer_(buffer), settings_(std::move(settings)) {
  for (const auto& signal : settings_.signals)
    frame_width_ += static_cast<std::size_t>(signal.width);
  signal_end_ = frame_width_;
  if (settings_.events) frame_width_ += 2;
  if (frame_width_ != buffer_.frame_width())
    throw std::invalid_argument("the scope buffer's frames do not match the scope's signals");
  const double window_steps = settings_.window * settings_.rate;
  decimation_ = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(window_steps / settings_.max_points - 1e-9)));
  popped_.resize(kPopChunk * frame_width_);
  pending_.reserve(2 * static_cast<std::size_t>(settings_.max_points) * frame_width_);
  last_frame_.assign(frame_width_, 0.0);

  const fs::path folder = settings_.asset_folder;
  page_ = read_whole(folder / "scope.html");
  script_ = read_whole(folder / "scope.js");
  uplot_script_ = read_whole(folder / "uplot.iife.min.js");
  uplot_style_ = read_whole(folder / "uplot.min.css");

  server_ = std::make_unique<httplib::Server>();
  // Threads for the page's files and one event stream per open page; an idle keep-alive
  // connection holds its thread, so it is let go after a second.
  server_->new_task_queue = [] { return new httplib::ThreadPool(8); };
  server_->set_keep_alive_timeout(1);
  server_->set_default_headers({{"Cache-Control", "no-store"}});
  auto serve = [this](const std::string& route, const std::string* body, const char* type) {
    server_->Get(route, [body, type](const httplib::Request&, httplib::Response& response) {
      response.set_content(*body, type);
    });
  };
  serve("/", &page_, "text/html; charset=utf-8");
  serve("/scope.js", &script_, "text/javascript; charset=utf-8");
  serve("/uplot.iife.min.js", &uplot_script_, "text/javascript; charset=utf-8");
  serve("/uplot.min.css", &uplot_style_, "text/css; charset=utf-8");
  server_->Get("/favicon.ico",
               [](const httplib::Request&, httplib::Response& response) { response.status = 204; });
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& response) {
    auto stream = std::make_shared<Stream>();
    {
      std::lock_guard lock(mutex_);
      ++open_streams_;
      ++statistics_.pages;
    }
    response.set_chunked_content_provider(
        "text/event-stream",
        [this, stream](std::size_t, httplib::DataSink& sink) {
          std::vector<std::string> texts;
          bool end = false;
          {
            std::unique_lock lock(mutex_);
            if (!stream->config_sent) {
              texts.push_back(config_event());
              stream->config_sent = true;
            } else {
              changed_.wait_for(lock, kKeepAlive,
                                [&] { return stopping_ || next_sequence_ > stream->next; });
            }
            // Batches that scrolled out of the window before this page read them are skipped.
            for (const auto& batch : history_)
              if (batch.sequence >= stream->next) texts.push_back(batch.text);
            stream->next = next_sequence_;
            end = stopping_ || ended_;
          }
          if (texts.empty() && !end) texts.emplace_back(": keep-alive\n\n");  // finds closed pages
          for (const auto& text : texts)
            if (!sink.write(text.data(), text.size())) return false;
          if (end) sink.done();
          return true;
        },
        [this](bool) {
          std::lock_guard lock(mutex_);
          --open_streams_;
          changed_.notify_all();
        });
  });

  const std::string host = "127.0.0.1";
  int port = settings_.port;
  if (port == 0) {
    port = server_->bind_to_any_port(host);
    if (port <= 0) throw tandem::RuntimeFailure("the scope cannot listen on " + host);
  } else if (!server_->bind_to_port(host, port)) {
    throw tandem::RuntimeFailure(fmt::format(
        "the scope cannot listen on {}:{} (in use? --scope 0 takes any free port)", host, port));
  }
  // Without a trailing '/', so that URL/events and URL/config are what a user types.
  url_ = fmt::format("http://{}:{}", host, port);
  listen_thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() only stops a server that is listening already.
  for (int i = 0; i < 2000 && !server_->is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  drain_thread_ = std::thread([this] { drain_loop(); });
}

ScopeServer::~ScopeServer() { stop(); }

std::string ScopeServer::config_event() const {
  nlohmann::json signals = nlohmann::json::array();
  for (const auto& signal : settings_.signals)
    signals.push_back({{"name", signal.name}, {"width", signal.width}});
  return sse_event("config", {{"diagram", settings_.diagram},
                              {"signals", std::move(signals)},
                              {"window", settings_.window},
                              {"rate", settings_.rate},
                              {"decimation", decimation_},
                              {"events", settings_.events},
                              {"updates_per_second", settings_.updates_per_second}});
}

void ScopeServer::drain_loop() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / settings_.updates_per_second));
  while (true) {
    bool finishing = false;
    {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, kDrainInterval, [this] { return stopping_ || finishing_; });
      if (stopping_) return;
      finishing = finishing_;
    }
    // finishing_ was set after the last push, so this drain sees every frame.
    drain();
    const auto now = std::chrono::steady_clock::now();
    if (finishing) {
      publish(true);
      return;
    }
    if ((!pending_.empty() || !pending_events_.empty()) && now - last_publish_ >= period) {
      publish(false);
      last_publish_ = now;
    }
  }
}

void ScopeServer::drain() {
  while (true) {
    const std::size_t count = buffer_.pop(popped_.data(), kPopChunk);
    for (std::size_t f = 0; f < count; ++f) keep(popped_.data() + f * frame_width_);
    {
      std::lock_guard lock(mutex_);
      statistics_.frames += count;
    }
    if (count < kPopChunk) return;
  }
}

void ScopeServer::keep(const double* frame) {
  std::copy(frame, frame + frame_width_, last_frame_.begin());
  // Events are seen in every frame, kept or decimated: each one the count grew by is marked.
  if (settings_.events) {
    const auto count = static_cast<std::int64_t>(frame[signal_end_]);
    if (count > event_count_) {
      pending_events_.push_back({frame[signal_end_ + 1], count - event_count_});
      event_count_ = count;
    }
  }
  const auto tick = static_cast<std::int64_t>(std::llround(frame[0] * settings_.rate));
  last_frame_kept_ = tick % decimation_ == 0;
  if (!last_frame_kept_) return;
  pending_.insert(pending_.end(), frame, frame + frame_width_);
  // More than a window since the last batch (a fast run): the oldest would scroll out anyway.
  const std::size_t limit = static_cast<std::size_t>(settings_.max_points) * frame_width_;
  if (pending_.size() >= 2 * limit)
    pending_.erase(pending_.begin(), pending_.end() - static_cast<std::ptrdiff_t>(limit));
}

void ScopeServer::publish(bool last) {
  if (last && !last_frame_kept_) {  // the page ends at the run's last time
    pending_.insert(pending_.end(), last_frame_.begin(), last_frame_.end());
    last_frame_kept_ = true;
  }
  const std::size_t limit = static_cast<std::size_t>(settings_.max_points) * frame_width_;
  if (pending_.size() > limit)
    pending_.erase(pending_.begin(), pending_.end() - static_cast<std::ptrdiff_t>(limit));
  const std::size_t frames = pending_.size() / frame_width_;
  const std::uint64_t dropped = buffer_.dropped();
  std::vector<Batch> out;
  if (frames > 0 || !pending_events_.empty()) {
    nlohmann::json times = nlohmann::json::array();
    for (std::size_t f = 0; f < frames; ++f) times.push_back(pending_[f * frame_width_]);
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t column = 1; column < signal_end_; ++column) {
      nlohmann::json series = nlohmann::json::array();
      for (std::size_t f = 0; f < frames; ++f)
        series.push_back(chart_precision(pending_[f * frame_width_ + column]));
      values.push_back(std::move(series));
    }
    nlohmann::json events = nlohmann::json::array();  // [time, count] of each marked event
    for (const auto& [time, count] : pending_events_) events.push_back({time, count});
    pending_events_.clear();
    const double newest = frames > 0 ? pending_[(frames - 1) * frame_width_] : last_frame_[0];
    out.push_back({0, newest,
                   sse_event("batch", {{"t", std::move(times)},
                                       {"v", std::move(values)},
                                       {"events", std::move(events)},
                                       {"dropped", dropped}})});
  }
  if (last)
    out.push_back(
        {0, last_frame_[0], sse_event("end", {{"t", last_frame_[0]}, {"dropped", dropped}})});
  pending_.clear();
  std::lock_guard lock(mutex_);
  for (auto& batch : out) {
    batch.sequence = next_sequence_++;
    history_.push_back(std::move(batch));
  }
  statistics_.points += frames;
  statistics_.batches += frames > 0 ? 1 : 0;
  statistics_.dropped = dropped;
  // Keep one window: what a page opened now needs to fill its charts.
  const double newest = history_.empty() ? 0.0 : history_.back().last_time;
  while (history_.size() > 1 && history_.front().last_time < newest - settings_.window)
    history_.pop_front();
  if (last) ended_ = true;
  changed_.notify_all();
}

void ScopeServer::finish(std::chrono::milliseconds timeout) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || finishing_) return;
    finishing_ = true;
  }
  changed_.notify_all();
  if (drain_thread_.joinable()) drain_thread_.join();
  // Every open stream sends what it has not had, then `end`, and closes (its releaser counts
  // it out); a page that does not read is given up after `timeout`.
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [this] { return open_streams_ == 0; });
}

void ScopeServer::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (drain_thread_.joinable()) drain_thread_.join();
  if (server_) server_->stop();
  if (listen_thread_.joinable()) listen_thread_.join();
}

ScopeStatistics ScopeServer::statistics() const {
  std::lock_guard lock(mutex_);
  ScopeStatistics statistics = statistics_;
  statistics.dropped = buffer_.dropped();
  return statistics;
}

}  // namespace tandem_cli

/// The module's entry point, looked up by start_live_scope() (live_scope.cpp).
extern "C" __attribute__((visibility("default"))) tandem_cli::LiveScope* tandem_start_live_scope(
    tandem::ScopeBuffer* buffer, const tandem_cli::ScopeSettings* settings) {
  return new tandem_cli::ScopeServer(*buffer, *settings);
}
