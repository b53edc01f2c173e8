// Exploration aid (not a test): renders one case, runs the wrist model, prints per-label depth
// statistics and the detector's scores, writes an overlay PNG into the current directory.
// explore_wrist <scenario> [object] [distance_m] [shift_y] [shift_z] [glove 0|1] [lighting]
#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/vision/wrist/wrist_model_detector.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  test::VisionSceneOptions o;
  o.scenario = argc > 1 ? argv[1] : "natural-giver";
  if (argc > 2 && std::string(argv[2]) != "-")
    o.object = argv[2];
  const double d = argc > 3 ? std::atof(argv[3]) : 0.8;
  const Eigen::Vector2d shift(argc > 4 ? std::atof(argv[4]) : 0.0,
                              argc > 5 ? std::atof(argv[5]) : 0.0);
  if (argc > 6)
    o.glove = std::atoi(argv[6]) != 0;
  if (argc > 7)
    o.lighting = argv[7];
  test::VisionScene scene(o);
  test::SceneView view;
  // PALM=1: aim at the palm (an empty hand held out, e.g. natural-receiver).
  const Eigen::Vector3d target =
      std::getenv("PALM") != nullptr ? scene.palmCentre() : scene.taskObjectCentre();
  scene.view(test::VisionScene::cameraFacing(target, d, shift), view);
  const cv::Mat1f ideal = view.ideal_depth_m;
  for (auto label : {sim::SceneLabel::TaskObject, sim::SceneLabel::Hand, sim::SceneLabel::Forearm,
                     sim::SceneLabel::Body}) {
    const cv::Mat1b m = view.maskOf(label);
    const cv::Rect r = cv::boundingRect(m);
    double mn = 0, mx = 0;
    cv::minMaxLoc(ideal, &mn, &mx, nullptr, nullptr, m);
    std::printf("label %d: %d px bbox (%d,%d %dx%d) depth %.3f..%.3f mean %.3f\n", int(label),
                cv::countNonZero(m), r.x, r.y, r.width, r.height, mn, mx, cv::mean(ideal, m)[0]);
  }
  vision::WristModelDetector det;
  for (int i = 0; i < 5; ++i)
    det.detect(view.frame);
  const auto t0 = std::chrono::steady_clock::now();
  const int reps = 20;
  for (int i = 0; i < reps; ++i)
    det.detect(view.frame);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
      reps;
  const vision::WristDetection& r = det.detect(view.frame);
  const cv::Mat1b truth = view.maskOf(sim::SceneLabel::TaskObject);
  vision::GraspAreaWorkspace ws;
  const vision::GraspArea g = vision::measureGraspArea(
      truth, view.ideal_depth_m, view.frame.intrinsics, det.params().gripper, ws);
  const double inter = cv::countNonZero(truth & r.object_mask),
               uni = cv::countNonZero(truth | r.object_mask);
  const Eigen::Vector3d e = r.packet.p_camera_target - g.p_camera_tracking;
  std::printf(
      "status %s (%s): IoU %.3f, err %.4f (%.4f %.4f %.4f), hand px %d (on hand %d), "
      "forearm sections %d, %.2f ms\n",
      std::string(vision::statusName(r.packet.status)).c_str(), r.reason.c_str(),
      uni > 0 ? inter / uni : 0.0, e.norm(), e.x(), e.y(), e.z(), cv::countNonZero(r.hand_mask),
      cv::countNonZero(r.hand_mask & view.maskOf(sim::SceneLabel::Hand)), r.forearm_sections, ms);
  std::printf("truth tracking (%.4f %.4f %.4f) px (%.1f %.1f); got px (%.1f %.1f)\n",
              g.p_camera_tracking.x(), g.p_camera_tracking.y(), g.p_camera_tracking.z(),
              g.tracking_px.x, g.tracking_px.y, r.grasp.tracking_px.x, r.grasp.tracking_px.y);
  std::printf("grasp: graspable %d band (%d,%d %dx%d) width %.3f height %.3f obj w %.3f h %.3f\n",
              int(r.grasp.graspable), r.grasp.band_px.x, r.grasp.band_px.y, r.grasp.band_px.width,
              r.grasp.band_px.height, r.grasp.width_m, r.grasp.height_m, r.grasp.object_width_m,
              r.grasp.object_height_m);
  {
    const cv::Mat1f sensed = view.frame.depth_m;
    const cv::Mat1b valid = truth & (sensed > 0.f);
    const auto& sm = r.object_surface;
    const cv::Rect tb = cv::boundingRect(truth);
    auto mz = [&](int u, int v) {
      const auto& K = view.frame.intrinsics;
      return 1.0 / sm.inverseDepth((u - K.cx) / K.fx, (v - K.cy) / K.fy);
    };
    std::printf("sensed mean on truth %.4f; model z at truth corners %.4f %.4f %.4f %.4f c3 %.3f\n",
                cv::mean(sensed, valid)[0], mz(tb.x, tb.y), mz(tb.x + tb.width, tb.y),
                mz(tb.x, tb.y + tb.height), mz(tb.x + tb.width, tb.y + tb.height), sm.c[3]);
  }
  {
    std::printf("object mask by true label:");
    for (int l = 0; l < sim::kSceneLabelCount; ++l)
      std::printf(" %d:%d", l,
                  cv::countNonZero(r.object_mask & view.maskOf(static_cast<sim::SceneLabel>(l))));
    std::printf("\n");
  }
  if (std::getenv("SECTIONS") != nullptr) {
    const auto& ax = det.scanner().axis();
    std::printf("axis origin (%.1f %.1f) dir (%.2f %.2f) wrist %d begin %d\n", ax.origin_px.x,
                ax.origin_px.y, ax.dir.x, ax.dir.y, det.wristSection(),
                det.scanner().forearmBegin());
    for (const auto& sec : det.scanner().sections())
      std::printf("s %6.1f c (%5.1f %5.1f) w %.3f z %.3f a2 %7.2f med %7.2f rms %.4f n %d %s\n",
                  sec.s_px, sec.centre().x, sec.centre().y, sec.width_m, sec.depth_m, sec.fit.a2,
                  sec.a2_median, sec.fit.rms_m, sec.fit.n, sec.arm_like ? "ARM" : "");
  }
  // Overlay: grey = depth, red = object found, blue = hand found, green = forearm, white
  // outline = true object.
  cv::Mat vis;
  cv::Mat1f dz = view.frame.depth_m;
  dz.convertTo(vis, CV_8U, -150.0, 300.0);
  cv::cvtColor(vis, vis, cv::COLOR_GRAY2BGR);
  vis.setTo(cv::Scalar(0, 0, 255), r.object_mask);
  vis.setTo(cv::Scalar(255, 0, 0), r.hand_mask);
  vis.setTo(cv::Scalar(0, 255, 0), r.forearm_mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(truth.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(vis, contours, -1, cv::Scalar(255, 255, 255), 1);
  cv::Mat1b hand_truth = view.maskOf(sim::SceneLabel::Hand);
  cv::findContours(hand_truth, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(vis, contours, -1, cv::Scalar(0, 255, 255), 1);
  cv::line(vis, r.wrist_px[0], r.wrist_px[1], cv::Scalar(255, 0, 255), 2);
  cv::circle(vis, cv::Point(int(g.tracking_px.x), int(g.tracking_px.y)), 3, {255, 255, 255}, -1);
  cv::circle(vis, cv::Point(int(r.grasp.tracking_px.x), int(r.grasp.tracking_px.y)), 3,
             {0, 255, 255}, -1);
  cv::imwrite("explore.png", vis);
  // EDGES=1: per 4th row of the found band, leftmost and rightmost column found and true.
  if (std::getenv("EDGES") != nullptr) {
    const cv::Rect& band = r.grasp.band_px;
    auto ends = [](const cv::Mat1b& m, int v) {
      int a = -1, b = -1;
      for (int u = 0; u < m.cols; ++u)
        if (m(v, u)) {
          a = a < 0 ? u : a;
          b = u;
        }
      return std::pair{a, b};
    };
    for (int v = band.y; v < band.y + band.height; v += 4) {
      const auto [fa, fb] = ends(r.object_mask, v);
      const auto [ta, tb] = ends(truth, v);
      std::printf("v%3d found %3d..%3d true %3d..%3d\n", v, fa, fb, ta, tb);
    }
  }
  // ROW=v: one image row across the object: label, mask found (O object, h hand), ideal,
  // sensed and fitted depth in mm.
  if (const char* row = std::getenv("ROW"); row != nullptr) {
    const int v = std::atoi(row);
    const cv::Rect box = cv::boundingRect(truth | view.maskOf(sim::SceneLabel::Hand));
    const auto& K = view.frame.intrinsics;
    for (int u = std::max(0, box.x - 6); u < std::min(K.width, box.x + box.width + 6); ++u) {
      const int l = view.labels.at<unsigned char>(v, u);
      const double w = r.object_surface.inverseDepth((u - K.cx) / K.fx, (v - K.cy) / K.fy);
      std::printf("u%3d %c %c ideal %4d sensed %4d fit %4d\n", u,
                  l == 3   ? 'O'
                  : l == 5 ? 'h'
                  : l == 6 ? 'f'
                  : l == 8 ? 'b'
                           : '.',
                  r.object_mask(v, u) ? 'O' : (r.hand_mask(v, u) ? 'h' : '.'),
                  int(std::lround(ideal(v, u) * 1000)),
                  int(std::lround(view.frame.depth_m.at<float>(v, u) * 1000)),
                  w > 0 ? int(std::lround(1000 / w)) : 0);
    }
  }
  // Depth profile of every 4th row of the hand and object, every 2nd column: label letter.
  if (std::getenv("PROFILE") != nullptr) {
    const cv::Rect box = cv::boundingRect(truth | view.maskOf(sim::SceneLabel::Hand));
    for (int v = box.y; v < box.y + box.height; v += 4) {
      std::printf("v%3d:", v);
      for (int u = box.x - 4; u < box.x + box.width + 4; u += 2) {
        const int l = view.labels.at<unsigned char>(v, u);
        const char c = l == 3 ? 'O' : l == 5 ? 'h' : l == 6 ? 'f' : l == 8 ? 'b' : '.';
        std::printf(" %c%3d", c, int(std::lround(ideal(v, u) * 1000)) % 1000);
      }
      std::printf("\n");
    }
  }
  return 0;
}
