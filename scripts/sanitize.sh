#!/usr/bin/env bash
# The sanitizer builds CI runs after the Release suite (.ci/run):
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer (preset asan): the whole test suite, every
#         label but slurm, so the parsers, the loader, the physics and the batch's forked children
#         run instrumented; any report fails the test (UBSan does not recover). The slurm test
#         (a local cluster around the batch) would add scheduler waits, not code: the batch's
#         SIGTERM handling it relies on is in the experiment tests.
#         The browser test (headless Chromium on the replay page, ~1 min) is left out too: its C++
#         (run, replay) is what test/cli/replay_command_test.cpp runs instrumented; Chromium and
#         the page's JavaScript are not instrumented.
#   tsan  ThreadSanitizer (preset tsan): the tests labelled runtime, which run the controller
#         thread against the physics in lockstep (spin, futex and hybrid hand-offs, random
#         stalls). The other layers are single-threaded, so TSan would only repeat ASan there.
#   Two settings of the asan preset (CMakePresets.json) make the reports ours alone:
#   - -DEIGEN_MALLOC_ALREADY_ALIGNED=1: Eigen 3.4 turns its glibc "malloc is already aligned"
#     shortcut off under __SANITIZE_ADDRESS__ and pads and offsets every heap block itself, while
#     liborocos-kdl (built without ASan) frees with plain free(); the inline allocator of our
#     binary serves KDL's ChainIkSolverPos_LMA, so its blocks came back to free() offset: "bad
#     free" in every numeric inverse kinematics. glibc's and ASan's malloc align to 16 bytes,
#     Eigen's alignment here (x86-64 without AVX), so the shortcut is sound.
#   - scripts/lsan_suppressions.txt: leaks inside libassimp while it rejects a malformed mesh.
#   The sanitizer presets build no Python module (AEROWRENCH_BUILD_PYTHON OFF), so the python
#   tests are not in these runs: an instrumented module needs the ASan runtime preloaded into
#   /usr/bin/python3 (LD_PRELOAD) and reports the uninstrumented interpreter's own allocations;
#   the module's C++ below the bindings is the same code these suites already cover.
#   scripts/sanitize.sh [asan|tsan]...   (default: both)
# Clean-clone timings on this 2-core machine are in .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
presets=("$@")
[[ ${#presets[@]} -eq 0 ]] && presets=(asan tsan)
for p in "${presets[@]}"; do
  echo "== sanitize: $p"
  start=$(date +%s)
  cmake --preset "$p"
  cmake --build --preset "$p"
  ctest --preset "$p" -j"$jobs"
  echo "== sanitize: $p passed in $(($(date +%s) - start)) s"
done
