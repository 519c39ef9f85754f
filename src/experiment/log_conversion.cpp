#include "experiment/log_conversion.hpp"

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "runtime/binary_log_writer.hpp"
#include "runtime/csv_format.hpp"

namespace aerowrench::experiment {

namespace fs = std::filesystem;

std::string binary_log_header(const runtime::LogLayout& layout) {
  return nlohmann::json{{"format", "aerowrench log"},
                        {"version", 1},
                        {"columns", runtime::log_column_names(layout)},
                        {"value", "float64 little-endian, one row per control period"}}
      .dump();
}

LogConversion convert_binary_log(const fs::path& binary, const fs::path& csv) {
  std::ifstream in(binary, std::ios::binary);
  if (!in) throw LogFileError(binary.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  const std::size_t magic = sizeof(runtime::kBinaryLogMagic) - 1;
  if (bytes.size() < magic + 4 || bytes.compare(0, magic, runtime::kBinaryLogMagic) != 0) {
    throw LogFileError(binary.string() + ": not a binary log (expected the magic AWLOG001)");
  }
  std::uint32_t header_bytes = 0;
  std::memcpy(&header_bytes, bytes.data() + magic, sizeof(header_bytes));
  if (magic + 4 + std::size_t{header_bytes} > bytes.size()) {
    throw LogFileError(binary.string() + ": truncated header (" + std::to_string(header_bytes) +
                       " bytes announced, " + std::to_string(bytes.size() - magic - 4) +
                       " in the file)");
  }
  std::vector<std::string> columns;
  try {
    const nlohmann::json header = nlohmann::json::parse(bytes.substr(magic + 4, header_bytes));
    columns = header.at("columns").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw LogFileError(binary.string() + ": header: " + e.what());
  }
  if (columns.empty()) throw LogFileError(binary.string() + ": header lists no columns");

  const std::size_t begin = magic + 4 + header_bytes;
  const std::size_t row_bytes = columns.size() * sizeof(double);
  LogConversion result;
  result.rows = static_cast<int>((bytes.size() - begin) / row_bytes);
  result.trailing_bytes = (bytes.size() - begin) % row_bytes;

  const fs::path part = csv.string() + ".part";
  std::ofstream out(part, std::ios::binary | std::ios::trunc);
  if (!out) throw LogFileError(part.string() + ": cannot open for writing");
  std::string line;
  for (const std::string& name : columns) line += (line.empty() ? "" : ",") + name;
  line.push_back('\n');
  std::vector<double> values(columns.size());
  for (int r = 0; r < result.rows; ++r) {
    std::memcpy(values.data(), bytes.data() + begin + r * row_bytes, row_bytes);
    runtime::append_csv_line(values, line);
    if (line.size() > (1u << 18)) {
      out << line;
      line.clear();
    }
  }
  out << line;
  out.close();
  if (!out) throw LogFileError(part.string() + ": write failed");
  fs::rename(part, csv);
  return result;
}

}  // namespace aerowrench::experiment
