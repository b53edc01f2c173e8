// Causes of the vision-mode episodes that ended wrong (docs/engine.md, "Known shortfalls"),
// each against the simulator's truth, and the safety cue it must not blind:
//  - natural-receiver: from the table view (SurfaceObject goal) the receiver's forearm, held
//    forward beside the table 0.42 m from the camera, was taken for the body (SF_body tripped
//    at its 0.42 m camera limit; the torso is 0.50 m away). The arm is not the body (the truth
//    mode's body is torso and head); a torso-wide surface as near still is.
//  - gloved-giver: the skin-coloured wooden block is skin to colour, so the skin detector's
//    hand mask covered the closing area (0.6 of it; the true hand 0.07): SF_hand's false
//    alarm. Depth tells the object's face from fingers (they stand 1.6 cm in front of it):
//    SF_hand now judges by depth alone (fingers_in_grasp_area.h); fingers across a
//    skin-coloured block held with a glove are flagged.
#include <QTest>
#include <cmath>
#include <string>

#include "engine/perception/vision_perception.h"
#include "engine/vision/vision_status.h"
#include "runner/vision_settings.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;
using namespace handover::perception;

namespace {

/// A camera pose from a recorded episode: position and orientation (w, x, y, z).
Eigen::Isometry3d recordedPose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = p;
  return T;
}

const char* labelName(int l) {
  static const char* names[] = {"background", "scene",   "robot", "object", "other",
                                "hand",       "forearm", "face",  "body"};
  return l >= 0 && l < 9 ? names[l] : "?";
}

}  // namespace

class TestPerceptionCauses : public QObject {
  Q_OBJECT

 private slots:
  void receiverArmBesideTheTableIsNotTheBody();
  void torsoNearTheTableViewIsTheBody();
  void skinColouredObjectIsNotFingers();
  void fingersAcrossASkinColouredObjectAreFlagged();
};

void TestPerceptionCauses::receiverArmBesideTheTableIsNotTheBody() {
  test::VisionSceneOptions o;
  o.scenario = "natural-receiver";
  o.settle_s = 6.0;  // the receiver waits, its right forearm held forward beside the table
  test::VisionScene scene(o);
  // natural-receiver --perception vision (replay_vision_episode, REPLAY_POSE=1): the camera
  // leaving home for the table view, 5.9–6.4 s; SF_body tripped at 6.4 s.
  const Eigen::Isometry3d poses[] = {
      recordedPose({0.476, 0.010, 0.906}, {-0.49893, 0.51274, -0.50057, 0.48744}),
      recordedPose({0.471, 0.024, 0.909}, {-0.49800, 0.52604, -0.49538, 0.47946}),
      recordedPose({0.465, 0.037, 0.912}, {-0.49694, 0.54025, -0.48959, 0.47062})};
  VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  int arm_in_view = 0;
  for (const Eigen::Isometry3d& T : poses) {
    test::SceneView view;
    scene.view(T, view);
    // The view holds what fooled the check: the forearm, nearer than the body.
    const cv::Mat1b forearm = view.maskOf(sim::SceneLabel::Forearm);
    const auto truth = test::trueNearestBody(view);
    QVERIFY(truth.has_value());
    const double true_d = (*truth - T.translation()).norm();
    double forearm_d = 1e9;
    for (int v = 0; v < forearm.rows; ++v)
      for (int u = 0; u < forearm.cols; ++u) {
        const float z = view.frame.depth_m.at<float>(v, u);
        if (forearm(v, u) != 0 && z > 0.f)
          forearm_d = std::min(forearm_d, view.frame.intrinsics.backproject(u, v, z).norm());
      }
    arm_in_view += forearm_d < true_d - 0.04;
    Request r;
    r.goal = Goal::SurfaceObject;
    r.object_id = 1;  // the scenario's juice box
    p.reset();
    const Percept& out = p.perceive(r, view.frame);
    QVERIFY(out.p_world_nearest_body.has_value());
    const Eigen::Vector3d pc = T.inverse() * *out.p_world_nearest_body;
    const Eigen::Vector2d uv = view.frame.intrinsics.project(pc);
    const int label =
        view.labels.at<unsigned char>(static_cast<int>(uv.y()), static_cast<int>(uv.x()));
    const double off_body = test::distanceToBody(view, *out.p_world_nearest_body);
    qInfo("body point %.3f m (%s, %.3f m off the body); true body %.3f m, forearm %.3f m",
          pc.norm(), labelName(label), off_body, true_d, forearm_d);
    QVERIFY2(off_body < 0.03, labelName(label));
    // Not nearer than the true body (beyond the depth noise), and not much farther either.
    QVERIFY2(std::abs(pc.norm() - true_d) < 0.04, qPrintable(QString::number(pc.norm())));
  }
  QVERIFY2(arm_in_view >= 2, "the forearm is not nearer than the body: the test proves nothing");
}

void TestPerceptionCauses::torsoNearTheTableViewIsTheBody() {
  // A torso-wide slab (35 cm) 0.45 m in front of a level camera, a wall behind: with the
  // SurfaceObject goal it is the nearest body point (SF_body must still see a leaning body).
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 200));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.5f));
  const int half = static_cast<int>(std::lround(0.35 / 2 * f.intrinsics.fx / 0.45));
  f.depth_m(cv::Range(60, 420), cv::Range(320 - half, 320 + half)).setTo(0.45f);
  f.T_world_camera =
      test::VisionScene::cameraFacing(Eigen::Vector3d(1.0, 0.0, 1.2), 1.0);  // level, z 1.2
  VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  Request r;
  r.goal = Goal::SurfaceObject;
  r.object_id = 1;
  const Percept& out = p.perceive(r, f);
  QVERIFY(out.p_world_nearest_body.has_value());
  const double d = (f.T_world_camera.inverse() * *out.p_world_nearest_body).z();
  QVERIFY2(std::abs(d - 0.45) < 0.01, qPrintable(QString::number(d)));
}

namespace {

/// SF_hand's cue on views of the held object from 0.45–0.55 m (the watch pose and the start
/// of the approach): how many were known, flagged, and the worst gap to the true hand's cover.
struct FingersViews {
  int known = 0, flagged = 0;
  double max_cover_error = 0.0;
};

FingersViews fingersOnViews(test::VisionScene& scene) {
  FingersViews out;
  VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  for (const double d : {0.45, 0.50, 0.55}) {
    for (const double dz : {0.0, 0.04}) {
      test::SceneView view;
      scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), d, {0.0, dz}), view);
      Request r;
      r.goal = Goal::CarriedObject;
      r.p_world_expected = scene.palmCentre();
      p.reset();
      // Found about the body tracker's palm, then seen again where the engine then expects
      // its grasp point (TrackPhase: its last sighting): the cue is given about that point.
      const Percept& found = p.perceive(r, view.frame);
      if (found.p_camera_grasp_centre)
        r.p_world_expected = view.frame.T_world_camera * *found.p_camera_grasp_centre;
      view.frame.stamp_s += 1.0 / 30.0;
      const Percept& out_p = p.perceive(r, view.frame);
      const FingersInGraspArea& f = p.fingersCheck();
      if (!f.known)
        continue;
      ++out.known;
      out.flagged += out_p.fingers_in_grasp_area.value_or(false);
      // The truth over the same pixels: the hand's share of the area's readings.
      const cv::Mat1b hand = view.maskOf(sim::SceneLabel::Hand);
      const FingersWorkspace& ws = p.fingersWorkspace();
      int readings = 0, hand_readings = 0;
      for (int v = f.area_px.y; v < f.area_px.y + f.area_px.height; ++v)
        for (int u = f.area_px.x; u < f.area_px.x + f.area_px.width; ++u) {
          const std::size_t i = static_cast<std::size_t>(v - ws.window.y) * ws.window.width +
                                static_cast<std::size_t>(u - ws.window.x);
          if (ws.range[i] == 0.f)
            continue;
          ++readings;
          hand_readings += hand(v, u) != 0;
        }
      const double true_cover = readings > 0 ? static_cast<double>(hand_readings) / readings : 0.0;
      out.max_cover_error = std::max(out.max_cover_error, std::abs(f.cover_fraction - true_cover));
      qInfo("  d=%.2f dz=%.2f from %-5s cover %.2f, true hand %.2f", d, dz, p.source().c_str(),
            f.cover_fraction, true_cover);
    }
  }
  return out;
}

}  // namespace

void TestPerceptionCauses::skinColouredObjectIsNotFingers() {
  test::VisionSceneOptions o;
  o.scenario = "gloved-giver";  // blue glove, skin-coloured wooden block held below its middle
  test::VisionScene scene(o);
  const FingersViews v = fingersOnViews(scene);
  QVERIFY2(v.known >= 4, qPrintable(QString::number(v.known)));
  QCOMPARE(v.flagged, 0);
  QVERIFY2(v.max_cover_error < 0.12, qPrintable(QString::number(v.max_cover_error)));
}

void TestPerceptionCauses::fingersAcrossASkinColouredObjectAreFlagged() {
  test::VisionSceneOptions o;
  o.scenario = "fingers-in-grasp-area";
  o.object = "wooden-block";
  o.glove = true;
  test::VisionScene scene(o);
  const FingersViews v = fingersOnViews(scene);
  QVERIFY2(v.known >= 4, qPrintable(QString::number(v.known)));
  // By depth, not colour: the gloved fingers stand in front of the block's face in every view
  // (the wrist model's split took them for the block's face at 0.45 m, when SF_hand used its
  // hand mask).
  QCOMPARE(v.flagged, v.known);
  QVERIFY2(v.max_cover_error < 0.12, qPrintable(QString::number(v.max_cover_error)));
}

QTEST_GUILESS_MAIN(TestPerceptionCauses)
#include "test_perception_causes.moc"
