#pragma once
// Writes LogRows as CSV, one line per control period. Column names carry frame and unit
// (docs/log-format.md lists them). The file is written as PATH.part and renamed to PATH by
// close(), so a run killed mid-way leaves either no PATH or a complete one; rows are flushed
// every `flush_every` rows so the .part file of a crashed run holds whole lines.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/log_columns.hpp"
#include "runtime/log_row.hpp"
#include "runtime/log_writer.hpp"

namespace aerowrench::runtime {

class CsvLogWriter final : public LogWriter {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened. rotor_count: the
  // columns rotor_cmd_<i>_radps, rotor_applied_<i>_radps, i = 1..rotor_count. tool_columns: also
  // write p_tool_{x,y,z}_W_m (LogRow::p_tool_W_m, NaN when a row has none) after the joint
  // columns. The energy balance's columns (LogRow::passivity, passivity_balance) follow;
  // physical_wrench_columns: then those of LogRow::physical_W (log_columns.hpp).
  CsvLogWriter(std::filesystem::path path, int rotor_count,
               const std::vector<std::string>& joint_names, bool tool_columns = false,
               bool physical_wrench_columns = false, int flush_every = 100);
  ~CsvLogWriter() override;
  CsvLogWriter(const CsvLogWriter&) = delete;
  CsvLogWriter& operator=(const CsvLogWriter&) = delete;

  void write(const LogRow& row) override;
  // Flushes, closes and renames PATH.part to PATH. Idempotent.
  void close() override;

  static std::vector<std::string> column_names(int rotor_count,
                                               const std::vector<std::string>& joint_names,
                                               bool tool_columns = false,
                                               bool physical_wrench_columns = false);

 private:
  std::filesystem::path path_;
  std::filesystem::path part_path_;
  std::unique_ptr<char[]> file_buffer_;  // the stdio buffer of file_ (csv_log_writer.cpp)
  std::FILE* file_ = nullptr;
  LogLayout layout_;
  int flush_every_;
  int unflushed_ = 0;
  std::vector<double> values_;  // scratch: one row
  std::string line_;
};

}  // namespace aerowrench::runtime
