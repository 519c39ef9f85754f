#pragma once
// The pose log of a run (docs/log-format.md "poses.bin"): whether a scenario writes one, at which
// decimation of the control rate, and its JSON header — the bodies and their geometry
// (runtime/pose_sampler.hpp), the trajectory's segments and the fan jets, so that the file alone
// is enough to draw the run (aerowrench replay).

#include <string>

#include "experiment/scenario.hpp"
#include "runtime/co_simulation.hpp"

namespace aerowrench::experiment {

// log.poses: on; off; auto: when log.csv is written and the robot has a moving joint or the
// scene has objects.
bool writes_pose_log(const Scenario& scenario, const runtime::CoSimulation& co_simulation);
// Control periods between frames: (1/T) / log.pose_rate_hz, >= 1.
int pose_log_every_periods(const Scenario& scenario);
// The header text of poses.bin.
std::string pose_log_header(const Scenario& scenario, const runtime::CoSimulation& co_simulation);

}  // namespace aerowrench::experiment
