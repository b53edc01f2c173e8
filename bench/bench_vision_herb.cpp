// Cost per 640×480 frame of HERB's perception (003 §III) in steady state: the hand correction
// (§III-A), the held-object box and its features (§III-B.2 steps 1–5), the SVM's prediction,
// and the handoff-intent update. Medians over many runs on simulator frames, the first runs
// excluded (first-touch of buffers). Run on one core: `taskset -c 0 ./bench_vision_herb`.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/resources.h"
#include "engine/vision/herb/hand_correction.h"
#include "engine/vision/herb/hand_frame.h"
#include "engine/vision/herb/handoff_intent.h"
#include "engine/vision/herb/held_object_box.h"
#include "engine/vision/herb/held_object_classifier.h"
#include "sim/world/sim_skeleton.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision::herb;

namespace {

double medianMs(int runs, const std::function<void()>& f) {
  for (int i = 0; i < 10; ++i)  // warm-up: buffers touched, caches filled
    f();
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return bench::median(std::move(ms));
}

}  // namespace

int main() {
  constexpr double kFramePeriodMs = 1000.0 / 30.0;
  std::printf("%-34s %10s %14s\n", "stage (640x480, one core)", "median ms", "of 33.3 ms");
  const HeldObjectClassifier classifier =
      HeldObjectClassifier::load(resourceDir() / "vision" / "held_object_svm.yml.gz");
  for (const char* scenario : {"natural-giver", "natural-receiver"}) {
    test::VisionSceneOptions o;
    o.scenario = scenario;
    test::VisionScene scene(o);
    sim::SimSkeletonSource tracker(scene.world());
    const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
    if (!s)
      return 1;
    test::SceneView view;
    scene.view(test::VisionScene::cameraFacing(scene.palmCentre(), 0.6, {0.05, 0.1}), view);

    HandPositionCorrector corrector;
    HandCorrection corrected;
    const double correct_ms =
        medianMs(300, [&] { corrected = corrector.correct(view.frame, s->right.p_world_hand); });
    const Eigen::Isometry3d T_world_hand =
        handFrame(s->right.p_world_shoulder, corrected.p_world_hand);
    HeldObjectBoxExtractor extractor;
    HeldObjectBox box;
    const double box_ms = medianMs(
        300, [&] { box = extractor.extract(view.frame, T_world_hand, s->right.p_world_wrist); });
    if (!box.has_features)
      return 1;
    HeldObjectPrediction held;
    const double svm_ms = medianMs(1000, [&] { held = classifier.predict(box.features); });
    HandoffIntentDetector detector;
    RobotBodyPoints robot;
    robot.p_world_hand = {0.45, 0.15, 0.85};
    double t = 0.0;
    const double intent_ms = medianMs(1000, [&] {
      Skeleton k = *s;
      k.stamp_s = (t += 1.0 / 30.0);
      (void)detector.update(t, k, robot, held);
    });
    std::printf("%s (%d box points, predicts %s):\n", scenario, box.box_points, held.label.c_str());
    const std::pair<const char*, double> rows[] = {
        {"  hand correction (003 III-A)", correct_ms},
        {"  held-object box + 49 features", box_ms},
        {"  SVM predict", svm_ms},
        {"  handoff intent update", intent_ms},
        {"  all of it", correct_ms + box_ms + svm_ms + intent_ms}};
    for (const auto& [name, ms] : rows)
      std::printf("%-34s %10.3f %13.1f%%\n", name, ms, 100.0 * ms / kFramePeriodMs);
  }
  return 0;
}
