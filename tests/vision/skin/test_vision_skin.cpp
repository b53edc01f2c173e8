// Skin-colour detectors against the simulator's ground truth (000 §3A, Eq. 2, Fig. 4a/d; 002):
// the carried object's mask and Eq. 5 tracking point across skin tones, lights, objects and
// camera poses; the load-free hand; the failure cases (dark, warm lamp, gloves) reported as
// such; bad frames.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/vision/frame_check.h"
#include "engine/vision/grasp_area.h"
#include "engine/vision/skin/load_free_hand_detector.h"
#include "engine/vision/skin/skin_carried_object_detector.h"
#include "engine/vision/skin/skin_range.h"
#include "engine/vision/vision_status.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision;

namespace {

const Eigen::Vector3f kLight{0.87f, 0.67f, 0.55f};
const Eigen::Vector3f kMedium{0.65f, 0.45f, 0.32f};
const Eigen::Vector3f kDark{0.40f, 0.27f, 0.18f};

double iou(const cv::Mat1b& a, const cv::Mat1b& b) {
  cv::Mat1b i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  const int nu = cv::countNonZero(u);
  return nu > 0 ? static_cast<double>(cv::countNonZero(i)) / nu : 0.0;
}

double median(std::vector<double> v) {
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The robot approaching the person: from 1.2 m (the face in view) to 0.5 m, with offsets. The
/// camera looks a little above the object so that the face is in the upper image, as an
/// eye-in-hand camera approaching from afar sees a person.
struct Pose {
  double distance_m;
  Eigen::Vector2d shift_yz;
};
const Pose kApproach[] = {{1.2, {0.0, 0.0}},   {1.0, {0.06, 0.0}}, {0.85, {-0.05, 0.03}},
                          {0.7, {0.0, -0.03}}, {0.6, {0.04, 0.0}}, {0.5, {0.0, 0.0}}};

struct FrameScore {
  VisionStatus status;
  std::string reason;
  double iou = 0.0;
  double tracking_error_m = std::numeric_limits<double>::infinity();
  bool adapted = false;
};

struct ConditionScore {
  std::string name;
  std::vector<FrameScore> frames;
  double medianIou() const {
    std::vector<double> v;
    for (const auto& f : frames)
      v.push_back(f.iou);
    return median(v);
  }
  double medianError() const {
    std::vector<double> v;
    for (const auto& f : frames)
      v.push_back(f.tracking_error_m);
    return median(v);
  }
};

/// Renders the approach once and runs one detector over it in order (stamps 0.25 s apart).
ConditionScore runCarried(const std::string& name, const test::VisionSceneOptions& options) {
  test::VisionScene scene(options);
  SkinCarriedObjectDetector detector;
  test::SceneView view;
  ConditionScore score{name, {}};
  double stamp = 0.0;
  for (const Pose& pose : kApproach) {
    const Eigen::Vector3d target = scene.taskObjectCentre();
    scene.view(test::VisionScene::cameraFacing(target, pose.distance_m, pose.shift_yz,
                                               Eigen::Vector3d(0.0, 0.0, 0.25 * pose.distance_m)),
               view);
    view.frame.stamp_s = stamp;
    stamp += 0.25;
    const CarriedObjectDetection& r = detector.detect(view.frame);
    const cv::Mat1b truth = view.maskOf(sim::SceneLabel::TaskObject);
    GraspAreaWorkspace ws;
    // Truth: Eq. 4–5 on the true mask with the ideal depth.
    const GraspArea truth_ga =
        measureGraspArea(truth, view.ideal_depth_m, view.frame.intrinsics, {}, ws);
    FrameScore f;
    f.status = r.packet.status;
    f.reason = r.reason;
    f.adapted = r.skin.adapted();
    if (r.packet.status == VisionStatus::ObjectSegmented) {
      f.iou = iou(r.object_mask, truth);
      f.tracking_error_m = (r.packet.p_camera_target - truth_ga.p_camera_tracking).norm();
    }
    score.frames.push_back(f);
  }
  return score;
}

QString describe(const ConditionScore& c) {
  QString s = QString("%1: IoU %2, error %3 mm;")
                  .arg(QString::fromStdString(c.name), -44)
                  .arg(c.medianIou(), 0, 'f', 3)
                  .arg(c.medianError() * 1000.0, 0, 'f', 1);
  for (const auto& f : c.frames)
    s += QString(" %1").arg(QString::fromUtf8(statusName(f.status).data()));
  return s;
}

test::VisionSceneOptions carried(const std::string& object, const Eigen::Vector3f& skin,
                                 const std::string& lighting) {
  test::VisionSceneOptions o;
  o.scenario = "natural-giver";
  o.object = object;
  o.skin_rgb = skin;
  o.lighting = lighting;
  o.settle_s = 2.0;
  return o;
}

RgbdFrame flatFrame(float depth) {
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 200));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(depth));
  return f;
}

}  // namespace

class TestVisionSkin : public QObject {
  Q_OBJECT

 private slots:
  void generalRangeIsEq2OnOpenCvScales();
  void faceColourNarrowsTheRangeWithinEq2();
  void badFramesAreInvalidInputWithAReason();
  void carriedObjectAcrossSkinLightObjectAndPose();
  void skinFailuresAreReportedNotGuessed();
  void loadFreeHandIsFoundWhenVisible();
  void buffersAreReusedAndTimeDifIsReported();
};

void TestVisionSkin::generalRangeIsEq2OnOpenCvScales() {
  // 000 Eq. 2 on 0–255 scales: H 0–128, S 59–175, V 0–255; OpenCV's hue is 0–180.
  const SkinRange g = generalSkinRange();
  QCOMPARE(g.lo[0], 0.0);
  QVERIFY(std::abs(g.hi[0] - 128.0 * 180.0 / 255.0) < 1e-9);
  QCOMPARE(g.lo[1], 59.0);
  QCOMPARE(g.hi[1], 175.0);
  QCOMPARE(g.lo[2], 0.0);
  QCOMPARE(g.hi[2], 255.0);
  QVERIFY(!g.adapted());
}

void TestVisionSkin::faceColourNarrowsTheRangeWithinEq2() {
  // A uniform "face" of a light skin colour: the range is built around it, inside Eq. 2.
  cv::Mat3b bgr(20, 20, cv::Vec3b(140, 171, 222));  // BGR of rgb (0.87, 0.67, 0.55)
  cv::Mat3b hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  const cv::Vec3b c = hsv(0, 0);
  SkinRange r;
  SkinAdaptWorkspace ws;
  QVERIFY(adaptSkinRange(bgr, hsv, {}, 3.5, ws, r));
  QCOMPARE(r.updated_at_s, 3.5);
  const SkinRange g = generalSkinRange();
  for (int k = 0; k < 3; ++k) {
    QVERIFY(r.lo[k] >= g.lo[k] && r.hi[k] <= g.hi[k]);
    QVERIFY2(std::abs(r.centre[k] - c[k]) <= 2.0, qPrintable(QString::number(k)));
    QVERIFY(c[k] >= r.lo[k] && c[k] <= r.hi[k]);
  }
  QVERIFY(r.hi[1] - r.lo[1] < g.hi[1] - g.lo[1]);  // narrower than Eq. 2
  // A face patch outside Eq. 2 (blue) says nothing about skin: no adaptation.
  bgr.setTo(cv::Vec3b(200, 60, 20));
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  SkinRange untouched;
  QVERIFY(!adaptSkinRange(bgr, hsv, {}, 4.0, ws, untouched));
  QVERIFY(!untouched.adapted());
}

void TestVisionSkin::badFramesAreInvalidInputWithAReason() {
  SkinCarriedObjectDetector carried_detector;
  LoadFreeHandDetector hand_detector;
  auto expectInvalid = [&](const RgbdFrame& f, const char* what) {
    const auto& a = carried_detector.detect(f);
    QVERIFY2(a.packet.status == VisionStatus::InvalidInput, what);
    QVERIFY2(!a.reason.empty(), what);
    const auto& b = hand_detector.detect(f);
    QVERIFY2(b.packet.status == VisionStatus::InvalidInput, what);
    QVERIFY2(!b.reason.empty(), what);
  };
  expectInvalid(RgbdFrame{}, "empty");
  RgbdFrame mismatch = flatFrame(1.0f);
  mismatch.depth_m = cv::Mat(240, 320, CV_32FC1, cv::Scalar(1.0));
  expectInvalid(mismatch, "size mismatch");
  QVERIFY(carried_detector.detect(mismatch).reason.find("320x240") != std::string::npos);
  expectInvalid(flatFrame(std::numeric_limits<float>::quiet_NaN()), "NaN depth");
  expectInvalid(flatFrame(0.0f), "all-zero depth");
  QVERIFY(carried_detector.detect(flatFrame(0.0f)).reason.find("no valid") != std::string::npos);
  // Partly NaN depth is usable: no crash, no InvalidInput.
  RgbdFrame partly = flatFrame(1.0f);
  partly.depth_m(cv::Rect(0, 0, 320, 480)).setTo(std::numeric_limits<float>::quiet_NaN());
  QVERIFY(carried_detector.detect(partly).packet.status != VisionStatus::InvalidInput);
  QVERIFY(hand_detector.detect(partly).packet.status != VisionStatus::InvalidInput);
}

void TestVisionSkin::carriedObjectAcrossSkinLightObjectAndPose() {
  std::vector<ConditionScore> conditions;
  const std::pair<const char*, Eigen::Vector3f> skins[] = {
      {"light", kLight}, {"medium", kMedium}, {"dark", kDark}};
  for (const auto& [skin_name, skin] : skins) {
    for (const char* light : {"normal", "cold"}) {
      for (const char* object : {"purple-box", "wooden-block"}) {
        conditions.push_back(runCarried(std::string(object) + " " + skin_name + " " + light,
                                        carried(object, skin, light)));
      }
    }
  }
  for (const char* object : {"red-cube", "blue-mug", "green-bottle", "orange-can"})
    conditions.push_back(
        runCarried(std::string(object) + " medium normal", carried(object, kMedium, "normal")));

  std::vector<double> ious, errors;
  int adapted = 0, frames = 0;
  for (const auto& c : conditions) {
    qInfo().noquote() << describe(c);
    for (const auto& f : c.frames) {
      ious.push_back(f.iou);
      errors.push_back(f.tracking_error_m);
      adapted += f.adapted;
      ++frames;
    }
  }
  const double median_iou = median(ious), median_error = median(errors);
  qInfo(
      "all %d frames: median IoU %.3f, median tracking error %.1f mm, face-adapted range in "
      "%d",
      frames, median_iou, median_error * 1000.0, adapted);
  QVERIFY2(median_iou >= 0.8, qPrintable(QString::number(median_iou)));
  QVERIFY2(median_error <= 0.01, qPrintable(QString::number(median_error)));
  // The face was found and used: the approach starts with the face in view.
  QVERIFY2(adapted > frames * 3 / 4, qPrintable(QString::number(adapted)));
  // The hard case the face is for (000 §3A): the skin-like wooden block held by light skin.
  for (const auto& c : conditions) {
    if (c.name == "wooden-block light normal") {
      QVERIFY2(c.medianIou() >= 0.8, qPrintable(describe(c)));
      QVERIFY2(c.medianError() <= 0.01, qPrintable(describe(c)));
    }
  }
}

void TestVisionSkin::skinFailuresAreReportedNotGuessed() {
  // Darkness, a warm lamp that saturates skin beyond Eq. 2, and a glove: skin colour cannot
  // work (000 §3A sends these to the wrist model). The detector must say so — Lost with a
  // reason — rather than hand over a wrong object.
  struct Case {
    const char* name;
    test::VisionSceneOptions options;
    const char* reason_word;
  };
  test::VisionSceneOptions gloved = carried("purple-box", kLight, "normal");
  gloved.glove = true;
  const Case cases[] = {{"dark", carried("purple-box", kLight, "dark"), "dark"},
                        {"warm", carried("wooden-block", kMedium, "warm"), "unreliable"},
                        {"gloved", gloved, "skin"}};
  for (const Case& c : cases) {
    const ConditionScore s = runCarried(c.name, c.options);
    qInfo().noquote() << describe(s) << QString::fromStdString(" — " + s.frames.back().reason);
    for (const auto& f : s.frames) {
      QVERIFY2(f.status == VisionStatus::Lost, qPrintable(describe(s)));
      QVERIFY2(f.reason.find(c.reason_word) != std::string::npos, f.reason.c_str());
    }
  }
}

void TestVisionSkin::loadFreeHandIsFoundWhenVisible() {
  // 002: the open palm is the largest skin area other than the face; found = status HandOnly,
  // its middle inside the true hand/forearm silhouette and within 8 cm of the true palm.
  int visible = 0, found = 0;
  for (const Eigen::Vector3f& skin : {kLight, kMedium, kDark}) {
    for (const char* light : {"normal", "cold"}) {
      test::VisionSceneOptions o;
      o.scenario = "natural-receiver";
      o.skin_rgb = skin;
      o.lighting = light;
      o.settle_s = 2.0;
      test::VisionScene scene(o);
      LoadFreeHandDetector detector;
      test::SceneView view;
      double stamp = 0.0;
      for (const Pose& pose : kApproach) {
        // From a little above the palm (it is held out flat): the palm, not its edge.
        const Eigen::Isometry3d T_world_camera = test::VisionScene::cameraFacing(
            scene.palmCentre(), pose.distance_m, pose.shift_yz + Eigen::Vector2d(0.0, 0.25));
        scene.view(T_world_camera, view);
        view.frame.stamp_s = stamp;
        stamp += 1.0 / 30.0;
        const cv::Mat1b palm = view.maskOf(sim::SceneLabel::Hand);
        if (cv::countNonZero(palm) < 100)
          continue;
        ++visible;
        const HandDetection& h = detector.detect(view.frame);
        const cv::Mat1b arm = palm | view.maskOf(sim::SceneLabel::Forearm);
        const Eigen::Vector3d p_camera_palm = T_world_camera.inverse() * scene.palmCentre();
        const bool ok = h.packet.status == VisionStatus::HandOnly && h.centre_px.x >= 0 &&
                        arm(cv::Point(h.centre_px)) != 0 &&
                        (h.packet.p_camera_target - p_camera_palm).norm() < 0.08;
        found += ok;
        if (!ok) {
          qInfo("missed: %s at %.2f m (%s), roi %dx%d+%d+%d", statusName(h.packet.status).data(),
                pose.distance_m, h.reason.c_str(), h.roi.width, h.roi.height, h.roi.x, h.roi.y);
          if (qEnvironmentVariableIsSet("SKIN_DUMP"))
            cv::imwrite("/tmp/skin_miss.png", view.frame.bgr);
        }
      }
    }
  }
  qInfo("load-free hand found in %d of %d frames where it is visible", found, visible);
  QVERIFY(visible >= 30);
  QVERIFY2(found >= 0.95 * visible, qPrintable(QString("%1/%2").arg(found).arg(visible)));
}

void TestVisionSkin::buffersAreReusedAndTimeDifIsReported() {
  test::VisionScene scene(carried("purple-box", kLight, "normal"));
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.8, Eigen::Vector2d::Zero(),
                                             Eigen::Vector3d(0.0, 0.0, 0.2)),
             view);
  SkinCarriedObjectDetector detector;
  view.frame.stamp_s = 10.0;
  const CarriedObjectDetection& a = detector.detect(view.frame);
  QCOMPARE(a.packet.time_dif_s, 0.0);
  QCOMPARE(a.packet.status, VisionStatus::ObjectSegmented);
  QVERIFY(a.face_detector_ran);
  const unsigned char* object_data = a.object_mask.data;
  view.frame.stamp_s = 10.1;
  const CarriedObjectDetection& b = detector.detect(view.frame);
  QVERIFY(std::abs(b.packet.time_dif_s - 0.1) < 1e-9);
  QCOMPARE(b.object_mask.data, object_data);
  QVERIFY(!b.face_detector_ran);  // within the 0.5 s period
  QVERIFY(b.skin.adapted());      // the range of the face seen 0.1 s ago
  QVERIFY(b.skin.updated_at_s >= 10.0);
  // Long after the face (hold 5 s), with the face out of view: back to Eq. 2.
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.6), view);
  view.frame.stamp_s = 20.0;
  const CarriedObjectDetection& c = detector.detect(view.frame);
  QVERIFY(c.face_detector_ran);
  QVERIFY2(!c.face_seen, "the face is above the image at 0.6 m looking straight");
  QVERIFY(!c.skin.adapted());
}

QTEST_GUILESS_MAIN(TestVisionSkin)
#include "test_vision_skin.moc"
