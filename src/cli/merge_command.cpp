// `aerowrench merge DIR... --out DIR`: the results.csv of the shards of one sweep combined into
// the results.csv an unsharded batch gives (experiment/batch_merge.hpp). Exit code 0 when every
// run of the sweep has its row, 1 when some are missing (the merged file is written anyway),
// 2 for bad input (not shards of one sweep, conflicting rows). Each input that lacks rows of its
// shard or has rows of failed processes gets a line on stderr: the shards to run again.

#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/batch_merge.hpp"

namespace aerowrench::cli {

void add_merge_command(CLI::App& app) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out_dir = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand("merge", "Combine the results.csv of batch shards");
  merge->add_option("dirs", *inputs, "Batch (shard) directories")->required();
  merge->add_option("--out", *out_dir, "Output directory")->required();
  merge->callback([inputs, out_dir] {
    const int code = guarded([&] {
      const std::vector<std::filesystem::path> dirs(inputs->begin(), inputs->end());
      const experiment::MergeResult result = experiment::merge_batches(dirs, *out_dir);
      std::cout << "merged " << dirs.size() << " directories: " << result.rows << " of "
                << result.total_runs << " runs";
      if (result.duplicates) std::cout << " (" << result.duplicates << " identical duplicates)";
      std::cout << "; " << (std::filesystem::path(*out_dir) / "results.csv").string() << "\n";
      for (const experiment::MergeInput& input : result.inputs) {
        if (input.rows >= input.shard_runs && input.process_failed == 0) continue;
        std::cerr << "merge: " << input.dir.string() << " (shard " << input.shard_index << "/"
                  << input.shard_count << "): " << input.rows << " of " << input.shard_runs
                  << " runs have a row, " << input.process_failed
                  << " of them a failed process (timeout, crashed_process, error)\n";
      }
      if (result.rows < result.total_runs) {
        std::cerr << "merge: " << result.total_runs - result.rows
                  << " runs have no row yet (a shard is missing or unfinished)\n";
        return kExitRunFailed;
      }
      return kExitOk;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
