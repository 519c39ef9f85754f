// Cost of loading each shipped model: parse and validate the URDF (urdfdom + checks), read its
// collision meshes with assimp, build convex hulls, the btMultiBody, colliders and limit
// constraints, in a fresh World. Two cases per model:
//   - cold: the process-wide mesh cache emptied before every load (the first run of a batch);
//   - warm: the meshes cached (every later run of the batch).
// Target: <= 20 ms for URDF + meshes, cold.
// Run: build/<dir>/bench/aerowrench_urdf_load_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "sim/model/mesh_cache.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

fs::path model_path(const std::string& name) {
  return fs::path(AEROWRENCH_SOURCE_DIR) / "urdf" / (name + ".urdf");
}

void BM_LoadUrdf(benchmark::State& state, const std::string& name, bool cold) {
  const fs::path path = model_path(name);
  sim::MeshCache::instance().clear();
  {
    sim::World warm_up;
    warm_up.load_robot(path);
  }
  for (auto _ : state) {
    if (cold) sim::MeshCache::instance().clear();
    sim::World world;
    sim::Robot& robot = world.load_robot(path);
    benchmark::DoNotOptimize(&robot);
  }
  state.counters["links"] = static_cast<double>(sim::parse_urdf_file(path).link_count());
}

void BM_ParseOnly(benchmark::State& state, const std::string& name) {
  const fs::path path = model_path(name);
  for (auto _ : state) {
    sim::UrdfModel model = sim::parse_urdf_file(path);
    benchmark::DoNotOptimize(model.links.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_LoadUrdf, pelican_cold, std::string("pelican"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, pelican_pendulum_cold, std::string("pelican_pendulum"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, pelican_arm_cold, std::string("pelican_arm"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, pelican_arm_pendulum_cold, std::string("pelican_arm_pendulum"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, pelican_arm_pendulum_warm, std::string("pelican_arm_pendulum"),
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParseOnly, pelican_arm_pendulum, std::string("pelican_arm_pendulum"))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
