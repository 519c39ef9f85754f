// The aerowrench command-line tool: one subcommand per job. Exit codes: commands.hpp (0 ok,
// 1 a run that failed, 2 bad input, malformed command lines included).

#include <CLI/CLI.hpp>
#include <iostream>

#include "aerowrench/version.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "aerowrench: co-simulation of aerial manipulators with a passivity-based controller"};
  app.set_version_flag("--version", std::string("aerowrench ") + aerowrench::kVersion);
  app.require_subcommand(1);
  aerowrench::cli::add_inspect_command(app);
  aerowrench::cli::add_run_command(app);
  aerowrench::cli::add_demo_command(app);
  aerowrench::cli::add_paper_command(app);
  aerowrench::cli::add_batch_command(app);
  aerowrench::cli::add_merge_command(app);
  aerowrench::cli::add_report_command(app);
  aerowrench::cli::add_manipulation_command(app);
  aerowrench::cli::add_replay_command(app);
  aerowrench::cli::add_log2csv_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's own exit code (commands.hpp)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other malformed command line is bad input.
    const int printed = app.exit(e);
    return printed == static_cast<int>(CLI::ExitCodes::Success) ? aerowrench::cli::kExitOk
                                                                : aerowrench::cli::kExitBadInput;
  }
  return aerowrench::cli::kExitOk;
}
