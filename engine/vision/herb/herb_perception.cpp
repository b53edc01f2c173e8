#include "engine/vision/herb/herb_perception.h"

#include "engine/vision/herb/hand_frame.h"

namespace handover::vision::herb {

HerbHandObservation HerbHandPerception::observe(
    const RgbdFrame& frame, const SkeletonArm& arm,
    const std::optional<Eigen::Vector3d>& p_world_robot_hand) {
  HerbHandObservation o;
  o.hand = corrector_.correct(frame, arm.p_world_hand, p_world_robot_hand);
  const Eigen::Vector3d hand =
      o.hand.packet.status == VisionStatus::HandOnly ? o.hand.p_world_hand : arm.p_world_hand;
  o.T_world_hand = handFrame(arm.p_world_shoulder, hand);
  o.box = extractor_.extract(frame, o.T_world_hand, arm.p_world_wrist, p_world_robot_hand);
  if (classifier_ != nullptr && o.box.has_features)
    o.held = classifier_->predict(o.box.features);
  return o;
}

}  // namespace handover::vision::herb
