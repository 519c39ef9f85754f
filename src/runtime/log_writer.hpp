#pragma once
// Where a run's log rows go (docs/log-format.md): log.csv (csv_log_writer.hpp) or the binary
// log.bin (binary_log_writer.hpp), chosen by the scenario's log.format. Both write PATH.part
// and rename it to PATH on close(), so a killed run leaves no PATH or a complete one.

#include "runtime/log_row.hpp"

namespace aerowrench::runtime {

class LogWriter {
 public:
  virtual ~LogWriter() = default;
  virtual void write(const LogRow& row) = 0;
  // Flushes, closes and renames PATH.part to PATH. Idempotent. Throws std::runtime_error.
  virtual void close() = 0;
};

}  // namespace aerowrench::runtime
