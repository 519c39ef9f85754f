// End-to-end tests of `aerowrench batch`, `merge` and `report` through the CLI binary: identical
// results for --jobs 1, --jobs 2, --exec-per-run and merged shards, kill -9 then --resume,
// killed workers then --resume --retry failed, SIGTERM (a scheduler's time limit), crash and
// hang isolation through the test-only fault hook (AEROWRENCH_TEST_FAULTS, docs/batch.md).

#include "experiment/batch.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "experiment/results_table.hpp"
#include "experiment/sweep.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

using test_support::read_text;

std::filesystem::path fresh_dir(const std::string& name) {
  return test_support::fresh_dir("batch_test", name);
}

const std::filesystem::path kBase =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "paper" / "case_b_pendulum.yaml";

// Short runs of case B: 2 s (the approach), metrics over it, no log.csv.
std::filesystem::path write_sweep(const std::filesystem::path& dir, const std::string& axes,
                                  double duration_s = 2.0) {
  const auto file = dir / "sweep.yaml";
  std::ofstream(file) << "name: test_sweep\n"
                      << "base: " << kBase.string() << "\n"
                      << "set: {duration_s: " << duration_s
                      << ", metrics.from_segment: reach, metrics.to_segment: reach}\n"
                      << "write_logs: false\n"
                      << axes;
  return file;
}

pid_t start_cli(const std::vector<std::string>& args, const std::filesystem::path& output) {
  std::vector<std::string> argv = {AEROWRENCH_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_args;
  for (auto& a : argv) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(c_args[0], c_args.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the CLI; the exit code, with its output in `output` (for failure messages).
int run_cli(const std::vector<std::string>& args, std::string* output = nullptr) {
  const auto log = std::filesystem::temp_directory_path() /
                   ("aerowrench_batch_test_cli_" + std::to_string(::getpid()) + ".txt");
  const int code = wait_exit_code(start_cli(args, log));
  if (output) *output = read_text(log);
  std::filesystem::remove(log);
  return code;
}

std::size_t data_rows(const std::filesystem::path& results) {
  const std::string text = read_text(results);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

const char* kAxes =
    "axes:\n"
    "  - {key: estimator.natural_frequency_radps, values: [3, 7]}\n"
    "compensation: [true, false]\n"
    "repetitions: {seeds: [1, 2]}\n";

TEST(Batch, JobsOneJobsTwoAndMergedShardsGiveTheSameResults) {
  const auto dir = fresh_dir("identical");
  const auto sweep_file = write_sweep(dir, kAxes);
  std::string out;
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "j1", "--jobs", "1"}, &out), 0) << out;
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "j2", "--jobs", "2"}, &out), 0) << out;
  ASSERT_EQ(
      run_cli({"batch", sweep_file, "--out", dir / "exec", "--jobs", "2", "--exec-per-run"}, &out),
      0)
      << out;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const std::string name = std::string("shard_") + shard[0];
    ASSERT_EQ(
        run_cli({"batch", sweep_file, "--out", dir / name, "--jobs", "2", "--shard", shard}, &out),
        0)
        << out;
  }
  ASSERT_EQ(
      run_cli({"merge", dir / "shard_1", dir / "shard_2", dir / "shard_3", "--out", dir / "merged"},
              &out),
      0)
      << out;
  const std::string j1 = read_text(dir / "j1" / "results.csv");
  EXPECT_EQ(j1, read_text(dir / "j2" / "results.csv"));
  EXPECT_EQ(j1, read_text(dir / "exec" / "results.csv"));  // a fresh program per run
  EXPECT_EQ(j1, read_text(dir / "merged" / "results.csv"));
  // A shard holds its runs only; a merge of two of three shards is incomplete (exit code 1).
  EXPECT_EQ(data_rows(dir / "shard_2" / "results.csv"), 3u);  // indices 1, 4, 7 of 8
  EXPECT_EQ(run_cli({"merge", dir / "shard_1", dir / "shard_2", "--out", dir / "partial"}), 1);

  // Every run of the sweep has one row, in run order, whose numbers are its summary.json's.
  const Sweep sweep = load_sweep(sweep_file);
  const ResultsTable table = read_results(dir / "j1" / "results.csv");
  ASSERT_EQ(table.rows.size(), sweep.runs.size());
  ASSERT_EQ(table.rows.size(), 8u);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    EXPECT_EQ(row[0], std::to_string(i));
    EXPECT_EQ(row[1], sweep.runs[i].id);
    EXPECT_EQ(row[table.column("status")], "ok") << row[table.column("reason")];
    EXPECT_EQ(row[table.column("controller.compensation")], sweep.settings(sweep.runs[i])[1].text);
    const nlohmann::json summary =
        nlohmann::json::parse(read_text(run_directory(dir / "j1", row[1]) / "summary.json"));
    ASSERT_TRUE(summary["mean_position_error_m"].is_number());
    EXPECT_EQ(std::stod(row[table.column("mean_position_error_m")]),
              summary["mean_position_error_m"].get<double>());
    EXPECT_EQ(row[table.column("seed")], std::to_string(summary["seed"].get<int>()));
    EXPECT_FALSE(std::filesystem::exists(run_directory(dir / "j1", row[1]) / "log.csv"));
  }
  // Compensation on and off differ (the runs really used their settings).
  EXPECT_NE(table.rows[0][table.column("estimator_force_rms_error_N")],
            table.rows[2][table.column("estimator_force_rms_error_N")]);

  // The report: Markdown with a table per parameter and metric (plots are not tested here).
  ASSERT_EQ(run_cli({"report", dir / "j1", "--no-plots"}, &out), 0) << out;
  const std::string report = read_text(dir / "j1" / "report.md");
  EXPECT_NE(report.find("### estimator.natural_frequency_radps"), std::string::npos);
  EXPECT_NE(report.find("| 3 | true | 2 | 0 |"), std::string::npos) << report;
  // --plot-format svg: the plots are SVG files and the report links them.
  ASSERT_EQ(run_cli({"report", dir / "j1", "--plot-format", "svg"}, &out), 0) << out;
  const std::string with_plots = read_text(dir / "j1" / "report.md");
  EXPECT_NE(with_plots.find(".svg"), std::string::npos) << with_plots;
  EXPECT_EQ(with_plots.find(".png"), std::string::npos) << with_plots;
  const std::string svg = read_text(dir / "j1" / "plots" /
                                    "mean_position_error_m__estimator.natural_frequency_radps.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// A worker runs at most 100 runs (run_pool.hpp kRunsPerWorker): the 101st and later go to a fresh
// fork, and every run still gets its row.
TEST(Batch, MoreRunsThanAWorkerTakesAllGetTheirRows) {
  const auto dir = fresh_dir("many");
  const auto sweep_file = write_sweep(dir, "repetitions: {count: 205, first_seed: 1}\n", 0.01);
  std::string out;
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "out", "--jobs", "2"}, &out), 0) << out;
  const ResultsTable table = read_results(dir / "out" / "results.csv");
  ASSERT_EQ(table.rows.size(), 205u);
  for (const auto& row : table.rows) EXPECT_EQ(row[table.column("status")], "ok") << row[1];
  std::filesystem::remove_all(dir);
}

// With stderr not a terminal (a file here, a Slurm log or a pipe elsewhere), progress comes as
// whole lines at the interval, without the terminal's carriage returns or escape codes, their
// done counts never going back, and a last line with the time taken.
TEST(Batch, ProgressComesAsLinesWhenStderrIsNotATerminal) {
  const auto dir = fresh_dir("progress");
  const auto sweep_file = write_sweep(dir, "repetitions: {count: 60, first_seed: 1}\n", 0.5);
  std::string out;
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "out", "--jobs", "1", "--progress-every",
                     "0.02"},
                    &out),
            0)
      << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << out;
  const std::regex line("test_sweep: ([0-9]+)/60 done, 0 failed, [01] running, (ETA|took) .*");
  std::istringstream lines(out);
  int progress_lines = 0, last_done = -1;
  std::string last_line;
  for (std::string text; std::getline(lines, text);) {
    std::smatch m;
    if (!std::regex_match(text, m, line)) continue;
    const int done = std::stoi(m[1]);
    EXPECT_GE(done, last_done) << out;
    last_done = done;
    last_line = text;
    ++progress_lines;
  }
  // 60 runs of 0.5 s simulated one at a time take well over 0.06 s on any machine (0.45 s here).
  EXPECT_GE(progress_lines, 3) << out;
  EXPECT_NE(last_line.find("60/60 done, 0 failed, 0 running, took "), std::string::npos) << out;
  EXPECT_EQ(run_cli({"batch", sweep_file, "--out", dir / "bad", "--progress-every", "0"}, &out), 2);
  EXPECT_NE(out.find("--progress-every 0.000000: expected seconds in (0, 86400]"),
            std::string::npos)
      << out;
  std::filesystem::remove_all(dir);
}

TEST(Batch, KillNineThenResumeRunsEachRunExactlyOnce) {
  const auto dir = fresh_dir("resume");
  const auto sweep_file = write_sweep(dir,
                                      "axes:\n"
                                      "  - {key: estimator.natural_frequency_radps, "
                                      "values: [3, 5, 7, 9, 11, 13]}\n"
                                      "compensation: [true, false]\n",
                                      3.0);
  const auto out_dir = dir / "batch";
  const pid_t batch =
      start_cli({"batch", sweep_file, "--out", out_dir, "--jobs", "2"}, dir / "first.txt");
  // Kill it once a few rows are in.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (data_rows(out_dir / "results.csv") < 4 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(batch, SIGKILL), 0);
  EXPECT_EQ(wait_exit_code(batch), 128 + SIGKILL);
  const ResultsTable before = read_results(out_dir / "results.csv");
  ASSERT_GE(before.rows.size(), 4u);
  ASSERT_LT(before.rows.size(), 12u) << "the batch finished before it was killed";
  std::map<std::string, std::filesystem::file_time_type> mtimes;
  for (const auto& row : before.rows)
    mtimes[row[1]] =
        std::filesystem::last_write_time(run_directory(out_dir, row[1]) / "summary.json");
  // What a writer killed inside a line would leave (one write() per line makes it unlikely).
  std::ofstream(out_dir / "results.csv", std::ios::app) << "11,half a ro";

  std::string out;
  EXPECT_EQ(run_cli({"batch", sweep_file, "--out", out_dir}, &out), 2)
      << "a second batch into the same directory must say --resume";
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", out_dir, "--jobs", "2", "--resume"}, &out), 0)
      << out;
  const ResultsTable after = read_results(out_dir / "results.csv");
  ASSERT_EQ(after.rows.size(), 12u);
  std::map<std::string, int> seen;
  for (const auto& row : after.rows) ++seen[row[1]];
  const Sweep sweep = load_sweep(sweep_file);
  for (const auto& run : sweep.runs) EXPECT_EQ(seen[run.id], 1) << run.id;
  for (const auto& [id, mtime] : mtimes) {
    EXPECT_EQ(std::filesystem::last_write_time(run_directory(out_dir, id) / "summary.json"), mtime)
        << "run " << id << " was recorded before the kill and ran again";
  }
  // The same file as an uninterrupted batch.
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "straight", "--jobs", "2"}, &out), 0);
  EXPECT_EQ(read_text(out_dir / "results.csv"), read_text(dir / "straight" / "results.csv"));
  std::filesystem::remove_all(dir);
}

// The pids of `parent`'s children (Linux /proc/<pid>/task/<pid>/children).
std::vector<pid_t> children_of(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) +
                   "/children");
  std::vector<pid_t> pids;
  for (pid_t pid; in >> pid;) pids.push_back(pid);
  return pids;
}

// Workers killed with SIGKILL mid-run leave crashed_process rows; `--resume --retry failed` runs
// those runs again, and only those, and the results are an uninterrupted batch's.
TEST(Batch, RetryFailedRunsAgainOnlyTheRunsWhoseProcessDied) {
  const auto dir = fresh_dir("retry");
  const auto sweep_file = write_sweep(dir,
                                      "axes:\n"
                                      "  - {key: estimator.natural_frequency_radps, "
                                      "values: [3, 5, 7, 9]}\n"
                                      "compensation: [true, false]\n",
                                      40.0);
  const auto out_dir = dir / "batch";
  const pid_t batch =
      start_cli({"batch", sweep_file, "--out", out_dir, "--jobs", "2"}, dir / "first.txt");
  const auto crashed_rows = [&] {
    const std::string text = read_text(out_dir / "results.csv");
    std::size_t n = 0;
    for (auto at = text.find("crashed_process"); at != std::string::npos;
         at = text.find("crashed_process", at + 1))
      ++n;
    return n;
  };
  int batch_status = 0;
  bool batch_ended = false;
  const auto ended = [&] {
    if (!batch_ended) batch_ended = ::waitpid(batch, &batch_status, WNOHANG) == batch;
    return batch_ended;
  };
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (crashed_rows() == 0 && std::chrono::steady_clock::now() < give_up && !ended()) {
    if (data_rows(out_dir / "results.csv") >= 1) {
      for (pid_t worker : children_of(batch)) ::kill(worker, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!batch_ended) ::waitpid(batch, &batch_status, 0);
  EXPECT_TRUE(WIFEXITED(batch_status) && WEXITSTATUS(batch_status) == 0)
      << "the batch goes on when a worker dies: " << read_text(dir / "first.txt");
  const ResultsTable first = read_results(out_dir / "results.csv");
  ASSERT_EQ(first.rows.size(), 8u) << read_text(dir / "first.txt");
  const std::size_t status = first.column("status");
  std::map<std::string, std::filesystem::file_time_type> ok_mtimes;
  std::size_t crashed = 0;
  for (const auto& row : first.rows) {
    if (row[status] == "ok") {
      ok_mtimes[row[1]] =
          std::filesystem::last_write_time(run_directory(out_dir, row[1]) / "summary.json");
    } else {
      EXPECT_EQ(row[status], "crashed_process");
      EXPECT_NE(row[first.column("reason")].find("signal " + std::to_string(SIGKILL)),
                std::string::npos);
      ++crashed;
    }
  }
  ASSERT_GE(crashed, 1u) << "no worker was killed mid-run";

  std::string out;
  EXPECT_EQ(run_cli({"batch", sweep_file, "--out", out_dir, "--retry", "failed"}, &out), 2)
      << "--retry without --resume";
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", out_dir, "--jobs", "2", "--resume", "--retry",
                     "failed"},
                    &out),
            0)
      << out;
  EXPECT_NE(out.find("(" + std::to_string(crashed) + " run now"), std::string::npos) << out;
  EXPECT_NE(out.find(std::to_string(crashed) + " retried"), std::string::npos) << out;
  const ResultsTable after = read_results(out_dir / "results.csv");
  ASSERT_EQ(after.rows.size(), 8u);
  for (const auto& row : after.rows) EXPECT_EQ(row[status], "ok") << row[1];
  for (const auto& [id, mtime] : ok_mtimes) {
    EXPECT_EQ(std::filesystem::last_write_time(run_directory(out_dir, id) / "summary.json"), mtime)
        << "run " << id << " was ok and ran again";
  }
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "straight", "--jobs", "2"}, &out), 0);
  EXPECT_EQ(read_text(out_dir / "results.csv"), read_text(dir / "straight" / "results.csv"));
  std::filesystem::remove_all(dir);
}

// What a scheduler's time limit or cancel does (Slurm: SIGTERM to every process of the job): the
// workers ignore it, the batch kills the runs in progress and writes a timeout row for them and
// for the runs it had not started, and exits 1.
TEST(Batch, SigtermGivesEveryRunARowAndStopsTheRuns) {
  ::setenv("AEROWRENCH_TEST_FAULTS", "1", 1);
  const auto dir = fresh_dir("sigterm");
  const auto sweep_file = write_sweep(dir,
                                      "timeout_s: 0\n"
                                      "axes:\n"
                                      "  - {key: debug.test_fault, values: [none, hang]}\n"
                                      "repetitions: {seeds: [1, 2, 3]}\n");
  const auto out_dir = dir / "batch";
  const pid_t batch =
      start_cli({"batch", sweep_file, "--out", out_dir, "--jobs", "2"}, dir / "first.txt");
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (data_rows(out_dir / "results.csv") < 3 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(data_rows(out_dir / "results.csv"), 3u) << "the three runs without a hang";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // two hangs started
  const std::vector<pid_t> workers = children_of(batch);
  EXPECT_EQ(workers.size(), 2u);
  for (pid_t worker : workers) ::kill(worker, SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(data_rows(out_dir / "results.csv"), 3u) << "a worker died of SIGTERM";
  ASSERT_EQ(::kill(batch, SIGTERM), 0);
  EXPECT_EQ(wait_exit_code(batch), 1) << read_text(dir / "first.txt");
  ::unsetenv("AEROWRENCH_TEST_FAULTS");
  for (pid_t worker : workers) EXPECT_NE(::kill(worker, 0), 0) << "worker " << worker << " lives";
  EXPECT_NE(read_text(dir / "first.txt").find("stopped by SIGTERM"), std::string::npos);

  const ResultsTable table = read_results(out_dir / "results.csv");
  ASSERT_EQ(table.rows.size(), 6u);
  const std::size_t status = table.column("status"), reason = table.column("reason");
  std::vector<std::string> reasons;
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(table.rows[i][status], i < 3 ? "ok" : "timeout") << i;
    if (i >= 3) reasons.push_back(table.rows[i][reason].substr(0, table.rows[i][reason].find(':')));
  }
  EXPECT_EQ(reasons, (std::vector<std::string>{"killed", "killed", "not started"}));
  EXPECT_NE(table.rows[5][reason].find("SIGTERM"), std::string::npos) << table.rows[5][reason];
  std::filesystem::remove_all(dir);
}

TEST(Batch, CrashHangAndDivergenceAreStatusesAndTheBatchGoesOn) {
  ::setenv("AEROWRENCH_TEST_FAULTS", "1", 1);
  const auto dir = fresh_dir("faults");
  const auto sweep_file = write_sweep(dir,
                                      "axes:\n"
                                      "  - zipped:\n"
                                      "      - {key: debug.test_fault, "
                                      "values: [none, crash, hang, none]}\n"
                                      "      - {key: failure.max_position_error_m, "
                                      "values: [5, 5, 5, 1.0e-4]}\n");
  std::string out;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(
      run_cli({"batch", sweep_file, "--out", dir / "b", "--jobs", "2", "--timeout", "1.5"}, &out),
      0)
      << out;
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::unsetenv("AEROWRENCH_TEST_FAULTS");
  EXPECT_GT(took, 1.5);   // the hang was waited for up to its timeout...
  EXPECT_LT(took, 30.0);  // ...and not longer
  const ResultsTable table = read_results(dir / "b" / "results.csv");
  ASSERT_EQ(table.rows.size(), 4u);
  const std::size_t status = table.column("status"), reason = table.column("reason");
  EXPECT_EQ(table.rows[0][status], "ok");
  EXPECT_EQ(table.rows[1][status], "crashed_process");
  EXPECT_NE(table.rows[1][reason].find("signal " + std::to_string(SIGSEGV)), std::string::npos)
      << table.rows[1][reason];
  EXPECT_EQ(table.rows[2][status], "timeout");
  EXPECT_EQ(table.rows[3][status], "diverged") << table.rows[3][reason];
  EXPECT_NE(table.rows[3][table.column("sim_time_s")], "");  // from the run's own summary
  EXPECT_EQ(table.rows[1][table.column("mean_position_error_m")], "");

  // Without the variable the fault key is not accepted: bad input, nothing runs.
  ASSERT_EQ(run_cli({"batch", sweep_file, "--out", dir / "c"}, &out), 2);
  EXPECT_NE(out.find("test-only"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "c" / "results.csv"));
  std::filesystem::remove_all(dir);
}

TEST(Batch, ABadScenarioKeyStopsTheBatchBeforeAnyRun) {
  const auto dir = fresh_dir("bad");
  const auto sweep_file =
      write_sweep(dir, "axes:\n  - {key: estimator.natural_frequncy_radps, values: [3, 7]}\n");
  std::string out;
  EXPECT_EQ(run_cli({"batch", sweep_file, "--out", dir / "b"}, &out), 2);
  EXPECT_NE(out.find("did you mean 'natural_frequency_radps'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "b" / "runs"));
  EXPECT_EQ(run_cli({"batch", sweep_file, "--out", dir / "b", "--shard", "3/2"}, &out), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aerowrench::experiment
