// Pointing to choose an object (002): the fingertip of Eq. 1–2 on drawn contours, and the whole
// Fig. 8 pipeline against the simulator's ground truth, including 002's Table 1 protocol.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/vision/pointing/fingertip.h"
#include "engine/vision/pointing/pointing_detector.h"
#include "engine/vision/pointing/same_distance.h"
#include "tests/vision/pointing/pointing_fixture.h"
#include "tests/vision/pointing/table1.h"

using namespace handover;
using namespace handover::vision;

namespace {

/// The outer contour of a filled polygon drawn into an image.
std::vector<cv::Point> contourOf(const std::vector<cv::Point>& polygon,
                                 cv::Size size = {640, 480}) {
  cv::Mat1b img(size, static_cast<unsigned char>(0));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(img, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  return contours.at(0);
}

double distance(const cv::Point2d& a, const Eigen::Vector2d& b) {
  return std::hypot(a.x - b.x(), a.y - b.y());
}

}  // namespace

class TestVisionPointing : public QObject {
  Q_OBJECT

 private slots:
  void fingertipOfADrawnFingerIsItsEnd();
  void valleyBetweenFingersFailsEq2();
  void badInputIsInvalidWithAReason();
  void noSkinIsLostAndAFistIsHandOnly();
  void fingertipNearTheTrueIndexTip();
  void picksThePointedObjectNotTheDistractor();
  void detectionRateTable1Quick();
};

void TestVisionPointing::fingertipOfADrawnFingerIsItsEnd() {
  // A palm (80 × 70 px) with one finger (16 px wide) sticking out 60 px to the left, its end
  // rounded to a point at (140, 205).
  const std::vector<cv::Point> hand{{300, 170}, {300, 240}, {220, 240}, {220, 213}, {160, 213},
                                    {140, 205}, {160, 197}, {220, 197}, {220, 170}};
  const std::vector<cv::Point> c = contourOf(hand);
  FingertipParams p;
  p.span_px = 20;
  const Fingertip tip = findFingertip(c, p, cv::Rect(0, 0, 640, 480));
  QVERIFY(tip.found);
  QVERIFY2(std::hypot(tip.tip_px.x - 140, tip.tip_px.y - 205) <= 2.0,
           qPrintable(QString("tip at %1,%2").arg(tip.tip_px.x).arg(tip.tip_px.y)));
  QVERIFY(tip.cos_theta > 0.5);
  // The palm's corners are right angles: cos Θ ≈ 0 there, below the threshold.
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == cv::Point(300, 170))
      QVERIFY(tipCosine(c, static_cast<int>(i), p.span_px) < 0.1);
  }
  // The orientation of the contour does not matter (Eq. 2 is signed by it).
  std::vector<cv::Point> reversed(c.rbegin(), c.rend());
  const Fingertip again = findFingertip(reversed, p, cv::Rect(0, 0, 640, 480));
  QVERIFY(again.found);
  QCOMPARE(again.tip_px, tip.tip_px);
  // A finger leaving the image is cut by the border: its corners there are not tips.
  const Fingertip cut = findFingertip(c, p, cv::Rect(150, 0, 490, 480));
  QVERIFY(!cut.found || cut.tip_px.x >= 153);
}

void TestVisionPointing::valleyBetweenFingersFailsEq2() {
  // Two fingers side by side (16 px wide, 8 px apart, tips at (188, 96) and (212, 96)); the
  // valley between them at (200, 176) is more acute than the tips. Eq. 1 alone would take the
  // valley; Eq. 2 must not.
  const std::vector<cv::Point> v{{180, 220}, {180, 110}, {188, 96},  {196, 110},
                                 {196, 170}, {200, 176}, {204, 170}, {204, 110},
                                 {212, 96},  {220, 110}, {220, 220}};
  const std::vector<cv::Point> c = contourOf(v);
  const int span = 20;
  int valley = -1;
  double nearest = 1e9;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double dist = std::hypot(c[i].x - 200, c[i].y - 176);
    if (dist < nearest) {
      nearest = dist;
      valley = static_cast<int>(i);
    }
  }
  QVERIFY(nearest <= 1.5);
  QVERIFY2(tipCosine(c, valley, span) > 0.8, "the valley is acute (Eq. 1 accepts it)");
  QVERIFY(tipCosine(c, valley, span) > tipCosine(c, 0, span));
  QVERIFY2(tipConvexity(c, valley, span) < 0.0, "Eq. 2 rejects it");
  FingertipParams p;
  p.span_px = span;
  const Fingertip tip = findFingertip(c, p, cv::Rect(0, 0, 640, 480));
  QVERIFY(tip.found);
  const double to_tip1 = std::hypot(tip.tip_px.x - 188, tip.tip_px.y - 96);
  const double to_tip2 = std::hypot(tip.tip_px.x - 212, tip.tip_px.y - 96);
  QVERIFY2(std::min(to_tip1, to_tip2) <= 3.0,
           qPrintable(QString("tip at %1,%2").arg(tip.tip_px.x).arg(tip.tip_px.y)));
  QVERIFY(tipConvexity(c, tip.index, span) > 0.0);
  // Reversed, the valley still fails Eq. 2.
  std::vector<cv::Point> reversed(c.rbegin(), c.rend());
  QVERIFY(tipConvexity(reversed, static_cast<int>(c.size()) - 1 - valley, span) < 0.0);
}

void TestVisionPointing::badInputIsInvalidWithAReason() {
  PointingDetector detector;
  RgbdFrame frame;
  auto expectInvalid = [&](const char* what) {
    const PointingResult& r = detector.detect(frame);
    QVERIFY2(r.packet.status == VisionStatus::InvalidInput, what);
    QVERIFY2(!r.reason.empty(), what);
    QVERIFY(!r.found());
  };
  expectInvalid("empty frame");
  frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(80, 120, 200));
  expectInvalid("no depth");
  frame.depth_m = cv::Mat1f(240, 320, 0.8f);
  expectInvalid("depth of another size");
  frame.depth_m = cv::Mat1f(480, 640, 0.0f);
  expectInvalid("no valid depth");
  QVERIFY(detector.detect(frame).reason.find("depth") != std::string::npos);
  frame.depth_m = cv::Mat1f(480, 640, std::numeric_limits<float>::quiet_NaN());
  expectInvalid("NaN depth");
  frame.depth_m = cv::Mat1f(480, 640, 0.8f);
  frame.bgr = cv::Mat(480, 640, CV_8UC1, cv::Scalar(0));
  expectInvalid("grey rgb");
  QVERIFY(detector.detect(frame).reason.find("rgb") != std::string::npos);
}

void TestVisionPointing::noSkinIsLostAndAFistIsHandOnly() {
  PointingDetector detector;
  RgbdFrame frame;
  frame.stamp_s = 1.0;
  frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 60, 30));  // blue: no skin
  frame.depth_m = cv::Mat1f(480, 640, 0.8f);
  const PointingResult& lost = detector.detect(frame);
  QCOMPARE(lost.packet.status, VisionStatus::Lost);
  QVERIFY(!lost.reason.empty());
  QCOMPARE(lost.packet.time_dif_s, 0.0);
  // A skin-coloured square (a fist seen from the front): a hand, but no fingertip.
  frame.stamp_s = 1.1;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(12, 100, 200));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  frame.bgr(cv::Rect(300, 300, 70, 70)).setTo(bgr.at<cv::Vec3b>(0, 0));
  const PointingResult& fist = detector.detect(frame);
  QCOMPARE(fist.packet.status, VisionStatus::HandOnly);
  QVERIFY(fist.hand_found && !fist.fingertip_found);
  QVERIFY(std::abs(fist.packet.time_dif_s - 0.1) < 1e-9);
  QVERIFY(std::abs(fist.hand_centroid_px.x - 334.5) < 1.0);
  QVERIFY(std::abs(fist.packet.p_camera_target.z() - 0.8) < 1e-6);
}

void TestVisionPointing::fingertipNearTheTrueIndexTip() {
  test::PointingScene ps({});
  test::SceneView view;
  ps.scene().view(ps.T_world_camera(), view);
  const Eigen::Vector2d tip_px = ps.indexTipPx();
  // The simulator's tip is on the drawn finger (labels), a little inside its end.
  const Eigen::Vector2d inside =
      tip_px + 3.0 * (ps.px(ps.scene().palmCentre()) - tip_px).normalized();
  QCOMPARE(static_cast<int>(view.labels.at<unsigned char>(static_cast<int>(inside.y()),
                                                          static_cast<int>(inside.x()))),
           static_cast<int>(sim::SceneLabel::Hand));
  PointingDetector detector;
  const PointingResult& r = detector.detect(view.frame);
  QVERIFY2(r.fingertip_found, r.reason.c_str());
  const double err = distance(r.fingertip_px, tip_px);
  const double px_per_m = view.frame.intrinsics.fx / r.fingertip_depth_m;
  qInfo("fingertip %.1f px (%.1f mm) from the true index tip; cos theta %.2f", err,
        1000.0 * err / px_per_m, r.tip_cos_theta);
  QVERIFY2(err < 8.0, qPrintable(QString("fingertip %1 px from the truth").arg(err)));
  // Its depth is the finger's: within 1.5 cm of the true tip's distance from the camera.
  const double z_true =
      (ps.T_world_camera().inverse() * ps.scene().world().human().p_world_index_tip()).z();
  QVERIFY(std::abs(r.fingertip_depth_m - z_true) < 0.015);
  // The direction points from the hand toward the object. 002's hand centre sits below the
  // index finger of a thumb-up hand, so its ray is tilted; the finger's own axis is not.
  const Eigen::Vector2d to_target = (ps.targetPx() - tip_px).normalized();
  auto degreesOff = [&](const Eigen::Vector2d& dir) {
    return std::acos(std::clamp(dir.dot(to_target), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  };
  const double finger_off = degreesOff(r.direction_px);
  PointingParams hand_centre;
  hand_centre.direction_radius_m = hand_centre.hand_radius_m;
  PointingDetector hand_detector(hand_centre);
  const double hand_off = degreesOff(hand_detector.detect(view.frame).direction_px);
  qInfo(
      "direction off the line to the object: %.1f deg from the hand centre, %.1f deg along "
      "the finger (aiming error of this gesture included)",
      hand_off, finger_off);
  QVERIFY(hand_off < 25.0);
  QVERIFY(finger_off < 8.0);
}

void TestVisionPointing::picksThePointedObjectNotTheDistractor() {
  // The blue mug stands 15 cm beyond the red cube on the table, equidistant from the camera:
  // a candidate region of its own, but below the pointing ray (which runs down into the table).
  test::PointingSetup setup;
  setup.distractor_id = 3;
  test::PointingScene ps(setup);
  test::SceneView view;
  ps.scene().view(ps.T_world_camera(), view);
  PointingDetector detector;
  const PointingResult& r = detector.detect(view.frame);
  QCOMPARE(r.packet.status, VisionStatus::ObjectPointedAt);
  const cv::Mat1b task = view.maskOf(sim::SceneLabel::TaskObject);
  const cv::Mat1b other = view.maskOf(sim::SceneLabel::OtherObject);
  const int selected = cv::countNonZero(r.object_mask);
  const int on_task = cv::countNonZero(r.object_mask & task);
  const int on_other = cv::countNonZero(r.object_mask & other);
  qInfo("selected %d px: %d on the task object, %d on the distractor; %.1f px from its centre",
        selected, on_task, on_other, distance(r.object_centroid_px, ps.targetPx()));
  QVERIFY(on_task > 0.8 * selected);
  QVERIFY(on_other == 0);
  QVERIFY(distance(r.object_centroid_px, ps.targetPx()) < 30.0);  // 002's success criterion
  // The distractor was a candidate at the same distance (so the ray decided, not the depth).
  const cv::Mat1b& mug = other;
  const Eigen::Vector2d mug_px = ps.px(ps.distractor()->T_world_object().translation());
  const cv::Mat1b same = detector.sameDistanceMask();
  int mug_same = 0, mug_total = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (mug(v, u) != 0 && std::hypot(u - mug_px.x(), v - mug_px.y()) < 40.0) {
        ++mug_total;
        mug_same += same(v, u) != 0;
      }
    }
  }
  QVERIFY2(
      mug_total > 200 && mug_same > 0.5 * mug_total,
      qPrintable(QString("mug %1 of %2 px at the same distance").arg(mug_same).arg(mug_total)));
  // 3D: the point is the cube's visible face, within its half-size of the true centre.
  const Eigen::Vector3d p_camera_true = ps.T_world_camera().inverse() * ps.targetCentre();
  QVERIFY((r.packet.p_camera_target - p_camera_true).norm() < 0.035);
  QVERIFY(r.packet.p_camera_target.z() < p_camera_true.z());  // the front face is nearer
}

void TestVisionPointing::detectionRateTable1Quick() {
  // 002 Table 1 with fewer trials (the full table is test_vision_pointing_table1, slow):
  // θ 180/185/190°, d = 100 mm.
  const std::vector<test::Table1> tables =
      test::measureTable1({180.0, 185.0, 190.0}, {0.10}, 6, test::table1Variants());
  for (const test::Table1& t : tables) {
    test::printTable1(t);
    QVERIFY2(t.rate(180.0, 0.10) >= 0.7, "002: 70 % at 180°; we must not do worse");
  }
}

QTEST_GUILESS_MAIN(TestVisionPointing)
#include "test_vision_pointing.moc"
