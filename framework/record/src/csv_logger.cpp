#include "tandem/embed/csv_logger.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstring>

#include "millisecond_time.hpp"
#include "row_queue.hpp"
#include "tandem/embed/log_writer.hpp"
#include "tandem/embed/signal_name.hpp"
#include "tandem/error.hpp"

namespace tandem {

namespace {
constexpr std::size_t kMaxNumberChars = 32;       // shortest round-trip double needs at most 24
constexpr std::size_t kPendingBytes = 64 * 1024;  // rows kept before one write(2)
}  // namespace

CsvLogger::CsvLogger(const std::string& path, const std::vector<LoggedSignal>& signals)
    : path_(path), signals_(signals) {
  file_ = std::make_unique<DurableFile>(path);
  std::string header = "t";
  std::size_t columns = 1;
  for (const auto& signal : signals_) {
    for (int i = 0; i < signal.width; ++i) {
      header += "," + (signal.width > 1 ? element_name(signal.name, i) : signal.name);
    }
    columns += static_cast<std::size_t>(signal.width);
  }
  header += "\n";
  // The units the blocks declare, in a comment line before the header (as a sweep table's
  // first line is), only where one is known: a log of unitless signals stays as it was, and
  // readers that skip '#' lines read the others (tandem plot labels its axes with them).
  const std::string units = log_units(signals_);
  if (!units.empty()) header = "# units: " + units + "\n" + header;
  row_.resize(columns * (kMaxNumberChars + 1) + 1);
  // The header is the first pending text: like the rows, it reaches the file from the writer.
  pending_.resize(std::max(kPendingBytes, row_.size() + header.size()));
  std::memcpy(pending_.data(), header.data(), header.size());
  pending_size_ = header.size();
  const std::size_t rows = std::max<std::size_t>(256, kQueueBytes / (columns * sizeof(double)));
  queue_ = std::make_unique<RowQueue>(columns, rows);
  // What a crash report needs, formatted now: the handler may not allocate.
  open_log_ = std::make_unique<OpenLog>();
  const std::string crashed = file_->in_place() ? "" : crashed_log_name(path_);
  if (file_->partial_path().size() < OpenLog::kPathBytes && crashed.size() < OpenLog::kPathBytes) {
    std::memcpy(open_log_->partial, file_->partial_path().c_str(), file_->partial_path().size());
    std::memcpy(open_log_->crashed, crashed.c_str(), crashed.size());
    open_log_->published = &queue_->published();
    register_open_log(open_log_.get());
  }
  writer_ = std::thread([this] { write_rows(); });
}

CsvLogger::~CsvLogger() { close(); }

void CsvLogger::write(double t, const double* signals) {
  double* slot = queue_->next_slot(failed_);
  if (slot == nullptr || failed_.load(std::memory_order_acquire)) throw RuntimeFailure(failure_);
  *slot++ = t;
  for (const auto& signal : signals_)
    for (int i = 0; i < signal.width; ++i) *slot++ = signals[signal.offset + i];
  queue_->publish();
}

std::size_t CsvLogger::format_row(const double* row) {
  char* p = row_.data();
  char* const end = row_.data() + row_.size();
  // A third of a typical log's numbers are its times: most take the fast path.
  if (char* const after = format_millisecond_time(p, row[0]))
    p = after;
  else
    p = std::to_chars(p, end, row[0]).ptr;
  for (std::size_t column = 1; column < queue_->width(); ++column) {
    *p++ = ',';
    p = std::to_chars(p, end, row[column]).ptr;
  }
  *p++ = '\n';
  return static_cast<std::size_t>(p - row_.data());
}

void CsvLogger::write_rows() {
  try {
    for (;;) {
      const double* row = queue_->front();
      if (row == nullptr) {
        if (closing_.load(std::memory_order_acquire)) {
          if (queue_->front() == nullptr) return;  // rows queued before closing_ was set
          continue;
        }
        // Caught up: the rows go to the kernel now (at most one write(2) per idle
        // millisecond), where a crash of the process does not lose them.
        write_pending();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const double t = row[0];
      const std::size_t size = format_row(row);
      queue_->pop();
      // Only whole rows leave the buffer, so the file never ends inside a number.
      if (pending_size_ + size > pending_.size()) write_pending();
      std::memcpy(pending_.data() + pending_size_, row_.data(), size);
      pending_size_ += size;
      ++pending_rows_;
      pending_last_time_ = t;
    }
  } catch (const std::exception& e) {
    failure_ = e.what();
    failed_.store(true, std::memory_order_release);
    open_log_->failed.store(true);
  }
}

void CsvLogger::write_pending() {
  if (pending_size_ == 0) return;
  file_->write(pending_.data(), pending_size_);
  pending_size_ = 0;
  open_log_->last_time.store(pending_last_time_);
  open_log_->written.fetch_add(pending_rows_);
  pending_rows_ = 0;
}

bool CsvLogger::close() {
  if (!file_) return true;
  closing_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  unregister_open_log(open_log_.get());
  bool ok = !failed_.load(std::memory_order_acquire);
  if (ok) {
    try {
      write_pending();
      file_->commit();
    } catch (const RuntimeFailure& e) {
      failure_ = e.what();
      ok = false;
    }
  }
  file_.reset();
  return ok;
}

}  // namespace tandem
