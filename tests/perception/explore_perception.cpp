// Exploration aid, not a test: one view through VisionPerception, with the label under the
// reported body point and overlays of the detectors' masks (/tmp/explore_*.png).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/perception/vision_perception.h"
#include "runner/vision_settings.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;

int main(int argc, char** argv) {
  test::VisionSceneOptions o;
  o.scenario = argc > 1 ? argv[1] : "natural-giver";
  const double d = argc > 2 ? std::stod(argv[2]) : 0.6;
  o.settle_s = argc > 3 ? std::stod(argv[3]) : 3.0;
  const int goal = argc > 4 ? std::stoi(argv[4]) : 1;
  const double dz = argc > 5 ? std::stod(argv[5]) : 0.0;
  if (argc > 6)
    o.object = argv[6];
  if (argc > 7)
    o.lighting = argv[7];
  if (argc > 8)
    o.glove = std::string(argv[8]) == "1";
  const double dy = argc > 9 ? std::stod(argv[9]) : 0.0;
  test::VisionScene scene(o);
  test::SceneView view;
  const Eigen::Vector3d target = goal == 2 ? scene.palmCentre() : scene.taskObjectCentre();
  const Eigen::Isometry3d T = test::VisionScene::cameraFacing(target, d, {dy, dz});
  scene.view(T, view);
  perception::VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  perception::Request r;
  r.goal = static_cast<perception::Goal>(goal);
  const perception::Percept& out = p.perceive(r, view.frame);
  if (std::getenv("EXPLORE_TIMING") != nullptr) {  // steady-state cost per frame, median
    std::vector<double> ms;
    for (int i = 0; i < 60; ++i) {
      view.frame.stamp_s += 1.0 / 30.0;
      const auto t0 = std::chrono::steady_clock::now();
      p.perceive(r, view.frame);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin() + 10, ms.end());
    std::printf("perceive: median %.2f ms over 50 frames (after 10 warm-up)\n", ms[35]);
  }
  std::printf("status %s from %s: %s\n", vision::statusName(out.packet.status).data(),
              p.source().c_str(), out.reason.c_str());
  if (const auto* w = p.wristDetection())
    std::printf("wrist: %s (%s), forearm sections %d, hand px %d, point %.3f %.3f %.3f\n",
                vision::statusName(w->packet.status).data(), w->reason.c_str(), w->forearm_sections,
                cv::countNonZero(w->hand_mask), w->packet.p_camera_target.x(),
                w->packet.p_camera_target.y(), w->packet.p_camera_target.z());
  const auto truth = test::trueNearestBody(view);
  if (out.p_world_nearest_body) {
    const Eigen::Vector3d pc = T.inverse() * *out.p_world_nearest_body;
    const Eigen::Vector2d uv = view.frame.intrinsics.project(pc);
    const int label = view.labels.at<unsigned char>(int(uv.y()), int(uv.x()));
    std::printf(
        "body point %.3f %.3f %.3f at px (%.0f, %.0f) label %d, %.3f m; truth %.3f m, err %.3f\n",
        out.p_world_nearest_body->x(), out.p_world_nearest_body->y(), out.p_world_nearest_body->z(),
        uv.x(), uv.y(), label, pc.norm(), truth ? (*truth - T.translation()).norm() : -1.0,
        truth ? (*truth - *out.p_world_nearest_body).norm() : -1.0);
    cv::Mat img = view.frame.bgr.clone();
    cv::circle(img, cv::Point(int(uv.x()), int(uv.y())), 6, cv::Scalar(0, 255, 0), 2);
    if (truth) {
      const Eigen::Vector2d tv = view.frame.intrinsics.project(T.inverse() * *truth);
      cv::circle(img, cv::Point(int(tv.x()), int(tv.y())), 6, cv::Scalar(0, 0, 255), 2);
    }
    if (const auto* w = p.wristDetection()) {
      img.setTo(cv::Scalar(255, 0, 0), w->forearm_mask);
      img.setTo(cv::Scalar(0, 255, 255), w->hand_mask);
      img.setTo(cv::Scalar(255, 0, 255), w->object_mask);
    }
    cv::imwrite("/tmp/explore_overlay.png", img);
  }
  cv::Mat lab;
  view.labels.convertTo(lab, CV_8U, 28);
  cv::applyColorMap(lab, lab, cv::COLORMAP_JET);
  cv::imwrite("/tmp/explore_labels.png", lab);
  cv::imwrite("/tmp/explore_bgr.png", view.frame.bgr);
  return 0;
}
