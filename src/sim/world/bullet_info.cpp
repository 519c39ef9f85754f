#include "sim/world/bullet_info.hpp"

#include <LinearMath/btScalar.h>

namespace aerowrench::sim {

std::string bullet_version() {
  const int version = btGetVersion();
  const char* precision = sizeof(btScalar) == sizeof(double) ? "double" : "float";
  return std::to_string(version / 100) + "." + std::to_string(version % 100) + " " + precision;
}

}  // namespace aerowrench::sim
