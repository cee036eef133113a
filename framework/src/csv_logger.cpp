#include "tandem/csv_logger.hpp"

#include <charconv>
#include <cstring>

#include "tandem/error.hpp"

namespace tandem {

namespace {
constexpr std::size_t kMaxNumberChars = 32;  // shortest round-trip double needs at most 24
}

CsvLogger::CsvLogger(const std::string& path, const std::vector<LoggedSignal>& signals)
    : path_(path), signals_(signals) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr)
    throw RuntimeFailure("cannot open log file '" + path + "': " + std::strerror(errno));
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
  std::fwrite(header.data(), 1, header.size(), file_);
  row_.resize(columns * (kMaxNumberChars + 1) + 1);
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
  if (std::fwrite(row_.data(), 1, static_cast<std::size_t>(p - row_.data()), file_) !=
      static_cast<std::size_t>(p - row_.data()))
    throw RuntimeFailure("cannot write log file '" + path_ + "'");
}

bool CsvLogger::close() {
  if (file_ == nullptr) return true;
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  return flushed && closed;
}

}  // namespace tandem
