// The colour-only patch tracker (vision::PatchTracker) below the Kinect's depth range: time per
// 640×480 frame to find the grasp centre's patch, at three distances of the approach (the patch
// grows as the camera comes in), against the 33 ms frame period.
#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/vision/tracking/patch_tracker.h"
#include "sim/link/truth_perception.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  test::VisionScene scene;  // natural-giver
  const Eigen::Vector3d target =
      sim::trueGraspCentre(*scene.world().human().held(), Eigen::Vector3d::UnitX());
  // The camera 8 cm above the tool axis, looking along it, as the approach holds it.
  auto cameraAt = [&](double depth) {
    return test::VisionScene::cameraFacing(target, depth, Eigen::Vector2d(0.0, 0.08),
                                           Eigen::Vector3d(0.0, 0.0, 0.08));
  };
  test::SceneView anchor_view;
  const Eigen::Isometry3d T0 = cameraAt(0.42);
  scene.view(T0, anchor_view);
  vision::PatchTracker tracker;
  if (!tracker.anchor(anchor_view.frame.bgr, anchor_view.frame.depth_m,
                      anchor_view.frame.intrinsics, T0.inverse() * target)) {
    std::printf("patch tracker: no anchor\n");
    return 1;
  }
  for (double depth : {0.35, 0.25, 0.18}) {
    test::SceneView view;
    const Eigen::Isometry3d T = cameraAt(depth);
    scene.view(T, view);
    const Eigen::Vector3d p_camera = T.inverse() * target + Eigen::Vector3d(0.003, -0.002, 0.0);
    for (int i = 0; i < 10; ++i)  // first-touch of the buffers excluded
      tracker.track(view.frame.bgr, view.frame.intrinsics, p_camera);
    std::vector<double> ms;
    int found = 0;
    for (int i = 0; i < 150; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      found += tracker.track(view.frame.bgr, view.frame.intrinsics, p_camera).has_value();
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    const double median = bench::median(ms);
    std::printf(
        "patch tracker at %.2f m: median %.2f ms, p99 %.2f ms per frame (found %d of 150; "
        "33 ms frame period: ratio %.3f)\n",
        depth, median, bench::percentile(ms, 0.99), found, median / 33.3);
  }
  return 0;
}
