// Pointing detector (002 Fig. 8) on simulator frames: median ms per 640×480 frame in steady
// state, one thread. Frames are rendered first (different tremor and sensor noise), then the
// detector runs over them repeatedly; the first pass (first-touch of buffers) is excluded.
#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/vision/pointing/pointing_detector.h"
#include "sim/scenario/human_geometry.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  cv::setNumThreads(1);
  // The `pointing` scenario as shipped (θ = 180°, d = 100 mm), seen as the tests see it: a
  // level camera 0.55 m from the pointing plane, on the robot's side.
  test::VisionSceneOptions options;
  options.scenario = "pointing";
  options.settle_s = 2.5;
  test::VisionScene scene(options);
  const Eigen::Vector3d target = scene.taskObjectCentre();
  const sim::HumanParams& human = scene.world().scenario().human;
  Eigen::Vector3d along =
      target -
      human.T_world_human * sim::human::shoulder(human.active_arm, human.shoulder_height_m);
  along.z() = 0.0;
  along.normalize();
  const Eigen::Vector3d look = target - 0.12 * along + Eigen::Vector3d(0, 0, 0.04);
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(along).normalized();
  const Eigen::Vector3d a = look + 0.55 * side;
  const Eigen::Vector3d b = look - 0.55 * side;
  const Eigen::Vector3d eye = a.norm() < b.norm() ? a : b;
  const Eigen::Isometry3d T_world_camera = opticalLookAt(eye, look);
  std::vector<RgbdFrame> frames(10);
  for (RgbdFrame& f : frames) {
    scene.step(0.037);
    scene.world().renderSensedFrom(T_world_camera, f);
  }
  vision::PointingDetector detector;
  for (const RgbdFrame& f : frames)
    detector.detect(f);  // warm-up: first touch of every buffer
  std::vector<double> ms;
  int pointed = 0;
  for (int pass = 0; pass < 20; ++pass) {
    for (const RgbdFrame& f : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      const vision::PointingResult& r = detector.detect(f);
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      pointed += r.packet.status == vision::VisionStatus::ObjectPointedAt;
    }
  }
  const double median = bench::median(ms);
  std::printf("bench_vision_pointing: %zu detections of 640x480 frames, one thread\n", ms.size());
  std::printf(
      "  PointingDetector::detect  median %.2f ms  (%.0f Hz; object pointed at in %d/%zu)\n",
      median, 1000.0 / median, pointed, ms.size());
  std::printf("  ratio to the 30 Hz camera period (33.3 ms): %.2f\n", median / (1000.0 / 30.0));
  return 0;
}
