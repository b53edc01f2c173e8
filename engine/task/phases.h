#pragma once
// The two flows of 000 Fig. 3 as phase sequences, and the phases that end an episode safely.

#include <memory>
#include <vector>

#include "engine/task/phase.h"

namespace handover::task {

using PhaseList = std::vector<std::unique_ptr<Phase>>;

/// From the human (000 Fig. 3, right): find the carried object, track it at a safety distance
/// until the hand is stable, approach, close, interact until the human lets go, carry to the
/// place, put down, release, home.
PhaseList fromHumanPhases();
/// To the human (000 Fig. 3, left): find the object on the table, grasp it from the surface
/// (000 §3B), lift, find the load-free hand, track it, deliver onto the palm, interact until
/// the human takes it (pull or tap), release, home.
PhaseList toHumanPhases();
/// After a failure or a cancel: let go of what the human still holds, back away.
PhaseList safeEndPhases();

}  // namespace handover::task
