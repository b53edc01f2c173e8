// Surface detector (000 §3A) speed: median first lock (full-frame SIFT search) and median
// per-frame time while tracking, on simulator frames of a camera descending slowly over the
// object, one thread, 640×480 (the first lock searches only what depth shows standing on the
// table: candidate_regions.h). Targets: first lock ≤ 150 ms, tracking ≤ 15 ms per frame.
//
//   bench_vision_surface [object]      (default cereal-box)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/vision/surface/object_database.h"
#include "engine/vision/surface/resource_dir.h"
#include "engine/vision/surface/surface_object_detector.h"
#include "tests/vision/common/vision_scene.h"
#include "tests/vision/surface/surface_views.h"

using namespace handover;

namespace {

using bench::median;

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  const std::string object = argc > 1 ? argv[1] : "cereal-box";
  auto db = std::make_shared<const vision::ObjectDatabase>(
      vision::ObjectDatabase::load(vision::defaultObjectDbDir()));
  test::VisionSceneOptions options;
  options.scenario = "natural-receiver";
  options.object = object;
  options.settle_s = 0.5;
  test::VisionScene scene(options);
  const Eigen::Vector3d top =
      scene.taskObjectCentre() +
      Eigen::Vector3d(0, 0, scene.world().taskObject().spec().size_m.z() / 2);
  // 90 frames (3 s at 30 Hz): 0.75 → 0.48 m, turning 0.5° and sliding 2 mm per frame.
  constexpr int kFrames = 90;
  std::vector<test::SceneView> views(kFrames);
  for (int k = 0; k < kFrames; ++k) {
    scene.step(1.0 / 30.0);
    scene.view(test::cameraAbove(top, 0.75 - 0.003 * k, (10 + 0.5 * k) * std::numbers::pi / 180,
                                 {0.08 - 0.002 * k, 0.03}),
               views[static_cast<std::size_t>(k)]);
  }
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };

  vision::SurfaceObjectDetector detector(db);
  detector.setTarget(object);
  // Warm-up (first-touch memory, SIFT's tables), not counted.
  for (int k = 0; k < 3; ++k) {
    detector.reset();
    detector.detect(views[0].frame);
  }
  std::vector<double> lock_ms;
  int lock_found = 0;
  for (int k = 0; k < kFrames; k += 6) {
    detector.reset();
    const auto t0 = Clock::now();
    lock_found += detector.detect(views[static_cast<std::size_t>(k)].frame).found();
    lock_ms.push_back(ms(Clock::now() - t0));
  }
  std::vector<double> track_ms;
  int tracked = 0, found = 0;
  detector.reset();
  detector.detect(views[0].frame);
  for (int pass = 0; pass < 2; ++pass) {  // the second pass runs with warm buffers
    detector.reset();
    detector.detect(views[0].frame);
    if (pass == 0)
      continue;
    for (int k = 1; k < kFrames; ++k) {
      const auto t0 = Clock::now();
      const vision::SurfaceDetection& d = detector.detect(views[static_cast<std::size_t>(k)].frame);
      track_ms.push_back(ms(Clock::now() - t0));
      tracked += d.tracking;
      found += d.found();
    }
  }
  const double lock = median(lock_ms), track = median(track_ms);
  std::sort(track_ms.begin(), track_ms.end());
  std::printf("bench_vision_surface (%s, 640x480, 1 thread)\n", object.c_str());
  std::printf(
      "  first lock (SIFT in depth candidate regions): median %.1f ms over %zu frames, found %d  "
      "target 150 ms  ratio %.2f\n",
      lock, lock_ms.size(), lock_found, lock / 150.0);
  std::printf(
      "  tracking: median %.2f ms, p90 %.2f ms, max %.2f ms over %zu frames, "
      "tracked %d, found %d  target 15 ms  ratio %.2f\n",
      track, track_ms[track_ms.size() * 9 / 10], track_ms.back(), track_ms.size(), tracked, found,
      track / 15.0);
  return 0;
}
