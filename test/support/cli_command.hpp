#pragma once
// Running the real CLI from a test: a command's exit code and its output (stdout and stderr).

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace aerowrench::test_support {

// Runs `command` in the shell; appends what it prints (stdout and stderr) to `out`. The exit
// code, or -1 when it did not exit (a signal).
inline int exit_code_of(const std::string& command, std::string& out) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// `p` in single quotes, for a shell command line.
inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace aerowrench::test_support
