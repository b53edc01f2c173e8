#pragma once
// The face-adapted skin colour of 000 §3A: a face detector finds the active person's face; its
// skin-ranged pixels narrow the general range of Eq. 2 to this person under this light. Face
// detection is the expensive part, so it runs at a low rate and in a region above the hand.

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>
#include <vector>

#include "engine/robot/camera_intrinsics.h"
#include "engine/vision/skin/skin_params.h"
#include "engine/vision/skin/skin_range.h"

namespace handover::vision {

class FaceSkinModel {
 public:
  /// Loads the cascade; throws std::runtime_error naming the file when it cannot.
  FaceSkinModel(const FaceParams& face, const SkinAdaptParams& adapt);

  /// Call once per frame after the hand's region is known. Drops an adapted range older than
  /// hold_s; runs the face detector when period_s has passed since it last ran (around the
  /// last face if there is one, else above the hand) and adapts the range from the face found.
  /// Returns true when the detector ran on this frame.
  bool update(const cv::Mat& bgr, const cv::Mat1f& depth_m, const CameraIntrinsics& K,
              const cv::Rect& hand_roi, double z_front_m, double stamp_s);

  /// The range to use now: adapted from a face seen within hold_s, else the general range.
  const SkinRange& range() const { return range_; }
  /// The face of the last detector run (empty when it found none).
  bool faceSeen() const { return face_seen_; }
  cv::Rect face() const { return face_px_; }
  double faceSeenAt() const { return face_seen_at_s_; }
  int detectorRuns() const { return runs_; }

  /// One detection over `search_px` (no scheduling, no adaptation): the best verified face, or
  /// an empty rect. Public so a bench can time it alone.
  cv::Rect detectFace(const cv::Mat& bgr, const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                      const cv::Rect& search_px, double z_near_m, double z_far_m);
  /// Where update() would search now.
  cv::Rect searchArea(const CameraIntrinsics& K, const cv::Rect& hand_roi, double z_front_m) const;

  void reset();

 private:
  cv::Rect innerPart(const cv::Rect& face) const;

  FaceParams face_params_;
  SkinAdaptParams adapt_params_;
  cv::CascadeClassifier cascade_;
  SkinRange range_;
  SkinAdaptWorkspace adapt_ws_;
  bool face_seen_ = false;
  cv::Rect face_px_;
  double face_seen_at_s_ = -1.0;
  double last_run_s_ = -1.0;
  int runs_ = 0;
  cv::Mat small_, gray_, hsv_inner_, in_range_;
  std::vector<cv::Rect> candidates_;
  std::vector<float> depths_;
};

}  // namespace handover::vision
