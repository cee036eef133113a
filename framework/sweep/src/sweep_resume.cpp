// --resume's reading of an earlier sweep's rows: only rows of this sweep and shard are kept, and
// anything else there stops the sweep before it runs, so that no row of another sweep is mixed in.

#include "sweep_resume.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tandem/error.hpp"

namespace tandem::sweep_detail {
namespace {

/// What to do about rows that are not of this sweep, for every refusal.
std::string what_to_do(const std::string& file) {
  return "; remove " + file + " to run the sweep anew, or give another --out";
}

/// The first file of `files` changed after `out` was written, or "".
std::string newer_than(const std::string& out, const std::vector<std::string>& files) {
  std::error_code error;
  const auto written = std::filesystem::last_write_time(out, error);
  if (error) return "";
  for (const auto& file : files) {
    const auto changed = std::filesystem::last_write_time(file, error);
    if (!error && changed > written) return file;
  }
  return "";
}

}  // namespace

FinishedRows read_finished_rows(DurableFile& file, const std::string& out,
                                const ResumedSweep& resumed) {
  const std::vector<const SweepRun*>& mine = resumed.mine;
  const std::string& header = resumed.header;
  FinishedRows finished(mine.size());
  std::string previous = file.contents(), previous_name = file.partial_path();
  const bool from_partial = !previous.empty();
  // A refusal keeps OUT.partial as it was when it held rows; an empty one (created just now)
  // goes with `file`, so that a refused --resume leaves nothing behind.
  auto refuse = [&](int line, const std::string& message) {
    if (from_partial) file.keep_partial();
    throw DiagramError({previous_name, line, 1}, "--resume: " + message);
  };
  std::size_t offset = 0;  // where the header is in `previous`
  if (from_partial) {
    const std::string expected = resumed.fingerprint.line();
    const std::size_t end = previous.find('\n');
    // Killed while writing the first lines: nothing kept.
    const std::string start = expected + header;
    if (previous.size() < start.size() && start.compare(0, previous.size(), previous) == 0)
      return finished;
    const std::string first = end == std::string::npos ? previous : previous.substr(0, end + 1);
    const std::optional<SweepFingerprint> theirs = SweepFingerprint::parse(first);
    if (!theirs)
      refuse(1,
             "these rows are not of this sweep (the file does not start with the "
             "fingerprint line '# tandem resume ...' that tandem sweep writes: another "
             "file, or a sweep of an older tandem)" +
                 what_to_do(previous_name));
    if (theirs->sweep != resumed.fingerprint.sweep)
      refuse(1, "these rows are not of this sweep: the sweep file " + resumed.sweep.file +
                    " changed since they were written (a grid value, an override, a seed, the "
                    "solver or the metrics)" +
                    what_to_do(previous_name));
    if (theirs->diagram != resumed.fingerprint.diagram) {
      std::string files;
      for (const auto& name : resumed.fingerprint.diagram_files)
        files += (files.empty() ? "" : ", ") + name;
      refuse(1,
             "these rows are not of this sweep: the diagram changed since they were "
             "written (one of " +
                 files + ")" + what_to_do(previous_name));
    }
    if (theirs->runs != resumed.fingerprint.runs)
      refuse(1, "these rows are not of this sweep: it had " + std::to_string(theirs->runs) +
                    " runs, this one has " + std::to_string(resumed.fingerprint.runs) +
                    what_to_do(previous_name));
    offset = first.size();
  } else if (std::filesystem::is_regular_file(out)) {
    std::ifstream in(out, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    previous = text.str();
    previous_name = out;
    // A complete table keeps no fingerprint (it is plain CSV): what it was made from must not
    // have changed since it was written.
    std::vector<std::string> sources = {resumed.sweep.file};
    sources.insert(sources.end(), resumed.fingerprint.diagram_files.begin(),
                   resumed.fingerprint.diagram_files.end());
    const std::string changed = newer_than(out, sources);
    if (!changed.empty())
      refuse(1, "these rows may not be of this sweep: " + changed +
                    " changed after they were written" + what_to_do(out));
  }
  const std::string body = previous.substr(offset);
  const int line_offset = offset > 0 ? 1 : 0;
  // Nothing, or killed while writing the header: nothing kept.
  if (body.size() < header.size() && header.compare(0, body.size(), body) == 0) return finished;
  if (body.compare(0, header.size(), header) != 0)
    refuse(1 + line_offset,
           "these rows are not of this sweep (their header differs from this "
           "sweep's)" +
               what_to_do(previous_name));
  std::size_t whole = 0;
  const std::size_t fields = csv_records(header, whole).back().fields.size();
  const std::size_t status_field = resumed.status_field;
  std::map<int, std::size_t> position;  // run index -> position in `mine`
  for (std::size_t i = 0; i < mine.size(); ++i) position[mine[i]->index] = i;
  const std::vector<std::string> names = csv_records(header, whole).back().fields;
  const std::vector<CsvRecord> records = csv_records(body, whole);
  for (const auto& record : records) {
    if (record.begin < header.size()) continue;
    const int line = record.line + line_offset;
    if (record.fields.size() != fields)
      refuse(line, "a row with " + std::to_string(record.fields.size()) +
                       " fields, the header has " + std::to_string(fields));
    long index = -1;
    std::from_chars(record.fields[0].data(), record.fields[0].data() + record.fields[0].size(),
                    index);
    const auto it = position.find(static_cast<int>(index));
    if (it == position.end() || mine[it->second]->name != record.fields[1])
      refuse(line, "run " + record.fields[0] + " '" + record.fields[1] +
                       "' is not a run of this sweep or shard" + what_to_do(previous_name));
    // The run's labels, seed and overrides as this sweep gives them: a changed grid value or
    // seed is another run, whatever the file says of where it came from.
    const SweepRun& run = *mine[it->second];
    std::size_t ignored = 0;
    const std::vector<std::string> expected =
        csv_records(row_text(resumed.sweep, resumed.columns, run, SweepResult{}), ignored)
            .back()
            .fields;
    for (std::size_t f = 2; f < expected.size() && f < fields; ++f) {
      const bool compared =
          f < status_field ||
          (f >= status_field + 3 && f < status_field + 3 + resumed.columns.overrides.size());
      if (compared && expected[f] != record.fields[f])
        refuse(line, "run " + record.fields[0] + " '" + record.fields[1] + "' has " + names[f] +
                         " '" + record.fields[f] + "' there, '" + expected[f] +
                         "' in this sweep: these rows are of another sweep" +
                         what_to_do(previous_name));
    }
    const std::string& status = record.fields[status_field];
    if ((status != "ok" && status != "failed") || finished.rows[it->second]) continue;
    finished.rows[it->second] = body.substr(record.begin, record.end - record.begin);
    finished.failed[it->second] = status == "failed";
    ++finished.kept;
  }
  if (from_partial) finished.partial_end = offset + whole;
  return finished;
}

}  // namespace tandem::sweep_detail
