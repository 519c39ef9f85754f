#include "experiment/results_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

using test_support::read_text;

std::filesystem::path fresh_dir(const std::string& name) {
  return test_support::fresh_dir("results_test", name);
}

TEST(ResultsTable, CsvLinesRoundTripQuotesCommasAndLineBreaks) {
  const std::vector<std::string> fields = {"1", "a,b", "say \"hi\"", "", "[1, 2, 3]"};
  const std::string line = csv_line(fields);
  EXPECT_EQ(line, "1,\"a,b\",\"say \"\"hi\"\"\",,\"[1, 2, 3]\"\n");
  EXPECT_EQ(parse_csv_line(line.substr(0, line.size() - 1)), fields);
  // A line break inside a field becomes a space: a row is always one line.
  EXPECT_EQ(csv_line({"two\nlines"}), "two lines\n");
  EXPECT_THROW(parse_csv_line("\"open"), std::runtime_error);
}

TEST(ResultsTable, NumbersAreShortestRoundTrip) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1.0), "1");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(format_number(third)), third);
}

TEST(ResultsTable, RowsTakeParametersFromSettingsAndMetricsFromTheSummary) {
  const std::vector<std::string> header = result_columns({"estimator.natural_frequency_radps"});
  EXPECT_EQ(header[4], "estimator.natural_frequency_radps");
  EXPECT_NE(std::find(header.begin(), header.end(), "hold_mean_f_hat_x_N"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "seed"), header.end());
  EXPECT_EQ(std::find(header.begin(), header.end(), "wall_time_s"), header.end());
  // A swept seed is a parameter column, not also a metric column.
  const auto with_seed = result_columns({"seed"});
  EXPECT_EQ(std::count(with_seed.begin(), with_seed.end(), "seed"), 1);

  nlohmann::json summary = {{"status", "ok"},
                            {"mean_position_error_m", 0.25},
                            {"max_position_error_m", nullptr},
                            {"hold_mean_f_hat_N", {0.5, -1.0, 2.0}},
                            {"seed", 3},
                            {"compensation", false}};
  const auto row = result_row(header, 7, "abc", "ok", "", {{header[4], "15"}}, summary);
  ResultsTable table{header, {row}};
  EXPECT_EQ(row[0], "7");
  EXPECT_EQ(row[1], "abc");
  EXPECT_EQ(row[table.column("estimator.natural_frequency_radps")], "15");
  EXPECT_EQ(row[table.column("mean_position_error_m")], "0.25");
  EXPECT_EQ(row[table.column("max_position_error_m")], "");
  EXPECT_EQ(row[table.column("hold_mean_f_hat_y_N")], "-1");
  EXPECT_EQ(row[table.column("hold_mean_f_true_x_N")], "");
  EXPECT_EQ(row[table.column("seed")], "3");
  EXPECT_EQ(row[table.column("compensation")], "false");
  const auto failed = result_row(header, 8, "def", "timeout", "killed", {}, nullptr);
  EXPECT_EQ(failed[table.column("mean_position_error_m")], "");
  EXPECT_EQ(failed[3], "killed");
}

TEST(ResultsTable, AppendsWholeLinesAndDropsAPartialTail) {
  const auto dir = fresh_dir("append");
  const auto file = dir / "results.csv";
  {
    ResultsAppender appender(file, {"index", "id"});
    appender.append({"2", "b"});
  }
  {
    ResultsAppender appender(file, {"index", "id"});  // existing file: no second header
    appender.append({"0", "a"});
  }
  EXPECT_EQ(read_text(file), "index,id\n2,b\n0,a\n");
  std::ofstream(file, std::ios::app) << "1,hal";  // what a writer killed mid-line would leave
  EXPECT_EQ(read_results(file).rows.size(), 2u);
  EXPECT_EQ(read_text(file), "index,id\n2,b\n0,a\n1,hal");  // not repaired without asking
  const ResultsTable table = read_results(file, /*repair=*/true);
  EXPECT_EQ(read_text(file), "index,id\n2,b\n0,a\n");
  EXPECT_EQ(table.header, (std::vector<std::string>{"index", "id"}));
  std::filesystem::remove_all(dir);
}

TEST(ResultsTable, SortedRewriteOrdersByNumericIndex) {
  const auto dir = fresh_dir("sort");
  const auto file = dir / "results.csv";
  write_results_sorted(file, {{"index", "id"}, {{"10", "c"}, {"9", "b"}, {"0", "a"}}});
  EXPECT_EQ(read_text(file), "index,id\n0,a\n9,b\n10,c\n");
  std::ofstream(file, std::ios::app) << "3\n";
  EXPECT_THROW(read_results(file), std::runtime_error);  // field count differs from the header
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerowrench::experiment
