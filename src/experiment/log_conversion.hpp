#pragma once
// The binary log log.bin (runtime/binary_log_writer.hpp, docs/log-format.md): its header, and
// its conversion to log.csv — byte for byte the file the CSV writer would have written for the
// same run (both format with runtime/csv_format.hpp).

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "runtime/log_columns.hpp"

namespace aerowrench::experiment {

// A file that is not a binary log, or is truncated inside its header: bad input.
class LogFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// {"format": "aerowrench log", "version": 1, "columns": [...], "value": "float64 LE"}.
std::string binary_log_header(const runtime::LogLayout& layout);

struct LogConversion {
  int rows = 0;                       // whole rows converted
  std::uintmax_t trailing_bytes = 0;  // bytes after the last whole row (a crashed run's .part)
};

// Reads `binary` and writes `csv` (as csv.part, renamed when complete). Throws LogFileError
// naming the file and what is wrong.
LogConversion convert_binary_log(const std::filesystem::path& binary,
                                 const std::filesystem::path& csv);

}  // namespace aerowrench::experiment
