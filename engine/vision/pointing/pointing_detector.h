#pragma once
// Choosing an object by pointing (002 §2.2 and "Object Recognition", Fig. 3 and Fig. 8):
//   1. the hand: skin (000 Eq. 2) blobs with depth, nearest first, face-sized blobs high in the
//      image skipped; the first whose contour has a fingertip (002 Eq. 1–2) is the pointing hand;
//   2. the direction: from the hand's centroid to the fingertip (002: azimuth φ from the centre
//      of the hand region to the fingertip), the hand being the skin within a hand's length of
//      the tip (a bare forearm is skin too, but not the hand);
//   3. regions at the fingertip's distance from the camera (from depth), as connected regions;
//   4. the pointing vector widened into a band; the regions it overlaps, small ones ignored as
//      noise (002: "a circumference of length less than a specific threshold"), the nearest to
//      the hand's centroid is the object pointed at.
// Thresholds are metric and turned into pixels at the measured depth, so they hold at any range.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/pointing/fingertip.h"
#include "engine/vision/pointing/same_distance.h"
#include "engine/vision/skin/skin_range.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct PointingParams {
  /// 000 Eq. 2 by default; a caller that knows the skin better (the face model) may narrow it.
  SkinRange skin = generalSkinRange();
  double min_hand_area_m2 = 0.0015;       ///< A blob smaller than ~4 × 4 cm is no hand.
  double min_valid_depth_fraction = 0.3;  ///< Of a blob's pixels; fewer: too near or holes.
  /// The hand is the blob's skin within this of its median depth: skin-like specks of things
  /// behind it (a printed box) touch it in the image but not in depth.
  double hand_depth_band_m = 0.10;
  /// Face test (a face is skin too): a blob starting in the image's top third, 10–30 cm wide,
  /// about as tall as wide and filling its box is tried last (002: the palm is the skin area other
  /// than the face); a hand turned just so can look the same by these measures.
  double face_min_width_m = 0.10, face_max_width_m = 0.30;
  double face_min_fill = 0.6;  ///< Of its bounding box (an oval fills 0.79).
  /// Eq. 1 span as a length along the contour: ~ a finger's width and a half, so the tip's
  /// angle is that of the finger, not of the pixel staircase.
  double tip_span_m = 0.028;
  double tip_cos_min = 0.5;  ///< Eq. 1 threshold: sharper than 60°.
  /// A fingertip ends in free space: just beyond it (0.5–3 cm out) the depth is missing or at
  /// least this much farther. A skin region cut off by something in front of or beside it at
  /// its own depth (a forearm entering a sleeve) has acute corners too, but not free ones.
  double tip_free_space_m = 0.04;
  double hand_radius_m = 0.13;  ///< Skin within this of the tip is the hand (an adult hand ~19 cm).
  /// The direction is from the centroid of the skin within this of the tip to the tip. 002's
  /// azimuth takes the hand's centre (set this to hand_radius_m); with the thumb up the index
  /// finger runs along the top of the fist, ~3 cm off the hand's centre, which tilts that ray by
  /// ~17° (measured) and loses the object at d = 150 mm. The default takes the finger's own
  /// part of the hand (002's elevation θ: "the lines of the finger's sides").
  double direction_radius_m = 0.05;
  SameDistanceParams same_distance;
  double ray_half_width_m = 0.02;        ///< 002: "the width of the pointing vector is expanded".
  double ray_length_m = 0.6;             ///< How far along the finger an object may be.
  double min_region_perimeter_m = 0.08;  ///< 002: smaller circumferences are noise (2 × 2 cm).
  double min_overlap_fraction = 0.02;    ///< Of a region's area, under the widened ray.
  int min_overlap_px = 15;
};

struct PointingResult : DetectionBase {
  bool hand_found = false;
  bool fingertip_found = false;
  cv::Point2d fingertip_px{-1, -1};
  cv::Point2d hand_centroid_px{-1, -1};
  Eigen::Vector2d direction_px = Eigen::Vector2d::Zero();  ///< Unit, image axes (x right, y down).
  double fingertip_depth_m = 0.0;
  double tip_cos_theta = -1.0;  ///< Eq. 1 at the tip.
  Eigen::Vector3d p_camera_fingertip = Eigen::Vector3d::Zero();
  std::array<cv::Point2d, 4> ray_px{};  ///< The widened ray as a quadrilateral, for overlays.
  int regions_under_ray = 0;            ///< Candidates before "nearest to the hand".
  bool object_found = false;
  /// 255 on the chosen object's pixels. Owned by the detector: valid until the next detect().
  cv::Mat1b object_mask;
  cv::Point2d object_centroid_px{-1, -1};
  Eigen::Vector3d p_camera_object = Eigen::Vector3d::Zero();  ///< Mean of its visible surface.
};

class PointingDetector {
 public:
  explicit PointingDetector(const PointingParams& params = {});

  /// The result lives in the detector and is overwritten by the next call.
  const PointingResult& detect(const RgbdFrame& frame);
  const PointingParams& params() const { return params_; }
  /// The last skin mask and same-distance mask, for overlays and tests.
  const cv::Mat1b& skinMask() const { return skin_; }
  const cv::Mat1b& sameDistanceMask() const { return same_; }
  /// The last hand candidate's skin at its depth (the pointing hand when a tip was found).
  const cv::Mat1b& handMask() const { return blob_; }

 private:
  struct Blob {
    int label;
    double depth_m;
    bool face_like;
  };
  bool findHand(const RgbdFrame& frame);
  bool selectObject(const RgbdFrame& frame);
  double medianDepth(const cv::Mat1i& labels, int label, const cv::Rect& box, int step);
  bool endsInFreeSpace(const TipCandidate& candidate, double z_hand,
                       const CameraIntrinsics& K) const;

  PointingParams params_;
  PointingResult result_;
  FrameClock clock_;

  // Workspace, reused frame to frame.
  cv::Mat1f depth_;
  cv::Mat hsv_;
  cv::Mat1b skin_, skin_open_, blob_, same_, ray_, object_;
  cv::Mat1i skin_labels_, region_labels_;
  cv::Mat skin_stats_, skin_centroids_, region_stats_, region_centroids_;
  cv::Mat morph_kernel_;
  std::vector<Blob> blobs_;
  std::vector<float> depths_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<int> overlap_;
  std::vector<TipCandidate> tips_;
  int hand_label_ = -1;
};

}  // namespace handover::vision
