#include "runtime/pose_sampler.hpp"

#include <algorithm>

namespace aerowrench::runtime {

const char* to_string(PoseBody::Kind kind) {
  return kind == PoseBody::Kind::link ? "link" : "object";
}

PoseSampler::PoseSampler(Plant& plant) : plant_(plant) {
  const sim::UrdfModel& model = plant.robot().model();
  for (const sim::Link& link : model.links) {
    bodies_.push_back({PoseBody::Kind::link, link.name, link.collisions, link.visuals, true});
  }
  if (const sim::SceneObjects* objects = plant.objects()) {
    for (int i = 0; i < objects->size(); ++i) {
      sim::Collision geometry;
      geometry.geometry = objects->spec(i).geometry;
      bodies_.push_back(
          {PoseBody::Kind::object, objects->spec(i).name, {geometry}, {}, !objects->is_static(i)});
    }
  }
}

bool PoseSampler::has_articulation_or_objects() const {
  const sim::UrdfModel& model = plant_.robot().model();
  const bool articulated = std::any_of(model.joints.begin(), model.joints.end(),
                                       [](const sim::Joint& j) { return j.moving(); });
  return articulated || (plant_.objects() && plant_.objects()->size() > 0);
}

void PoseSampler::sample(std::vector<Eigen::Isometry3d>& X_W) const {
  X_W = plant_.robot().link_poses_W();
  if (const sim::SceneObjects* objects = plant_.objects()) {
    for (int i = 0; i < objects->size(); ++i) X_W.push_back(objects->pose_W(i));
  }
}

}  // namespace aerowrench::runtime
