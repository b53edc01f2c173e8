#pragma once
// The HSV skin-colour range: the general range of 000 Eq. 2 (from Phung et al., ref. [8] of 000)
// and its narrowing to the colour of the active person's face (000 §3A).

#include <opencv2/core.hpp>
#include <vector>

namespace handover::vision {

/// An inclusive HSV box on OpenCV's 8-bit scales (H 0–180, S and V 0–255).
struct SkinRange {
  cv::Scalar lo{0, 0, 0};
  cv::Scalar hi{180, 255, 255};
  /// The colour the box was built around (the face's, then the hand's); unset for Eq. 2.
  cv::Scalar centre{-1, -1, -1};
  /// Stamp of the frame whose face last narrowed this range; −1 = the general range.
  double updated_at_s = -1.0;
  bool adapted() const { return updated_at_s >= 0.0; }
};

/// 000 Eq. 2 is given on 0–255 scales for all three channels; OpenCV's 8-bit hue is 0–180.
constexpr double hueTo8BitOpenCv(double h_255) {
  return h_255 * 180.0 / 255.0;
}

/// 000 Eq. 2: GH 0–128, GS 59–175, GV 0–255 (0–255 scales), converted to OpenCV's.
SkinRange generalSkinRange();

/// How the face's pixels narrow the range (000 §3A). The centre is the mean colour of the
/// face's skin-ranged pixels (a face's texture — brows, beard shadow, highlights — spreads far
/// wider than a hand's skin, so its percentiles would say little about the hand); the box
/// around it is as wide as the same skin is under different shading. Never wider than Eq. 2.
struct SkinAdaptParams {
  double hue_half_width = 4.0;  ///< OpenCV hue units (2° each).
  double saturation_half_width = 11.0;
  /// Shading darkens a palm turned from the lamp more than highlights brighten it.
  double value_below = 90.0;
  double value_above = 60.0;
  int min_pixels = 40;  ///< Fewer skin-ranged face pixels than this: no adaptation.
  /// Mean-shift window towards the hand's own colour (half-widths in S and V).
  double mode_saturation_window = 11.0;
  double mode_value_window = 25.0;
};

/// Mean shift from the face's colour to the nearest mode of the near skin-ranged pixels in
/// (saturation, value): a face and a hand of the same person differ a little (shade, a face's
/// texture), and the hand — not the face — is what must be told from a skin-like object,
/// whose mode lies farther from the face's colour. `hsv` and `near` are views of the same
/// region; pixels outside the general range (Eq. 2) or the range's hue are ignored. Re-centres
/// `range` (same widths, within Eq. 2) on the mode; false with fewer than min_pixels pixels.
struct SkinModeWorkspace {
  std::vector<int> histogram;  ///< 128 × 128 bins of (S, V) / 2.
};
bool recentreSkinRange(const cv::Mat& hsv, const cv::Mat& near, const SkinAdaptParams& params,
                       SkinModeWorkspace& ws, SkinRange& range);

/// Reusable buffer of adaptSkinRange.
struct SkinAdaptWorkspace {
  cv::Mat lab;
};

/// Narrows the general range to the skin-ranged pixels of a face region, given as the same
/// region in BGR and HSV (CV_8UC3 each). Returns false (and leaves `out` alone) with fewer
/// than min_pixels such pixels.
bool adaptSkinRange(const cv::Mat& bgr_face, const cv::Mat& hsv_face, const SkinAdaptParams& params,
                    double stamp_s, SkinAdaptWorkspace& ws, SkinRange& out);

}  // namespace handover::vision
