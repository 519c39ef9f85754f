#pragma once
// Files for tests: an empty temporary directory per test, and a whole file as text.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace aerowrench::test_support {

// An empty directory <tmp>/aerowrench_<suite>_<pid>_<name>: the pid keeps the test processes
// that ctest -j runs at once apart.
inline std::filesystem::path fresh_dir(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerowrench_" + suite + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The bytes of `file`; empty if it cannot be read.
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace aerowrench::test_support
