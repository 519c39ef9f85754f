#pragma once
// Which Bullet this build links: its version and precision, for summary.json (a run's results
// are bit-identical only with the same Bullet).

#include <string>

namespace aerowrench::sim {

// "3.24 double": BT_BULLET_VERSION as major.minor and the precision of btScalar.
std::string bullet_version();

}  // namespace aerowrench::sim
