#include "experiment/batch_merge.hpp"

#include <map>

#include "experiment/batch.hpp"
#include "experiment/results_table.hpp"
#include "experiment/runner.hpp"
#include "experiment/yaml_reader.hpp"

namespace aerowrench::experiment {

MergeResult merge_batches(const std::vector<std::filesystem::path>& inputs,
                          const std::filesystem::path& out_dir) {
  if (inputs.empty()) throw ScenarioError("merge: no input directories");
  for (const auto& input : inputs) {
    if (std::filesystem::exists(out_dir) && std::filesystem::exists(input) &&
        std::filesystem::equivalent(input, out_dir)) {
      throw ScenarioError("merge: --out " + out_dir.string() + " is also an input");
    }
  }
  nlohmann::json first;
  ResultsTable merged;
  std::map<unsigned long long, std::pair<std::vector<std::string>, std::filesystem::path>> rows;
  MergeResult result;
  for (const auto& input : inputs) {
    const nlohmann::json manifest = read_batch_manifest(input);
    if (first.is_null()) {
      first = manifest;
    } else {
      for (const char* key : {"sweep_sha256", "columns"}) {
        if (manifest.value(key, nlohmann::json()) != first.value(key, nlohmann::json())) {
          throw ScenarioError("merge: " + input.string() + " has another '" + key + "' than " +
                              inputs.front().string() + ": not shards of the same sweep");
        }
      }
    }
    ResultsTable table;
    try {
      table = read_results(input / "results.csv");
    } catch (const std::runtime_error& e) {
      throw ScenarioError(std::string("merge: ") + e.what());
    }
    if (table.header != first["columns"].get<std::vector<std::string>>())
      throw ScenarioError("merge: " + (input / "results.csv").string() +
                          ": its header is not the columns of batch.json");
    merged.header = table.header;
    MergeInput summary;
    summary.dir = input;
    summary.shard_index = manifest["shard"].value("index", std::size_t{1});
    summary.shard_count = manifest["shard"].value("count", std::size_t{1});
    summary.shard_runs = manifest.value("shard_runs", std::size_t{0});
    summary.rows = table.rows.size();
    const std::size_t status = table.column("status");
    for (const auto& row : table.rows) {
      if (process_failure(row[status])) ++summary.process_failed;
    }
    result.inputs.push_back(summary);
    for (auto& row : table.rows) {
      const unsigned long long index = std::stoull(row.at(0));
      const auto found = rows.find(index);
      if (found == rows.end()) {
        rows.emplace(index, std::make_pair(std::move(row), input));
      } else if (found->second.first == row) {
        ++result.duplicates;
      } else {
        throw ScenarioError("merge: run " + row.at(1) + " (index " + row.at(0) +
                            ") has different rows in " + found->second.second.string() + " and " +
                            input.string());
      }
    }
  }
  for (auto& [index, entry] : rows) merged.rows.push_back(std::move(entry.first));
  result.rows = merged.rows.size();
  result.total_runs = first.value("total_runs", std::size_t{0});
  std::filesystem::create_directories(out_dir);
  nlohmann::json manifest = first;
  manifest["shard"] = {{"index", 1}, {"count", 1}};
  manifest["shard_runs"] = result.total_runs;
  manifest["merged_from"] = nlohmann::json::array();
  for (const auto& input : inputs) manifest["merged_from"].push_back(input.string());
  write_file_atomically(out_dir / "batch.json", manifest.dump(2) + "\n");
  write_results_sorted(out_dir / "results.csv", std::move(merged));
  return result;
}

}  // namespace aerowrench::experiment
