#include "tandem/csv_logger.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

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
      header += "," + signal.name;
      if (signal.width > 1) header += "[" + std::to_string(i) + "]";
    }
    columns += static_cast<std::size_t>(signal.width);
  }
  header += "\n";
  file_->write(header.data(), header.size());
  row_.resize(columns * (kMaxNumberChars + 1) + 1);
  pending_.resize(std::max(kPendingBytes, row_.size()));
}

CsvLogger::~CsvLogger() { close(); }

void CsvLogger::write(double t, const double* signals) {
  char* p = row_.data();
  char* const end = row_.data() + row_.size();
  p = std::to_chars(p, end, t).ptr;
  for (const auto& signal : signals_) {
    for (int i = 0; i < signal.width; ++i) {
      *p++ = ',';
      p = std::to_chars(p, end, signals[signal.offset + i]).ptr;
    }
  }
  *p++ = '\n';
  const auto size = static_cast<std::size_t>(p - row_.data());
  // Only whole rows leave the buffer, so the file never ends inside a number.
  if (pending_size_ + size > pending_.size()) {
    file_->write(pending_.data(), pending_size_);
    pending_size_ = 0;
  }
  std::memcpy(pending_.data() + pending_size_, row_.data(), size);
  pending_size_ += size;
}

bool CsvLogger::close() {
  if (!file_) return true;
  bool ok = true;
  try {
    file_->write(pending_.data(), pending_size_);
    pending_size_ = 0;
    file_->commit();
  } catch (const RuntimeFailure&) {
    ok = false;
  }
  file_.reset();
  return ok;
}

}  // namespace tandem
