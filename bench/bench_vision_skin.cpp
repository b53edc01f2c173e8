// Costs of the skin-colour detectors (000 §3A; 002) per 640×480 simulator frame, one thread,
// steady state (buffers warm; the first pass over the frames is not timed). Prints medians and
// the ratios to the budgets: carried object ≤ 5 ms, load-free hand ≤ 3 ms (NITE's 30 fps).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/vision/skin/load_free_hand_detector.h"
#include "engine/vision/skin/skin_carried_object_detector.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision;

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

using bench::median;

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

int main() {
  cv::setNumThreads(1);
  std::vector<RgbdFrame> carried_frames, hand_frames;
  {
    test::VisionSceneOptions o;
    o.object = "wooden-block";
    test::VisionScene scene(o);
    test::SceneView view;
    for (double d : {1.2, 1.0, 0.85, 0.7, 0.6, 0.5}) {
      scene.view(
          test::VisionScene::cameraFacing(scene.taskObjectCentre(), d, Eigen::Vector2d::Zero(),
                                          Eigen::Vector3d(0.0, 0.0, 0.25 * d)),
          view);
      carried_frames.push_back(view.frame);
      carried_frames.back().bgr = view.frame.bgr.clone();
      carried_frames.back().depth_m = view.frame.depth_m.clone();
    }
  }
  {
    test::VisionSceneOptions o;
    o.scenario = "natural-receiver";
    test::VisionScene scene(o);
    test::SceneView view;
    for (double d : {1.2, 1.0, 0.85, 0.7, 0.6, 0.5}) {
      scene.view(test::VisionScene::cameraFacing(scene.palmCentre(), d, Eigen::Vector2d(0.0, 0.25)),
                 view);
      hand_frames.push_back(view.frame);
      hand_frames.back().bgr = view.frame.bgr.clone();
      hand_frames.back().depth_m = view.frame.depth_m.clone();
    }
  }

  // Carried object: a 30 fps stream; the face detector runs every 0.5 s (every 15th frame).
  SkinCarriedObjectDetector carried;
  std::vector<double> all, without_face, with_face;
  const int passes = 30;
  double stamp = 0.0;
  for (int pass = 0; pass <= passes; ++pass) {
    for (RgbdFrame& f : carried_frames) {
      f.stamp_s = stamp;
      stamp += 1.0 / 30.0;
      const auto t0 = Clock::now();
      const CarriedObjectDetection& r = carried.detect(f);
      const auto t1 = Clock::now();
      if (pass == 0)
        continue;  // warm-up
      all.push_back(ms(t0, t1));
      (r.face_detector_ran ? with_face : without_face).push_back(ms(t0, t1));
    }
  }

  // Face detection alone: one call in the region update() uses above the hand (reduced scale,
  // sizes bounded by depth), against the stock full-frame call.
  FaceSkinModel face(FaceParams{}, SkinAdaptParams{});
  cv::CascadeClassifier cascade(FaceParams{}.cascade_path);
  std::vector<double> face_region, face_full;
  cv::Mat1f depth;
  cv::Mat gray;
  std::vector<cv::Rect> faces;
  for (int pass = 0; pass <= 3; ++pass) {
    for (const RgbdFrame& f : carried_frames) {
      const CarriedObjectDetection& r = carried.detect(f);
      depth = f.depth_m;
      const cv::Rect search = face.searchArea(f.intrinsics, r.roi, r.z_front_m);
      const auto t0 = Clock::now();
      face.detectFace(f.bgr, depth, f.intrinsics, search, r.z_front_m, r.z_front_m + 1.3);
      const auto t1 = Clock::now();
      cv::cvtColor(f.bgr, gray, cv::COLOR_BGR2GRAY);
      cv::equalizeHist(gray, gray);
      cascade.detectMultiScale(gray, faces, 1.1, 3, 0, {24, 24});
      const auto t2 = Clock::now();
      if (pass == 0)
        continue;
      face_region.push_back(ms(t0, t1));
      face_full.push_back(ms(t1, t2));
    }
  }

  LoadFreeHandDetector hand;
  std::vector<double> hand_ms;
  int hand_found = 0, hand_runs = 0;
  for (int pass = 0; pass <= passes; ++pass) {
    for (RgbdFrame& f : hand_frames) {
      f.stamp_s = stamp;
      stamp += 1.0 / 30.0;
      const auto t0 = Clock::now();
      const HandDetection& h = hand.detect(f);
      const auto t1 = Clock::now();
      if (pass == 0)
        continue;
      hand_ms.push_back(ms(t0, t1));
      hand_found += h.packet.status == VisionStatus::HandOnly;
      ++hand_runs;
    }
  }

  const double carried_median = median(all);
  const double hand_median = median(hand_ms);
  std::printf("bench_vision_skin: 640x480 simulator frames, 1 thread, medians in ms\n");
  std::printf(
      "carried object (skin, 000 §3A): median %.2f ms over %zu frames (budget 5 ms: "
      "%.2fx); without face detection %.2f ms; mean incl. face detection %.2f ms\n",
      carried_median, all.size(), carried_median / 5.0, median(without_face), mean(all));
  std::printf(
      "  face detector ran on %zu of %zu frames (every %.1f s = 1 in %.0f at 30 fps); "
      "frames with it: median %.1f ms\n",
      with_face.size(), all.size(), FaceParams{}.period_s, FaceParams{}.period_s * 30.0,
      with_face.empty() ? 0.0 : median(with_face));
  std::printf(
      "face detection per call: region above the hand, reduced scale %.1f ms; stock "
      "full frame %.1f ms (ratio %.2f)\n",
      median(face_region), median(face_full), median(face_region) / median(face_full));
  std::printf(
      "load-free hand (002): median %.2f ms over %zu frames (budget 3 ms: %.2fx), "
      "found in %d of %d\n",
      hand_median, hand_ms.size(), hand_median / 3.0, hand_found, hand_runs);
  return 0;
}
