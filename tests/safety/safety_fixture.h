#pragma once
// Inputs of a healthy cycle for the safety tests: the link answers, the frame is fresh, the
// target is seen, nothing touches the tool, no body in view, the human is along world +x.

#include "engine/safety/safety_inputs.h"

namespace handover::safety::test {

inline SafetyInputs healthyInputs(double now_s) {
  SafetyInputs in;
  in.now_s = now_s;
  in.link_answered = true;
  in.state_stamp_s = now_s;
  in.percept_stamp_s = now_s;
  in.p_world_camera = Eigen::Vector3d(0.3, 0.15, 0.88);
  in.fingers_in_grasp_area = false;
  in.target_seen = true;
  in.target_last_seen_s = now_s;
  in.p_world_target = Eigen::Vector3d(0.65, 0.15, 0.80);
  in.p_world_tcp = Eigen::Vector3d(0.375, 0.15, 0.80);
  in.u_world_toward_human = Eigen::Vector3d::UnitX();
  return in;
}

}  // namespace handover::safety::test
