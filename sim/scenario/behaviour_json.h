#pragma once
// Reads the "behaviour" block of a scenario file into BehaviourParams, checking types, ranges,
// that the task has its hand behaviour (give / receive), and that every configured palm target
// is within the human's reach.

#include "sim/scenario/behaviour_params.h"
#include "sim/scenario/human_geometry.h"
#include "sim/scenario/strict_json.h"

namespace handover::sim {

enum class Task;

BehaviourParams parseBehaviour(json::Node& node, Task task, const Reacher& who, double duration_s);

}  // namespace handover::sim
