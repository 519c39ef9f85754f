#pragma once
// Where the executable finds its data: experiments/, scripts/ (the plot scripts), urdf/, meshes/.
// No build or source path is compiled in; data_dir() looks, in this order, at
//   1. $AEROWRENCH_DATA_DIR, if set and not empty (taken as it is);
//   2. <folder of the running executable>/../share/aerowrench: the install layout
//      (bin/aerowrench next to share/aerowrench/, cmake --install);
//   3. the nearest folder above the executable holding experiments/paper/ and scripts/: the
//      source tree of a build tree (build/<preset>/aerowrench);
//   4. otherwise "" (paths relative to the current directory).
// The executable is read from /proc/self/exe (Linux).
#include <filesystem>

namespace aerowrench::experiment {

std::filesystem::path data_dir();

}  // namespace aerowrench::experiment
