#include "experiment/data_dir.hpp"

#include <cstdlib>
#include <system_error>

// The install layout's data folder relative to its bin folder (CMake: GNUInstallDirs).
#ifndef AEROWRENCH_DATA_FROM_BINDIR
#define AEROWRENCH_DATA_FROM_BINDIR "../share/aerowrench"
#endif

namespace aerowrench::experiment {

namespace fs = std::filesystem;

namespace {

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "experiments" / "paper", ec) &&
         fs::is_directory(dir / "scripts", ec);
}

}  // namespace

fs::path data_dir() {
  if (const char* env = std::getenv("AEROWRENCH_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const fs::path bin = exe.parent_path();
  const fs::path installed = (bin / AEROWRENCH_DATA_FROM_BINDIR).lexically_normal();
  if (holds_data(installed)) return installed;
  for (fs::path dir = bin; !dir.empty(); dir = dir.parent_path()) {
    if (holds_data(dir)) return dir;
    if (dir == dir.parent_path()) break;
  }
  return {};
}

}  // namespace aerowrench::experiment
