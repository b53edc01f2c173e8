#pragma once
// Sanity of a homography, judged by the quadrilateral it maps the database image onto: a real
// planar face seen by a camera stays convex and unmirrored, and its opposite sides keep
// comparable lengths (false matches give twisted, sliver or exploded quads).

#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "engine/vision/surface/surface_params.h"

namespace handover::vision {

/// Maps the four image corners of a w×h database image through H.
std::array<cv::Point2f, 4> mapCorners(const cv::Matx33d& H, const std::array<cv::Point2f, 4>& in);

/// Empty when plausible; else why not ("not convex", "mirrored", …).
std::string checkQuad(const std::array<cv::Point2f, 4>& quad, const cv::Size& frame_size,
                      const SurfaceParams& params);

}  // namespace handover::vision
