// The CSV table of a sweep: its header and rows as run_sweep() writes them, the records that
// --resume and --merge read back, a shard's first line, and the merge of shards into one table.
// The functions are documented where they are declared (sweep_table.hpp, sweep.hpp).

#include "sweep_table.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "tandem/embed/durable_file.hpp"
#include "tandem/embed/signal_name.hpp"
#include "tandem/value.hpp"

namespace tandem {
namespace {

/// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace

namespace sweep_detail {

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash) {
  for (unsigned char ch : bytes) hash = (hash ^ ch) * 0x100000001b3ull;
  return hash;
}

std::vector<std::string> metric_columns(const Report& report) {
  std::vector<std::string> columns;
  for (const auto& entry : report) {
    if (entry.values.size() == 1) {
      columns.push_back(entry.name);
    } else {
      for (std::size_t i = 0; i < entry.values.size(); ++i)
        columns.push_back(element_name(entry.name, static_cast<int>(i)));
    }
  }
  return columns;
}

std::string header_text(const SweepSpec& sweep, const Columns& columns) {
  std::string csv = "run,name";
  for (const auto& label : sweep.label_columns) csv += "," + label;
  csv += ",seed,status,error,simulated_time";
  for (const auto& name : columns.overrides) csv += "," + csv_field(name);
  for (const auto& name : columns.metrics) csv += "," + csv_field(name);
  return csv + "\n";
}

std::string row_text(const SweepSpec& sweep, const Columns& columns, const SweepRun& run,
                     const SweepResult& result) {
  std::string csv = std::to_string(run.index) + "," + csv_field(run.name);
  for (const auto& label : sweep.label_columns) {
    const auto it = run.labels.find(label);
    csv += "," + csv_field(it == run.labels.end() ? "" : it->second);
  }
  // The seed is a value of the run only when it reaches the diagram (seed_parameter:); else
  // the column stays empty, so that no one takes a number that nothing used for a seed.
  csv += "," + (sweep.seed_parameter.empty() ? std::string() : std::to_string(run.seed)) + "," +
         (result.ok            ? "ok"
          : result.interrupted ? "interrupted"
                               : "failed") +
         "," + csv_field(result.error) + "," +
         (result.ok ? format_number(result.simulated_time) : "");
  for (const auto& name : columns.overrides) {
    const auto it = std::find_if(run.overrides.begin(), run.overrides.end(),
                                 [&](const auto& o) { return o.first == name; });
    csv += "," + csv_field(it == run.overrides.end() ? "" : it->second);
  }
  std::vector<double> values;
  for (const auto& entry : result.metrics)
    values.insert(values.end(), entry.values.begin(), entry.values.end());
  for (std::size_t m = 0; m < columns.metrics.size(); ++m)
    csv += "," + (result.ok && m < values.size() ? format_number(values[m]) : std::string());
  return csv + "\n";
}

std::vector<CsvRecord> csv_records(const std::string& text, std::size_t& whole) {
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  bool quoted = false;
  int line = 1;
  whole = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      record.fields.push_back(std::move(field));
      field.clear();
    } else if (ch == '\n') {
      record.fields.push_back(std::move(field));
      field.clear();
      record.end = i + 1;
      records.push_back(std::move(record));
      record = CsvRecord{};
      record.begin = i + 1;
      record.line = ++line;
      whole = i + 1;
    } else {
      field += ch;
    }
  }
  return records;
}

}  // namespace sweep_detail

std::string sweep_shard_line(const SweepSpec& sweep, int shard, int shards) {
  std::ifstream in(sweep.file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(sweep_detail::fnv1a(text.str())));
  return "# tandem sweep " + std::string(hash) + " runs=" + std::to_string(sweep.runs.size()) +
         " shard=" + std::to_string(shard) + "/" + std::to_string(shards);
}

void merge_sweep_csv(const std::vector<std::string>& inputs, const std::string& out) {
  std::vector<DiagramError> errors;
  std::string identity, header, first_input;
  int total = -1, shards = 0;
  std::map<long, std::pair<std::string, std::string>> rows;  // run -> row, "FILE:LINE"
  std::size_t fields = 0;
  for (const auto& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    if (!in) {
      errors.emplace_back(SourceLocation{input, 0, 0}, "cannot open the shard CSV");
      continue;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::size_t whole = 0;
    const std::vector<sweep_detail::CsvRecord> records = sweep_detail::csv_records(text, whole);
    if (whole < text.size()) {
      int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + whole, '\n'));
      errors.emplace_back(SourceLocation{input, line, 1}, "a row cut short (no end of line)");
    }
    char hash[17] = {};
    int runs = 0, k = 0, n = 0;
    const std::string first = records.empty() ? "" : records[0].fields[0];
    if (records.size() < 2 ||
        std::sscanf(first.c_str(), "# tandem sweep %16s runs=%d shard=%d/%d", hash, &runs, &k,
                    &n) != 4 ||
        n < 1 || k < 1 || k > n || runs < 0) {
      errors.emplace_back(SourceLocation{input, 1, 1},
                          "not a shard of a sweep: its first line is not '# tandem sweep "
                          "FINGERPRINT runs=N shard=K/M' (as tandem sweep --shard K/M writes)");
      continue;
    }
    const std::string its_identity =
        std::string(hash) + " runs=" + std::to_string(runs) + " of " + std::to_string(n);
    const std::string its_header = text.substr(records[1].begin, records[1].end - records[1].begin);
    if (identity.empty()) {
      identity = its_identity;
      header = its_header;
      first_input = input;
      total = runs;
      shards = n;
      fields = records[1].fields.size();
    } else if (its_identity != identity) {
      errors.emplace_back(SourceLocation{input, 1, 1},
                          "a shard of another sweep than '" + first_input + "' (sweep " +
                              its_identity + ", not " + identity + ")");
      continue;
    } else if (its_header != header) {
      errors.emplace_back(SourceLocation{input, 2, 1},
                          "other columns than '" + first_input + "' (another sweep)");
      continue;
    }
    // run,name,LABELS...,seed,status,...
    const auto& names = records[1].fields;
    const std::size_t status_field =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), "seed") - names.begin()) + 1;
    if (status_field >= fields) {
      errors.emplace_back(SourceLocation{input, 2, 1}, "not the header of a sweep CSV");
      continue;
    }
    for (std::size_t r = 2; r < records.size(); ++r) {
      const sweep_detail::CsvRecord& record = records[r];
      const SourceLocation where{input, record.line, 1};
      if (record.fields.size() < fields) {
        errors.emplace_back(where, "a row cut short (" + std::to_string(record.fields.size()) +
                                       " fields, the header has " + std::to_string(fields) + ")");
        continue;
      }
      if (record.fields.size() > fields) {
        errors.emplace_back(where, "a row with " + std::to_string(record.fields.size()) +
                                       " fields, the header has " + std::to_string(fields));
        continue;
      }
      long run = -1;
      const std::string& number = record.fields[0];
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), run);
      if (error != std::errc() || end != number.data() + number.size() || run < 0 || run >= total) {
        errors.emplace_back(where, "not a row of this sweep (run '" + number + "')");
        continue;
      }
      if (run % n != k - 1) {
        errors.emplace_back(where, "run " + number + " is not of shard " + std::to_string(k) + "/" +
                                       std::to_string(n));
        continue;
      }
      if (record.fields[status_field] != "ok" && record.fields[status_field] != "failed") {
        errors.emplace_back(where, "run " + number + " did not finish (status '" +
                                       record.fields[status_field] +
                                       "'); run its shard again with --resume");
        continue;
      }
      const std::string place = input + ":" + std::to_string(record.line);
      const auto [it, fresh] = rows.emplace(
          run, std::make_pair(text.substr(record.begin, record.end - record.begin), place));
      if (!fresh)
        errors.emplace_back(
            where, "run " + number + " appears twice (first at " + it->second.second + ")");
    }
  }
  for (long run = 0; run < total; ++run)
    if (rows.count(run) == 0)
      errors.emplace_back(SourceLocation{"tandem sweep --merge", 0, 0},
                          "run " + std::to_string(run) + " is missing (shard " +
                              std::to_string(run % shards + 1) + "/" + std::to_string(shards) +
                              ")");
  if (!errors.empty()) throw DiagramError(std::move(errors));
  std::string content = header;
  for (const auto& [run, row] : rows) content += row.first;
  write_file_durably(out, content);
}

}  // namespace tandem
