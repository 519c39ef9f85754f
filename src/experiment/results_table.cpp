#include "experiment/results_table.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/runner.hpp"

namespace aerowrench::experiment {
namespace {

// summary.json keys that are plain values.
const std::vector<std::string> kScalarMetrics = {
    "sim_time_s",
    "rows_in_metrics_window",
    "mean_position_error_m",
    "rms_position_error_m",
    "max_position_error_m",
    "mean_attitude_error_deg",
    "max_attitude_error_deg",
    "estimator_force_rms_error_N",
    "estimator_moment_rms_error_Nm",
    "estimator_fidelity_rms",
    "estimator_fidelity_rel_rms",
    "saturation_fraction",
    // The energy balance of (20) (docs/passivity.md).
    "passivity_wrench_energy_J",
    "passivity_port_energy_J",
    "passivity_dissipated_energy_J",
    "passivity_residual_energy_J",
    "passivity_residual_rms_W",
    "passivity_residual_ratio",
    // Scenarios with tasks (null, an empty field, without): whether every task ended ok, and
    // how far and when the grasped object moved in the gripper.
    "tasks_ok",
    "max_grasp_drift_m",
    "grasp_slip_s",
};
// summary.json keys that are [x, y, z] and become three columns key_x, key_y, key_z (the unit
// suffix "_N" stays last: hold_mean_f_hat_x_N).
const std::vector<std::string> kVectorMetrics = {"hold_mean_f_hat_N", "hold_mean_f_true_N"};
const std::vector<std::string> kTrailing = {"seed", "compensation", "inputs_sha256"};

std::string vector_column(const std::string& key, char axis) {
  const std::string stem = key.substr(0, key.size() - 2);  // without "_N"
  return stem + "_" + axis + "_N";
}

std::string field_text(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) return format_number(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

// key_x_N of a summary vector key_N.
std::string vector_field(const nlohmann::json& summary, const std::string& column) {
  for (const auto& key : kVectorMetrics) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (column != vector_column(key, "xyz"[i]) || !summary.contains(key)) continue;
      const nlohmann::json& v = summary.at(key);
      return v.is_array() && v.size() == 3 ? field_text(v[i]) : "";
    }
  }
  return "";
}

}  // namespace

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> out = kScalarMetrics;
    for (const auto& key : kVectorMetrics) {
      for (char axis : {'x', 'y', 'z'}) out.push_back(vector_column(key, axis));
    }
    out.insert(out.end(), kTrailing.begin(), kTrailing.end());
    return out;
  }();
  return columns;
}

std::vector<std::string> result_columns(const std::vector<std::string>& parameters) {
  std::vector<std::string> out = {"index", "id", "status", "reason"};
  out.insert(out.end(), parameters.begin(), parameters.end());
  for (const auto& metric : metric_columns()) {
    if (std::find(parameters.begin(), parameters.end(), metric) == parameters.end())
      out.push_back(metric);
  }
  return out;
}

std::size_t ResultsTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? std::string::npos : static_cast<std::size_t>(it - header.begin());
}

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::vector<std::string> result_row(const std::vector<std::string>& header, std::size_t index,
                                    const std::string& id, const std::string& status,
                                    const std::string& reason,
                                    const std::vector<SweepSetting>& settings,
                                    const nlohmann::json& summary) {
  std::vector<std::string> out;
  for (const auto& column : header) {
    const auto setting = std::find_if(settings.begin(), settings.end(),
                                      [&](const SweepSetting& s) { return s.key == column; });
    if (column == "index") {
      out.push_back(std::to_string(index));
    } else if (column == "id") {
      out.push_back(id);
    } else if (column == "status") {
      out.push_back(status);
    } else if (column == "reason") {
      out.push_back(reason);
    } else if (setting != settings.end()) {
      out.push_back(setting->text);
    } else if (!summary.is_object()) {
      out.push_back("");
    } else if (summary.contains(column)) {
      out.push_back(field_text(summary.at(column)));
    } else {
      out.push_back(vector_field(summary, column));
    }
  }
  return out;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    std::string field = fields[i];
    std::replace(field.begin(), field.end(), '\n', ' ');
    std::replace(field.begin(), field.end(), '\r', ' ');
    if (field.find_first_of(",\"") == std::string::npos) {
      line += field;
      continue;
    }
    line += '"';
    for (char c : field) {
      if (c == '"') line += '"';
      line += c;
    }
    line += '"';
  }
  line += '\n';
  return line;
}

std::vector<std::string> parse_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw std::runtime_error("unterminated quote in CSV line '" + line + "'");
  return fields;
}

ResultsTable read_results(const std::filesystem::path& file, bool repair) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (repair && complete < text.size()) std::filesystem::resize_file(file, complete);
  ResultsTable table;
  std::size_t start = 0, line_number = 0;
  while (start < complete) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    std::vector<std::string> fields;
    try {
      fields = parse_csv_line(line);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_number) + ": " + e.what());
    }
    if (line_number == 1) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_number) + ": " +
                               std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  return table;
}

void write_results_sorted(const std::filesystem::path& file, ResultsTable table) {
  const auto index = [](const std::vector<std::string>& row) { return std::stoull(row.at(0)); };
  std::stable_sort(table.rows.begin(), table.rows.end(),
                   [&](const auto& a, const auto& b) { return index(a) < index(b); });
  std::string text = csv_line(table.header);
  for (const auto& row : table.rows) text += csv_line(row);
  write_file_atomically(file, text);
}

ResultsAppender::ResultsAppender(const std::filesystem::path& file,
                                 const std::vector<std::string>& header)
    : file_(file) {
  const bool exists = std::filesystem::exists(file) && std::filesystem::file_size(file) > 0;
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error(file.string() +
                             ": cannot open for appending: " + std::strerror(errno));
  }
  if (!exists) write_all(csv_line(header));
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(const std::vector<std::string>& fields) {
  write_all(csv_line(fields));
}

void ResultsAppender::write_all(const std::string& line) {
  // One write() of the whole line: with O_APPEND a regular file gets all of it or, if the
  // process dies inside the call, nothing after the previous line.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw std::runtime_error(file_.string() + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace aerowrench::experiment
