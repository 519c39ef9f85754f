#pragma once
// The one exception type for a robot description that cannot be simulated: an unreadable file,
// a URDF that urdfdom rejects, or a model that parses but is physically or structurally wrong.
// Every message names the file, the link or joint, and what is wrong with it, e.g.
//   "urdf/quad.urdf: link 'arm_1': inertia is not positive definite (principal moments ...)".

#include <stdexcept>

namespace aerowrench::sim {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aerowrench::sim
