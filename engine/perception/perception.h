#pragma once
// What the task phases and the safety monitors learn from one camera frame, whatever produced
// it: the vision pipeline (`vision` mode, the real thing) or the simulator's ground truth with
// a noise model (`truth` mode, for fast sweeps, as HandoverSim's state mode). The engine is
// written against this interface only; the truth implementation lives in sim/.

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "engine/robot/robot_link.h"
#include "engine/vision/vision_packet.h"

namespace handover::perception {

/// What the current phase wants found (000 §3A–C).
enum class Goal {
  None,           ///< Nothing to look for (the robot is carrying or going home).
  CarriedObject,  ///< From-human: the object in the human's hand (wrist model / skin colour).
  LoadFreeHand,   ///< To-human: the open hand that will receive the object (002).
  SurfaceObject,  ///< To-human: object `object_id` lying on the table (SIFT database).
};

struct Request {
  Goal goal = Goal::None;
  int object_id = -1;  ///< Catalogue id for SurfaceObject.
  /// Where the target was last believed to be (world); detectors may use it to pick among
  /// several candidates and to place the handover zone excluded from the body check.
  std::optional<Eigen::Vector3d> p_world_expected;
};

struct Percept {
  double stamp_s = 0.0;  ///< Exposure time of the frame.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< At exposure (kinematics).
  /// The target's tracking point in the camera frame, time_dif and vision_status (000 Eq. 1).
  vision::VisionPacket packet;
  std::string reason;  ///< Why there is no target, when there is none.
  /// Centre of the grasp area GA (000 Eq. 4) in the camera frame, at the nearest depth: where a
  /// centred grip goes. Eq. 5's tracking point is GA's upper-left corner, a contact point, not
  /// a place for the pad centre; the engine servos the tcp here when it is given.
  std::optional<Eigen::Vector3d> p_camera_grasp_centre;
  /// Nearer than the depth sensor reads (Kinect < 0.4 m) the colour image still shows the
  /// target: the unit direction from the camera to the grasp centre, camera frame. Given only
  /// when there is no 3D reading (packet status without a target); the blind approach uses it to
  /// keep its frozen grasp point on the line of sight (ApproachPhase).
  std::optional<Eigen::Vector3d> bearing_camera_grasp;
  /// Graspability of the target (000 Eq. 4): unknown when the detector cannot tell.
  std::optional<bool> graspable;
  /// Object's width across the closing direction, m, when measured.
  std::optional<double> object_width_m;
  /// SF_hand's cue (000 §3D): human fingers lie across the area the gripper would close on.
  std::optional<bool> fingers_in_grasp_area;
  /// SF_body's cue (000 §3D): the nearest point of the human body seen outside the handover
  /// zone (a sphere about the target), world frame. Empty: no body point in view.
  std::optional<Eigen::Vector3d> p_world_nearest_body;
  /// The frame itself was unusable (vision_status invalid_input), as opposed to "nothing seen".
  bool frame_invalid = false;
};

class Perception {
 public:
  virtual ~Perception() = default;
  /// Processes one frame for `request`; returns the percept. Called at the camera rate.
  virtual const Percept& perceive(const Request& request, const CameraFrame& frame) = 0;
  /// Forgets tracks (a new episode, or the goal changed).
  virtual void reset() = 0;
};

}  // namespace handover::perception
