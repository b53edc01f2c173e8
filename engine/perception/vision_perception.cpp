#include "engine/perception/vision_perception.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/vision/skin/hand_point.h"
#include "engine/vision/skin/skin_range.h"
#include "engine/vision/surface/upright_pose.h"

namespace handover::perception {

using vision::VisionStatus;

namespace {

/// The database is loaded once, up front: a missing or broken one is a load-time error.
std::shared_ptr<const vision::ObjectDatabase> loadDatabase(const std::filesystem::path& dir) {
  return std::make_shared<const vision::ObjectDatabase>(vision::ObjectDatabase::load(dir));
}

std::string statusText(VisionStatus s) {
  return std::string(vision::statusName(s));
}

}  // namespace

VisionPerception::VisionPerception(const std::filesystem::path& object_db_dir,
                                   const VisionPerceptionSettings& settings)
    : settings_(settings),
      database_(loadDatabase(object_db_dir)),
      wrist_(settings.wrist),
      skin_(settings.skin),
      hand_(settings.hand),
      surface_(database_, settings.surface),
      body_(settings.body) {
  const int k = 2 * std::max(0, settings_.exclude_grow_px) + 1;
  grow_kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
}

void VisionPerception::reset() {
  skin_.reset();
  hand_.reset();
  surface_.reset();
  clock_.reset();
  surface_agreeing_ = 0;
  surface_target_id_ = -1;
  patch_.reset();
  p_world_track_.reset();
  track_cylinders_.clear();
  track_hand_zones_.clear();
  fingers_seen_ = false;
}

const Percept& VisionPerception::perceive(const Request& request, const CameraFrame& frame) {
  out_.stamp_s = frame.stamp_s;
  out_.T_world_camera = frame.T_world_camera;
  out_.packet.p_camera_target.setZero();
  out_.packet.status = VisionStatus::Lost;
  out_.packet.time_dif_s = clock_.tick(frame.stamp_s);  // 000 Eq. 1: every frame counts
  out_.reason.clear();
  out_.graspable.reset();
  out_.p_camera_grasp_centre.reset();
  out_.object_width_m.reset();
  out_.fingers_in_grasp_area.reset();
  out_.p_world_nearest_body.reset();
  out_.frame_invalid = false;
  source_.clear();
  fingers_ = FingersInGraspArea{};
  wrist_last_ = nullptr;
  exclude_any_ = false;
  cylinders_.clear();
  hand_zones_.clear();
  arm_axis_.reset();
  p_world_hand_seen_.reset();
  refused_.clear();
  out_.bearing_camera_grasp.reset();
  if (request.goal != last_goal_) {  // a new target: no confirmation or track carries over
    patch_.reset();
    fingers_seen_ = false;
    surface_agreeing_ = 0;
    p_world_track_.reset();
    track_cylinders_.clear();
    track_hand_zones_.clear();
    last_goal_ = request.goal;
  }
  // Where the hand (or what it holds) should be: the engine's belief, else this perception's
  // own recent track of it.
  expected_ = request.p_world_expected;
  if (expected_ && !expected_->allFinite())
    expected_.reset();
  request_expected_ = expected_;
  const bool in_hand = request.goal == Goal::CarriedObject || request.goal == Goal::LoadFreeHand;
  if (in_hand && !expected_ && p_world_track_ &&
      frame.stamp_s - track_stamp_s_ <= settings_.track_memory_s)
    expected_ = p_world_track_;

  // The frame first (every detector does the same; this names the problem once for the engine).
  // The surface task can do without depth; everything else (and SF_body) needs it.
  const bool needs_depth = request.goal != Goal::SurfaceObject;
  std::string why =
      vision::checkFrame(frame, needs_depth ? vision::FrameNeeds::Depth : vision::FrameNeeds::Rgb);
  bool has_depth = false;
  if (why.empty()) {
    has_depth = vision::checkFrame(frame, vision::FrameNeeds::Depth).empty() &&
                vision::sanitizeDepth(frame.depth_m, depth_) > 0;
    if (needs_depth && !has_depth)
      why = "depth has no valid reading";
  }
  if (!why.empty()) {
    out_.frame_invalid = true;
    out_.packet.status = VisionStatus::InvalidInput;
    out_.reason = why;
    return out_;
  }
  if (has_depth) {
    exclude_.create(depth_.size());
    exclude_.setTo(0);
  }

  switch (request.goal) {
    case Goal::None:
      out_.reason = "nothing requested";
      // Carrying or going home the robot may pass the person's lowered arm: an arm is not the
      // body (the truth mode's body is torso and head). Only the arm's narrow shape is
      // excluded, not the wrist model's masks: a torso taken for an arm must stay in view.
      if (has_depth) {
        const vision::WristDetection& w = wrist_.detect(frame);
        wrist_last_ = &w;
        excludeWristArm(w, frame, /*with_masks=*/false);
      }
      break;
    case Goal::CarriedObject:
      carriedObject(frame);
      break;
    case Goal::LoadFreeHand:
      loadFreeHand(frame);
      break;
    case Goal::SurfaceObject:
      // The person's arm beside the table (the receiver waits with it held forward, 0.42 m
      // from the table view's camera in natural-receiver) is not the body either: as with no
      // goal, the wrist model's arm shape only (3.5 ms beside SIFT's 5–80 ms).
      if (has_depth) {
        const vision::WristDetection& w = wrist_.detect(frame);
        wrist_last_ = &w;
        excludeWristArm(w, frame, /*with_masks=*/false);
      }
      surfaceObject(request, frame);
      break;
  }
  if (in_hand && vision::hasTarget(out_.packet.status)) {
    p_world_track_ = frame.T_world_camera * out_.packet.p_camera_target;
    track_stamp_s_ = frame.stamp_s;
    track_source_ = source_;
    if (!cylinders_.empty() || !hand_zones_.empty()) {
      track_cylinders_ = cylinders_;
      track_hand_zones_ = hand_zones_;
      p_world_track_arm_ref_ = *p_world_track_;
      track_arm_stamp_s_ = frame.stamp_s;
    }
  }
  colourSighting(request, frame);
  // Without a target in a hand (nothing requested, or an object on the table) no detector's
  // masks exclude the person's arms: they are told from the body by their thinness. Measured
  // in natural-receiver: from the table view the receiver's forearm, held forward beside the
  // table, lies 0.42 m from the camera, the torso 0.50 m.
  if (has_depth)
    bodyCheck(frame, in_hand ? expected_ : request.p_world_expected, /*drop_thin=*/!in_hand);
  return out_;
}

void VisionPerception::colourSighting(const Request& request, const CameraFrame& frame) {
  if (request.goal != Goal::CarriedObject)
    return;
  if (vision::hasTarget(out_.packet.status)) {
    // Re-anchored only on a reading near the point the engine aims at (the mean of its recent
    // sightings): a single reading is ~1 cm off in vision, and the lines of sight would carry
    // that frame's error onto the grasp (measured in natural-giver: two fists, then timeout).
    if (!out_.p_camera_grasp_centre)
      return;
    const Eigen::Vector3d& p_camera = *out_.p_camera_grasp_centre;
    const bool near_mean = !request.p_world_expected ||
                           (frame.T_world_camera * p_camera - *request.p_world_expected).norm() <=
                               settings_.colour_anchor_gate_m;
    if (near_mean && patch_.anchor(frame.bgr, depth_, frame.intrinsics, p_camera))
      patch_stamp_s_ = frame.stamp_s;
    return;
  }
  if (!request.p_world_expected || !patch_.anchored() ||
      frame.stamp_s - patch_stamp_s_ > settings_.colour_track_memory_s)
    return;
  const Eigen::Vector3d p_camera = frame.T_world_camera.inverse() * *request.p_world_expected;
  if (p_camera.z() > settings_.colour_track_below_m)
    return;
  if (const auto seen = patch_.track(frame.bgr, frame.intrinsics, p_camera))
    out_.bearing_camera_grasp = seen->bearing_camera;
}

void VisionPerception::setTarget(const Eigen::Vector3d& p_camera, VisionStatus status,
                                 const std::string& source) {
  out_.packet.p_camera_target = p_camera;
  out_.packet.status = status;
  out_.reason.clear();
  source_ = source;
}

bool VisionPerception::admissible(const Eigen::Vector3d& p_camera,
                                  const std::optional<Eigen::Vector3d>& p_world_expected,
                                  const char* what, std::string& why) const {
  if (!p_camera.allFinite() || !(p_camera.z() > 0.0)) {
    why += std::string("; ") + what + "'s point is not in front of the camera";
    return false;
  }
  if (!p_world_expected)
    return true;
  const double d = (out_.T_world_camera * p_camera - *p_world_expected).norm();
  if (d <= settings_.expected_gate_m)
    return true;
  char text[160];
  std::snprintf(text, sizeof text,
                "; %s's candidate refused: %.2f m from the expected target (> %.2f m)", what, d,
                settings_.expected_gate_m);
  why += text;
  return false;
}

bool VisionPerception::nearerToExpected(
    const Eigen::Vector3d& a_camera, const Eigen::Vector3d& b_camera,
    const std::optional<Eigen::Vector3d>& p_world_expected) const {
  if (!p_world_expected)
    return false;
  const Eigen::Isometry3d& T = out_.T_world_camera;
  const double da = (T * a_camera - *p_world_expected).norm();
  const double db = (T * b_camera - *p_world_expected).norm();
  return da + settings_.prefer_expected_margin_m < db;
}

void VisionPerception::addToExclusion(const cv::Mat1b& mask, const CameraFrame& frame,
                                      const Eigen::Vector3d& p_world_target) {
  if (mask.size() != exclude_.size())
    return;
  const Eigen::Vector3d p_camera_target = frame.T_world_camera.inverse() * p_world_target;
  const double r2 = settings_.target_extent_m * settings_.target_extent_m;
  const CameraIntrinsics& K = frame.intrinsics;
  for (int v = 0; v < mask.rows; ++v) {
    const unsigned char* m = mask[v];
    const float* z = depth_[v];
    unsigned char* e = exclude_[v];
    for (int u = 0; u < mask.cols; ++u) {
      if (m[u] == 0 || e[u] != 0)
        continue;
      // No reading: nothing the body check would see there anyway; mark it (cheap and safe).
      if (z[u] <= 0.f || (K.backproject(u, v, z[u]) - p_camera_target).squaredNorm() < r2)
        e[u] = 255;
    }
  }
  exclude_any_ = true;
}

void VisionPerception::excludeWristArm(const vision::WristDetection& w, const CameraFrame& frame,
                                       bool with_masks) {
  if (w.packet.status != VisionStatus::HandOnly && w.packet.status != VisionStatus::ObjectSegmented)
    return;
  const Eigen::Isometry3d& T = frame.T_world_camera;
  if (with_masks) {
    const Eigen::Vector3d p_world_point = T * w.packet.p_camera_target;
    if (!p_world_hand_seen_)
      p_world_hand_seen_ = p_world_point;
    addToExclusion(w.object_mask, frame, p_world_point);
    addToExclusion(w.hand_mask, frame, p_world_point);
    addToExclusion(w.forearm_mask, frame, p_world_point);
  }

  // The forearm's axis in 3D through the centres of the forearm's cross-sections (half
  // resolution). A section's depth is the mean of its visible surface, which faces the camera:
  // the axis of a round arm lies ~0.4 of its width deeper (a half-cylinder's mean depth is
  // 0.21 r behind its nearest point, the axis r). Its direction is the sections' principal
  // axis when they span enough of the forearm, else from the hand's middle through their mean
  // (they may cover only the wrist end).
  const std::vector<vision::ArmSection>& sections = wrist_.scanner().sections();
  const int wrist = wrist_.wristSection(), begin = wrist_.scanner().forearmBegin();
  if (wrist < 0 || begin < 0 || begin > wrist || wrist >= static_cast<int>(sections.size()))
    return;
  CameraIntrinsics K2 = frame.intrinsics;  // as the wrist model halves it
  K2.fx /= 2;
  K2.fy /= 2;
  K2.cx = (K2.cx - 0.5) / 2;
  K2.cy = (K2.cy - 0.5) / 2;
  const auto surface = [&](const vision::ArmSection& a) {
    const cv::Point2f c = a.centre();
    return K2.backproject(c.x, c.y, a.depth_m);
  };
  const auto centre = [&](const vision::ArmSection& a) {
    const cv::Point2f c = a.centre();
    return K2.backproject(c.x, c.y, a.depth_m + 0.4 * std::min(a.width_m, 0.12));
  };
  Eigen::Vector3d surface_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d forearm_mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  int n = 0;
  for (int i = begin; i <= wrist; ++i) {
    if (sections[i].depth_m > 0.0) {
      const Eigen::Vector3d p = centre(sections[i]);
      surface_mean += surface(sections[i]);
      forearm_mean += p;
      second_moment += p * p.transpose();
      ++n;
    }
  }
  const vision::HandPoint hand =
      vision::handMiddlePoint(w.hand_mask, depth_, {0, 0}, frame.intrinsics, depths_);
  if (hand.valid)
    hand_zones_.push_back(T * hand.p_camera);
  if (n == 0 || !hand.valid || !(sections[wrist].depth_m > 0.0))
    return;
  forearm_mean /= n;
  surface_mean /= n;
  Eigen::Vector3d dir = surface_mean - hand.p_camera;
  if (dir.norm() < 0.01)
    return;
  dir.normalize();
  // Skin's palm is judged against the surface points and the hand's direction: measured on
  // natural-receiver with a glove, the fitted axis below refuses less of skin's forearm "palm".
  arm_axis_ = ArmAxis3d{surface(sections[wrist]), dir};
  dir = forearm_mean - hand.p_camera;
  if (dir.norm() < 0.01)
    return;
  dir.normalize();
  if (n >= 3) {
    const Eigen::Matrix3d covariance = second_moment / n - forearm_mean * forearm_mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
    // Spread along the principal axis: sd of a uniform run of length L is L/√12.
    const double length = std::sqrt(std::max(0.0, eig.eigenvalues()(2)) * 12.0);
    if (length >= settings_.forearm_fit_min_span_m) {
      Eigen::Vector3d axis = eig.eigenvectors().col(2);
      if (axis.dot(dir) < 0.0)
        axis = -axis;  // toward the elbow, away from the hand
      dir = axis;
    }
  }
  const Eigen::Vector3d p_camera_wrist = centre(sections[wrist]);
  ExcludedCylinder c;
  c.p_world_begin = T * (p_camera_wrist - settings_.forearm_exclude_behind_wrist_m * dir);
  c.p_world_end = T * (p_camera_wrist + settings_.forearm_exclude_length_m * dir);
  c.radius_m = settings_.forearm_exclude_radius_m;
  cylinders_.push_back(c);
}

void VisionPerception::excludeSkinArm(const CameraFrame& frame,
                                      const Eigen::Vector3d& p_world_target) {
  // The held-out forearm is bare skin (000 Fig. 4), and the detectors' masks stop at their
  // depth band, short of the elbow: skin-coloured pixels (000 Eq. 2's general range) within
  // the arm's reach of the target are the arm. Only called where colour has just worked.
  cv::cvtColor(frame.bgr, hsv_, cv::COLOR_BGR2HSV);
  const vision::SkinRange range = vision::generalSkinRange();
  cv::inRange(hsv_, range.lo, range.hi, skin_pixels_);
  addToExclusion(skin_pixels_, frame, p_world_target);
}

const vision::WristDetection& VisionPerception::detectWristArm(const CameraFrame& frame,
                                                               bool& arm) {
  const vision::WristDetection& w = wrist_.detect(frame);
  wrist_last_ = &w;
  // A candidate far from where the target is expected is something else (the torso taken for
  // an arm, the resting arm): neither the target nor to be excluded from the body check.
  arm = (w.packet.status == VisionStatus::HandOnly ||
         w.packet.status == VisionStatus::ObjectSegmented) &&
        admissible(w.packet.p_camera_target, expected_, "wrist model", refused_);
  return w;
}

void VisionPerception::carriedObject(const CameraFrame& frame) {
  const std::optional<Eigen::Vector3d>& expected = expected_;
  bool w_arm = false;
  const vision::WristDetection& w = detectWristArm(frame, w_arm);
  const bool w_ok = w_arm && w.packet.status == VisionStatus::ObjectSegmented;
  const vision::CarriedObjectDetection* s = nullptr;
  if ((settings_.skin_cross_check || !w_ok) &&
      vision::checkFrame(frame, vision::FrameNeeds::RgbAndDepth).empty())
    s = &skin_.detect(frame);
  const bool s_hand = s != nullptr && s->found() &&
                      admissible(s->packet.p_camera_target, expected, "skin", refused_);
  bool s_ok = s_hand && s->packet.status == VisionStatus::ObjectSegmented;
  // Skin taking over from the wrist model (which lost the arm, at the Kinect's 0.4 m) must
  // continue its target: colour is the weaker cue (a glove, a skin-coloured object), and a
  // candidate that jumps is another part of the arm (gloved-giver: the bare forearm by the
  // glove, 5 cm from the block the wrist model held). The engine carries the last target
  // through the blind part of the approach instead.
  if (s_ok && !w_ok && p_world_track_ && track_source_ == "wrist" &&
      frame.stamp_s - track_stamp_s_ <= settings_.detector_switch_memory_s) {
    const double d = (frame.T_world_camera * s->packet.p_camera_target - *p_world_track_).norm();
    if (d > settings_.detector_switch_gate_m) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "; skin's candidate refused: %.3f m from the wrist model's target of %.2f s "
                    "ago (> %.3f m)",
                    d, frame.stamp_s - track_stamp_s_, settings_.detector_switch_gate_m);
      refused_ += text;
      s_ok = false;
    }
  }

  // The arm is never the body, whether or not an object is found in its hand.
  if (w_arm)
    excludeWristArm(w, frame);
  if (s_hand) {
    const Eigen::Vector3d p_world_point = frame.T_world_camera * s->packet.p_camera_target;
    if (!p_world_hand_seen_)
      p_world_hand_seen_ = p_world_point;
    addToExclusion(s->object_mask, frame, p_world_point);
    addToExclusion(s->hand_mask, frame, p_world_point);
    excludeSkinArm(frame, p_world_point);
  }

  // The wrist model is the primary (000 §3A: it does not depend on colour); skin replaces it
  // when it fails, or when it is clearly nearer to where the target was believed to be.
  const vision::GraspArea* grasp = nullptr;
  if (w_ok &&
      !(s_ok && nearerToExpected(s->packet.p_camera_target, w.packet.p_camera_target, expected))) {
    setTarget(w.packet.p_camera_target, VisionStatus::ObjectSegmented, "wrist");
    grasp = &w.grasp;
  } else if (s_ok) {
    setTarget(s->packet.p_camera_target, VisionStatus::ObjectSegmented, "skin");
    grasp = &s->grasp;
  } else {
    out_.reason =
        "no carried object: wrist model " + statusText(w.packet.status) + " (" + w.reason + ")";
    if (s != nullptr)
      out_.reason += "; skin " + statusText(s->packet.status) + " (" + s->reason + ")";
    out_.reason += refused_;
    return;
  }

  // Eq. 4: graspable, and the width that decided it (the band's when there is one).
  out_.graspable = grasp->graspable;
  const double width = grasp->graspable ? grasp->width_m : grasp->object_width_m;
  if (width > 0.0)
    out_.object_width_m = width;

  // Where the pads go: grip_below_top_m below the object's top (as on the table and in the
  // truth perception), not GA's centre, which lies as low as GA reaches — onto the hand below
  // a short object (measured on the 9–11.5 cm cup, mug and can: GA's centre up to 2.5 cm under
  // the true grasp point, the pads' band over the giver's top finger).
  if (grasp == &w.grasp)
    cv::bitwise_or(w.object_mask, w.hand_mask, held_);
  else
    cv::bitwise_or(s->object_mask, s->hand_mask, held_);
  const std::optional<Eigen::Vector3d> p_camera_grip = heldGraspPoint(
      *grasp, held_, depth_, frame.intrinsics, frame.T_world_camera, settings_.fingers);
  if (!p_camera_grip)
    return;
  out_.p_camera_grasp_centre = *p_camera_grip;
  // SF_hand: fingers across the pads' band, by depth (fingers_in_grasp_area.h).
  fingers_ = checkFingersInGraspArea(*grasp, *p_camera_grip, held_, depth_, frame.intrinsics,
                                     frame.T_world_camera, fingers_ws_, settings_.fingers);
  // The cue is about where the pads will close only when this frame's grasp point is where
  // the engine expects it (its grasp point in the approach, its last sighting while tracking):
  // farther than the pads' height, the band checked and the band the pads close on do not
  // overlap — this frame's "object" is another part of the hand (measured on the 4.5–5 cm
  // pill bottle and spice jar at 0.45–0.5 m: the wrist model's object on the fingers, 3–13 cm
  // off, its band "covered"). It then says nothing either way. (Only against the engine's
  // point: this perception's own track is Eq. 5's corner, not a grasp point.)
  if (request_expected_) {
    fingers_.offset_m = (frame.T_world_camera * *p_camera_grip - *request_expected_).norm();
    fingers_.off_target = fingers_.offset_m > settings_.fingers.pad_depth_m;
  }
  if (fingers_.known && !fingers_.off_target) {
    out_.fingers_in_grasp_area = fingers_.fingers;
    fingers_seen_ = fingers_.fingers;
    fingers_seen_stamp_s_ = frame.stamp_s;
  } else if (fingers_seen_ && frame.stamp_s - fingers_seen_stamp_s_ <= settings_.track_memory_s) {
    // Fingers were across the grasp area when last they could be seen there: they still are,
    // until a frame shows otherwise. The last frames before the depth sensor's range ends are
    // the ones that cannot (fingers_in_grasp_area.h: min_depth_range_m), and the engine holds
    // the cue only for a second of sightings.
    out_.fingers_in_grasp_area = true;
  }
  // Fingers across the object hide its grasp area, and Eq. 4 measures them with it (measured on
  // the 7 cm cyan cup with fingers across: the wrist model's object took in the fingers and the
  // hand beside, 8.8–9.1 cm wide against Grip_width's 9 cm, "not graspable" in 4 of 9 views):
  // it cannot tell the object's graspability; SF_hand tells why not to close. (This frame's GA,
  // whether or not it is where the engine expects its target.)
  if (fingers_.known && fingers_.fingers)
    out_.graspable.reset();
}

std::optional<Eigen::Vector3d> VisionPerception::surfaceGraspCentre(
    const vision::SurfaceDetection& d, const CameraFrame& frame) const {
  // The object's height from the database: a box's three faces, a cylinder's label.
  const vision::ObjectEntry* entry = database_->find(std::to_string(d.object_id));
  if (entry == nullptr)
    return std::nullopt;
  const Eigen::Isometry3d& T = frame.T_world_camera;
  if (d.solid) {
    // The solid detector's top centre and footprint axes; the sides from the database (the
    // object is known once it fits), a cylinder's radius.
    const vision::SurfaceDetection::Solid& s = *d.solid;
    const Eigen::Vector3d long_axis = T.linear() * s.long_axis_camera;
    const double long_m =
        entry->solid ? std::max(entry->solid->size_m.x(), entry->solid->size_m.y()) : s.long_side_m;
    const double short_m = entry->solid
                               ? std::min(entry->solid->size_m.x(), entry->solid->size_m.y())
                               : s.short_side_m;
    return T.inverse() * nearFaceGrip(T * s.p_camera_top_centre, long_axis, long_m, short_m,
                                      s.cylinder, s.height_m);
  }
  std::optional<double> height_m;
  double radius_m = 0.0;
  const std::optional<Eigen::Vector3d> box = vision::boxSizeOf(*entry);
  if (box)
    height_m = box->z();
  for (const vision::ObjectView& v : entry->views) {
    if (v.radius_m > 0.0 && v.height_m > 0.0) {
      radius_m = v.radius_m;
      if (!height_m)
        height_m = v.height_m;
    }
  }
  if (!height_m)
    return std::nullopt;
  if (box && !d.on_axis && (d.face == "top" || d.face == "end" || d.face == "side")) {
    // A box's matched face and θz give the whole box: its x axis's yaw is θz + π/2 for the top
    // and end views (their image x is the object's −y), θz for the side (sim/tools/
    // render_object_images.cpp), modulo π as the prints repeat on opposite faces. The pads go
    // on the face toward the robot's base, whichever face matched: the top's centre is the
    // box's axis, and a grip there went in half the box too deep (the shoe box's 15 cm).
    const double yaw_x = d.face == "side" ? d.theta_z_rad : d.theta_z_rad + 0.5 * std::numbers::pi;
    const Eigen::Vector3d x_axis(std::cos(yaw_x), std::sin(yaw_x), 0.0);
    const Eigen::Vector3d y_axis(-x_axis.y(), x_axis.x(), 0.0);
    Eigen::Vector3d p_world_top = T * d.p_camera_centre;
    if (d.face != "top") {
      // The matched side's centre at mid-height: back across the box to its axis, then up.
      const Eigen::Vector3d& n = d.face == "end" ? x_axis : y_axis;
      const double half_n = 0.5 * (d.face == "end" ? box->x() : box->y());
      Eigen::Vector3d to_camera = T.translation() - p_world_top;
      to_camera.z() = 0.0;
      const Eigen::Vector3d n_out = n.dot(to_camera) >= 0.0 ? n : Eigen::Vector3d(-n);
      Eigen::Vector3d radial = p_world_top;
      radial.z() = 0.0;
      // The face toward the robot's base is where the pads go: its centre, as seen, stays.
      if (radial.norm() > 1e-6 &&
          -n_out.dot(radial.normalized()) > std::cos(std::numbers::pi / 4)) {
        const double rise_m = std::max(0.0, *height_m / 2 - settings_.grip_below_top_m);
        return d.p_camera_centre + T.linear().transpose() * Eigen::Vector3d(0.0, 0.0, rise_m);
      }
      p_world_top += -half_n * n_out + Eigen::Vector3d(0.0, 0.0, *height_m / 2);
    }
    const bool x_longer = box->x() >= box->y();
    return T.inverse() * nearFaceGrip(p_world_top, x_longer ? x_axis : y_axis,
                                      std::max(box->x(), box->y()), std::min(box->x(), box->y()),
                                      false, *height_m);
  }
  // The pads' centre grip_below_top_m below the top: the detector's point is the matched
  // face's centre, at mid-height on a side (or a label), on the top for a top.
  const double below_top_m = settings_.grip_below_top_m;
  const double rise_m = d.face == "top" ? -below_top_m : std::max(0.0, *height_m / 2 - below_top_m);
  const Eigen::Matrix3d R_camera_world = T.linear().transpose();
  Eigen::Vector3d p = d.p_camera_centre + R_camera_world * Eigen::Vector3d(0.0, 0.0, rise_m);
  // A label's point is the cylinder's axis; the pads go in from its near side, which faces
  // the robot's base (the table pick comes radially, as pickPose does): one radius toward it.
  if (d.on_axis && radius_m > 0.0) {
    Eigen::Vector3d radial = T * p;
    radial.z() = 0.0;
    if (radial.norm() > 1e-6)
      p -= R_camera_world * (radius_m * radial.normalized());
  }
  return p;
}

Eigen::Vector3d VisionPerception::nearFaceGrip(const Eigen::Vector3d& p_world_top_centre,
                                               const Eigen::Vector3d& long_axis_world,
                                               double long_m, double short_m, bool cylinder,
                                               double height_m) const {
  // As the pick comes: radially from the robot's base (pickPose), the tool level. The pads'
  // centre goes on the near face, where the engine's grasp depth is counted from (gripper.json:
  // grasp_depth_m past the near face), grip_below_top_m below the top (or at mid-height on an
  // object lower than twice that) — as the truth perception's grasp centre.
  Eigen::Vector3d radial(p_world_top_centre.x(), p_world_top_centre.y(), 0.0);
  if (radial.norm() < 1e-6)
    radial = Eigen::Vector3d::UnitX();
  radial.normalize();
  double toward_base_m = 0.5 * short_m;  // a cylinder's radius
  if (!cylinder) {
    Eigen::Vector3d a(long_axis_world.x(), long_axis_world.y(), 0.0);
    const double c = a.norm() > 1e-9 ? std::abs(radial.dot(a.normalized())) : 1.0;
    toward_base_m = 0.5 * (c * long_m + std::sqrt(std::max(0.0, 1.0 - c * c)) * short_m);
  }
  const double below_top_m = std::min(settings_.grip_below_top_m, 0.5 * height_m);
  return p_world_top_centre - toward_base_m * radial - below_top_m * Eigen::Vector3d::UnitZ();
}

void VisionPerception::loadFreeHand(const CameraFrame& frame) {
  // Both run: skin gives the open palm (002), the wrist model the hand where colour fails and
  // the forearm, which the body check must not take for the body.
  const std::optional<Eigen::Vector3d>& expected = expected_;
  bool w_arm = false;
  const vision::WristDetection& w = detectWristArm(frame, w_arm);
  if (w_arm)
    excludeWristArm(w, frame);
  const vision::HandDetection* h = nullptr;
  if (vision::checkFrame(frame, vision::FrameNeeds::RgbAndDepth).empty())
    h = &hand_.detect(frame);
  const bool h_ok = h != nullptr && h->packet.status == VisionStatus::HandOnly &&
                    admissible(h->packet.p_camera_target, expected, "skin", refused_);
  // The wrist model's hand: the middle of what lies beyond its wrist at its median depth (as
  // the skin detector's palm point). The hand to receive is empty by the task's premise, so
  // an "object" the wrist model splits off is a part of the hand.
  vision::HandPoint wp;
  if (w_arm) {
    if (w.packet.status == VisionStatus::ObjectSegmented)
      cv::bitwise_or(w.hand_mask, w.object_mask, hand_pixels_);
    else
      w.hand_mask.copyTo(hand_pixels_);
    wp = vision::handMiddlePoint(hand_pixels_, depth_, {0, 0}, frame.intrinsics, depths_);
    if (wp.valid && !admissible(wp.p_camera, expected, "wrist model's hand", refused_))
      wp.valid = false;
  }
  // Skin colour finds the nearest skin: with a glove that is the bare forearm. Where the wrist
  // model found the arm, a "palm" on the elbow's side of its wrist is refused.
  bool h_on_forearm = false;
  if (h_ok && arm_axis_) {
    const double along =
        (h->packet.p_camera_target - arm_axis_->p_camera_wrist).dot(arm_axis_->dir_camera_to_elbow);
    h_on_forearm = along > settings_.max_palm_behind_wrist_m;
  }

  if (h_ok && !h_on_forearm &&
      !(wp.valid && nearerToExpected(wp.p_camera, h->packet.p_camera_target, expected))) {
    setTarget(h->packet.p_camera_target, VisionStatus::HandOnly, "skin");
  } else if (wp.valid) {
    setTarget(wp.p_camera, VisionStatus::HandOnly, "wrist");
  } else {
    out_.reason =
        "no load-free hand: wrist model " + statusText(w.packet.status) + " (" + w.reason + ")";
    if (h != nullptr)
      out_.reason += "; skin " + statusText(h->packet.status) + " (" + h->reason + ")";
    if (h_on_forearm)
      out_.reason += "; skin's hand lies on the forearm";
    out_.reason += refused_;
    return;
  }
  if (h_ok && !h_on_forearm) {
    const Eigen::Vector3d p_world_hand = frame.T_world_camera * h->packet.p_camera_target;
    addToExclusion(h->hand_mask, frame, p_world_hand);
    excludeSkinArm(frame, p_world_hand);
  }
}

void VisionPerception::surfaceObject(const Request& request, const CameraFrame& frame) {
  if (request.object_id < 0) {
    out_.reason = "no object id requested";
    return;
  }
  if (request.object_id != surface_target_id_) {
    surface_target_id_ = request.object_id;
    surface_agreeing_ = 0;
    try {
      surface_.setTarget(std::to_string(request.object_id));
    } catch (const std::invalid_argument&) {
      surface_.reset();
    }
  }
  const vision::ObjectEntry* entry = database_->find(std::to_string(request.object_id));
  if (entry == nullptr) {
    out_.reason = "object " + std::to_string(request.object_id) + " is not in the database";
    return;
  }
  const vision::SurfaceDetection& d = surface_.detect(frame);
  if (d.packet.status != VisionStatus::ObjectOnSurface || !d.has_position ||
      d.object_id != request.object_id) {
    surface_agreeing_ = 0;
    out_.reason = "surface object " + std::to_string(request.object_id) + ": " +
                  statusText(d.packet.status) + " (" + d.reason + ")";
    return;
  }
  const Eigen::Vector3d p_world = frame.T_world_camera * d.p_camera_centre;
  // Hits agree by where the pads would go: the SIFT views' face centres and the solid's top
  // centre are different points of one object (a printed object is found by either).
  const std::optional<Eigen::Vector3d> p_grip = surfaceGraspCentre(d, frame);
  const Eigen::Vector3d p_world_agree =
      frame.T_world_camera * (p_grip ? *p_grip : d.p_camera_centre);
  if (request.p_world_expected &&
      (p_world - *request.p_world_expected).norm() > settings_.surface_expected_gate_m) {
    surface_agreeing_ = 0;
    out_.reason = "surface hit ignored: too far from the expected place";
    return;
  }
  const bool agrees = surface_agreeing_ > 0 &&
                      (p_world_agree - p_world_surface_last_).norm() <= settings_.surface_agree_m;
  surface_agreeing_ = agrees ? surface_agreeing_ + 1 : 1;
  p_world_surface_last_ = p_world_agree;
  if (!depth_.empty() && d.mask.size() == depth_.size())
    addToExclusion(d.mask, frame, p_world);
  if (surface_agreeing_ < settings_.surface_confirm_frames) {
    out_.reason = "surface hit not yet confirmed (" + std::to_string(surface_agreeing_) + " of " +
                  std::to_string(settings_.surface_confirm_frames) + " agreeing frames)";
    return;
  }
  setTarget(d.p_camera_centre, VisionStatus::ObjectOnSurface, "surface");
  if (p_grip)
    out_.p_camera_grasp_centre = *p_grip;
  // Eq. 4 (common to both tasks, 000 Fig. 3 and 7). On a measured solid: its width across the
  // fingers — the footprint across the radial pick — and its height above the table, in metres
  // (the outline seen obliquely from the table view adds the top face to the rows: the 3.5 cm
  // soap bar's would be "taller" than Grip_height).
  if (d.solid) {
    const Eigen::Isometry3d& T = frame.T_world_camera;
    const Eigen::Vector3d p_world_top = T * d.solid->p_camera_top_centre;
    Eigen::Vector3d radial(p_world_top.x(), p_world_top.y(), 0.0);
    Eigen::Vector3d long_axis = T.linear() * d.solid->long_axis_camera;
    long_axis.z() = 0.0;
    if (radial.norm() > 1e-6 && long_axis.norm() > 1e-6) {
      const double s = std::abs(radial.normalized().cross(long_axis.normalized()).z());
      const double across_m =
          d.solid->cylinder ? d.solid->short_side_m
                            : s * d.solid->long_side_m +
                                  std::sqrt(std::max(0.0, 1.0 - s * s)) * d.solid->short_side_m;
      const vision::GripperGeometry& g = settings_.wrist.gripper;
      out_.graspable = across_m < g.grip_width_m && d.solid->height_m >= g.grip_height_m;
      out_.object_width_m = across_m;
    }
  } else if (!depth_.empty() && d.mask.size() == depth_.size()) {
    const vision::GraspArea ga = vision::measureGraspArea(d.mask, depth_, frame.intrinsics,
                                                          settings_.wrist.gripper, grasp_ws_);
    if (ga.object_width_m > 0.0) {
      out_.graspable = ga.graspable;
      out_.object_width_m = ga.graspable ? ga.width_m : ga.object_width_m;
    }
  }
}

void VisionPerception::bodyCheck(const CameraFrame& frame,
                                 const std::optional<Eigen::Vector3d>& p_world_expected,
                                 bool drop_thin) {
  // The handover zone sits on the target seen now, on the hand seen holding it, and where the
  // target was expected (the body tracker's hand): the palm lies 10–15 cm below a held
  // object's tracking point, and a frame may miss the hand that the tracker still follows.
  // None of them holds the torso (~0.3 m behind the palm, also when leaning in).
  zone_centres_.clear();
  if (vision::hasTarget(out_.packet.status))
    zone_centres_.push_back(frame.T_world_camera * out_.packet.p_camera_target);
  if (p_world_hand_seen_)
    zone_centres_.push_back(*p_world_hand_seen_);
  if (p_world_expected && p_world_expected->allFinite())
    zone_centres_.push_back(*p_world_expected);
  // The arm not seen on this frame (too near, cut by the image border): where it was, moved
  // along with the expected target.
  const bool arm_seen = !cylinders_.empty() || !hand_zones_.empty();
  if (!arm_seen && p_world_expected && p_world_expected->allFinite() &&
      frame.stamp_s - track_arm_stamp_s_ <= settings_.track_memory_s &&
      (!track_cylinders_.empty() || !track_hand_zones_.empty())) {
    const Eigen::Vector3d shift = *p_world_expected - p_world_track_arm_ref_;
    if (shift.norm() <= settings_.expected_gate_m) {
      for (const ExcludedCylinder& c : track_cylinders_) {
        ExcludedCylinder moved = c;
        moved.p_world_begin += shift;
        moved.p_world_end += shift;
        cylinders_.push_back(moved);
      }
      for (const Eigen::Vector3d& z : track_hand_zones_)
        hand_zones_.push_back(z + shift);
    }
  }
  const cv::Mat1b* exclude = nullptr;
  if (exclude_any_) {
    cv::dilate(exclude_, exclude_grown_, grow_kernel_);
    exclude = &exclude_grown_;
  }
  // The hand beyond the wrist: its middle is a zone centre too (the hand is ~18 cm long).
  zone_centres_.insert(zone_centres_.end(), hand_zones_.begin(), hand_zones_.end());
  const BodyProximity& b = body_.find(depth_, frame.intrinsics, frame.T_world_camera,
                                      std::span<const Eigen::Vector3d>(zone_centres_),
                                      exclude != nullptr ? *exclude : cv::Mat1b(), cylinders_,
                                      /*drop_thin_parts=*/drop_thin);
  if (b.found)
    out_.p_world_nearest_body = b.p_world;
}

}  // namespace handover::perception
