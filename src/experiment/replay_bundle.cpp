#include "experiment/replay_bundle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "experiment/data_dir.hpp"
#include "experiment/results_table.hpp"
#include "runtime/pose_log_writer.hpp"
#include "sim/model/mesh_cache.hpp"

namespace aerowrench::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReplayError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string base64(const char* data, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < size ? static_cast<std::uint32_t>(static_cast<unsigned char>(data[k])) : 0u;
    };
    const std::uint32_t word = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out.push_back(kAlphabet[(word >> 18) & 63]);
    out.push_back(kAlphabet[(word >> 12) & 63]);
    out.push_back(i + 1 < size ? kAlphabet[(word >> 6) & 63] : '=');
    out.push_back(i + 2 < size ? kAlphabet[word & 63] : '=');
  }
  return out;
}

// A value rounded to 0.1 mm / 0.1 mN: the page draws, it does not compute. NaN (a row without
// a tool point) stays NaN, which the JSON holds as null.
double rounded(double x) { return std::isfinite(x) ? std::round(x * 1e4) / 1e4 : x; }

struct PoseLog {
  json header;
  std::string frames;  // whole frames only
  int frame_count = 0;
};

PoseLog read_pose_log(const fs::path& path) {
  if (!fs::exists(path)) {
    throw ReplayError(path.string() +
                      ": no pose log; run the scenario with log.poses: on (docs/log-format.md)");
  }
  const std::string bytes = read_bytes(path);
  const std::size_t magic = sizeof(runtime::kPoseLogMagic) - 1;
  if (bytes.size() < magic + 4 || bytes.compare(0, magic, runtime::kPoseLogMagic) != 0) {
    throw ReplayError(path.string() + ": not a pose log (expected the magic AWPOSES1)");
  }
  std::uint32_t header_bytes = 0;
  std::memcpy(&header_bytes, bytes.data() + magic, sizeof(header_bytes));
  if (magic + 4 + std::size_t{header_bytes} > bytes.size()) {
    throw ReplayError(path.string() + ": truncated header");
  }
  PoseLog log;
  try {
    log.header = json::parse(bytes.substr(magic + 4, header_bytes));
  } catch (const json::exception& e) {
    throw ReplayError(path.string() + ": header is not JSON: " + e.what());
  }
  const std::size_t frame_bytes = log.header.value("frame_bytes", std::size_t{0});
  if (frame_bytes == 0) throw ReplayError(path.string() + ": header has no frame_bytes");
  const std::size_t begin = magic + 4 + header_bytes;
  log.frame_count = static_cast<int>((bytes.size() - begin) / frame_bytes);
  log.frames = bytes.substr(begin, log.frame_count * frame_bytes);
  return log;
}

// The columns the page draws, from log.csv (absent columns are left out).
json read_log_columns(const fs::path& path) {
  json out = json::object();
  std::ifstream in(path);
  if (!in) return out;
  std::string line;
  if (!std::getline(in, line)) return out;
  const std::vector<std::string> names = parse_csv_line(line);
  const std::vector<std::pair<std::string, std::string>> wanted = {{"t", "t_s"}};
  const std::vector<std::pair<std::string, std::string>> vectors = {{"p", "p_%_W_m"},
                                                                    {"p_d", "p_d_%_W_m"},
                                                                    {"p_tool", "p_tool_%_W_m"},
                                                                    {"f_hat", "f_hat_%_W_N"},
                                                                    {"f_true", "f_true_%_W_N"}};
  std::map<std::string, std::vector<std::size_t>> index;
  const auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return i;
    }
    return std::string::npos;
  };
  for (const auto& [key, column] : wanted) index[key] = {find(column)};
  for (const auto& [key, pattern] : vectors) {
    for (const char* axis : {"x", "y", "z"}) {
      std::string column = pattern;
      column.replace(column.find('%'), 1, axis);
      index[key].push_back(find(column));
    }
  }
  for (auto it = index.begin(); it != index.end();) {
    const bool missing = std::any_of(it->second.begin(), it->second.end(),
                                     [](std::size_t i) { return i == std::string::npos; });
    it = missing ? index.erase(it) : std::next(it);
  }
  for (const auto& [key, columns] : index) out[key] = json::array();
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = parse_csv_line(line);
    for (const auto& [key, columns] : index) {
      for (std::size_t c : columns) {
        out[key].push_back(c < fields.size() ? rounded(std::strtod(fields[c].c_str(), nullptr))
                                             : 0.0);
      }
    }
  }
  return out;
}

json read_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return json::object();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json::object();
  }
}

// Replaces a mesh geometry's file by an id into `meshes` (vertices [m], triangle indices).
void convert_mesh(json& g, const std::string& body, json& meshes,
                  std::map<std::string, std::string>& ids) {
  const fs::path file = g.at("file").get<std::string>();
  const auto s = g.at("scale");
  const Eigen::Vector3d scale(s[0].get<double>(), s[1].get<double>(), s[2].get<double>());
  const std::string key = file.string() + "|" + s.dump();
  if (!ids.count(key)) {
    std::shared_ptr<const sim::TriangleMesh> mesh;
    try {
      mesh = sim::MeshCache::instance().mesh(file, scale);
    } catch (const std::exception& e) {
      throw ReplayError("mesh of " + body + ": " + e.what());
    }
    json vertices = json::array(), indices = json::array();
    for (const Eigen::Vector3d& v : mesh->vertices_m) {
      for (int a = 0; a < 3; ++a) vertices.push_back(std::round(v[a] * 1e5) / 1e5);
    }
    for (const auto& t : mesh->triangles) {
      for (int k : t) indices.push_back(k);
    }
    const std::string id = "mesh" + std::to_string(ids.size());
    meshes[id] = {
        {"file", file.filename().string()}, {"vertices_m", vertices}, {"indices", indices}};
    ids[key] = id;
  }
  g["mesh"] = ids[key];
  g.erase("file");
}

// Converts every collision and visual mesh of the header's bodies (convert_mesh). A body with a
// visual mesh that the URDF's parser did not find loses all its visuals (the page then draws its
// collision geometry) and the file name is added to `missing`.
void convert_meshes(json& header, json& meshes, std::map<std::string, std::string>& ids,
                    std::vector<std::string>& missing) {
  for (json& body : header["bodies"]) {
    const std::string name = body.value("name", "");
    for (json& g : body["geometry"]) {
      if (g.value("type", "") == "mesh") convert_mesh(g, name, meshes, ids);
    }
    if (!body.contains("visual")) continue;
    bool complete = true;
    for (const json& g : body["visual"]) {
      if (g.value("type", "") != "missing") continue;
      missing.push_back(name + ": " + g.value("file", ""));
      complete = false;
    }
    if (!complete) {
      body["visual"] = json::array();
      continue;
    }
    for (json& g : body["visual"]) {
      if (g.value("type", "") == "mesh") convert_mesh(g, name, meshes, ids);
    }
  }
}

json run_json(const fs::path& run_dir, json& meshes, std::map<std::string, std::string>& ids,
              ReplaySummary* summary, std::vector<std::string>& missing_visuals) {
  PoseLog poses = read_pose_log(run_dir / "poses.bin");
  convert_meshes(poses.header, meshes, ids, missing_visuals);
  const json run_summary = read_summary(run_dir / "summary.json");
  if (summary) {
    summary->frames = poses.frame_count;
    summary->bodies = static_cast<int>(poses.header["bodies"].size());
    summary->duration_s = poses.frame_count > 0
                              ? (poses.frame_count - 1) / poses.header.value("pose_rate_hz", 1.0)
                              : 0.0;
  }
  json run = {{"dir", run_dir.filename().string()},
              {"header", poses.header},
              {"frame_count", poses.frame_count},
              {"poses_base64", base64(poses.frames.data(), poses.frames.size())},
              {"log", read_log_columns(run_dir / "log.csv")},
              {"scenario", run_summary.value("scenario", "")},
              {"status", run_summary.value("status", "")},
              {"compensation", run_summary.value("compensation", json())},
              {"tasks", run_summary.value("tasks", json::array())}};
  return run;
}

void copy_file(const fs::path& from, const fs::path& to, const std::string& what) {
  if (!fs::exists(from)) throw ReplayError(from.string() + ": not found (" + what + ")");
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

ReplaySummary write_replay(const ReplayOptions& options) {
  ReplaySummary summary;
  json meshes = json::object();
  std::map<std::string, std::string> ids;
  json runs = json::array();
  runs.push_back(run_json(options.run_dir, meshes, ids, &summary, summary.missing_visuals));
  if (!options.ghost_run_dir.empty()) {
    std::vector<std::string> ghost_missing;  // the same robot's are reported once
    runs.push_back(run_json(options.ghost_run_dir, meshes, ids, nullptr, ghost_missing));
  }
  summary.meshes = static_cast<int>(meshes.size());

  fs::create_directories(options.out_dir);
  const fs::path page = data_dir() / "web" / "replay";
  for (const char* file : {"index.html", "replay.js", "replay.css"}) {
    copy_file(page / file, options.out_dir / file, "the replay page, web/replay/");
  }
  const std::string libjs = "Debian's libjs-three; scripts/install-deps.sh installs it";
  copy_file(options.three_dir / "three.min.js", options.out_dir / "three.min.js", libjs);
  copy_file(options.three_dir / "examples" / "js" / "controls" / "OrbitControls.js",
            options.out_dir / "OrbitControls.js", libjs);

  const json data = {
      {"meshes", meshes}, {"runs", runs}, {"layout", options.beside ? "beside" : "ghost"}};
  const fs::path data_js = options.out_dir / "data.js";
  {
    std::ofstream out(data_js, std::ios::binary | std::ios::trunc);
    out << "// Written by aerowrench replay (docs/replay.md).\nwindow.AEROWRENCH_REPLAY = "
        << data.dump() << ";\n";
    if (!out) throw ReplayError(data_js.string() + ": write failed");
  }
  summary.data_bytes = fs::file_size(data_js);
  return summary;
}

}  // namespace aerowrench::experiment
