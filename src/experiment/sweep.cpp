#include "experiment/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <set>
#include <stdexcept>
#include <utility>

#include "experiment/sha256.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/model/input_file.hpp"
#include "sim/random.hpp"

namespace aerowrench::experiment {
namespace {

// One axis: a key and its values, as override text.
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

// Axes that vary together (one axis, or a zipped group of equally long axes).
struct AxisGroup {
  std::vector<Axis> axes;
  std::size_t size() const { return axes.front().values.size(); }
};

// The override text of a YAML value: scalars as written, lists and mappings in flow style.
std::string node_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// Range values with 12 significant digits: 0.1 * 3 is written 0.3, not 0.30000000000000004.
std::string range_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

// Random samples with all 17 significant digits (the override is the value the run uses).
std::string sample_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::vector<std::string> read_range(YamlReader& axis) {
  YamlReader range = axis.child("range");
  double start = 0.0, stop = 0.0, step = 0.0;
  range.require("start", start);
  range.require("stop", stop);
  range.require("step", step);
  range.finish();
  if (!(step > 0.0)) range.fail("step", "expected a number > 0");
  if (stop < start) range.fail("stop", "expected a number >= start (" + range_text(start) + ")");
  // Inclusive of stop up to a rounding error of the division.
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > 1e6) range.fail("step", "gives more than 10^6 values");
  std::vector<std::string> values;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    values.push_back(range_text(start + static_cast<double>(i) * step));
  }
  return values;
}

std::vector<std::string> read_distribution(YamlReader& axis, const std::string& key) {
  int samples = 0, seed = 1;
  axis.require("samples", samples);
  axis.read("seed", seed);
  if (samples < 1) axis.fail("samples", "expected an integer >= 1");
  if (seed < 0) axis.fail("seed", "expected an integer >= 0");
  YamlReader distribution = axis.child("distribution");
  // Each axis draws from its own stream, so two axes with the same seed differ.
  sim::Rng rng = sim::make_stream(static_cast<std::uint64_t>(seed), key);
  std::vector<std::string> values;
  int kinds = 0;
  if (distribution.has("uniform")) {
    ++kinds;
    std::vector<double> bounds;
    distribution.read("uniform", bounds);
    if (bounds.size() != 2 || !(bounds[0] <= bounds[1]))
      distribution.fail("uniform", "expected [low, high] with low <= high");
    for (int i = 0; i < samples; ++i)
      values.push_back(sample_text(bounds[0] + (bounds[1] - bounds[0]) * rng.uniform()));
  }
  if (distribution.has("normal")) {
    ++kinds;
    std::vector<double> moments;
    distribution.read("normal", moments);
    if (moments.size() != 2 || moments[1] < 0.0)
      distribution.fail("normal", "expected [mean, standard deviation] with deviation >= 0");
    for (int i = 0; i < samples; ++i)
      values.push_back(sample_text(moments[0] + moments[1] * rng.normal()));
  }
  if (distribution.has("choice")) {
    ++kinds;
    const YAML::Node choices = distribution.raw("choice");
    if (!choices.IsSequence() || choices.size() == 0)
      distribution.fail("choice", "expected a non-empty list of values");
    for (int i = 0; i < samples; ++i) {
      const auto pick =
          static_cast<std::size_t>(rng.uniform() * static_cast<double>(choices.size()));
      values.push_back(node_text(choices[std::min(pick, choices.size() - 1)]));
    }
  }
  distribution.finish();
  if (kinds != 1) axis.fail("distribution", "expected exactly one of uniform, normal, choice");
  return values;
}

Axis read_axis(YamlReader& r) {
  Axis axis;
  r.require("key", axis.key);
  if (axis.key.empty() || axis.key.find('=') != std::string::npos)
    r.fail("key", "expected a scenario key path such as estimator.natural_frequency_radps");
  if (axis.key == kTestFaultKey && !test_faults_enabled())
    r.fail("key", "is a test-only hook; set AEROWRENCH_TEST_FAULTS=1 to use it");
  const int kinds = int{r.has("values")} + int{r.has("range")} + int{r.has("distribution")};
  if (kinds != 1) {
    // A misspelt key is the likelier cause: report it first, with its suggestion.
    for (const char* key : {"values", "range", "distribution", "samples", "seed"}) r.raw(key);
    r.finish();
    r.fail("key", "expected exactly one of values, range, distribution");
  }
  if (r.has("values")) {
    const YAML::Node values = r.raw("values");
    if (!values.IsSequence() || values.size() == 0)
      r.fail("values", "expected a non-empty list of values");
    for (const auto& value : values) axis.values.push_back(node_text(value));
  } else if (r.has("range")) {
    axis.values = read_range(r);
  } else {
    axis.values = read_distribution(r, axis.key);
  }
  r.finish();
  return axis;
}

AxisGroup read_group(YamlReader& r) {
  AxisGroup group;
  if (!r.has("zipped")) {
    group.axes.push_back(read_axis(r));
    return group;
  }
  for (auto& member : r.children("zipped")) group.axes.push_back(read_axis(member));
  r.finish();
  if (group.axes.empty()) r.fail("zipped", "expected a non-empty list of axes");
  for (const auto& axis : group.axes) {
    if (axis.values.size() != group.size()) {
      r.fail("zipped", "axis '" + axis.key + "' has " + std::to_string(axis.values.size()) +
                           " values, '" + group.axes.front().key + "' has " +
                           std::to_string(group.size()) + ": zipped axes need the same number");
    }
  }
  return group;
}

// `compensation: [true, false]`: an axis over controller.compensation.
Axis read_compensation(YamlReader& r, const YAML::Node& compensation) {
  Axis axis{"controller.compensation", {}};
  if (!compensation.IsSequence() || compensation.size() == 0)
    r.fail("compensation", "expected a non-empty list of true/false");
  for (const auto& value : compensation) {
    bool b = false;
    if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b))
      r.fail("compensation", "expected a list of true/false, found '" + node_text(value) + "'");
    axis.values.push_back(b ? "true" : "false");
  }
  return axis;
}

// `repetitions: {seeds: [...]}` or `{count: N, first_seed: S}`: an axis over the scenario seed.
Axis read_repetitions(YamlReader& reps) {
  Axis seeds{"seed", {}};
  if (reps.has("seeds") == reps.has("count"))
    reps.fail("seeds", "expected either seeds: [...] or count: N (with first_seed)");
  if (reps.has("seeds")) {
    std::vector<double> list;
    reps.read("seeds", list);
    for (double s : list) {
      if (s < 0 || s != std::floor(s) || s > 2147483647.0)
        reps.fail("seeds", "expected integers in [0, 2^31)");
      seeds.values.push_back(range_text(s));
    }
  } else {
    int count = 0, first = 1;
    reps.require("count", count);
    reps.read("first_seed", first);
    if (count < 1) reps.fail("count", "expected an integer >= 1");
    if (first < 0) reps.fail("first_seed", "expected an integer >= 0");
    for (int i = 0; i < count; ++i) seeds.values.push_back(std::to_string(first + i));
  }
  reps.finish();
  if (seeds.values.empty()) reps.fail("seeds", "expected a non-empty list");
  return seeds;
}

std::vector<std::string> fixed_overrides(YamlReader& r) {
  std::vector<std::string> out;
  const YAML::Node set = r.raw("set");
  if (!set.IsDefined() || set.IsNull()) return out;
  if (!set.IsMap()) r.fail("set", "expected a mapping of scenario key paths to values");
  for (const auto& entry : set) {
    out.push_back(entry.first.as<std::string>() + "=" + node_text(entry.second));
  }
  return out;
}

// One axis's id lines: "key=value\n" per value, made once for the whole run list.
struct AxisLines {
  std::string prefix;                  // key=
  std::vector<std::string> per_value;  // key=value\n
  std::size_t group;
};

// The run list: the Cartesian product of the axis groups, the first slowest. Each run's id is
// run_id(settings), its lines joined in the order of their "key=" prefixes: keys hold no '=',
// so two prefixes differ before either ends, and that is the order of the whole lines.
std::vector<SweepRun> expand_runs(const std::vector<SweepAxis>& axes,
                                  const std::vector<std::size_t>& group_sizes, std::size_t total) {
  std::vector<AxisLines> lines;
  for (const auto& axis : axes) {
    AxisLines axis_lines{axis.key + "=", {}, axis.group};
    for (const auto& value : axis.values)
      axis_lines.per_value.push_back(axis_lines.prefix + value + "\n");
    lines.push_back(std::move(axis_lines));
  }
  std::sort(lines.begin(), lines.end(),
            [](const AxisLines& a, const AxisLines& b) { return a.prefix < b.prefix; });
  std::vector<SweepRun> runs;
  runs.reserve(total);
  std::vector<std::size_t> digit(group_sizes.size(), 0);
  std::string canonical;
  for (std::size_t index = 0; index < total; ++index) {
    canonical.clear();
    for (const auto& axis_lines : lines) canonical += axis_lines.per_value[digit[axis_lines.group]];
    runs.push_back({index, sha256_hex(canonical).substr(0, 12)});
    for (std::size_t g = digit.size(); g-- > 0;) {
      if (++digit[g] < group_sizes[g]) break;
      digit[g] = 0;
    }
  }
  return runs;
}

// Two runs with the same id: repeated values on an axis, or two runs whose 48-bit ids collide
// (about one pair in 2.8 * 10^14).
void check_ids_unique(const std::vector<SweepRun>& runs, YamlReader& r) {
  // As numbers (the 12 hex digits of sha256_hex fit in 48 bits): integers sort faster than
  // strings. Each with its run index, so that the error names both runs, the earlier first.
  std::vector<std::pair<std::uint64_t, std::size_t>> ids;
  ids.reserve(runs.size());
  for (const auto& run : runs) {
    std::uint64_t value = 0;
    std::from_chars(run.id.data(), run.id.data() + run.id.size(), value, 16);
    ids.emplace_back(value, run.index);
  }
  std::sort(ids.begin(), ids.end());
  const auto twin = std::adjacent_find(
      ids.begin(), ids.end(), [](const auto& a, const auto& b) { return a.first == b.first; });
  if (twin != ids.end()) {
    r.fail("axes", "runs " + std::to_string(twin->second) + " and " +
                       std::to_string(std::next(twin)->second) + " have the same parameters (id " +
                       runs[twin->second].id + "): repeated values?");
  }
}

}  // namespace

bool test_faults_enabled() {
  const char* value = std::getenv("AEROWRENCH_TEST_FAULTS");
  return value != nullptr && std::string(value) == "1";
}

std::vector<std::string> Sweep::parameters() const {
  std::vector<std::string> keys;
  for (const auto& axis : axes) keys.push_back(axis.key);
  return keys;
}

std::vector<SweepSetting> Sweep::settings(const SweepRun& run) const {
  if (run.index >= runs.size() || run.id != runs[run.index].id) {
    throw std::invalid_argument("Sweep::settings: run " + std::to_string(run.index) + " (id " +
                                run.id + ") is not a run of sweep '" + name + "'");
  }
  std::vector<std::size_t> digit(group_sizes.size(), 0);
  std::size_t rest = run.index;
  for (std::size_t g = group_sizes.size(); g-- > 0;) {
    digit[g] = rest % group_sizes[g];
    rest /= group_sizes[g];
  }
  std::vector<SweepSetting> out;
  out.reserve(axes.size());
  for (const auto& axis : axes) out.push_back({axis.key, axis.values[digit[axis.group]]});
  return out;
}

std::vector<std::string> Sweep::overrides(const SweepRun& run) const {
  std::vector<std::string> out;
  for (const auto& s : settings(run)) out.push_back(s.key + "=" + s.text);
  return out;
}

std::string run_id(const std::vector<SweepSetting>& settings) {
  std::vector<std::string> lines;
  for (const auto& s : settings) lines.push_back(s.key + "=" + s.text + "\n");
  std::sort(lines.begin(), lines.end());
  std::string canonical;
  for (const auto& line : lines) canonical += line;
  return sha256_hex(canonical).substr(0, 12);
}

Sweep parse_sweep(const std::string& yaml_text, const std::filesystem::path& file,
                  const std::vector<std::string>& extra_overrides) {
  const std::string label = file.empty() ? std::string("<sweep>") : file.string();
  if (const std::string problem =
          sim::input_size_problem(yaml_text.size(), sim::kMaxYamlInputBytes, "a sweep file");
      !problem.empty())
    throw ScenarioError(label + ": the sweep " + problem);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(label + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": invalid YAML: " + e.msg);
  }
  reject_key_problems(root, label);
  YamlReader r(root, label);
  Sweep sweep;
  sweep.file = file;
  std::string hashed = yaml_text;
  for (const auto& o : extra_overrides) hashed += "\n--set " + o;
  sweep.sha256 = sha256_hex(hashed);
  r.require("name", sweep.name);
  r.read("description", sweep.description);
  std::string base;
  r.require("base", base);
  sweep.base = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base)
                                                         : file.parent_path() / base;
  if (const std::string reason = missing_file_reason(sweep.base); !reason.empty())
    r.fail("base", "no scenario file at '" + sweep.base.string() + "': it " + reason);
  sweep.fixed_overrides = fixed_overrides(r);
  bool write_logs = true;
  r.read("write_logs", write_logs);
  if (!write_logs) sweep.fixed_overrides.push_back("log.csv=false");
  for (const auto& o : extra_overrides) sweep.fixed_overrides.push_back(o);
  r.read("timeout_s", sweep.timeout_s);
  if (sweep.timeout_s < 0.0) r.fail("timeout_s", "expected a number >= 0 (0: no timeout)");

  std::vector<AxisGroup> groups;
  for (auto& axis : r.children("axes")) groups.push_back(read_group(axis));
  const YAML::Node compensation = r.raw("compensation");  // raw() and child() mark the key known,
  YamlReader reps = r.child("repetitions");               // so a misspelt one finds its suggestion
  if (r.has("compensation")) groups.push_back({{read_compensation(r, compensation)}});
  if (r.has("repetitions")) groups.push_back({{read_repetitions(reps)}});
  r.finish();

  std::set<std::string> seen;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    sweep.group_sizes.push_back(groups[g].size());
    for (auto& axis : groups[g].axes) {
      if (!seen.insert(axis.key).second)
        r.fail("axes", "key '" + axis.key + "' is swept twice (axes, compensation, repetitions)");
      sweep.axes.push_back({axis.key, std::move(axis.values), g});
    }
  }
  // Cartesian product, first group slowest.
  std::size_t total = 1;
  for (const std::size_t size : sweep.group_sizes) {
    total *= size;
    // A run list entry takes 40 bytes, but each run's overrides are checked before the batch
    // starts, so 10^6 runs (minutes of checks) is where a sweep should be split.
    if (total > 1'000'000) r.fail("axes", "more than 10^6 runs: split the sweep");
  }
  sweep.runs = expand_runs(sweep.axes, sweep.group_sizes, total);
  check_ids_unique(sweep.runs, r);
  return sweep;
}

Sweep load_sweep(const std::filesystem::path& file,
                 const std::vector<std::string>& extra_overrides) {
  sim::InputFile input = sim::read_input_file(file, sim::kMaxYamlInputBytes, "a sweep file");
  if (!input.error.empty())
    throw ScenarioError(file.string() + ": cannot read the sweep file: it " + input.error);
  return parse_sweep(input.text, file, extra_overrides);
}

std::vector<SweepRun> shard_runs(const Sweep& sweep, std::size_t index, std::size_t count) {
  std::vector<SweepRun> out;
  for (const auto& run : sweep.runs) {
    if (run.index % count == index - 1) out.push_back(run);
  }
  return out;
}

}  // namespace aerowrench::experiment
