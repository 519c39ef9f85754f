#pragma once
// A variant of the paper's case studies: one set of overrides applied to each case, read from a
// YAML file of the form
//   name: realistic
//   set:
//     sensors.motion_capture.latency_s: 0.02
// Each entry becomes the `--set key=value` override it stands for (the value's YAML text), so
// the runs' scenario_sha256 covers it. experiments/paper/realistic.yaml is the shipped one.

#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::experiment {

struct PaperVariant {
  std::string name;
  std::vector<std::string> overrides;  // "key.path=value", in the file's order
};

// Throws ScenarioError naming the file, line and key for a file that is unreadable, too large,
// not a mapping with `name` and `set`, or whose `set` is empty or has a non-scalar value.
PaperVariant load_paper_variant(const std::filesystem::path& file);

}  // namespace aerowrench::experiment
