#pragma once
// One log row as a CSV line: each value in the shortest form that reads back to the same double
// (std::to_chars), comma-separated, '\n' at the end. log.csv (csv_log_writer.hpp) and the
// binary log's converter (aerowrench log2csv) both format with it, so their bytes are equal.

#include <charconv>
#include <string>
#include <vector>

namespace aerowrench::runtime {

inline void append_csv_line(const std::vector<double>& values, std::string& line) {
  char buffer[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line.push_back(',');
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), values[i]);
    line.append(buffer, result.ptr);
  }
  line.push_back('\n');
}

}  // namespace aerowrench::runtime
