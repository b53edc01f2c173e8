#include "tests/perception/perception_fixture.h"

#include <algorithm>

namespace handover::test {

std::optional<Eigen::Vector3d> trueNearestBody(const SceneView& view) {
  const CameraIntrinsics& K = view.frame.intrinsics;
  std::optional<Eigen::Vector3d> best;
  double best_d = 1e9;
  for (int v = 0; v < view.labels.rows; ++v) {
    const unsigned char* l = view.labels.ptr<unsigned char>(v);
    const float* z = view.ideal_depth_m.ptr<float>(v);
    for (int u = 0; u < view.labels.cols; ++u) {
      const auto label = static_cast<sim::SceneLabel>(l[u]);
      if ((label != sim::SceneLabel::Body && label != sim::SceneLabel::Face) || !(z[u] > 0.f))
        continue;
      const Eigen::Vector3d p = K.backproject(u, v, z[u]);
      if (p.norm() < best_d) {
        best_d = p.norm();
        best = view.frame.T_world_camera * p;
      }
    }
  }
  return best;
}

double distanceToBody(const SceneView& view, const Eigen::Vector3d& p_world) {
  const CameraIntrinsics& K = view.frame.intrinsics;
  const Eigen::Vector3d p_camera = view.frame.T_world_camera.inverse() * p_world;
  double best = 1e9;
  for (int v = 0; v < view.labels.rows; ++v) {
    const unsigned char* l = view.labels.ptr<unsigned char>(v);
    const float* z = view.ideal_depth_m.ptr<float>(v);
    for (int u = 0; u < view.labels.cols; ++u) {
      const auto label = static_cast<sim::SceneLabel>(l[u]);
      if ((label == sim::SceneLabel::Body || label == sim::SceneLabel::Face) && z[u] > 0.f)
        best = std::min(best, (K.backproject(u, v, z[u]) - p_camera).norm());
    }
  }
  return best;
}

vision::GraspArea trueGraspArea(const SceneView& view) {
  vision::GraspAreaWorkspace ws;
  return vision::measureGraspArea(view.maskOf(sim::SceneLabel::TaskObject), view.ideal_depth_m,
                                  view.frame.intrinsics, vision::GripperGeometry{}, ws);
}

void Stats::add(double x) {
  mean = (mean * n + x) / (n + 1);
  max = std::max(max, x);
  ++n;
}

}  // namespace handover::test
