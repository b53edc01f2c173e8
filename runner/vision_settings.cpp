#include "runner/vision_settings.h"

namespace handover::runner {

perception::VisionPerceptionSettings visionSettings(const task::Workcell& cell,
                                                    const control::GripperModel& gripper) {
  perception::VisionPerceptionSettings s;
  s.body.table_top_z_m = cell.geometry.table_top_z_m;
  s.body.workcell_boxes = cell.geometry.static_boxes_m;
  s.grip_below_top_m = gripper.grip_below_top_m;
  // A held object: the pads' centre as far below its top, the pads as tall as they are across
  // the closing axis (the tool is horizontal toward the person).
  s.fingers.grip_below_top_m = gripper.grip_below_top_m;
  s.fingers.pad_depth_m = gripper.pad_depth_m;
  s.fingers.open_half_width_m = gripper.max_opening_m / 2;
  for (vision::GripperGeometry* g : {&s.wrist.gripper, &s.skin.gripper}) {
    g->grip_width_m = gripper.grip_width_m;
    g->grip_height_m = gripper.grip_height_m;
  }
  return s;
}

perception::VisionPerceptionSettings shippedVisionSettings() {
  return visionSettings(task::loadWorkcell(),
                        control::loadGripperModel(control::defaultGripperModelPath()));
}

}  // namespace handover::runner
