#include "tandem/embed/log_writer.hpp"

#include "tandem/embed/csv_logger.hpp"
#include "tandem/embed/mat_logger.hpp"
#include "tandem/embed/signal_name.hpp"

namespace tandem {

std::string log_units(const std::vector<LoggedSignal>& signals) {
  std::string units;
  for (const auto& signal : signals)
    for (int i = 0; i < signal.width; ++i) {
      const std::string unit = element_unit(signal.unit, i, signal.width);
      if (!unit.empty())
        units +=
            "; " + (signal.width > 1 ? element_name(signal.name, i) : signal.name) + "=" + unit;
    }
  return units.empty() ? units : "t=s" + units;
}

bool is_mat_log_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  for (char& ch : extension)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return extension == ".mat";
}

std::unique_ptr<LogWriter> open_log_writer(const std::string& path, const CompiledDiagram& diagram,
                                           const DiagramSpec& settings,
                                           std::int64_t expected_rows) {
  if (is_mat_log_path(path)) {
    MatLoggerOptions options;
    options.expected_rows = expected_rows;
    return std::make_unique<MatLogger>(path, diagram.logged, settings, options);
  }
  return std::make_unique<CsvLogger>(path, diagram.logged);
}

}  // namespace tandem
