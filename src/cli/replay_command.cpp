// `aerowrench replay RUN_DIR [--out DIR] [--ghost RUN_DIR2 | --beside RUN_DIR2]`: writes a folder
// that plays the run in a browser (experiment/replay_bundle.hpp, docs/replay.md). Default DIR:
// RUN_DIR/replay. Exit code 0 when written, 2 for a run directory without a readable pose log.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/replay_bundle.hpp"

namespace aerowrench::cli {

void add_replay_command(CLI::App& app) {
  auto options = std::make_shared<experiment::ReplayOptions>();
  auto run_dir = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto ghost_dir = std::make_shared<std::string>();
  auto beside_dir = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "replay", "Write a self-contained folder (index.html) that plays a run's poses in 3D");
  command->add_option("RUN_DIR", *run_dir, "A run's output directory (poses.bin, log.csv)")
      ->required();
  command->add_option("--out", *out_dir, "Output directory (default: RUN_DIR/replay)");
  CLI::Option* ghost = command->add_option(
      "--ghost", *ghost_dir, "A second run (e.g. without compensation) drawn translucent with it");
  command
      ->add_option("--beside", *beside_dir,
                   "A second run drawn in its own half of the window, the same camera for both")
      ->excludes(ghost);
  command->callback([=] {
    const int code = guarded([&] {
      options->run_dir = *run_dir;
      options->out_dir =
          out_dir->empty() ? options->run_dir / "replay" : std::filesystem::path(*out_dir);
      options->beside = !beside_dir->empty();
      options->ghost_run_dir = options->beside ? *beside_dir : *ghost_dir;
      try {
        const experiment::ReplaySummary s = experiment::write_replay(*options);
        std::cout << "replay: " << s.frames << " frames (" << s.duration_s << " s) of " << s.bodies
                  << " bodies, " << s.meshes << " meshes; data.js " << s.data_bytes / 1024
                  << " KiB\n"
                  << "wrote " << (options->out_dir / "index.html").string() << "\n";
        for (const std::string& missing : s.missing_visuals) {
          std::cerr << "warning: visual mesh not found, drawn with its collision geometry: "
                    << missing << "\n";
        }
      } catch (const experiment::ReplayError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      }
      return kExitOk;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
