#pragma once
// Vision's view of the workcell and the gripper, from the engine's own files
// (resources/workcell.json, resources/robot/gripper.json): what stands still in the cell is not
// a body (SF_body), Eq. 4 measures against this gripper, and the table grasp point goes as far
// below a top as the engine's held-object geometry says. The one place that composes them.

#include "engine/control/gripper_model.h"
#include "engine/perception/vision_perception.h"
#include "engine/task/workcell.h"

namespace handover::runner {

perception::VisionPerceptionSettings visionSettings(const task::Workcell& cell,
                                                    const control::GripperModel& gripper);

/// The same from the shipped files (tests, tools): throws like loadWorkcell and
/// loadGripperModel.
perception::VisionPerceptionSettings shippedVisionSettings();

}  // namespace handover::runner
