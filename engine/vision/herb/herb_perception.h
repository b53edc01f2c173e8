#pragma once
// HERB's hand perception for one frame (003 §III-A then §III-B.2): the skeleton's hand is
// corrected on the depth cloud, the hand frame is built from the shoulder and the corrected
// hand, the held-object box is extracted there, and, with a classifier, what the hand holds
// is predicted. The training tool and the tests use exactly this chain.

#include <optional>

#include "engine/robot/skeleton.h"
#include "engine/vision/herb/hand_correction.h"
#include "engine/vision/herb/held_object_box.h"
#include "engine/vision/herb/held_object_classifier.h"

namespace handover::vision::herb {

struct HerbHandObservation {
  HandCorrection hand;
  Eigen::Isometry3d T_world_hand = Eigen::Isometry3d::Identity();
  HeldObjectBox box;
  std::optional<HeldObjectPrediction> held;  ///< With a classifier and a box with features.
};

class HerbHandPerception {
 public:
  /// `classifier` may be null (no object cue); it must outlive this object.
  explicit HerbHandPerception(const HandCorrectionParams& correction = {},
                              const HeldObjectBoxParams& box = {},
                              const HeldObjectClassifier* classifier = nullptr)
      : corrector_(correction), extractor_(box), classifier_(classifier) {}

  /// `arm`: the tracked arm whose hand is looked at. Without a usable correction (no points,
  /// merged with the robot) the box is taken around the skeleton's own hand.
  HerbHandObservation observe(
      const RgbdFrame& frame, const SkeletonArm& arm,
      const std::optional<Eigen::Vector3d>& p_world_robot_hand = std::nullopt);

 private:
  HandPositionCorrector corrector_;
  HeldObjectBoxExtractor extractor_;
  const HeldObjectClassifier* classifier_;
};

}  // namespace handover::vision::herb
