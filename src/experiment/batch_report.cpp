#include "experiment/batch_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace aerowrench::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Columns that describe a run rather than measure it.
bool is_descriptive(const std::string& column) {
  return column == "seed" || column == "compensation" || column == "inputs_sha256" ||
         column == "rows_in_metrics_window" || column == "sim_time_s";
}

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string fmt(double v) {
  if (!std::isfinite(v)) return "–";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string md_cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out.empty() ? "–" : out;
}

// The values of a column in order: numerically ascending when all are numbers, else as first
// seen.
std::vector<std::string> ordered_values(const ResultsTable& table, std::size_t column) {
  std::vector<std::string> values;
  for (const auto& row : table.rows) {
    if (std::find(values.begin(), values.end(), row[column]) == values.end())
      values.push_back(row[column]);
  }
  const bool numeric = std::all_of(values.begin(), values.end(),
                                   [](const auto& v) { return number(v).has_value(); });
  if (numeric) {
    std::stable_sort(values.begin(), values.end(),
                     [](const auto& a, const auto& b) { return *number(a) < *number(b); });
  }
  return values;
}

}  // namespace

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double rank = (static_cast<double>(sorted.size()) - 1.0) * p / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

MetricStats describe(std::vector<double> values) {
  MetricStats s;
  s.count = values.size();
  if (values.empty()) {
    s.mean = s.std_dev = s.p5 = s.p50 = s.p95 = kNaN;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.count);
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std_dev = s.count > 1 ? std::sqrt(squares / static_cast<double>(s.count - 1)) : 0.0;
  s.p5 = percentile(values, 5.0);
  s.p50 = percentile(values, 50.0);
  s.p95 = percentile(values, 95.0);
  return s;
}

std::string batch_report_markdown(const nlohmann::json& manifest, const ResultsTable& table,
                                  const std::vector<std::string>& plots) {
  const auto parameters = manifest.value("parameters", std::vector<std::string>{});
  const std::size_t status = table.column("status");
  // Compensation: the swept key if it is swept, else what each run's summary says.
  std::size_t compensation = table.column("controller.compensation");
  if (compensation == std::string::npos) compensation = table.column("compensation");
  std::vector<std::string> metrics;
  for (std::size_t c = status + 1; c < table.header.size(); ++c) {
    const std::string& name = table.header[c];
    if (name == "reason" || is_descriptive(name) ||
        std::find(parameters.begin(), parameters.end(), name) != parameters.end())
      continue;
    const bool has_value = std::any_of(table.rows.begin(), table.rows.end(), [&](const auto& row) {
      return row[status] == "ok" && number(row[c]).has_value();
    });
    if (has_value) metrics.push_back(name);
  }

  std::ostringstream md;
  md << "# Batch report: " << manifest.value("name", std::string("?")) << "\n\n";
  if (!manifest.value("description", std::string()).empty())
    md << manifest["description"].get<std::string>() << "\n\n";
  md << "- base scenario: `" << manifest.value("base", std::string()) << "`\n";
  for (const auto& o : manifest.value("fixed_overrides", std::vector<std::string>{}))
    md << "- every run: `--set " << o << "`\n";
  md << "- swept: ";
  for (std::size_t i = 0; i < parameters.size(); ++i)
    md << (i ? ", " : "") << "`" << parameters[i] << "`";
  md << "\n- runs: " << table.rows.size() << " of " << manifest.value("total_runs", 0) << "\n\n";

  std::map<std::string, std::size_t> by_status;
  for (const auto& row : table.rows) ++by_status[row[status]];
  md << "| status | runs |\n|---|---|\n";
  for (const auto& [name, count] : by_status) md << "| " << name << " | " << count << " |\n";
  md << "\n";

  std::vector<const std::vector<std::string>*> failures;
  for (const auto& row : table.rows) {
    if (row[status] != "ok") failures.push_back(&row);
  }
  if (!failures.empty()) {
    md << "## Failed runs\n\n| index | id | status | reason |";
    for (const auto& p : parameters) md << " " << md_cell(p) << " |";
    md << "\n|---|---|---|---|";
    for (std::size_t i = 0; i < parameters.size(); ++i) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < failures.size() && i < 100; ++i) {
      const auto& row = *failures[i];
      md << "| " << row[0] << " | " << row[1] << " | " << row[status] << " | "
         << md_cell(row[table.column("reason")]) << " |";
      for (const auto& p : parameters) md << " " << md_cell(row[table.column(p)]) << " |";
      md << "\n";
    }
    if (failures.size() > 100) md << "\n(" << failures.size() - 100 << " more in results.csv)\n";
    md << "\n";
  }

  md << "## Per swept value\n\nStatistics over the runs with status `ok` that have the value "
        "(all other parameters pooled); `failed`: runs with the value and another status. "
        "Percentiles interpolate linearly between ranks; std is the sample standard deviation."
        "\n\n";
  const std::vector<std::string> compensation_values = compensation == std::string::npos
                                                           ? std::vector<std::string>{""}
                                                           : ordered_values(table, compensation);
  for (const auto& parameter : parameters) {
    const std::size_t column = table.column(parameter);
    if (column == std::string::npos) continue;
    md << "### " << parameter << "\n\n";
    const auto values = ordered_values(table, column);
    for (const auto& metric : metrics) {
      const std::size_t m = table.column(metric);
      md << "`" << metric << "`\n\n| " << md_cell(parameter)
         << " | compensation | runs | failed | mean | std | p5 | p50 | p95 |\n"
         << "|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& value : values) {
        for (const auto& comp : compensation_values) {
          std::vector<double> data;
          std::size_t failed = 0, ok = 0;
          for (const auto& row : table.rows) {
            if (row[column] != value) continue;
            if (compensation != std::string::npos && row[compensation] != comp) continue;
            if (row[status] != "ok") {
              ++failed;
              continue;
            }
            ++ok;
            if (const auto v = number(row[m])) data.push_back(*v);
          }
          if (ok + failed == 0) continue;
          const MetricStats s = describe(data);
          md << "| " << md_cell(value) << " | " << md_cell(comp) << " | " << s.count << " | "
             << failed << " | " << fmt(s.mean) << " | " << fmt(s.std_dev) << " | " << fmt(s.p5)
             << " | " << fmt(s.p50) << " | " << fmt(s.p95) << " |\n";
        }
      }
      md << "\n";
    }
  }
  if (!plots.empty()) {
    md << "## Plots\n\nEach metric against each swept parameter: dots are runs, lines the mean "
          "per value, bands p5–p95, one colour per compensation setting "
          "(scripts/plot_batch.py).\n\n";
    for (const auto& plot : plots) md << "![" << plot << "](" << plot << ")\n\n";
  }
  return md.str();
}

}  // namespace aerowrench::experiment
