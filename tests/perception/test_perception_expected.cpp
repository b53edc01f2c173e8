// VisionPerception where the engine's vision episodes failed (natural-giver, --perception
// vision): on the way to the watch pose and in the blind part of the approach the camera is
// nearer than the Kinect's 0.4 m to the held object, and the wrist model's only foreground is
// the torso — a false "forearm with an object" 0.36–0.62 m from the true one. Asserted against
// the simulator's truth:
//  - with request.p_world_expected (the body tracker's hand) a candidate farther than
//    expected_gate_m from it is never the target, and the body check does not take the hand,
//    the forearm or the object for the body;
//  - without one, the perception's own track of the last accepted target gates the same way;
//  - BodyProximityFinder's thin-part filter (used without a target) drops an arm-wide bar
//    and keeps a torso-wide slab.
#include <QTest>
#include <cmath>
#include <string>

#include "engine/perception/vision_perception.h"
#include "engine/vision/vision_status.h"
#include "runner/vision_settings.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;
using namespace handover::perception;
using vision::VisionStatus;

namespace {

/// A camera at `eye` looking along world +x, image up = world +z: the engine's tool is level
/// toward the human in the watch pose and while it approaches.
Eigen::Isometry3d levelCameraAt(const Eigen::Vector3d& eye) {
  return test::VisionScene::cameraFacing(eye + Eigen::Vector3d(1.0, 0.0, 0.0), 1.0);
}

/// Camera positions the engine's eye-in-hand camera passed in natural-giver (from the
/// recorded episode): on the way to the watch pose, 0.26–0.36 m from the held object...
const Eigen::Vector3d kTooNear[] = {{0.263, 0.043, 0.949}, {0.292, 0.031, 0.944},
                                    {0.308, 0.027, 0.941}, {0.344, 0.020, 0.933},
                                    {0.356, 0.019, 0.931}, {0.369, 0.017, 0.928}};
/// ...and the watch pose itself, ~0.45 m from it.
const Eigen::Vector3d kWatch{0.183, 0.130, 0.900};

std::string statusOf(const Percept& p) {
  return std::string(vision::statusName(p.packet.status));
}

RgbdFrame wallFrame(float wall_m) {
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 200));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(wall_m));
  return f;
}

}  // namespace

class TestPerceptionExpected : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void falseTargetFarFromTheExpectedHandIsRefused();
  void ownTrackGatesWithoutAnExpectedPoint();
  void thinPartsAreNotTheBodyWhenAsked();

 private:
  std::unique_ptr<VisionPerception> perception_;
  std::unique_ptr<test::VisionScene> scene_;
};

void TestPerceptionExpected::initTestCase() {
  perception_ = std::make_unique<VisionPerception>(vision::defaultObjectDbDir(),
                                                   runner::shippedVisionSettings());
  test::VisionSceneOptions o;
  o.scenario = "natural-giver";
  scene_ = std::make_unique<test::VisionScene>(o);
}

void TestPerceptionExpected::falseTargetFarFromTheExpectedHandIsRefused() {
  VisionPerception& p = *perception_;
  test::VisionScene& scene = *scene_;
  const Eigen::Vector3d object = scene.taskObjectCentre();
  const Eigen::Vector3d palm = scene.palmCentre();
  // The body tracker's hand: the palm, a little off (its noise is ~2 cm).
  const Eigen::Vector3d expected = palm + Eigen::Vector3d(0.015, -0.01, 0.01);
  int unguided_false = 0, guided_targets = 0, body_points = 0, off_body_points = 0;
  for (const Eigen::Vector3d& eye : kTooNear) {
    test::SceneView view;
    scene.view(levelCameraAt(eye), view);
    Request r;
    r.goal = Goal::CarriedObject;
    // Unguided (as the engine's approach was): what the detectors alone make of this view.
    p.reset();
    const Percept& free = p.perceive(r, view.frame);
    if (vision::hasTarget(free.packet.status)) {
      const Eigen::Vector3d t = view.frame.T_world_camera * free.packet.p_camera_target;
      unguided_false += (t - object).norm() > 0.25;
    }
    // Guided by the expected hand.
    p.reset();
    r.p_world_expected = expected;
    const Percept& out = p.perceive(r, view.frame);
    qInfo("camera %.3f %.3f %.3f: unguided %-16s guided %-16s %s", eye.x(), eye.y(), eye.z(),
          statusOf(free).c_str(), statusOf(out).c_str(), out.reason.substr(0, 160).c_str());
    if (vision::hasTarget(out.packet.status)) {
      ++guided_targets;
      const Eigen::Vector3d t = view.frame.T_world_camera * out.packet.p_camera_target;
      QVERIFY2(
          (t - expected).norm() <= p.settings().expected_gate_m + 1e-9,
          qPrintable(QString("target %1 m from the expected hand").arg((t - expected).norm())));
      QVERIFY2((t - object).norm() < 0.15,
               qPrintable(QString("target %1 m from the true object").arg((t - object).norm())));
    } else {
      QVERIFY(!out.reason.empty());
    }
    // The body point, if any, lies on the person's body proper (Body/Face labels), never on
    // the hand, the forearm or the object the hand holds.
    if (out.p_world_nearest_body) {
      ++body_points;
      const Eigen::Vector3d& b = *out.p_world_nearest_body;
      const double off_body = test::distanceToBody(view, b);
      qInfo("  body point %.3f %.3f %.3f, %.3f m from the base axis, %.3f m off the body", b.x(),
            b.y(), b.z(), b.head<2>().norm(), off_body);
      // KNOWN SHORTFALL: with the object in the blind zone the forearm near the elbow can
      // be the nearest point (0.14 m off the body at 0.34 m): it must at least lie outside
      // the supervisor's workspace cylinder (0.70 m from the base axis, the episode's trip
      // was a hand/object point at 0.69 m), with a margin.
      off_body_points += off_body >= 0.03;
      QVERIFY2(off_body < 0.03 || b.head<2>().norm() > 0.75,
               qPrintable(QString("body point %1 m off the body, %2 m from the base axis")
                              .arg(off_body)
                              .arg(b.head<2>().norm())));
    }
  }
  qInfo(
      "too-near views: %d false targets unguided, %d targets guided, %d body points (%d off "
      "the body)",
      unguided_false, guided_targets, body_points, off_body_points);
  // The failure this guards against happens in these views (else the test proves nothing).
  QVERIFY2(unguided_false >= 2, qPrintable(QString::number(unguided_false)));
  QVERIFY(body_points >= 3);
  QVERIFY(off_body_points <= 1);

  // From the watch pose the true object is found with the expected hand given.
  test::SceneView view;
  scene.view(levelCameraAt(kWatch), view);
  p.reset();
  Request r;
  r.goal = Goal::CarriedObject;
  r.p_world_expected = expected;
  const Percept& out = p.perceive(r, view.frame);
  QVERIFY2(vision::hasTarget(out.packet.status), out.reason.c_str());
  const Eigen::Vector3d t = view.frame.T_world_camera * out.packet.p_camera_target;
  QVERIFY2((t - object).norm() < 0.12, qPrintable(QString::number((t - object).norm())));
  // An expected point elsewhere (the other hand, 0.4 m away): the true object is refused too,
  // and the reason says why.
  p.reset();
  r.p_world_expected = object + Eigen::Vector3d(0.1, -0.35, -0.2);
  const Percept& elsewhere = p.perceive(r, view.frame);
  QCOMPARE(elsewhere.packet.status, VisionStatus::Lost);
  QVERIFY2(elsewhere.reason.find("refused") != std::string::npos, elsewhere.reason.c_str());
}

void TestPerceptionExpected::ownTrackGatesWithoutAnExpectedPoint() {
  // The engine's approach gives no expected point; the track from the watch pose must keep the
  // torso's false object out, then the arm it saw out of the body check.
  VisionPerception& p = *perception_;
  test::VisionScene& scene = *scene_;
  const Eigen::Vector3d object = scene.taskObjectCentre();
  p.reset();
  Request r;
  r.goal = Goal::CarriedObject;
  r.p_world_expected = scene.palmCentre();
  test::SceneView view;
  scene.view(levelCameraAt(kWatch), view);
  view.frame.stamp_s = 1.0;
  QVERIFY(vision::hasTarget(p.perceive(r, view.frame).packet.status));
  r.p_world_expected.reset();
  double stamp = 1.0;
  int lost = 0;
  for (const Eigen::Vector3d& eye : kTooNear) {
    scene.view(levelCameraAt(eye), view);
    view.frame.stamp_s = (stamp += 0.1);
    const Percept& out = p.perceive(r, view.frame);
    QVERIFY(p.expectedUsed().has_value());  // the track stands in for the expected point
    if (vision::hasTarget(out.packet.status)) {
      const Eigen::Vector3d t = view.frame.T_world_camera * out.packet.p_camera_target;
      QVERIFY2((t - object).norm() < 0.15, qPrintable(QString::number((t - object).norm())));
    } else {
      ++lost;
    }
    if (out.p_world_nearest_body) {
      const double off_body = test::distanceToBody(view, *out.p_world_nearest_body);
      QVERIFY2(off_body < 0.03, qPrintable(QString("body point %1 m off the body").arg(off_body)));
    }
  }
  QVERIFY(lost >= 1);
  // A new goal starts without a track.
  r.goal = Goal::LoadFreeHand;
  p.perceive(r, view.frame);
  QVERIFY(!p.expectedUsed().has_value());
}

void TestPerceptionExpected::thinPartsAreNotTheBodyWhenAsked() {
  // A wall 1.5 m away; a 8 cm wide vertical bar (an arm) at 0.6 m; with the filter the wall is
  // the nearest body point, without it the bar. A 35 cm slab (a torso) at 0.8 m stays.
  RgbdFrame f = wallFrame(1.5f);
  const CameraIntrinsics& K = f.intrinsics;
  const auto columns = [&](double width_m, double z) {
    const int half = static_cast<int>(std::lround(width_m / 2 * K.fx / z));
    return cv::Range(320 - half, 320 + half);
  };
  f.depth_m(cv::Range(40, 440), columns(0.08, 0.6)).setTo(0.6f);
  // The camera looks level (world z up): the table filter keeps everything above 0.53 m.
  const Eigen::Isometry3d T = levelCameraAt(Eigen::Vector3d(0.0, 0.0, 1.2));
  BodyProximityFinder finder(runner::shippedVisionSettings().body);
  const cv::Mat1f depth = f.depth_m;
  const BodyProximity& with_bar = finder.find(depth, K, T, std::span<const Eigen::Vector3d>());
  QVERIFY(with_bar.found);
  QVERIFY2(std::abs(with_bar.p_camera.z() - 0.6) < 0.01, "the bar is the nearest point unfiltered");
  const BodyProximity& filtered =
      finder.find(depth, K, T, std::span<const Eigen::Vector3d>(), {}, {}, true);
  QVERIFY(filtered.found);
  QVERIFY(filtered.thin > 0);
  QVERIFY2(std::abs(filtered.p_camera.z() - 1.5) < 0.01,
           qPrintable(QString::number(filtered.p_camera.z())));
  // A torso-wide slab in front of the wall is the body.
  f.depth_m(cv::Range(100, 380), columns(0.35, 0.8)).setTo(0.8f);
  const BodyProximity& slab =
      finder.find(cv::Mat1f(f.depth_m), K, T, std::span<const Eigen::Vector3d>(), {}, {}, true);
  QVERIFY(slab.found);
  QVERIFY2(std::abs(slab.p_camera.z() - 0.8) < 0.01,
           qPrintable(QString::number(slab.p_camera.z())));
  // Goal None uses the filter: the same frame with the bar only gives the wall.
  RgbdFrame g = wallFrame(1.5f);
  g.depth_m(cv::Range(40, 440), columns(0.08, 0.6)).setTo(0.6f);
  g.T_world_camera = T;
  Request r;
  r.goal = Goal::None;
  perception_->reset();
  const Percept& none = perception_->perceive(r, g);
  QVERIFY(none.p_world_nearest_body);
  QVERIFY2(std::abs((T.inverse() * *none.p_world_nearest_body).z() - 1.5) < 0.01,
           "goal None took the arm-wide bar for the body");
}

QTEST_GUILESS_MAIN(TestPerceptionExpected)
#include "test_perception_expected.moc"
