#pragma once
// Cross-sections of a held-out arm across its axis in the image, each fitted with 000 Eq. 3,
// and the wrist: where a2 stops being stably positive going from the elbow toward the hand.
//
// Axis: the arm comes from the person toward the camera, so the forearm is the far part of
// the arm's region and the hand (with what it holds) the near part. The axis is the principal
// direction (PCA, in 3D: held toward the camera the forearm is foreshortened in the image) of
// the region's far part — the forearm alone — projected into the image and oriented toward
// the near part's centroid. "Far" is beyond the middle of the region's depth range. Rows
// alone (000 Fig. 5 has a vertical forearm) would cut a forearm held out at an angle
// obliquely, or along its length when it is near-horizontal.

#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/camera_intrinsics.h"
#include "engine/vision/wrist/quadratic_fit.h"
#include "engine/vision/wrist/wrist_params.h"

namespace handover::vision {

struct ArmAxis {
  cv::Point2f origin_px;         ///< Centroid of the forearm part.
  cv::Point2f dir{0.f, 1.f};     ///< Unit, from the elbow toward the hand.
  cv::Point2f normal{1.f, 0.f};  ///< Unit, across the arm: dir turned by +90°.
  float s_far_px = 0.f;          ///< The far end of the forearm part along dir (≤ 0).
  bool ok = false;
};

struct ArmSection {
  float s_px = 0.f;              ///< Position along the axis from its origin.
  cv::Point2f end0_px, end1_px;  ///< Ends of the section's run across the arm.
  float t0 = 0.f, t1 = 0.f;      ///< The same as offsets along the normal.
  QuadraticFit fit;              ///< Z(x) of Eq. 3, x metres across the arm.
  double a2_median = 0.0;        ///< Running median of a2 along the arm.
  double width_m = 0.0;
  double depth_m = 0.0;  ///< Mean depth of the section.
  bool arm_like = false;
  cv::Point2f centre() const { return (end0_px + end1_px) * 0.5f; }
};

class ArmSectionScanner {
 public:
  /// Axis of the arm in `region` (CV_8UC1, nonzero = the arm's region) with depth `depth_m`.
  /// Only pixels inside `bounds` (the region's bounding box) are looked at.
  const ArmAxis& estimateAxis(const cv::Mat1b& region, const cv::Mat1f& depth_m,
                              const CameraIntrinsics& K, const cv::Rect& bounds);
  /// Turns the axis round (elbow and hand swapped); the next scan covers the whole region.
  void flipAxis();
  /// Cross-sections every `section_step_px` along the axis, over the whole region, tracking
  /// the run that continues the previous one (the arm, not what lies beside it).
  const std::vector<ArmSection>& scan(const cv::Mat1b& region, const cv::Mat1f& depth_m,
                                      const CameraIntrinsics& K, const WristParams& params,
                                      const cv::Rect& bounds);
  /// Index of the wrist section (the last stably positive one), or −1 if no forearm run.
  int findWrist(const WristParams& params);

  const ArmAxis& axis() const { return axis_; }
  const std::vector<ArmSection>& sections() const { return sections_; }
  int forearmBegin() const { return forearm_begin_; }

 private:
  ArmAxis axis_;
  std::vector<ArmSection> sections_;
  std::vector<float> depths_;
  std::vector<double> window_;
  int forearm_begin_ = -1;
  double fx_ = 525.0;
};

}  // namespace handover::vision
