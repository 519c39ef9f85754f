#pragma once
// Writes the binary log log.bin (docs/log-format.md "log.bin", the scenario's log.format:
// binary): the magic "AWLOG001", the header's length as a little-endian uint32, the JSON header
// (the column names of log_columns.hpp; padded with spaces so that the rows start at a multiple
// of 8 bytes), then one row per control period: the values of append_log_values() as
// little-endian float64, the same numbers log.csv would hold. `aerowrench log2csv` turns it into
// log.csv byte for byte. Written as PATH.part and renamed by close(); rows are flushed every
// `flush_every` rows, so a crashed run's .part file holds whole rows after the header.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/log_columns.hpp"
#include "runtime/log_writer.hpp"

namespace aerowrench::runtime {

inline constexpr char kBinaryLogMagic[] = "AWLOG001";  // 8 bytes, no terminator in the file

class BinaryLogWriter final : public LogWriter {
 public:
  // header_json: the header text (UTF-8 JSON). Throws std::runtime_error naming the path when
  // it cannot be opened or written.
  BinaryLogWriter(std::filesystem::path path, LogLayout layout, const std::string& header_json,
                  int flush_every = 100);
  ~BinaryLogWriter() override;
  BinaryLogWriter(const BinaryLogWriter&) = delete;
  BinaryLogWriter& operator=(const BinaryLogWriter&) = delete;

  void write(const LogRow& row) override;
  void close() override;

 private:
  std::filesystem::path path_;
  std::filesystem::path part_path_;
  std::unique_ptr<char[]> file_buffer_;  // the stdio buffer of file_, as csv_log_writer.cpp's
  std::FILE* file_ = nullptr;
  LogLayout layout_;
  int flush_every_;
  int unflushed_ = 0;
  std::vector<double> values_;  // scratch: one row
};

}  // namespace aerowrench::runtime
