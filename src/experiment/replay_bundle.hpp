#pragma once
// `aerowrench replay RUN_DIR`: a self-contained folder that plays a run in a browser
// (docs/replay.md). From RUN_DIR's poses.bin (docs/log-format.md), log.csv and summary.json it
// writes OUT/data.js (the bodies' geometry, meshes as vertex/index arrays, the poses as base64
// float32 frames, the log's paths and wrenches, the tasks and segments) beside the page's own
// files (data_dir()/web/replay/: index.html, replay.js, replay.css) and three.js r111 with its
// OrbitControls, copied from Debian's libjs-three. Nothing is fetched at view time, so the page
// works from file:// and from any static file server.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench::experiment {

// Missing or malformed input (a run without poses.bin, a truncated header): a bad-input error.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayOptions {
  std::filesystem::path run_dir;
  std::filesystem::path out_dir;
  // A second run: "" for none. Drawn translucent in the first run's scene, or with `beside` in
  // its own half of the window (the same camera, its own paths and arrows).
  std::filesystem::path ghost_run_dir;
  bool beside = false;
  // three.min.js and examples/js/controls/OrbitControls.js (Debian's libjs-three).
  std::filesystem::path three_dir = "/usr/share/javascript/three";
};

struct ReplaySummary {
  int frames = 0;  // pose frames of the run
  int bodies = 0;  // links and objects per frame
  int meshes = 0;  // distinct mesh files converted
  double duration_s = 0.0;
  std::uintmax_t data_bytes = 0;  // size of data.js
  // "link: file" of each <visual> mesh the URDF names but that was not found (those links are
  // drawn with their collision geometry).
  std::vector<std::string> missing_visuals;
};

// Throws ReplayError naming the file and what is wrong.
ReplaySummary write_replay(const ReplayOptions& options);

}  // namespace aerowrench::experiment
