#pragma once
// Reading an input file whole, with a size limit checked before anything is read or allocated.
//
// yaml-cpp holds about 130 bytes of nodes per byte of a YAML list (a 1.04 MB scenario of one
// list of numbers peaks at 136 MB), so an input of any size would take memory without bound; the
// limits below are far above any real file of each kind (the largest shipped URDF is 25 kB,
// scenario 7.6 kB) and keep parsing a YAML file within about 140 MB.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace aerowrench::sim {

// Scenario, sweep and vehicle files: 1 MiB.
inline constexpr std::uintmax_t kMaxYamlInputBytes = std::uintmax_t{1} << 20;
// URDF files: 16 MiB.
inline constexpr std::uintmax_t kMaxUrdfInputBytes = std::uintmax_t{16} << 20;
// Mesh files (STL, OBJ, Collada, read by assimp): 256 MiB.
inline constexpr std::uintmax_t kMaxMeshInputBytes = std::uintmax_t{256} << 20;

struct InputFile {
  std::string text;
  // "" when read; else why not, without the path: "does not exist", "is a directory, not a
  // file", "is 52428800 bytes: more than the 1048576 bytes (1 MiB) a scenario file may have",
  // or what the system says ("cannot be read: File name too long").
  std::string error;
};

// `kind` names the file in the size message ("a scenario file").
InputFile read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                          std::string_view kind);

// "" when a file of `size_bytes` is within `max_bytes`; else the size message above.
std::string input_size_problem(std::uintmax_t size_bytes, std::uintmax_t max_bytes,
                               std::string_view kind);

}  // namespace aerowrench::sim
