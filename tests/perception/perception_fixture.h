#pragma once
// Ground truth for the perception tests: the simulator's labels and ideal depth of a view.

#include <Eigen/Geometry>
#include <optional>

#include "engine/vision/grasp_area.h"
#include "tests/vision/common/vision_scene.h"

namespace handover::test {

/// The nearest point to the camera (world frame) of the person's body proper — labels Body
/// and Face — from the ideal depth, every pixel: what SF_body must find.
std::optional<Eigen::Vector3d> trueNearestBody(const SceneView& view);

/// Distance from `p_world` to the nearest true Body/Face point of the view (ideal depth): how
/// far off the body a reported body point is.
double distanceToBody(const SceneView& view, const Eigen::Vector3d& p_world);

/// Eq. 4–5 on the true task-object mask with the ideal depth: the true tracking point.
vision::GraspArea trueGraspArea(const SceneView& view);

/// Mean and max of a list (printing helpers).
struct Stats {
  double mean = 0.0, max = 0.0;
  int n = 0;
  void add(double x);
};

}  // namespace handover::test
