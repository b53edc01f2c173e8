// The patch tracker (vision::PatchTracker) against the simulator's truth: anchored on a held
// object's true grasp centre at the Kinect's last depth range, it follows the centre in colour
// as an eye-in-hand camera comes in beside the tool axis to 0.15 m.

#include <QtTest>
#include <cmath>

#include "engine/vision/tracking/patch_tracker.h"
#include "sim/link/truth_perception.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;
using namespace handover::test;

namespace {

struct Errors {
  Stats across_mm;
  bool anchored = false;
  int tracked = 0, views = 0;
};

Errors approach(const char* scenario, const vision::PatchTrackerParams& params) {
  VisionSceneOptions o;
  o.scenario = scenario;
  VisionScene scene(o);
  const sim::SimObject* held = scene.world().human().held();
  Errors e;
  if (!held)
    return e;
  const Eigen::Vector3d target = sim::trueGraspCentre(*held, Eigen::Vector3d::UnitX());
  // The camera 8 cm above the tool axis, looking along it (+x), as the approach holds it.
  auto cameraAt = [&](double depth) {
    return VisionScene::cameraFacing(target, depth, Eigen::Vector2d(0.0, 0.08),
                                     Eigen::Vector3d(0.0, 0.0, 0.08));
  };
  SceneView view;
  vision::PatchTracker tracker(params);
  const Eigen::Isometry3d T0 = cameraAt(0.42);
  scene.view(T0, view);
  if (!tracker.anchor(view.frame.bgr, view.frame.depth_m, view.frame.intrinsics,
                      T0.inverse() * target))
    return e;
  e.anchored = true;
  for (double depth = 0.40; depth >= 0.15; depth -= 0.01) {
    const Eigen::Isometry3d T = cameraAt(depth);
    scene.view(T, view);
    const Eigen::Vector3d p_true = T.inverse() * target;
    // The engine's prediction is off by its arm model's drift: 4 mm here.
    const Eigen::Vector3d p_pred = p_true + Eigen::Vector3d(0.003, -0.002, 0.002);
    ++e.views;
    const auto s = tracker.track(view.frame.bgr, view.frame.intrinsics, p_pred);
    if (!s)
      continue;
    ++e.tracked;
    const Eigen::Vector3d d = p_true.normalized();
    e.across_mm.add((s->bearing_camera - d * d.dot(s->bearing_camera)).norm() * p_true.norm() *
                    1e3);
  }
  return e;
}

}  // namespace

class TestColourSighting : public QObject {
  Q_OBJECT

 private slots:
  void followsTheGraspCentreBelowTheDepthRange_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<bool>("lit");
    for (const char* s :
         {"natural-giver", "gloved-giver", "warm-light", "cold-light", "hold-and-drive"})
      QTest::newRow(s) << QString(s) << true;
    QTest::newRow("dark-giver") << QString("dark-giver") << false;
  }
  void followsTheGraspCentreBelowTheDepthRange() {
    QFETCH(QString, scenario);
    QFETCH(bool, lit);
    const Errors e = approach(scenario.toUtf8().constData(), vision::PatchTrackerParams{});
    qInfo(
        "%s: anchored %d, tracked %d of %d views (0.40 to 0.15 m); across the line mean %.1f "
        "max %.1f mm",
        qPrintable(scenario), e.anchored, e.tracked, e.views, e.across_mm.mean, e.across_mm.max);
    if (!lit) {
      // In the dark the patch has no contrast to match: no sightings, none wrong. The engine
      // then keeps the last 3D sighting's grasp point, as before.
      QVERIFY(!e.anchored);
      return;
    }
    QVERIFY(e.anchored);
    // Measured: 24–25 of 25 views, mean 0.9–1.9 mm, max 2.6–4.4 mm across the line, where the
    // arm model's drift to be corrected is ~5–10 mm (docs/engine.md).
    QVERIFY2(e.tracked >= 0.8 * e.views, "the patch was lost");
    QVERIFY(e.across_mm.mean < 3.0);
    QVERIFY(e.across_mm.max < 8.0);
  }

  void unusableInputIsRefused() {
    vision::PatchTracker tracker;
    const CameraIntrinsics K;
    const Eigen::Vector3d ahead(0.0, 0.0, 0.42);
    QVERIFY(!tracker.track(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(90)), K, ahead));
    // No image, wrong types, a point behind the camera or at the border, no contrast.
    cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar::all(90));
    cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(255));
    const cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(0.42));
    QVERIFY(!tracker.anchor(cv::Mat(), depth, K, ahead));
    QVERIFY(!tracker.anchor(bgr, cv::Mat(480, 640, CV_16UC1, cv::Scalar(420)), K, ahead));
    QVERIFY(!tracker.anchor(bgr, depth, K, Eigen::Vector3d(0.0, 0.0, -0.42)));
    QVERIFY(!tracker.anchor(bgr, depth, K, K.backproject(10.0, 240.0, 0.42)));
    QVERIFY(!tracker.anchor(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(90)), depth, K, ahead));
    // Nothing at the point's depth (all behind it): nothing to match.
    QVERIFY(!tracker.anchor(bgr, cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.9)), K, ahead));
    QVERIFY(!tracker.anchored());
    // A textured patch anchors, and is found again where it is.
    QVERIFY(tracker.anchor(bgr, depth, K, ahead));
    const auto s = tracker.track(bgr, K, ahead + Eigen::Vector3d(0.003, 0.0, 0.0));
    QVERIFY(s);
    QVERIFY((s->bearing_camera - ahead.normalized()).norm() < 0.002);
    // Grown past max_scale (the camera 3.5 times nearer): not trusted.
    QVERIFY(!tracker.track(bgr, K, ahead / 3.5));
  }
};

QTEST_GUILESS_MAIN(TestColourSighting)
#include "test_colour_sighting.moc"
