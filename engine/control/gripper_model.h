#pragma once
// The engine's model of its gripper (resources/robot/gripper.json, next to the arm model): the
// sizes the phases and vision reason with. Like the arm model it is the engine's belief, read
// from a file an installation edits, never from the simulator.

#include <filesystem>

namespace handover::control {

struct GripperModel {
  double max_opening_m = 0.0;  ///< Pad distance fully open.
  double pad_length_m = 0.0;   ///< Along the tool axis.
  double pad_depth_m = 0.0;    ///< Across the closing axis.
  double grip_width_m = 0.0;   ///< 000 Eq. 4's Grip_width.
  double grip_height_m = 0.0;  ///< 000 Eq. 4's Grip_height.
  /// How far past an object's near face the pads' centre (the tcp) goes.
  double grasp_depth_m = 0.0;
  /// On an object taller than the pads, how far below its top the pads' centre goes.
  double grip_below_top_m = 0.0;
  /// The gripper body's underside below the tool axis: what touches an object's top.
  double body_below_axis_m = 0.0;
};

/// Strict loader (every field required, none unknown, all positive, the pads no longer than
/// grip_height allows and Grip_width inside the opening). Throws std::runtime_error naming the
/// file and the field.
GripperModel loadGripperModel(const std::filesystem::path& path);

/// resourceDir()/robot/gripper.json.
std::filesystem::path defaultGripperModelPath();

}  // namespace handover::control
