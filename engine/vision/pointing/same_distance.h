#pragma once
// 002 Fig. 8, step 3: "regions at the same distance as the pointing fingertip are extracted".
// A pixel belongs when its depth is within a band of the fingertip's and its surface faces the
// camera: a surface seen at a grazing angle (the table top from just above it) changes depth
// so fast from pixel to pixel that it would otherwise join every object standing on it into
// one region.

#include <opencv2/core.hpp>

namespace handover::vision {

struct SameDistanceParams {
  /// |z − z_tip| allowed. 002 assumes finger and object equidistant from the camera; an object
  /// 8 cm deep shows its front 4 cm nearer than its centre, hence 6 cm.
  double band_m = 0.06;
  /// Depth change per lateral metre above which a surface counts as seen edge-on: tan 70°.
  double max_slope = 2.75;
};

/// 255 where depth (metres, 0 = no reading) is within band of z_ref and its local slope is
/// below max_slope; fx converts pixels to metres at each pixel's depth. `out` is reused.
void sameDistanceMask(const cv::Mat1f& depth_m, double z_ref_m, double fx,
                      const SameDistanceParams& params, cv::Mat1b& out);

}  // namespace handover::vision
