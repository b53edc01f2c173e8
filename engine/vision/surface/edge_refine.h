#pragma once
// Outline refinement of 000 §3A: the features' homography places the outline to a few pixels;
// the object's straight edges, found with Canny and the progressive probabilistic Hough
// transform (PPHT, cv::HoughLinesP) after a morphological closing of the edge map, pull each
// side of the quadrilateral onto the true edge.

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/vision/surface/surface_params.h"

namespace handover::vision {

struct EdgeRefineWorkspace {
  cv::Mat edges, closed;
  std::vector<cv::Vec4i> lines;
  std::vector<cv::Point2f> support;
};

/// Moves the sides of `quad` (TL, TR, BR, BL) onto Hough lines within max_edge_shift_px and
/// max_edge_angle_rad of them; corners become the intersections of neighbouring sides. Returns
/// how many sides were moved (0–4); the quad is unchanged when none had support.
int refineQuadEdges(const cv::Mat& gray, std::array<cv::Point2f, 4>& quad,
                    const SurfaceParams& params, EdgeRefineWorkspace& ws);

}  // namespace handover::vision
