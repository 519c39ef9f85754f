#pragma once
// A sweep: a base scenario and the axes of a batch of runs (docs/batch.md lists every key).
//
// Each axis varies one scenario key over a list of values, a range, or samples drawn from a
// distribution with its own seed (sim::Rng, so the samples are the same on every platform).
// Axes listed under `zipped:` vary together; the run list is the Cartesian product of the axes
// (and zipped groups) in file order, the first slowest, then `compensation`, then
// `repetitions` (over the scenario seed) fastest. Every run is a list of --set overrides; its id
// is the first 12 hex digits of the SHA-256 of those overrides as sorted lines, so the same
// parameters give the same id whatever the order of the axes or the other runs.

#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::experiment {

// One value of one key: `text` is what goes after "key=" in the override (YAML).
struct SweepSetting {
  std::string key;
  std::string text;
};

// One swept key, its values (override text) and the group of axes it varies with.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
  std::size_t group = 0;  // index into Sweep::group_sizes
};

struct SweepRun {
  std::size_t index = 0;  // position in the run list, from 0
  std::string id;         // 12 hex digits, from the settings alone
};

struct Sweep {
  std::filesystem::path file;  // the sweep file ("" when parsed from text without one)
  std::string sha256;          // of the sweep text, then of each extra override in order
  std::string name;
  std::string description;
  std::filesystem::path base;                // the base scenario, resolved against the file
  std::vector<std::string> fixed_overrides;  // `set:` then the command line's, for every run
  double timeout_s = 600.0;                  // [s] per run; 0: none
  std::vector<SweepAxis> axes;               // one per swept key, in run-list order
  std::vector<std::size_t> group_sizes;      // values per group of axes, the first slowest
  std::vector<SweepRun> runs;

  // The swept keys, in run-list order (the axes' keys).
  std::vector<std::string> parameters() const;
  // A run's settings, in the order of the parameters, from its index (the run list is the
  // product of the groups, so a run needs no copy of its values).
  std::vector<SweepSetting> settings(const SweepRun& run) const;
  // "key=value" per setting; the fixed overrides are not included.
  std::vector<std::string> overrides(const SweepRun& run) const;
};

// The key a test-only fault axis uses (values none, crash, hang). Accepted only when the
// environment has AEROWRENCH_TEST_FAULTS=1 (docs/batch.md); the child honours it before the run.
inline constexpr const char* kTestFaultKey = "debug.test_fault";
bool test_faults_enabled();

// Reads a sweep file; `extra_overrides` ("key=value") are added to every run after the file's
// `set:`. Throws ScenarioError naming the file, line and key.
Sweep load_sweep(const std::filesystem::path& file,
                 const std::vector<std::string>& extra_overrides = {});
Sweep parse_sweep(const std::string& yaml_text, const std::filesystem::path& file,
                  const std::vector<std::string>& extra_overrides = {});

// The id of a list of settings (12 hex digits of SHA-256 over the "key=value\n" lines sorted as
// byte strings).
std::string run_id(const std::vector<SweepSetting>& settings);

// The runs of shard `index` of `count` (1-based): those with run index % count == index - 1.
std::vector<SweepRun> shard_runs(const Sweep& sweep, std::size_t index, std::size_t count);

}  // namespace aerowrench::experiment
