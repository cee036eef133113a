// --resume's reading of an earlier sweep's rows: only rows of this sweep and shard are kept, and
// anything else there stops the sweep before it runs, so that no row of another sweep is mixed in.

#include "sweep_resume.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sweep_table.hpp"
#include "tandem/error.hpp"

namespace tandem::sweep_detail {

FinishedRows read_finished_rows(DurableFile& file, const std::string& out,
                                const std::string& header, std::size_t status_field,
                                const std::vector<const SweepRun*>& mine) {
  FinishedRows finished(mine.size());
  std::string previous = file.contents(), previous_name = file.partial_path();
  bool from_partial = true;
  if (previous.empty() && std::filesystem::is_regular_file(out)) {
    std::ifstream in(out, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    previous = text.str();
    previous_name = out;
    from_partial = false;
  }
  // Nothing, or killed while writing the header: nothing kept.
  if (previous.size() < header.size() && header.compare(0, previous.size(), previous) == 0)
    return finished;
  if (previous.compare(0, header.size(), header) != 0) {
    file.keep_partial();
    throw DiagramError({previous_name, 1, 1},
                       "--resume: these rows are not of this sweep (their header differs "
                       "from this sweep's); remove the file or give another --out");
  }
  std::size_t whole = 0;
  const std::size_t fields = csv_records(header, whole).back().fields.size();
  std::map<int, std::size_t> position;  // run index -> position in `mine`
  for (std::size_t i = 0; i < mine.size(); ++i) position[mine[i]->index] = i;
  const std::vector<CsvRecord> records = csv_records(previous, whole);
  for (const auto& record : records) {
    if (record.begin < header.size()) continue;
    if (record.fields.size() != fields) {
      file.keep_partial();
      throw DiagramError({previous_name, record.line, 1},
                         "--resume: a row with " + std::to_string(record.fields.size()) +
                             " fields, the header has " + std::to_string(fields));
    }
    long index = -1;
    std::from_chars(record.fields[0].data(), record.fields[0].data() + record.fields[0].size(),
                    index);
    const auto it = position.find(static_cast<int>(index));
    if (it == position.end() || mine[it->second]->name != record.fields[1]) {
      file.keep_partial();
      throw DiagramError({previous_name, record.line, 1},
                         "--resume: run " + record.fields[0] + " '" + record.fields[1] +
                             "' is not a run of this sweep or shard");
    }
    const std::string& status = record.fields[status_field];
    if ((status != "ok" && status != "failed") || finished.rows[it->second]) continue;
    finished.rows[it->second] = previous.substr(record.begin, record.end - record.begin);
    finished.failed[it->second] = status == "failed";
    ++finished.kept;
  }
  if (from_partial) finished.partial_end = whole;
  return finished;
}

}  // namespace tandem::sweep_detail
