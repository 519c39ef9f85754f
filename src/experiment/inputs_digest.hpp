#pragma once
// Every file a run reads, and one SHA-256 over them all: summary.json `inputs_sha256` and
// `inputs` (docs/log-format.md).
//
// The files: the URDF, the vehicle file, each collision mesh of the URDF (in link order, each
// once) and each mesh of a scene object (in the order of `objects`); the URDF's visual meshes are
// not read by a run and are not among them. The digest is the SHA-256 of the text
//   "scenario <scenario_sha256>\n" then "<role> <sha256 of the file's bytes>\n" per file,
// so it changes with any byte of any input, with the --set overrides and with the files' roles,
// and not with where the files are (two copies of a set of inputs in other folders hash alike).

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/scenario.hpp"

namespace aerowrench::experiment {

struct InputFile {
  std::string role;  // "urdf", "vehicle", "collision_mesh <link>", "object_mesh <object>"
  std::filesystem::path path;
  std::string sha256;  // of the file's bytes
};

struct InputsDigest {
  std::vector<InputFile> files;
  std::string sha256;
};

// Reads the files (the URDF is parsed for its collision meshes). Throws ScenarioError naming a
// file that cannot be read, sim::ModelError for a URDF that does not parse.
InputsDigest inputs_digest(const Scenario& scenario);

}  // namespace aerowrench::experiment
