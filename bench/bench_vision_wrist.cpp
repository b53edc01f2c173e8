// Wrist-model detector (000 §3A, Eq. 3): median time per 640×480 frame in steady state, on
// simulator frames of a held-out object, against the 5 ms target (the paper ran at 10 fps).
#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "engine/vision/wrist/wrist_model_detector.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  test::VisionSceneOptions options;
  options.scenario = "gloved-giver";
  test::VisionScene scene(options);
  std::vector<test::SceneView> views(3);
  const double distances[] = {0.6, 0.8, 1.1};
  for (int i = 0; i < 3; ++i)
    scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), distances[i]), views[i]);
  vision::WristModelDetector detector;
  for (int i = 0; i < 10; ++i)  // first-touch of the buffers excluded
    detector.detect(views[i % 3].frame);
  std::vector<double> ms;
  for (int i = 0; i < 150; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    detector.detect(views[i % 3].frame);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + 75, ms.end());
  const double median = ms[75];
  std::printf(
      "wrist model detect: median %.2f ms per 640x480 frame (target 5 ms: ratio %.2f; "
      "paper 100 ms at 10 fps: ratio %.3f)\n",
      median, median / 5.0, median / 100.0);
  return 0;
}
