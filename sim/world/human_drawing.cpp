// How the human looks to the cameras: skin, glove and shirt colours, the face, and fingers that
// curl with the hand's closure. Fingers are drawn, not simulated: holding is the grip constraint.
#include <cmath>

#include "sim/scenario/human_geometry.h"
#include "sim/scenario/pointing_layer.h"
#include "sim/world/human_body.h"
#include "sim/world/sim_object.h"

namespace handover::sim {
namespace {

constexpr double kFingerWidth = 0.018;
constexpr double kFingerThickness = 0.016;
constexpr double kProximalLength = 0.045;
constexpr double kDistalLength = 0.035;
constexpr double kMaxCurlRad = 1.35;  // per phalanx at a full fist

DrawItem box(const Eigen::Isometry3d& T, const Eigen::Vector3d& half, const Eigen::Vector3f& rgb) {
  DrawItem d;
  d.shape = MeshShape::Box;
  d.T_world_body = T;
  d.scale = half;
  d.material.albedo_rgb = rgb;
  return d;
}

/// Rotation that curls a finger (palm x) toward the palm normal (palm z) by `angle`.
Eigen::Matrix3d curl(double angle) {
  return Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

void appendFinger(std::vector<DrawItem>& items, const Eigen::Isometry3d& T_world_palm,
                  const Eigen::Vector3d& knuckle_palm, const Eigen::Matrix3d& R_palm_base,
                  double curl_rad, double length_scale, const Eigen::Vector3f& rgb) {
  const Eigen::Matrix3d R1 = R_palm_base * curl(curl_rad);
  const Eigen::Matrix3d R2 = R1 * curl(curl_rad);
  const double l1 = kProximalLength * length_scale;
  const double l2 = kDistalLength * length_scale;
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity();
  T1.linear() = R1;
  T1.translation() = knuckle_palm + R1 * Eigen::Vector3d(l1 / 2, 0, 0);
  Eigen::Isometry3d T2 = Eigen::Isometry3d::Identity();
  T2.linear() = R2;
  T2.translation() =
      knuckle_palm + R1 * Eigen::Vector3d(l1, 0, 0) + R2 * Eigen::Vector3d(l2 / 2, 0, 0);
  const Eigen::Vector3d half1(l1 / 2, kFingerWidth / 2, kFingerThickness / 2);
  const Eigen::Vector3d half2(l2 / 2, kFingerWidth / 2 * 0.9, kFingerThickness / 2 * 0.9);
  items.push_back(box(T_world_palm * T1, half1, rgb));
  items.back().label = SceneLabel::Hand;
  items.push_back(box(T_world_palm * T2, half2, rgb));
  items.back().label = SceneLabel::Hand;
}

}  // namespace

void HumanBody::appendDrawItems(std::vector<DrawItem>& items, int face_texture) const {
  const Eigen::Vector3f skin = params_.skin_rgb;
  const Eigen::Vector3f hand = params_.glove ? params_.glove_rgb : skin;
  const Eigen::Vector3f shirt = params_.shirt_rgb;
  const Eigen::Vector3f trousers(0.18f, 0.18f, 0.22f);
  const Eigen::Vector3f hair(0.15f, 0.10f, 0.07f);

  auto drawn = [](const RigidBody& body, const Eigen::Vector3f& rgb,
                  SceneLabel label = SceneLabel::Body) {
    Material m;
    m.albedo_rgb = rgb;
    m.specular = 0.05f;
    DrawItem item = body.drawItem(m);
    item.label = label;
    return item;
  };
  items.push_back(drawn(*legs_, trousers));
  items.push_back(drawn(*torso_, shirt));
  items.push_back(drawn(*neck_, skin));
  items.push_back(drawn(*head_, hair));
  items.push_back(drawn(*upper_arm_, shirt));
  items.push_back(
      drawn(*forearm_, skin,
            SceneLabel::Forearm));  // short sleeves: the forearm is bare skin (000 Fig. 4)
  items.push_back(drawn(*rest_upper_arm_, shirt));
  items.push_back(drawn(*rest_forearm_, skin));
  items.push_back(drawn(*rest_hand_, skin));
  items.push_back(drawn(*palm_, hand, SceneLabel::Hand));

  // Face: a textured plate on the front of the head, which turns with the head.
  DrawItem face = box(T_world_face(), {0.012, 0.085, 0.105}, Eigen::Vector3f(1.0f, 1.0f, 1.0f));
  if (face_texture >= 0) {
    face.material.texture = face_texture;
  } else {
    face.material.albedo_rgb = skin;
  }
  face.label = SceneLabel::Face;
  items.push_back(face);

  // Fingers: four across the palm's y, the thumb on the side human_geometry.h names. Pointing
  // (002 Fig. 3): the index finger (next to the thumb) stays straight, the others curl, and the
  // thumb is tucked across the curled fingers so that the index tip is the hand's only tip.
  const Eigen::Isometry3d T_world_palm = palm_->T_world_body();
  const double curl_rad = closure_ * kMaxCurlRad;
  const double thumb_side = arm_ == Arm::Right ? -1.0 : 1.0;
  const int index_finger = arm_ == Arm::Right ? 0 : 3;
  for (int i = 0; i < 4; ++i) {
    const double y = (i - 1.5) * 0.021;
    const double length = i == 0 || i == 3 ? 0.85 : 1.0;  // little and index fingers are shorter
    const double curl = pointing_ && i == index_finger ? 0.0 : curl_rad;
    appendFinger(items, T_world_palm, Eigen::Vector3d(0.045, y, 0.0), Eigen::Matrix3d::Identity(),
                 curl, length, hand);
  }
  const Eigen::Matrix3d R_thumb =
      Eigen::AngleAxisd(pointing_ ? -thumb_side * 1.0 : thumb_side * 0.9, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  appendFinger(items, T_world_palm, Eigen::Vector3d(-0.005, thumb_side * 0.045, 0.0), R_thumb,
               pointing_ ? 0.5 : curl_rad * 0.6, 0.9, hand);

  // Fingers across the grasp area: the hand's fingers spread over the held object's
  // robot-facing side, right where the robot would put its own (SF_hand of 000 §3D).
  if (fingers_across_ && held_ != nullptr) {
    const Eigen::Isometry3d T_world_object = held_->T_world_object();
    const Eigen::Vector3d half = held_->spec().halfExtents();
    const Eigen::Vector3d to_robot_world = params_.T_world_human.linear().col(0);  // human x
    const Eigen::Vector3d to_robot_object = T_world_object.linear().transpose() * to_robot_world;
    const double front = to_robot_object.cwiseAbs().dot(half) + kFingerThickness / 2 + 0.001;
    for (int i = 0; i < 3; ++i) {
      Eigen::Isometry3d T = T_world_object;
      T.translation() +=
          to_robot_world * front + T_world_object.linear().col(2) * ((i - 1) * 0.024 + 0.02);
      items.push_back(box(T, {kFingerThickness / 2, half.y() * 0.9, kFingerWidth / 2}, hand));
      items.back().T_world_body.linear() = params_.T_world_human.linear();
      items.back().label = SceneLabel::Hand;
    }
  }
}

Eigen::Vector3d HumanBody::p_world_index_tip() const {
  // The straight index finger's tip (pointing_layer.h gives it in the palm frame); when not
  // pointing the finger curls with the closure and this is where it would be if straight.
  return palm_->T_world_body() * human::indexTipInPalm(arm_);
}

}  // namespace handover::sim
