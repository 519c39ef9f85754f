#pragma once
// Each subcommand lives in its own file and registers itself on the application here.

#include <CLI/CLI.hpp>

namespace aerowrench::cli {

// Exit codes: 0 success, 1 a run that failed (diverged, crashed), 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

// The override `paper` and `manipulation` fly their scenarios with: the physical wrench split
// (runtime/physical_wrench.hpp; off in the scenario files, it costs ~1.5 µs per physics step).
inline constexpr const char* kPhysicalWrench = "metrics.physical_wrench=true";

// `aerowrench inspect FILE.urdf [--json]` (inspect_command.cpp).
void add_inspect_command(CLI::App& app);

// `aerowrench run [SCENARIO.yaml] [--out DIR] [--set k=v]... [--no-compensation]`.
void add_run_command(CLI::App& app);

// `aerowrench demo [--duration S] [--force-x N] [--force-y N] [--force-z N] [--delay K]`.
void add_demo_command(CLI::App& app);

// `aerowrench paper [--out DIR] [--no-plots]`: case studies A, B, C, table and plots.
void add_paper_command(CLI::App& app);

// `aerowrench batch SWEEP.yaml --out DIR [--jobs N] [--shard I/N] [--resume] [--timeout S]`
// (and the hidden `batch-run` it execs per run).
void add_batch_command(CLI::App& app);

// `aerowrench merge DIR... --out DIR`: combine the results of batch shards.
void add_merge_command(CLI::App& app);

// `aerowrench report DIR [--no-plots]`: report.md and plots of a batch.
void add_report_command(CLI::App& app);

// `aerowrench manipulation [--out DIR] [--no-plots]`: issue 5's experiments with and without
// compensation, table and plots.
void add_manipulation_command(CLI::App& app);

// `aerowrench replay RUN_DIR [--out DIR] [--ghost RUN_DIR2 | --beside RUN_DIR2]`: a folder that
// plays the run in a browser (replay_command.cpp, docs/replay.md).
void add_replay_command(CLI::App& app);

// `aerowrench log2csv RUN_DIR|LOG.bin [--out FILE]`: a binary log as log.csv (log2csv_command.cpp).
void add_log2csv_command(CLI::App& app);

}  // namespace aerowrench::cli
