#include "runtime/csv_log_writer.hpp"

#include <stdexcept>

#include "runtime/csv_format.hpp"
#include "runtime/log_columns.hpp"
#include "runtime/part_file.hpp"

namespace aerowrench::runtime {
namespace {

// The file's stdio buffer: room for flush_every rows (100 rows of case B or pick_and_place: 87 kB
// and 132 kB), so the rows reach the kernel in one write() per flush, whole lines only. The
// default buffer (4 kB, st_blksize) made a write() every ~5 rows: 869 per case-B run.
constexpr std::size_t kFileBufferBytes = std::size_t{1} << 18;

}  // namespace

std::vector<std::string> CsvLogWriter::column_names(int rotor_count,
                                                    const std::vector<std::string>& joint_names,
                                                    bool tool_columns,
                                                    bool physical_wrench_columns) {
  return log_column_names(
      LogLayout{rotor_count, joint_names, tool_columns, physical_wrench_columns});
}

CsvLogWriter::CsvLogWriter(std::filesystem::path path, int rotor_count,
                           const std::vector<std::string>& joint_names, bool tool_columns,
                           bool physical_wrench_columns, int flush_every)
    : path_(std::move(path)),
      part_path_(path_.string() + ".part"),
      layout_{rotor_count, joint_names, tool_columns, physical_wrench_columns},
      flush_every_(flush_every) {
  file_ = std::fopen(part_path_.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(part_path_.string() + ": cannot open the log for writing");
  }
  // With a null buffer glibc ignores the size: the buffer is ours.
  file_buffer_ = std::make_unique<char[]>(kFileBufferBytes);
  std::setvbuf(file_, file_buffer_.get(), _IOFBF, kFileBufferBytes);
  std::string header;
  for (const auto& name :
       column_names(rotor_count, joint_names, tool_columns, physical_wrench_columns)) {
    header += (header.empty() ? "" : ",") + name;
  }
  header.push_back('\n');
  std::fputs(header.c_str(), file_);
}

CsvLogWriter::~CsvLogWriter() {
  if (file_ != nullptr) std::fclose(file_);  // left as .part: the run did not close it
}

void CsvLogWriter::write(const LogRow& row) {
  values_.clear();
  append_log_values(row, layout_, values_);
  line_.clear();
  append_csv_line(values_, line_);  // shortest round-trip form: logs compare bit for bit
  std::fwrite(line_.data(), 1, line_.size(), file_);
  if (++unflushed_ >= flush_every_) {
    std::fflush(file_);
    unflushed_ = 0;
  }
}

void CsvLogWriter::close() { close_part_file(file_, part_path_, path_); }

}  // namespace aerowrench::runtime
