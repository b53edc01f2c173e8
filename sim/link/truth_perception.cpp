#include "sim/link/truth_perception.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace handover::sim {
namespace {

constexpr double kGripHeightM = 0.05;  // pads' length along the tool axis (arm_params.h)

}  // namespace

Eigen::Vector3d trueGraspCentre(const SimObject& object, const Eigen::Vector3d& approach_in) {
  Eigen::Vector3d approach = approach_in;
  approach.z() = 0.0;
  approach.normalize();
  const Eigen::Isometry3d T = object.T_world_object();
  const Eigen::Vector3d half = object.spec().halfExtents();
  // The object's extent along the approach, from its centre.
  double near = 0.0;
  if (object.spec().shape == ObjectShape::Cylinder) {
    // Its round side: the radius across the axis (not the bounding box's corner, which lies
    // up to 41 % farther out when the cylinder is turned about its axis), plus the caps'.
    const double along_axis = std::abs(approach.dot(T.linear().col(2)));
    near =
        half.x() * std::sqrt(std::max(0.0, 1.0 - along_axis * along_axis)) + half.z() * along_axis;
  } else {
    for (int i = 0; i < 3; ++i)
      near += std::abs(approach.dot(T.linear().col(i))) * half(i);
  }
  Eigen::Vector3d p = T.translation() - approach * near;
  p.z() += std::max(0.0, half.z() - kGripHeightM / 2 - 0.005);
  return p;
}

namespace {

bool graspableBox(const ObjectSpec& spec) {
  // 000 Eq. 4 with the gripper of arm_params.h: width across the fingers < Grip_width, and at
  // least Grip_height of it for the pads.
  const double width = std::min(spec.size_m.x(), spec.size_m.y());
  return width < 0.09 && spec.size_m.z() > 0.04;
}

}  // namespace

TruthPerception::TruthPerception(const SimWorld& world, const SimRobotLink& link,
                                 std::uint64_t seed, const TruthNoise& noise)
    : world_(world), link_(link), noise_(noise), seed_(seed), rng_(seed) {}

void TruthPerception::reset() {
  rng_.seed(seed_);
  out_ = {};
  last_stamp_s_.reset();
}

Eigen::Vector3d TruthPerception::noise(double sd) {
  return Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_)) * sd;
}

Eigen::Vector3d TruthPerception::measure(const Eigen::Vector3d& p_world, double sd) {
  return T_world_camera_true_.inverse() * (p_world + noise(sd));
}

TruthPerception::Sight TruthPerception::sight(const CameraIntrinsics& K,
                                              const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d p = T_world_camera_true_.inverse() * p_world;
  if (p.z() < noise_.colour_min_range_m || !K.contains(K.project(p)))
    return Sight::None;
  return p.z() < noise_.min_range_m ? Sight::ColourOnly : Sight::Depth;
}

void TruthPerception::colourSighting(const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_camera_true_.inverse() * p_world;
  const Eigen::Vector3d d = p.normalized();
  // Small-angle noise across the line of sight.
  const Eigen::Vector3d a = d.unitOrthogonal();
  const Eigen::Vector3d b = d.cross(a);
  out_.bearing_camera_grasp =
      (d + (a * normal_(rng_) + b * normal_(rng_)) * noise_.bearing_sd_rad).normalized();
}

bool TruthPerception::handHidden() const {
  const HumanBody& human = world_.human();
  const Eigen::Isometry3d T_human_world = human.T_world_human().inverse();
  const Eigen::Vector3d palm = T_human_world * human.T_world_palm().translation();
  const Eigen::Vector3d torso = T_human_world * human.T_world_torso().translation();
  return palm.x() < torso.x() - noise_.hand_hidden_behind_m;
}

const perception::Percept& TruthPerception::perceive(const perception::Request& request,
                                                     const CameraFrame& frame) {
  const std::optional<Eigen::Isometry3d> T_true = link_.trueCameraPose(frame.stamp_s);
  if (!T_true)
    throw std::logic_error("truth perception: the frame stamped " + std::to_string(frame.stamp_s) +
                           " s is not the link's last delivered frame");
  T_world_camera_true_ = *T_true;
  const double time_dif = last_stamp_s_ ? frame.stamp_s - *last_stamp_s_ : 0.0;
  last_stamp_s_ = frame.stamp_s;
  out_ = {};
  out_.stamp_s = frame.stamp_s;
  out_.T_world_camera = frame.T_world_camera;
  out_.packet.time_dif_s = time_dif;
  out_.packet.status = vision::VisionStatus::Lost;
  switch (request.goal) {
    case perception::Goal::None:
      out_.reason = "nothing requested";
      break;
    case perception::Goal::CarriedObject:
      if (const SimObject* held = world_.human().held())
        perceiveObject(*held, frame, false);
      else
        out_.reason = "the hand holds nothing";
      break;
    case perception::Goal::SurfaceObject: {
      const SimObject* wanted = nullptr;
      for (const auto& o : world_.objects())
        if (o->spec().id == request.object_id && o.get() != world_.human().held())
          wanted = o.get();
      if (wanted)
        perceiveObject(*wanted, frame, true);
      else
        out_.reason = "no such object on the table";
      break;
    }
    case perception::Goal::LoadFreeHand:
      perceiveHand(frame);
      break;
  }
  perceiveBody(frame);
  return out_;
}

void TruthPerception::perceiveObject(const SimObject& object, const CameraFrame& frame,
                                     bool on_surface) {
  // The near face as the camera sees it: the gripper comes along the camera's axis (the tool
  // axis is parallel to it) for a held object, radially from the base for one on the table.
  const Eigen::Vector3d approach = on_surface
                                       ? Eigen::Vector3d(object.T_world_object().translation())
                                       : Eigen::Vector3d(T_world_camera_true_.linear().col(2));
  const Eigen::Vector3d p_world = trueGraspCentre(object, approach);
  if (!on_surface && handHidden()) {
    out_.reason = "the hand is behind the body";
    return;
  }
  const Sight seen = sight(frame.intrinsics, p_world);
  // As vision's patch tracker: a held object only (VisionPerception::colourSighting), and not
  // in the dark.
  if (seen == Sight::ColourOnly && !on_surface && world_.lighting() != LightingPreset::Dark)
    colourSighting(p_world);
  if (seen != Sight::Depth) {
    out_.reason = "the object is outside the camera's view or range";
    return;
  }
  const Eigen::Vector3d p_camera = measure(p_world, noise_.point_sd_m);
  out_.packet.p_camera_target = p_camera;
  out_.packet.status =
      on_surface ? vision::VisionStatus::ObjectOnSurface : vision::VisionStatus::ObjectSegmented;
  out_.p_camera_grasp_centre = p_camera;
  out_.graspable = graspableBox(object.spec());
  out_.object_width_m = std::min(object.spec().size_m.x(), object.spec().size_m.y());
  if (!on_surface)
    out_.fingers_in_grasp_area = world_.humanIntent().fingers_across_grasp_area;
}

void TruthPerception::perceiveHand(const CameraFrame& frame) {
  if (handHidden()) {
    out_.reason = "the hand is behind the body";
    return;
  }
  const Eigen::Vector3d p_world = world_.human().T_world_palm().translation();
  if (!visible(frame.intrinsics, p_world)) {
    out_.reason = "the hand is outside the camera's view or range";
    return;
  }
  out_.packet.p_camera_target = measure(p_world, noise_.point_sd_m);
  out_.packet.status = vision::VisionStatus::HandOnly;
  out_.p_camera_grasp_centre = out_.packet.p_camera_target;
}

void TruthPerception::perceiveBody(const CameraFrame& frame) {
  // The body's front surface: torso and head as the skeleton tracker places them, pushed
  // toward the robot by their depth (a torso is ~0.12 m deep to its centre, a head ~0.09 m).
  const HumanBody& human = world_.human();
  const Eigen::Vector3d forward = human.T_world_human().linear().col(0);
  const std::array<Eigen::Vector3d, 2> points{human.T_world_torso().translation() + forward * 0.12,
                                              human.T_world_head().translation() + forward * 0.09};
  const Eigen::Vector3d p_camera_origin = T_world_camera_true_.translation();
  double best = 1e9;
  for (const auto& p : points) {
    if (!visible(frame.intrinsics, p))
      continue;
    const double d = (p - p_camera_origin).norm();
    if (d < best) {
      best = d;
      // Seen in the true camera, placed in the world through the engine's pose (as vision's).
      out_.p_world_nearest_body = frame.T_world_camera * measure(p, noise_.body_sd_m);
    }
  }
}

}  // namespace handover::sim
