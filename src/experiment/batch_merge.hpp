#pragma once
// `aerowrench merge DIR... --out DIR`: combines the results.csv of the shards of one sweep into
// the results.csv an unsharded batch of that sweep gives (rows sorted by run index), and a
// batch.json for the whole sweep (shard 1/1). docs/batch.md.

#include <filesystem>
#include <vector>

namespace aerowrench::experiment {

// What one input holds, to tell which shard to run again.
struct MergeInput {
  std::filesystem::path dir;
  std::size_t shard_index = 1, shard_count = 1;  // its batch.json's shard
  std::size_t shard_runs = 0;                    // runs of that shard
  std::size_t rows = 0;                          // rows in its results.csv
  // Rows whose process failed (timeout, crashed_process, error): what --retry failed runs again.
  std::size_t process_failed = 0;
};

struct MergeResult {
  std::size_t rows = 0;        // distinct runs in the merged table
  std::size_t total_runs = 0;  // runs of the sweep
  std::size_t duplicates = 0;  // identical rows found in more than one input
  std::vector<MergeInput> inputs;
};

// Throws ScenarioError when an input is not a batch directory, the inputs are of different
// sweeps (sweep_sha256, columns), two inputs disagree about a run, or `out_dir` is an input.
MergeResult merge_batches(const std::vector<std::filesystem::path>& inputs,
                          const std::filesystem::path& out_dir);

}  // namespace aerowrench::experiment
