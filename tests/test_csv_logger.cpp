// The CSV log written by a writer thread: the same bytes as formatting each row in the step
// loop (shortest round-trip numbers), every row kept when the loop outruns the writer, and a
// write error that fails the run instead of losing rows silently.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "harness.hpp"
#include "tandem/embed/csv_logger.hpp"
#include "tandem/embed/log_writer.hpp"
#include "tandem/error.hpp"

namespace tandem {
namespace {

/// Two logged signals: a scalar at offset 0 and a 2-vector at offset 1.
std::vector<LoggedSignal> two_signals() { return {{"a.y", 0, 1}, {"b.y", 1, 2}}; }

/// What the log must hold for rows (t, values) as the step loop used to format them.
std::string expected_csv(const std::vector<std::vector<double>>& rows) {
  std::string text = "t,a.y,b.y[0],b.y[1]\n";
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      char number[40];
      const auto end = std::to_chars(number, number + sizeof number, row[i]).ptr;
      if (i > 0) text += ',';
      text.append(number, end);
    }
    text += '\n';
  }
  return text;
}

TEST(CsvLogger, WriterThreadGivesTheBytesOfShortestRoundTripFormatting) {
  const std::vector<double> hard = {0.1,
                                    -0.0,
                                    1.0 / 3.0,
                                    1e-300,
                                    std::numeric_limits<double>::denorm_min(),
                                    std::numeric_limits<double>::max(),
                                    123456789012345678.0,
                                    -2.5e-7,
                                    5e-324,
                                    1.0};
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < 3000; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    rows.push_back({t, hard[i % hard.size()], std::sin(0.37 * i), hard[(i * 7) % hard.size()]});
  }
  const std::string path = (testing::scratch_folder() / "writer_bytes.csv").string();
  {
    CsvLogger log(path, two_signals());
    for (const auto& row : rows) log.write(row[0], row.data() + 1);
    ASSERT_TRUE(log.close());
  }
  EXPECT_EQ(testing::read_file(path), expected_csv(rows));
}

TEST(CsvLogger, UnitsTheBlocksDeclareAreAFirstCommentLineOnlyWhereKnown) {
  // One unit for a port, one per element, an element's own, and a port without one.
  const std::vector<LoggedSignal> signals = {
      {"motor.speed", 0, 1, "rad/s"}, {"table.pose", 1, 3, "rad, m, m"}, {"g.y", 4, 1, ""}};
  EXPECT_EQ(log_units(signals),
            "t=s; motor.speed=rad/s; table.pose[0]=rad; table.pose[1]=m; table.pose[2]=m");
  const std::string path = (testing::scratch_folder() / "units.csv").string();
  {
    CsvLogger log(path, signals);
    const double values[5] = {1, 2, 3, 4, 5};
    log.write(0.0, values);
    ASSERT_TRUE(log.close());
  }
  EXPECT_EQ(testing::read_file(path),
            "# units: t=s; motor.speed=rad/s; table.pose[0]=rad; table.pose[1]=m; "
            "table.pose[2]=m\nt,motor.speed,table.pose[0],table.pose[1],table.pose[2],g.y\n"
            "0,1,2,3,4,5\n");
  // A log of signals without units is as it always was (the header first).
  EXPECT_EQ(log_units(two_signals()), "");
  // The blocks' declarations say the units: `tandem blocks --json` lists them.
  const auto blocks = testing::run_tandem("blocks --json");
  ASSERT_EQ(blocks.code, 0) << blocks.err;
  EXPECT_NE(blocks.out.find(R"("name": "velocity",)"), std::string::npos);
  EXPECT_NE(blocks.out.find(R"("unit": "rad/s, m/s, m/s")"), std::string::npos);
}

TEST(CsvLogger, KeepsEveryRowWhenTheLoopOutrunsTheWriter) {
  // 3 columns of 8 bytes: the queue holds kQueueBytes / 32 rows; write far more, as fast as
  // the loop can, so that it has to wait for the writer.
  const std::size_t count = 3 * CsvLogger::kQueueBytes / 32;
  const std::string path = (testing::scratch_folder() / "writer_backpressure.csv").string();
  {
    CsvLogger log(path, {{"a.y", 0, 1}, {"b.y", 1, 1}});
    double values[2];
    for (std::size_t i = 0; i < count; ++i) {
      values[0] = static_cast<double>(i);
      values[1] = -static_cast<double>(i);
      log.write(static_cast<double>(i), values);
    }
    ASSERT_TRUE(log.close());
  }
  const std::string text = testing::read_file(path);
  std::size_t lines = 0, position = 0;
  while ((position = text.find('\n', position)) != std::string::npos) ++lines, ++position;
  EXPECT_EQ(lines, count + 1);  // the header and every row
  const std::string last = std::to_string(count - 1);
  EXPECT_NE(text.find("\n" + last + "," + last + ",-" + last + "\n"), std::string::npos);
}

TEST(CsvLogger, AWriteErrorFailsTheRunNamingTheFile) {
  // /dev/full refuses every write (ENOSPC): the run must learn of it, by an exception from
  // write() once the writer has failed, or at the latest from close().
  bool failed = false;
  CsvLogger log("/dev/full", two_signals());
  const double values[3] = {1.0, 2.0, 3.0};
  try {
    for (int i = 0; i < 200000; ++i) log.write(i * 1e-3, values);
  } catch (const RuntimeFailure& failure) {
    failed = true;
    EXPECT_NE(std::string(failure.what()).find("/dev/full"), std::string::npos) << failure.what();
  }
  EXPECT_FALSE(log.close());
  EXPECT_TRUE(failed) << "200000 rows into /dev/full and no error while writing";
}

}  // namespace
}  // namespace tandem
