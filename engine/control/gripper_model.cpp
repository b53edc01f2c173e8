#include "engine/control/gripper_model.h"

#include "engine/control/strict_json.h"
#include "engine/resources.h"

namespace handover::control {

GripperModel loadGripperModel(const std::filesystem::path& path) {
  StrictObject root(readJsonObject(path, "gripper model"), path.string(), "");
  if (root.has("comment"))
    (void)root.string("comment");  // free text for people
  (void)root.string("units");
  GripperModel g;
  const auto positive = [&root](const char* key) {
    const double v = root.number(key);
    if (!(v > 0.0))
      root.fail(key, "must be positive");
    return v;
  };
  g.max_opening_m = positive("max_opening_m");
  g.pad_length_m = positive("pad_length_m");
  g.pad_depth_m = positive("pad_depth_m");
  g.grip_width_m = positive("grip_width_m");
  g.grip_height_m = positive("grip_height_m");
  g.grasp_depth_m = positive("grasp_depth_m");
  g.grip_below_top_m = positive("grip_below_top_m");
  g.body_below_axis_m = positive("body_below_axis_m");
  root.rejectUnknown();
  if (g.grip_width_m > g.max_opening_m)
    root.fail("grip_width_m", "must not exceed max_opening_m (the fingers cannot open wider)");
  if (g.grip_height_m > g.pad_length_m)
    root.fail("grip_height_m", "must not exceed pad_length_m (more pad than there is)");
  return g;
}

std::filesystem::path defaultGripperModelPath() {
  return resourceDir() / "robot" / "gripper.json";
}

}  // namespace handover::control
