// `aerowrench log2csv RUN_DIR|LOG.bin [--out FILE]`: the binary log of a run (log.format: binary,
// docs/log-format.md) as log.csv, byte for byte the file the run would have written with
// log.format: csv (experiment/log_conversion.hpp). Default FILE: log.csv beside the log.bin.
// Exit 0 when written, 2 for a file that is not a binary log.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/log_conversion.hpp"

namespace aerowrench::cli {

void add_log2csv_command(CLI::App& app) {
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "log2csv", "Convert a run's binary log (log.bin) to log.csv, the same bytes as a CSV run");
  command->add_option("LOG", *input, "A run directory holding log.bin, or the file itself")
      ->required();
  command->add_option("--out", *output, "The CSV file (default: log.csv beside log.bin)");
  command->callback([=] {
    const int code = guarded([&] {
      namespace fs = std::filesystem;
      const fs::path binary =
          fs::is_directory(*input) ? fs::path(*input) / "log.bin" : fs::path(*input);
      const fs::path csv = output->empty() ? binary.parent_path() / "log.csv" : fs::path(*output);
      try {
        const experiment::LogConversion c = experiment::convert_binary_log(binary, csv);
        std::cout << "log2csv: " << c.rows << " rows\nwrote " << csv.string() << "\n";
        if (c.trailing_bytes > 0) {
          std::cerr << "warning: " << binary.string() << ": " << c.trailing_bytes
                    << " bytes after the last whole row left out (a run that did not finish)\n";
        }
      } catch (const experiment::LogFileError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      }
      return kExitOk;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
