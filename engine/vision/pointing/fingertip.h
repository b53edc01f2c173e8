#pragma once
// The fingertip of 002 Eq. 1–2 (Fig. 3): along the hand's contour, for three points P_a,
// P_target, P_b a fixed number of contour steps apart, A = P_a − P_target, B = P_b − P_target;
// the fingertip is where cos Θ = A·B / (|A||B|) is largest (the most acute point) and above a
// threshold, and a_x b_y − a_y b_x > 0 (Eq. 2) says the point is convex: a tip, not the valley
// between two fingers, which is just as acute.

#include <opencv2/core.hpp>
#include <span>
#include <vector>

namespace handover::vision {

struct FingertipParams {
  int span_px = 20;  ///< Contour steps from P_target to P_a and to P_b.
  /// cos Θ must exceed this: 0.5 is a tip sharper than 60° (a finger is ~40–75° at its span).
  double cos_min = 0.5;
  /// Contour points within this many pixels of `frame` are not tips: where a blob leaves the
  /// image its corners are acute but are the image's, not the hand's.
  int border_px = 3;
};

struct Fingertip {
  bool found = false;
  int index = -1;           ///< Into the contour.
  cv::Point tip_px;         ///< P_target.
  double cos_theta = -1.0;  ///< Eq. 1 at the tip.
  int acute_points = 0;     ///< Contour points above cos_min (convex or not), for diagnostics.
};

/// cos Θ of Eq. 1 at contour index i (the contour is closed).
double tipCosine(std::span<const cv::Point> contour, int i, int span);
/// a_x b_y − a_y b_x of Eq. 2 at index i, signed so that it is > 0 at convex points whatever
/// the contour's orientation (a valley between fingers gives < 0).
double tipConvexity(std::span<const cv::Point> contour, int i, int span);

/// The most acute convex contour point away from the frame border (002 Eq. 1–2).
Fingertip findFingertip(std::span<const cv::Point> contour, const FingertipParams& params,
                        const cv::Rect& frame);

/// Every tip candidate: the most acute point of each run of convex points above cos_min, most
/// acute first, with `outward` the unit bisector pointing out of the tip. `out` is reused.
struct TipCandidate {
  Fingertip tip;
  cv::Point2d outward;
};
void findTipCandidates(std::span<const cv::Point> contour, const FingertipParams& params,
                       const cv::Rect& frame, std::vector<TipCandidate>& out);

}  // namespace handover::vision
