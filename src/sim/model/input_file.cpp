#include "sim/model/input_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace aerowrench::sim {

namespace {

std::string binary_size(std::uintmax_t bytes) {
  if (bytes % (std::uintmax_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::string input_size_problem(std::uintmax_t size_bytes, std::uintmax_t max_bytes,
                               std::string_view kind) {
  if (size_bytes <= max_bytes) return "";
  return "is " + std::to_string(size_bytes) + " bytes: more than the " + std::to_string(max_bytes) +
         " bytes (" + binary_size(max_bytes) + ") " + std::string(kind) + " may have";
}

InputFile read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          std::string_view kind) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error && error != std::errc::no_such_file_or_directory)
    return {"", "cannot be read: " + error.message()};
  if (!std::filesystem::exists(status)) return {"", "does not exist"};
  if (std::filesystem::is_directory(status)) return {"", "is a directory, not a file"};
  // A pipe or device has no size in advance: read at most one byte past the limit.
  std::uintmax_t read_bytes = max_bytes;
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) return {"", "cannot be read: " + error.message()};
    if (std::string problem = input_size_problem(size, max_bytes, kind); !problem.empty())
      return {"", std::move(problem)};
    read_bytes = size;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return {"", "cannot be read"};
  std::string text(static_cast<std::size_t>(read_bytes) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return {"", "cannot be read"};
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > read_bytes) {
    if (read_bytes < max_bytes) return {"", "grew while it was read"};
    return {"", "gives more than the " + std::to_string(max_bytes) + " bytes (" +
                    binary_size(max_bytes) + ") " + std::string(kind) + " may have"};
  }
  return {std::move(text), ""};
}

}  // namespace aerowrench::sim
