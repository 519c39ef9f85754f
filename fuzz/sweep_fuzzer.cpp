// Fuzzes the sweep parser: any text either gives a Sweep whose run list is consistent or a
// ScenarioError naming where it went wrong; any other outcome (a crash, a sanitizer report,
// another exception) is a finding. Consistent: unique ids; each axis with as many values as its
// group; as many runs as the product of the group sizes, indexed in order; the first and last
// runs' ids are run_id of their settings. The file is placed in experiments/sweeps/ so that the
// seeds' `base: ../paper/...` resolves.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "experiment/sweep.hpp"
#include "experiment/yaml_reader.hpp"

namespace {

using aerowrench::experiment::Sweep;

void check_consistent(const Sweep& sweep) {
  for (const auto& axis : sweep.axes) {
    if (axis.group >= sweep.group_sizes.size() ||
        axis.values.size() != sweep.group_sizes[axis.group])
      std::abort();
  }
  std::size_t product = 1;
  for (const std::size_t size : sweep.group_sizes) product *= size;
  if (sweep.runs.size() != product) std::abort();
  std::vector<std::uint64_t> ids;  // 12 hex digits each, compared as numbers (a string sort
  ids.reserve(sweep.runs.size());  // of 10^6 ids under the fuzzer's memcmp hooks takes seconds)
  for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
    const std::string& id = sweep.runs[i].id;
    if (sweep.runs[i].index != i || id.size() != 12 ||
        id.find_first_not_of("0123456789abcdef") != std::string::npos)
      std::abort();
    ids.push_back(std::stoull(id, nullptr, 16));
  }
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) std::abort();
  for (const auto* run : {&sweep.runs.front(), &sweep.runs.back()}) {
    if (aerowrench::experiment::run_id(sweep.settings(*run)) != run->id) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_consistent(aerowrench::experiment::parse_sweep(
        text, std::string(AEROWRENCH_SOURCE_DIR) + "/experiments/sweeps/fuzz.yaml"));
  } catch (const aerowrench::experiment::ScenarioError&) {
  }
  return 0;
}
