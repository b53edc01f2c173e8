#include "engine/safety/safety_inputs.h"

namespace handover::safety {

void updateFromState(bool answered, const RobotState& state, SafetyInputs& inputs) {
  inputs.link_answered = answered;
  if (!answered) {
    return;
  }
  inputs.state_stamp_s = state.stamp_s;
  inputs.sensor_saturated = (state.faults & kFaultSensorSaturated) != 0;
  inputs.p_world_tcp = state.T_world_tcp.translation();
}

void updateFromPercept(const perception::Percept& percept, SafetyInputs& inputs) {
  if (percept.frame_invalid) {
    return;
  }
  inputs.percept_stamp_s = percept.stamp_s;
  inputs.p_world_camera = percept.T_world_camera.translation();
  inputs.p_world_nearest_body = percept.p_world_nearest_body;
  inputs.fingers_in_grasp_area = percept.fingers_in_grasp_area;
  const vision::VisionStatus status = percept.packet.status;
  inputs.target_seen = vision::hasTarget(status) && status != vision::VisionStatus::Degraded;
  if (inputs.target_seen) {
    inputs.target_last_seen_s = percept.stamp_s;
  }
  if (vision::hasTarget(status)) {
    inputs.p_world_target = percept.T_world_camera * percept.packet.p_camera_target;
  }
}

}  // namespace handover::safety
