// Fuzzes the sweep parser: any text either gives a Sweep whose run list is consistent (unique
// ids, one setting per parameter in every run) or a ScenarioError naming where it went wrong;
// any other outcome (a crash, a sanitizer report, another exception) is a finding. The file is
// placed in experiments/sweeps/ so that the seeds' `base: ../paper/...` resolves.

#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "experiment/sweep.hpp"
#include "experiment/yaml_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aerowrench::experiment::Sweep sweep = aerowrench::experiment::parse_sweep(
        text, std::string(AEROWRENCH_SOURCE_DIR) + "/experiments/sweeps/fuzz.yaml");
    std::set<std::string> ids;
    for (const auto& run : sweep.runs) {
      if (!ids.insert(run.id).second) std::abort();
      if (run.settings.size() != sweep.parameters.size()) std::abort();
    }
  } catch (const aerowrench::experiment::ScenarioError&) {
  }
  return 0;
}
