// Debugging aid, not a test: SF_hand's cue (000 §3D) over many people, objects and lights.
// For each scenario file: the held object seen through VisionPerception from an approach
// (1.0 → 0.45 m, level and from above, aside), as the engine's camera sees it; per view the
// flag, the closing area and the cover, beside the truth (the scenario's
// give.fingers_across_grasp_area, and the true hand pixels in the true pads' band). One summary
// line per file: views known, flagged.
//
//   sfhand_sweep [-v] [-o DIR] FILE.json...     (-v: every view; -o: overlays of flagged views)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/perception/vision_perception.h"
#include "engine/vision/vision_status.h"
#include "runner/vision_settings.h"
#include "sim/link/truth_perception.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;

namespace {

struct View {
  double d, dy, dz;
};
// The watch pose ~0.8–1.0 m, then the approach down to the Kinect's 0.45 m; the engine's camera
// rides 8 cm above the tool axis, level, so later views are from above the grasp point.
const View kViews[] = {{1.0, 0.0, 0.0},    {0.9, 0.04, 0.02}, {0.8, -0.03, 0.04},  {0.7, 0.0, 0.06},
                       {0.65, 0.03, 0.08}, {0.6, 0.0, 0.08},  {0.55, -0.02, 0.08}, {0.5, 0.0, 0.06},
                       {0.47, 0.02, 0.08}, {0.45, 0.0, 0.04}};

}  // namespace

int main(int argc, char** argv) {
  bool verbose = false;
  std::filesystem::path out_dir;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-v") == 0)
      verbose = true;
    else if (std::strcmp(argv[i], "-o") == 0 && i + 1 < argc)
      out_dir = argv[++i];
    else
      files.emplace_back(argv[i]);
  }
  if (!out_dir.empty())
    std::filesystem::create_directories(out_dir);
  perception::VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  for (const std::string& file : files) {
    test::VisionSceneOptions o;
    o.scenario = file;
    std::unique_ptr<test::VisionScene> made;
    try {
      made = std::make_unique<test::VisionScene>(o);
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", file.c_str(), e.what());
      continue;
    }
    test::VisionScene& scene = *made;
    const bool across = scene.scenario().behaviour.give &&
                        scene.scenario().behaviour.give->fingers_across_grasp_area;
    p.reset();
    int known = 0, flagged = 0, seen = 0, index = 0;
    std::vector<Eigen::Vector3d> sightings;
    double band_min = 1.0, band_max = 0.0, free_min = 1.0, free_max = -1.0;
    double stamp = 0.0;
    for (const View& v : kViews) {
      ++index;
      scene.step(0.1);
      stamp += 0.1;
      const Eigen::Vector3d c = scene.taskObjectCentre();
      const Eigen::Isometry3d T = test::VisionScene::cameraFacing(
          c, v.d, {v.dy, v.dz}, Eigen::Vector3d(0.0, 0.0, v.dz * 0.5));
      test::SceneView view;
      scene.view(T, view);
      view.frame.stamp_s = stamp;
      // As the engine asks: about the body tracker's hand until it has sightings, then about
      // the mean of its last ten (TargetEstimator's SightingMean).
      perception::Request r;
      r.goal = perception::Goal::CarriedObject;
      r.p_world_expected = scene.palmCentre();
      if (!sightings.empty()) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& q : sightings)
          mean += q;
        r.p_world_expected = mean / static_cast<double>(sightings.size());
      }
      const perception::Percept& out = p.perceive(r, view.frame);
      const perception::FingersInGraspArea& f = p.fingersCheck();
      if (out.p_camera_grasp_centre && vision::hasTarget(out.packet.status)) {
        sightings.push_back(T * *out.p_camera_grasp_centre);
        if (sightings.size() > 10)
          sightings.erase(sightings.begin());
      }
      seen += vision::hasTarget(out.packet.status);
      known += out.fingers_in_grasp_area.has_value();
      flagged += out.fingers_in_grasp_area.value_or(false);
      // The truth: the true grip point (as the truth perception places it), its row, and the
      // true hand pixels in the pads' band (±1.25 cm) over the object's columns.
      const Eigen::Vector3d approach = T.linear().col(2);
      const Eigen::Vector3d p_grip_world =
          sim::trueGraspCentre(scene.world().taskObject(), approach);
      const Eigen::Vector3d p_grip = T.inverse() * p_grip_world;
      const CameraIntrinsics& K = view.frame.intrinsics;
      const double grip_row = K.project(p_grip).y();
      const cv::Mat1b obj = view.maskOf(sim::SceneLabel::TaskObject);
      const cv::Mat1b hand = view.maskOf(sim::SceneLabel::Hand);
      cv::Rect ob = cv::boundingRect(obj);
      int true_band_hand = 0, band_px = 0;
      const int half = static_cast<int>(0.0125 * K.fy / p_grip.z());
      for (int row = int(grip_row) - half; row <= int(grip_row) + half; ++row) {
        if (row < 0 || row >= hand.rows)
          continue;
        for (int u = ob.x; u < ob.x + ob.width; ++u) {
          ++band_px;
          true_band_hand += hand(row, u) != 0;
        }
      }
      // In 3D (ideal depth, world z): the object's top and the highest hand point over the
      // object's columns, in front of its far side: the free height above the hand.
      double obj_top_z = -1e9, hand_top_z = -1e9;
      for (int row = 0; row < hand.rows; ++row)
        for (int u = ob.x; u < ob.x + ob.width; ++u) {
          const float z = view.ideal_depth_m.at<float>(row, u);
          if (!(z > 0.f))
            continue;
          const Eigen::Vector3d pw = T * K.backproject(u, row, z);
          if (obj(row, u) != 0)
            obj_top_z = std::max(obj_top_z, pw.z());
          else if (hand(row, u) != 0)
            hand_top_z = std::max(hand_top_z, pw.z());
        }
      const double free_m = obj_top_z - hand_top_z;
      free_min = std::min(free_min, free_m);
      free_max = std::max(free_max, free_m);
      if (std::getenv("SWEEP_DUMP") != nullptr && index == std::atoi(std::getenv("SWEEP_DUMP"))) {
        // Sensed depth against the true object's nearest point, and the labels, every 3rd px.
        float zn = 1e9f;
        for (int row = ob.y; row < ob.y + ob.height; ++row)
          for (int u = ob.x; u < ob.x + ob.width; ++u)
            if (obj(row, u) != 0 && view.ideal_depth_m.at<float>(row, u) > 0.f)
              zn = std::min(zn, view.ideal_depth_m.at<float>(row, u));
        std::printf(
            "  depth (F <-2.5 cm, f <-1.2, n <-0.5, 0, 1..9 cm behind, # farther) | labels "
            "(o object, h hand, a forearm, b body)\n");
        for (int row = ob.y - 12; row < ob.y + ob.height + 6; row += 3) {
          std::string a, b;
          for (int u = ob.x - 24; u < ob.x + ob.width + 12; u += 3) {
            if (row < 0 || u < 0 || row >= 480 || u >= 640)
              continue;
            const float z = view.frame.depth_m.at<float>(row, u);
            const double rel = (z - zn) * 100.0;
            char ch = ' ';
            if (z > 0.f)
              ch = rel < -2.5   ? 'F'
                   : rel < -1.2 ? 'f'
                   : rel < -0.5 ? 'n'
                   : rel < 0.5  ? '0'
                   : rel < 9.5  ? char('0' + int(rel + 0.5))
                                : '#';
            a += ch;
            const int l = view.labels.at<unsigned char>(row, u);
            b += l == 3 ? 'o' : l == 5 ? 'h' : l == 6 ? 'a' : l == 8 ? 'b' : '.';
          }
          std::printf("  %3d %s | %s\n", row, a.c_str(), b.c_str());
        }
      }
      if (std::getenv("SWEEP_DUMP") != nullptr && index == std::atoi(std::getenv("SWEEP_DUMP"))) {
        const perception::FingersWorkspace& fw = p.fingersWorkspace();
        std::printf(
            "  check window x%d y%d %dx%d, area y%d-%d; per column: face range, then each "
            "band row (. none, - behind the face, o on it, F in front)\n",
            fw.window.x, fw.window.y, fw.window.width, fw.window.height, f.area_px.y,
            f.area_px.y + f.area_px.height - 1);
        for (int uu = 0; uu < fw.window.width; uu += 2) {
          std::string col;
          for (int vv = f.area_px.y - fw.window.y;
               vv < f.area_px.y + f.area_px.height - fw.window.y; ++vv) {
            const float a = fw.range[vv * fw.window.width + uu];
            const float fc = fw.face[uu];
            col += a == 0.f                                 ? '.'
                   : fw.cls[vv * fw.window.width + uu] == 2 ? 'F'
                   : a > fc + 0.003f                        ? '-'
                                                            : 'o';
          }
          // Where the column's farthest reading below the top lies, and its label.
          float best = 0.f;
          int best_v = -1;
          for (int vv = 0; vv < fw.window.height; ++vv)
            if (fw.cls[vv * fw.window.width + uu] != 0 &&
                fw.range[vv * fw.window.width + uu] > best) {
              best = fw.range[vv * fw.window.width + uu];
              best_v = vv;
            }
          const int lab =
              best_v >= 0 ? view.labels.at<unsigned char>(fw.window.y + best_v, fw.window.x + uu)
                          : -1;
          std::printf("  u%3d face %.3f %s  (column max %.3f at row %d, label %d)\n",
                      fw.window.x + uu, fw.face[uu], col.c_str(), best, fw.window.y + best_v, lab);
        }
      }
      const vision::WristDetection* w = p.wristDetection();
      const double in_band = band_px > 0 ? double(true_band_hand) / band_px : 0.0;
      band_min = std::min(band_min, in_band);
      band_max = std::max(band_max, in_band);
      // Vision's grip row, and the true hand's topmost row over the object's columns.
      double vision_grip_row = -1.0;
      if (out.p_camera_grasp_centre)
        vision_grip_row = K.project(*out.p_camera_grasp_centre).y();
      int hand_top = -1;
      for (int row = 0; row < hand.rows && hand_top < 0; ++row)
        for (int u = ob.x; u < ob.x + ob.width; ++u)
          if (hand(row, u) != 0) {
            hand_top = row;
            break;
          }
      if (std::getenv("SWEEP_VIEWS") != nullptr) {  // one machine-readable line per view
        const double grip_err = out.p_camera_grasp_centre
                                    ? (T * *out.p_camera_grasp_centre - p_grip_world).norm()
                                    : -1.0;
        // The grasp point against the expected one: vertical, lateral, along the heading.
        Eigen::Vector3d off = Eigen::Vector3d::Zero();
        if (out.p_camera_grasp_centre && r.p_world_expected) {
          const Eigen::Vector3d dv = T * *out.p_camera_grasp_centre - *r.p_world_expected;
          Eigen::Vector3d fwd = T.linear().col(2);
          fwd.z() = 0.0;
          fwd.normalize();
          const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(fwd);
          off = {dv.z(), dv.dot(side), dv.dot(fwd)};
        }
        std::printf("VIEW %s %d %d %d %.3f %.3f %.4f %s %d %.3f %.3f %.3f %.3f %d\n",
                    std::filesystem::path(file).stem().string().c_str(), across, index,
                    f.known ? 1 : 0, f.cover_fraction,
                    band_px > 0 ? double(true_band_hand) / band_px : 0.0, grip_err,
                    p.source().c_str(), out.fingers_in_grasp_area.has_value() ? 1 : 0, f.offset_m,
                    off.x(), off.y(), off.z(), out.fingers_in_grasp_area.value_or(false) ? 1 : 0);
      }
      if (verbose) {
        std::printf(
            "  v%02d d=%.2f dz=%.2f %-16s %-5s fingers %s cover %.2f area y%d-%d x%d-%d | true: "
            "obj rows %d-%d grip row %.0f (vision %.0f) hand top %d, in band %.2f | %s\n",
            index, v.d, v.dz, std::string(vision::statusName(out.packet.status)).c_str(),
            p.source().c_str(),
            out.fingers_in_grasp_area ? (*out.fingers_in_grasp_area ? "YES" : "no ") : "?  ",
            f.cover_fraction, f.area_px.y, f.area_px.y + f.area_px.height, f.area_px.x,
            f.area_px.x + f.area_px.width, ob.y, ob.y + ob.height, grip_row, vision_grip_row,
            hand_top, band_px > 0 ? double(true_band_hand) / band_px : 0.0,
            out.reason.substr(0, 100).c_str());
        if (const vision::WristDetection* wd = p.wristDetection())
          std::printf("      wrist GA: graspable %d height %.3f width %.3f (object %.3f x %.3f)\n",
                      wd->grasp.graspable, wd->grasp.height_m, wd->grasp.width_m,
                      wd->grasp.object_width_m, wd->grasp.object_height_m);
      }
      if (!out_dir.empty() && (std::getenv("SWEEP_ALL") != nullptr ||
                               out.fingers_in_grasp_area.value_or(false) != across)) {
        cv::Mat img = view.frame.bgr.clone();
        if (w != nullptr) {
          img.setTo(cv::Scalar(255, 0, 0), w->forearm_mask);
          img.setTo(cv::Scalar(0, 255, 255), w->hand_mask);
          img.setTo(cv::Scalar(255, 0, 255), w->object_mask);
        }
        // The check's own view: vertical surfaces dark, fingers in front of the face red.
        const perception::FingersWorkspace& fw = p.fingersWorkspace();
        for (int vv = 0; vv < fw.window.height; ++vv)
          for (int uu = 0; uu < fw.window.width; ++uu) {
            const unsigned char cls = fw.cls[vv * fw.window.width + uu];
            if (cls == 2)
              img.at<cv::Vec3b>(fw.window.y + vv, fw.window.x + uu) = cv::Vec3b(0, 0, 255);
            else if (cls == 1)
              img.at<cv::Vec3b>(fw.window.y + vv, fw.window.x + uu) /= 2;
          }
        if (f.known)
          cv::rectangle(img, f.area_px, cv::Scalar(0, 255, 0), 1);
        cv::line(img, {ob.x - 10, int(grip_row)}, {ob.x + ob.width + 10, int(grip_row)},
                 cv::Scalar(0, 0, 255), 1);
        if (vision_grip_row >= 0)
          cv::line(img, {ob.x - 10, int(vision_grip_row)},
                   {ob.x + ob.width + 10, int(vision_grip_row)}, cv::Scalar(255, 128, 0), 1);
        cv::Mat lab;
        view.labels.convertTo(lab, CV_8U, 28);
        cv::applyColorMap(lab, lab, cv::COLORMAP_JET);
        cv::Mat row;
        cv::hconcat(std::vector<cv::Mat>{view.frame.bgr, img, lab}, row);
        if (std::getenv("SWEEP_CROP") != nullptr) {  // the object and the hand, 3x
          const cv::Rect crop = cv::Rect(ob.x - 50, ob.y - 40, ob.width + 100, ob.height + 80) &
                                cv::Rect(0, 0, 640, 480);
          std::vector<cv::Mat> parts;
          for (const cv::Mat& m : {view.frame.bgr, img, lab}) {
            cv::Mat big;
            cv::resize(m(crop), big, cv::Size(), 3.0, 3.0, cv::INTER_NEAREST);
            parts.push_back(big);
          }
          cv::hconcat(parts, row);
        }
        const std::string stem = std::filesystem::path(file).stem().string();
        char name[256];
        std::snprintf(name, sizeof name, "%s_v%02d.png", stem.c_str(), index);
        cv::imwrite((out_dir / name).string(), row);
      }
    }
    std::printf(
        "%-48s across %d  seen %2d known %2d flagged %2d  true hand in the pads' band %.2f-%.2f, "
        "free above the hand %.3f-%.3f m\n",
        std::filesystem::path(file).stem().string().c_str(), across, seen, known, flagged, band_min,
        band_max, free_min, free_max);
    std::fflush(stdout);
  }
  return 0;
}
