#pragma once
// The engine's Perception in `vision` mode: the vision detectors behind one call per camera
// frame, chosen by what the phase wants found (000 §3A–D):
//  - CarriedObject (from-human): the wrist model (000 Eq. 3) first — depth only, so it works
//    with gloves and in darkness —, skin colour (000 Eq. 2) as the cross-check and fallback;
//    graspability and width from the grasp area (Eq. 4), the tracking point of Eq. 5, and
//    the grasp point grip_below_top_m below the object's top, and SF_hand's fingers-in-grasp-area
//    cue from depth (fingers_in_grasp_area.h);
//  - LoadFreeHand (to-human delivery): the skin detector's open palm (002), else the wrist
//    model's hand (its mask's middle point) when colour fails (dark, gloves);
//  - SurfaceObject (to-human pick): the SIFT detector on the object database, for
//    request.object_id only — for an object without a print, its solid (size, shape, colour
//    against the table; solid_object_detector.h); since a single view is right only about half the
//    time (docs/vision.md), a hit is reported once a few consecutive hits agree in the world; the
//    person's arms (the receiver's beside the table) are kept out of the body check as thin parts
//    (BodyProximityParams::min_body_extent_m);
//  - None: no target; the wrist model's arm shape is kept out of the body check, and so are
//    thin parts (arms, hands).
// Candidates far from request.p_world_expected (else from this perception's own recent track
// of the target) are refused: the torso seen as an arm is not the target (expected_gate_m).
// Whatever the goal, SF_body's nearest body point (000 §3D) comes from the depth map with the
// target's masks, its zones (target, hand, expected point) and its forearm excluded.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/perception/body_proximity.h"
#include "engine/perception/fingers_in_grasp_area.h"
#include "engine/perception/perception.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/skin/load_free_hand_detector.h"
#include "engine/vision/skin/skin_carried_object_detector.h"
#include "engine/vision/surface/object_database.h"
#include "engine/vision/surface/resource_dir.h"
#include "engine/vision/surface/surface_object_detector.h"
#include "engine/vision/tracking/patch_tracker.h"
#include "engine/vision/wrist/wrist_model_detector.h"

namespace handover::perception {

struct VisionPerceptionSettings {
  vision::WristParams wrist;
  vision::SkinParams skin;
  vision::LoadFreeHandParams hand;
  vision::SurfaceParams surface;
  BodyProximityParams body;
  FingersInGraspAreaParams fingers;
  /// Run skin colour beside the wrist model on carried objects (its mask also shows fingers).
  bool skin_cross_check = true;
  /// Consecutive surface hits that must agree before one is reported (a single view's lock is
  /// right in 85–96 % of views, and its rare wrong reports scatter: docs/vision.md).
  int surface_confirm_frames = 3;
  /// How far below an object's top the pads' centre goes (GripperModel::grip_below_top_m; the
  /// runner sets it, and the gripper sizes above, from resources/robot/gripper.json).
  double grip_below_top_m = vision::kGripBelowTopM;
  /// ...agree = their world positions lie within this of the previous hit's.
  double surface_agree_m = 0.02;
  /// With request.p_world_expected: surface hits farther than this from it are not counted
  /// (a table object stays where it was seen).
  double surface_expected_gate_m = 0.25;
  /// With request.p_world_expected: carried-object and hand candidates farther than this from
  /// it are refused, and their masks are not taken for the target's. The expected point is the
  /// body tracker's hand (or the tracker's estimate that follows it), so a hand that jumps
  /// (000 Fig. 9) takes it along; what lies farther is another thing — the torso seen as a
  /// "forearm with an object", the resting arm, the table (measured in natural-giver on the
  /// way to the watch pose: false targets 0.36–0.62 m from the true object). The held object's
  /// tracking point (Eq. 5, its upper corner) lies ≤ 0.2 m from the palm the tracker follows.
  double expected_gate_m = 0.25;
  /// Without request.p_world_expected (the engine's approach gives none), the last target this
  /// perception accepted for the goal serves as the expected one for this long: close to the
  /// hand the camera is blind (Kinect < 0.4 m) and the wrist model's only foreground is the
  /// torso or the wall, whose false "object" would otherwise move the grasp point there
  /// (measured in natural-giver: 0.45 m off, 0.8 s after the object left the depth range; the
  /// blind part of the approach lasts ~5 s). The engine holds its grasp point as long and
  /// notices a hand that moves meanwhile by the body tracker, then gives an expected point again.
  double track_memory_s = 10.0;
  /// The target's masks are grown by this many pixels before the body check excludes them:
  /// silhouette edges carry mixed and noisy depth readings.
  int exclude_grow_px = 4;
  /// Mask pixels count as the target's only within this of its point: the forearm (27 cm) and
  /// the hand reach 40 cm from a held object, the torso stands ~27 cm behind it.
  double target_extent_m = 0.40;
  /// A second detector's candidate replaces the primary one only when it is this much nearer
  /// to request.p_world_expected.
  double prefer_expected_margin_m = 0.05;
  /// Skin takes over a carried object from the wrist model that tracked it within the last
  /// `detector_switch_memory_s` only when its target lies within `detector_switch_gate_m` of
  /// the wrist model's last one (see carriedObject).
  double detector_switch_memory_s = 0.5;
  double detector_switch_gate_m = 0.04;
  /// Skin's palm is refused when it lies this far on the elbow's side of the wrist model's
  /// wrist (with a glove the nearest skin is the bare forearm, its middle 15 cm from the palm's;
  /// the wrist model places its wrist within a few centimetres).
  double max_palm_behind_wrist_m = 0.06;
  /// The held-out forearm excluded from the body check beyond the wrist model's masks: a
  /// cylinder from the wrist toward the elbow. Its length stops short of the elbow (the
  /// forearm is 27 cm, sim/scenario/human_geometry.h; 000's subjects alike), where the upper
  /// arm — the body — begins; its radius is a forearm's (≤ 5 cm) plus depth noise.
  double forearm_exclude_length_m = 0.20;
  double forearm_exclude_radius_m = 0.06;
  /// ...and this far back over the wrist toward the hand.
  double forearm_exclude_behind_wrist_m = 0.04;
  /// The forearm's direction is fitted to its cross-sections when they span this much of it.
  double forearm_fit_min_span_m = 0.06;
  /// Below the depth sensor's range a held object's grasp centre is followed in colour
  /// (Percept::bearing_camera_grasp): its patch from the last frame with a 3D reading, found
  /// again about the engine's expected point when that lies nearer than `colour_track_below_m`
  /// (the wrist model's range and a margin) and the patch is at most `colour_track_memory_s` old.
  vision::PatchTrackerParams patch;
  double colour_track_below_m = 0.45;
  double colour_track_memory_s = 8.0;
  /// The patch is cut only about a reading within this of the engine's expected point.
  double colour_anchor_gate_m = 0.006;
};

class VisionPerception : public Perception {
 public:
  /// Loads the object database from `object_db_dir`: throws std::runtime_error naming the file
  /// when it is missing or broken, as the skin detectors do when the face cascade is missing.
  explicit VisionPerception(
      const std::filesystem::path& object_db_dir = vision::defaultObjectDbDir(),
      const VisionPerceptionSettings& settings = {});

  const Percept& perceive(const Request& request, const CameraFrame& frame) override;
  void reset() override;

  const VisionPerceptionSettings& settings() const { return settings_; }
  /// What the last frame's detectors gave (tests, diagnostics).
  /// The wrist model's result on the last frame, or nullptr when it did not run.
  const vision::WristDetection* wristDetection() const { return wrist_last_; }
  /// The surface detector's result on the last frame (SurfaceObject goal), or nullptr when it
  /// did not run on it (another goal, an unusable frame, an object not in the database).
  const vision::SurfaceDetection* surfaceDetection() const {
    const vision::SurfaceDetection& d = surface_.last();
    return last_goal_ == Goal::SurfaceObject && surface_.hasTarget() && d.stamp_s == out_.stamp_s &&
                   !out_.frame_invalid
               ? &d
               : nullptr;
  }
  /// The surface detector's last result, whatever it was (diagnostics).
  const vision::SurfaceDetection& surfaceDetectionAny() const { return surface_.last(); }
  /// The solid detector's regions on the last SurfaceObject frame (an untextured target).
  const std::vector<vision::SolidRegion>& surfaceRegions() const { return surface_.solidRegions(); }
  const FingersInGraspArea& fingersCheck() const { return fingers_; }
  /// The last check's window, faces and in-front pixels (diagnostics).
  const FingersWorkspace& fingersWorkspace() const { return fingers_ws_; }
  const BodyProximity& bodyProximity() const { return body_.last(); }
  /// Which detector the last percept's target came from ("wrist", "skin", "surface", "").
  const std::string& source() const { return source_; }
  /// Where the last frame's candidates were expected (request's, or this perception's own
  /// track of the target): none when any candidate was taken.
  const std::optional<Eigen::Vector3d>& expectedUsed() const { return expected_; }
  /// The last frame's body-check exclusions beyond the masks: the handover zones' centres and
  /// the forearm cylinders (seen, or remembered with the track).
  const std::vector<Eigen::Vector3d>& zoneCentres() const { return zone_centres_; }
  const std::vector<ExcludedCylinder>& excludedCylinders() const { return cylinders_; }

 private:
  // Both look for their target about expected_.
  void carriedObject(const CameraFrame& frame);
  /// The wrist model on `frame`; `arm`: it found an arm (with or without an object) where the
  /// target may be (admissible).
  const vision::WristDetection& detectWristArm(const CameraFrame& frame, bool& arm);
  /// The grasp centre in colour when the depth sensor is too near to see it (see settings).
  void colourSighting(const Request& request, const CameraFrame& frame);
  void loadFreeHand(const CameraFrame& frame);
  void surfaceObject(const Request& request, const CameraFrame& frame);
  /// `drop_thin`: without a target, arms and hands are told from the body by their thinness.
  void bodyCheck(const CameraFrame& frame, const std::optional<Eigen::Vector3d>& p_world_expected,
                 bool drop_thin);
  void setTarget(const Eigen::Vector3d& p_camera, vision::VisionStatus status,
                 const std::string& source);
  /// Marks the mask's pixels as the target's for the body check, those within reach of the
  /// target's world point only (a wrong mask must not hide the torso).
  void addToExclusion(const cv::Mat1b& mask, const CameraFrame& frame,
                      const Eigen::Vector3d& p_world_target);
  /// Skin-coloured pixels within reach of the target: the bare forearm up to the elbow.
  void excludeSkinArm(const CameraFrame& frame, const Eigen::Vector3d& p_world_target);
  /// The wrist model's hand, object and forearm masks and its forearm cylinder, when it found
  /// an arm with a hand (whatever the goal: the arm is never the body).
  /// `with_masks` false: the forearm cylinder and the hand's zone only (no target to check
  /// the masks' reach against).
  void excludeWristArm(const vision::WristDetection& w, const CameraFrame& frame,
                       bool with_masks = true);
  /// Where the pads go on a surface object (camera frame): nothing without its height.
  std::optional<Eigen::Vector3d> surfaceGraspCentre(const vision::SurfaceDetection& d,
                                                    const CameraFrame& frame) const;
  /// The pads' centre on an upright object whose top centre, footprint (long side's axis) and
  /// height are known: on the face toward the robot's base, below the top (world frame).
  Eigen::Vector3d nearFaceGrip(const Eigen::Vector3d& p_world_top_centre,
                               const Eigen::Vector3d& long_axis_world, double long_m,
                               double short_m, bool cylinder, double height_m) const;
  /// A detector's point may be the target: in front of the camera and, when the target is
  /// expected somewhere, within expected_gate_m of it. Otherwise says why in `why`.
  bool admissible(const Eigen::Vector3d& p_camera,
                  const std::optional<Eigen::Vector3d>& p_world_expected, const char* what,
                  std::string& why) const;
  /// Ranks two candidate camera-frame points by their distance to the expected world point.
  bool nearerToExpected(const Eigen::Vector3d& a_camera, const Eigen::Vector3d& b_camera,
                        const std::optional<Eigen::Vector3d>& p_world_expected) const;

  VisionPerceptionSettings settings_;
  std::shared_ptr<const vision::ObjectDatabase> database_;
  vision::WristModelDetector wrist_;
  vision::SkinCarriedObjectDetector skin_;
  vision::LoadFreeHandDetector hand_;
  vision::SurfaceObjectDetector surface_;
  BodyProximityFinder body_;

  Percept out_;
  vision::FrameClock clock_;
  Goal last_goal_ = Goal::None;
  int surface_target_id_ = -1;
  std::string source_;
  FingersInGraspArea fingers_;
  FingersWorkspace fingers_ws_;
  bool fingers_seen_ = false;  // the last cue given from a check (SF_hand), and when
  double fingers_seen_stamp_s_ = 0.0;
  cv::Mat1b held_;  // the hand and the object of the detector the target came from

  // The own track (track_memory_s): the last accepted hand or carried-object target.
  std::optional<Eigen::Vector3d> p_world_track_;
  double track_stamp_s_ = 0.0;
  std::string track_source_;                         // the detector that gave it
  std::optional<Eigen::Vector3d> expected_;          // this frame's expected target (world)
  std::optional<Eigen::Vector3d> request_expected_;  // ...as the engine gave it (not the own track)

  // Surface confirmation: consecutive hits agreeing in the world.
  int surface_agreeing_ = 0;
  Eigen::Vector3d p_world_surface_last_ = Eigen::Vector3d::Zero();

  // Per-frame buffers.
  cv::Mat1f depth_;
  cv::Mat1b hand_pixels_;  // the wrist model's hand and object (the load-free hand)
  cv::Mat1b exclude_;      // the target's pixels (SF_body)
  cv::Mat1b exclude_grown_;
  cv::Mat grow_kernel_;
  cv::Mat hsv_;
  cv::Mat1b skin_pixels_;
  std::vector<float> depths_;
  std::vector<ExcludedCylinder> cylinders_;
  struct ArmAxis3d {
    Eigen::Vector3d p_camera_wrist;
    Eigen::Vector3d dir_camera_to_elbow;
  };
  std::optional<ArmAxis3d> arm_axis_;                 // the wrist model's forearm on this frame
  std::optional<Eigen::Vector3d> p_world_hand_seen_;  // a hand seen this frame (zone centre)
  std::vector<Eigen::Vector3d> zone_centres_;         // the body check's handover zones
  std::vector<Eigen::Vector3d> hand_zones_;           // the wrist model's hand on this frame
  // The held-out arm as last seen with the target (world): excluded while the camera is too
  // near to see it, shifted with the expected target (000 §3D: the arm is not the body).
  std::vector<ExcludedCylinder> track_cylinders_;
  std::vector<Eigen::Vector3d> track_hand_zones_;
  Eigen::Vector3d p_world_track_arm_ref_ = Eigen::Vector3d::Zero();
  double track_arm_stamp_s_ = -1e9;
  std::string refused_;  // candidates refused on this frame, and why (for the reason)
  vision::GraspAreaWorkspace grasp_ws_;
  vision::PatchTracker patch_;
  double patch_stamp_s_ = -1e9;
  bool exclude_any_ = false;
  const vision::WristDetection* wrist_last_ = nullptr;
};

}  // namespace handover::perception
