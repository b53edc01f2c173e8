// VisionPerception (engine/perception): per goal against the simulator's ground truth — the
// carried object's tracking point (000 Eq. 5) and graspability (Eq. 4), SF_hand's fingers in
// the grasp area, the load-free hand (002), the surface object with its confirmation, SF_body's
// nearest body point (000 §3D) — and bad frames.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/perception/vision_perception.h"
#include "engine/vision/vision_status.h"
#include "runner/vision_settings.h"
#include "tests/perception/perception_fixture.h"
#include "tests/vision/surface/surface_views.h"

using namespace handover;
using namespace handover::perception;
using vision::VisionStatus;

namespace {

struct View {
  double distance_m;
  Eigen::Vector2d shift_yz;
};
/// An approach from 1.0 m to 0.5 m with sideways and vertical offsets.
const View kApproach[] = {{1.0, {0.0, 0.0}},   {0.9, {0.05, 0.0}}, {0.8, {-0.04, 0.03}},
                          {0.7, {0.0, -0.03}}, {0.6, {0.03, 0.0}}, {0.5, {0.0, 0.02}}};

std::string statusOf(const Percept& p) {
  return std::string(vision::statusName(p.packet.status));
}

VisionPerception& sharedPerception() {
  // Loads the object database once for the whole suite; the shipped workcell and gripper.
  static VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  return p;
}

test::VisionSceneOptions scenario(const std::string& name, const std::string& object = {},
                                  const std::string& lighting = {}, double settle_s = 3.0) {
  test::VisionSceneOptions o;
  o.scenario = name;
  o.object = object;
  o.lighting = lighting;
  o.settle_s = settle_s;
  return o;
}

RgbdFrame flatFrame(float depth) {
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 200));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(depth));
  return f;
}

/// What vision reported for a table object seen from the robot's side, in the world.
struct SurfaceGrip {
  Eigen::Vector3d p_world_target;  ///< The detector's point (a face's centre, a label's axis).
  std::optional<Eigen::Vector3d> p_world_grip;  ///< Percept::p_camera_grasp_centre.
};

/// Eight oblique views of the scene's table object from the robot's side (0.55 → 0.52 m,
/// 5–12° aside, 30° down), through the shared perception; one entry per reported frame.
std::vector<SurfaceGrip> surfaceGripsFromTheRobotsSide(test::VisionScene& scene, int object_id) {
  VisionPerception& p = sharedPerception();
  p.reset();
  Request r;
  r.goal = Goal::SurfaceObject;
  r.object_id = object_id;
  const sim::SimObject& object = scene.world().taskObject();
  const Eigen::Vector3d centre = object.T_world_object().translation();
  const Eigen::Vector3d toward_robot = object.T_world_object().linear() * -Eigen::Vector3d::UnitX();
  constexpr double kDeg = 3.14159265358979 / 180.0;
  std::vector<SurfaceGrip> grips;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Isometry3d T =
        test::cameraOblique(centre, toward_robot, (5 + k) * kDeg, 30 * kDeg, 0.55 - 0.005 * k);
    scene.step(1.0 / 30.0);
    test::SceneView view;
    scene.view(T, view);
    const Percept& out = p.perceive(r, view.frame);
    if (out.packet.status != VisionStatus::ObjectOnSurface)
      continue;
    SurfaceGrip& g = grips.emplace_back();
    g.p_world_target = view.frame.T_world_camera * out.packet.p_camera_target;
    if (out.p_camera_grasp_centre)
      g.p_world_grip = view.frame.T_world_camera * *out.p_camera_grasp_centre;
  }
  return grips;
}

}  // namespace

class TestPerceptionVision : public QObject {
  Q_OBJECT

 private slots:
  void badFramesAreFrameInvalidWithAReason();
  void carriedObjectTrackingPointAgainstTruth();
  void wideCarriedObjectIsNotGraspable();
  void fingersAcrossTheGraspAreaAreFlagged();
  void loadFreeHandAgainstTruth();
  void surfaceObjectIsConfirmedBeforeReported();
  void surfaceObjectIsGrippedBelowItsTop();
  void cylinderOnSurfaceIsGrippedOnItsNearSide();
  void nearestBodyPointIsTheBodyNotTheArm();
  void noGoalFindsNothingButTheBody();
};

void TestPerceptionVision::badFramesAreFrameInvalidWithAReason() {
  VisionPerception& p = sharedPerception();
  for (const Goal goal : {Goal::None, Goal::CarriedObject, Goal::LoadFreeHand}) {
    Request r;
    r.goal = goal;
    RgbdFrame f;  // nothing at all
    QVERIFY(p.perceive(r, f).frame_invalid);
    QCOMPARE(p.perceive(r, f).packet.status, VisionStatus::InvalidInput);
    QVERIFY(p.perceive(r, f).reason.find("depth image is empty") != std::string::npos);
    f = flatFrame(1.0f);
    f.depth_m = cv::Mat(480, 640, CV_16UC1, cv::Scalar(800));
    QVERIFY(p.perceive(r, f).reason.find("32-bit float") != std::string::npos);
    f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    const Percept& nan = p.perceive(r, f);
    QVERIFY(nan.frame_invalid);
    QVERIFY2(nan.reason.find("no valid reading") != std::string::npos, nan.reason.c_str());
    QVERIFY(!nan.p_world_nearest_body);
    f.depth_m = cv::Mat(240, 320, CV_32FC1, cv::Scalar(1.0));
    QVERIFY(p.perceive(r, f).frame_invalid);
    QVERIFY(p.perceive(r, f).reason.find("intrinsics") != std::string::npos);
  }
  // The surface task needs colour, not depth: an RGB-only frame is usable, an empty one is not.
  Request surface;
  surface.goal = Goal::SurfaceObject;
  surface.object_id = 5;
  RgbdFrame f = flatFrame(1.0f);
  f.depth_m.release();
  const Percept& rgb_only = p.perceive(surface, f);
  QVERIFY2(!rgb_only.frame_invalid, rgb_only.reason.c_str());
  QCOMPARE(rgb_only.packet.status, VisionStatus::Lost);
  f.bgr.release();
  QVERIFY(p.perceive(surface, f).frame_invalid);
  QVERIFY(p.perceive(surface, f).reason.find("rgb image is empty") != std::string::npos);
  // A valid but empty view (a wall at 1.5 m): nothing found, not invalid, with a reason.
  Request carried;
  carried.goal = Goal::CarriedObject;
  const Percept& wall = p.perceive(carried, flatFrame(1.5f));
  QVERIFY(!wall.frame_invalid);
  QCOMPARE(wall.packet.status, VisionStatus::Lost);
  QVERIFY(!wall.reason.empty());
  QVERIFY(!wall.graspable && !wall.fingers_in_grasp_area);
  p.reset();
}

void TestPerceptionVision::carriedObjectTrackingPointAgainstTruth() {
  // Skin works in normal light, the wrist model everywhere (gloves, dark, warm): whichever
  // VisionPerception chose, its point must be Eq. 5's point of the true object.
  struct Condition {
    test::VisionSceneOptions options;
    const char* name;
  };
  const Condition conditions[] = {
      {scenario("natural-giver"), "natural-giver purple-box"},
      {scenario("natural-giver", "green-bottle"), "natural-giver green-bottle"},
      {scenario("gloved-giver"), "gloved-giver"},
      {scenario("dark-giver", "purple-box"), "dark-giver purple-box"},
      {scenario("warm-light"), "warm-light"},
  };
  VisionPerception& p = sharedPerception();
  test::Stats err;
  std::vector<double> errors;
  int frames = 0, found = 0, graspable = 0, from_wrist = 0, from_skin = 0, within_1cm = 0;
  for (const Condition& c : conditions) {
    test::VisionScene scene(c.options);
    p.reset();
    Request r;
    r.goal = Goal::CarriedObject;
    double stamp = 0.0;
    for (const View& v : kApproach) {
      test::SceneView view;
      scene.view(
          test::VisionScene::cameraFacing(scene.taskObjectCentre(), v.distance_m, v.shift_yz),
          view);
      view.frame.stamp_s = stamp;
      const Percept& out = p.perceive(r, view.frame);
      if (stamp > 0.0)
        QVERIFY(std::abs(out.packet.time_dif_s - 1.0 / 30.0) < 1e-9);
      stamp += 1.0 / 30.0;
      ++frames;
      const vision::GraspArea truth = test::trueGraspArea(view);
      const bool ok = out.packet.status == VisionStatus::ObjectSegmented;
      const double e = ok ? (out.packet.p_camera_target - truth.p_camera_tracking).norm() : 1.0;
      qInfo("%-28s d=%.2f: %-16s from %-5s err %5.1f mm graspable %d width %.3f fingers %d %s",
            c.name, v.distance_m, statusOf(out).c_str(), p.source().c_str(), e * 1000,
            int(out.graspable.value_or(false)), out.object_width_m.value_or(0.0),
            int(out.fingers_in_grasp_area.value_or(false)), out.reason.c_str());
      if (!ok)
        continue;
      ++found;
      err.add(e);
      errors.push_back(e);
      within_1cm += e < 0.01;
      graspable += out.graspable.value_or(false);
      from_wrist += p.source() == "wrist";
      from_skin += p.source() == "skin";
      QVERIFY(out.graspable.has_value());
      QVERIFY(out.object_width_m.has_value());
      QVERIFY(out.p_camera_grasp_centre.has_value());
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? 1.0 : errors[errors.size() / 2];
  qInfo(
      "carried object: found %d of %d frames (wrist %d, skin %d), graspable %d; tracking "
      "point error median %.1f mm, mean %.1f mm, max %.1f mm, within 1 cm %d",
      found, frames, from_wrist, from_skin, graspable, median * 1000, err.mean * 1000,
      err.max * 1000, within_1cm);
  // KNOWN SHORTFALL (measured, asserted as such): under the warm lamp at 1.0 m the wrist model
  // sees an empty hand and skin colour returns a wrong object (a 17 cm region, 0.57 m off);
  // there the wrist model's point is also 3 cm off at 0.8–0.9 m. In the dark at 1.0 m neither
  // finds the object.
  QVERIFY2(found >= frames * 8 / 10, qPrintable(QString("%1/%2").arg(found).arg(frames)));
  QVERIFY2(median < 0.006, qPrintable(QString::number(median)));
  QVERIFY2(within_1cm >= found * 85 / 100, qPrintable(QString("%1/%2").arg(within_1cm).arg(found)));
  QVERIFY2(graspable >= found - 1, "a graspable object was refused");
}

void TestPerceptionVision::wideCarriedObjectIsNotGraspable() {
  // The flower pot (14 cm) is wider than Grip_width (9 cm): Eq. 4 says no, with its width.
  test::VisionScene scene(scenario("natural-giver", "flower-pot"));
  VisionPerception& p = sharedPerception();
  p.reset();
  Request r;
  r.goal = Goal::CarriedObject;
  int seen = 0, refused = 0;
  for (const View& v : kApproach) {
    test::SceneView view;
    scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), v.distance_m, v.shift_yz),
               view);
    const Percept& out = p.perceive(r, view.frame);
    qInfo("flower-pot d=%.2f: %s graspable %d width %.3f %s", v.distance_m, statusOf(out).c_str(),
          int(out.graspable.value_or(true)), out.object_width_m.value_or(0.0), out.reason.c_str());
    if (out.packet.status != VisionStatus::ObjectSegmented)
      continue;
    ++seen;
    refused += out.graspable == false && out.object_width_m && *out.object_width_m > 0.09;
  }
  qInfo("flower-pot: refused in %d of %d views where it was segmented", refused, seen);
  QVERIFY2(seen >= 3, qPrintable(QString::number(seen)));
  // KNOWN SHORTFALL: at 0.5 m the wrist model's mask of the pot is partial (8.9 cm wide) and
  // Eq. 4 passes it.
  QVERIFY2(refused >= seen - 1, qPrintable(QString("%1/%2").arg(refused).arg(seen)));
}

void TestPerceptionVision::fingersAcrossTheGraspAreaAreFlagged() {
  // SF_hand (000 §3D): fingers across the object's front where the pads would close are
  // flagged; a natural giver holds the object below that area, and must never be flagged.
  VisionPerception& p = sharedPerception();
  int hits = 0, across_views = 0, false_alarms = 0, natural_views = 0;
  for (const bool across : {true, false}) {
    test::VisionScene scene(scenario(across ? "fingers-in-grasp-area" : "natural-giver"));
    p.reset();
    Request r;
    r.goal = Goal::CarriedObject;
    for (const View& v : kApproach) {
      test::SceneView view;
      scene.view(
          test::VisionScene::cameraFacing(scene.taskObjectCentre(), v.distance_m, v.shift_yz),
          view);
      const Percept& out = p.perceive(r, view.frame);
      const FingersInGraspArea& f = p.fingersCheck();
      qInfo("%-22s d=%.2f: %-16s from %-5s fingers %s cover %.2f of %dx%d %s",
            across ? "fingers-in-grasp-area" : "natural-giver", v.distance_m, statusOf(out).c_str(),
            p.source().c_str(),
            out.fingers_in_grasp_area ? (*out.fingers_in_grasp_area ? "yes" : "no") : "unknown",
            f.cover_fraction, f.area_px.width, f.area_px.height, out.reason.c_str());
      if (across) {
        ++across_views;
        hits += out.fingers_in_grasp_area.value_or(false);
      } else {
        ++natural_views;
        false_alarms += out.fingers_in_grasp_area.value_or(false);
        // The natural giver's object must be found with its cue known, not dodged.
        QVERIFY2(out.fingers_in_grasp_area.has_value(), out.reason.c_str());
      }
    }
  }
  qInfo(
      "fingers in grasp area: flagged %d of %d fingers-across views, %d false alarms in %d "
      "natural-giver views",
      hits, across_views, false_alarms, natural_views);
  QCOMPARE(hits, across_views);
  QCOMPARE(false_alarms, 0);
}

void TestPerceptionVision::loadFreeHandAgainstTruth() {
  // 002's open palm by skin; in the dark and with a glove the wrist model's hand takes over.
  VisionPerception& p = sharedPerception();
  test::Stats err;
  int frames = 0, found = 0, within_8cm = 0;
  struct Condition {
    const char* name;
    std::string lighting;
    bool glove;
  };
  for (const Condition& c : {Condition{"normal", "normal", false}, Condition{"dark", "dark", false},
                             Condition{"gloved", "normal", true}}) {
    test::VisionSceneOptions o = scenario("natural-receiver", {}, c.lighting);
    o.glove = c.glove;
    test::VisionScene scene(o);
    p.reset();
    Request r;
    r.goal = Goal::LoadFreeHand;
    for (const View& v : kApproach) {
      // From a little above the palm (held out flat, palm up): the palm, not its edge.
      const Eigen::Isometry3d T = test::VisionScene::cameraFacing(
          scene.palmCentre(), v.distance_m, v.shift_yz + Eigen::Vector2d(0.0, 0.25));
      test::SceneView view;
      scene.view(T, view);
      const Percept& out = p.perceive(r, view.frame);
      const Eigen::Vector3d p_camera_palm = T.inverse() * scene.palmCentre();
      const bool ok = out.packet.status == VisionStatus::HandOnly;
      const double e = ok ? (out.packet.p_camera_target - p_camera_palm).norm() : 1.0;
      qInfo("load-free hand %-6s d=%.2f: %-10s from %-5s err %5.1f mm %s", c.name, v.distance_m,
            statusOf(out).c_str(), p.source().c_str(), e * 1000, out.reason.c_str());
      ++frames;
      if (!ok)
        continue;
      ++found;
      err.add(e);
      within_8cm += e < 0.08;
      QVERIFY(!out.graspable && !out.fingers_in_grasp_area);
    }
  }
  qInfo(
      "load-free hand: found %d of %d frames, %d of them within 8 cm of the true palm centre; "
      "error mean %.1f mm, max %.1f mm",
      found, frames, within_8cm, err.mean * 1000, err.max * 1000);
  QVERIFY2(found >= frames * 8 / 10, qPrintable(QString("%1/%2").arg(found).arg(frames)));
  // The skin test's bar: within 8 cm of the palm's centre (the palm is 10 cm long). KNOWN
  // SHORTFALL: with a glove at 0.5–0.6 m the wrist model finds no forearm against which to
  // refuse skin's "palm" on the bare forearm (16 cm off); its own hand point at 1.0 m is 11 cm
  // off.
  QVERIFY2(within_8cm >= found * 3 / 4, qPrintable(QString("%1/%2").arg(within_8cm).arg(found)));
}

void TestPerceptionVision::surfaceObjectIsGrippedBelowItsTop() {
  // natural-receiver's juice box (13 cm) seen from the robot's side: the detector reports the
  // matched side's centre, at mid-height; the grip goes vision::kGripBelowTopM (3 cm) below the
  // top, where the held-object geometry and the simulator's grasp centre have it (it was
  // gripped 4.2 cm low, hung 4 cm higher than the over-palm pose assumed, and never reached
  // the palm; then 2.5 cm, half the 4 cm Grip_height of Eq. 4 instead of the 5 cm pads).
  test::VisionScene scene(scenario("natural-receiver", "juice-box", {}, 0.5));
  const double top_z =
      scene.taskObjectCentre().z() + scene.world().taskObject().spec().size_m.z() / 2;
  const std::vector<SurfaceGrip> grips = surfaceGripsFromTheRobotsSide(scene, 1);
  QVERIFY2(grips.size() >= 3, qPrintable(QString::number(grips.size())));
  for (const SurfaceGrip& g : grips) {
    QVERIFY(g.p_world_grip);
    qInfo("face centre %.1f mm, grip %.1f mm below the top", (top_z - g.p_world_target.z()) * 1000,
          (top_z - g.p_world_grip->z()) * 1000);
    QVERIFY2(std::abs(top_z - g.p_world_grip->z() - vision::kGripBelowTopM) < 0.01,
             qPrintable(QString::number(top_z - g.p_world_grip->z())));
    // Straight up from it.
    QVERIFY((g.p_world_grip->head<2>() - g.p_world_target.head<2>()).norm() < 1e-9);
  }
}

void TestPerceptionVision::cylinderOnSurfaceIsGrippedOnItsNearSide() {
  // A label's pose is the cylinder's axis; the pads go in from the side facing the robot's
  // base (the table pick's radial approach), one radius nearer: the spice jar was gripped on
  // its axis, the tcp 2 cm past it, the pads at the far side.
  test::VisionScene scene(scenario("natural-receiver", "spice-jar", {}, 0.5));
  const sim::SimObject& object = scene.world().taskObject();
  QCOMPARE(object.spec().shape, sim::ObjectShape::Cylinder);
  const Eigen::Vector3d centre = scene.taskObjectCentre();
  const double radius = object.spec().size_m.x() / 2;
  const double top_z = centre.z() + object.spec().size_m.z() / 2;
  const Eigen::Vector2d to_base = -centre.head<2>().normalized();
  const std::vector<SurfaceGrip> grips = surfaceGripsFromTheRobotsSide(scene, 17);
  QVERIFY2(grips.size() >= 3, qPrintable(QString::number(grips.size())));
  for (const SurfaceGrip& g : grips) {
    QVERIFY(g.p_world_grip);
    const Eigen::Vector2d off = g.p_world_grip->head<2>() - centre.head<2>();
    qInfo(
        "grip %.1f mm toward the base from the axis (radius %.1f), %.1f mm across, %.1f mm "
        "below the top",
        off.dot(to_base) * 1000, radius * 1000, (off - off.dot(to_base) * to_base).norm() * 1000,
        (top_z - g.p_world_grip->z()) * 1000);
    // The label's PnP pose is good to ~1 cm (docs/vision.md): the near side, not the axis.
    QVERIFY2(std::abs(off.dot(to_base) - radius) < 0.01,
             qPrintable(QString::number(off.dot(to_base))));
    QVERIFY(std::abs(top_z - g.p_world_grip->z() - vision::kGripBelowTopM) < 0.01);
  }
}

void TestPerceptionVision::surfaceObjectIsConfirmedBeforeReported() {
  // to-human pick: the cereal box on the table, the camera descending from above. The first
  // hits are held back until three agree; then the top face's centre is reported.
  test::VisionScene scene(scenario("natural-receiver", "cereal-box", {}, 0.5));
  VisionPerception& p = sharedPerception();
  p.reset();
  Request r;
  r.goal = Goal::SurfaceObject;
  r.object_id = 5;  // cereal-box
  const Eigen::Vector3d top =
      scene.taskObjectCentre() +
      Eigen::Vector3d(0, 0, scene.world().taskObject().spec().size_m.z() / 2);
  constexpr double kDeg = 3.14159265358979 / 180.0;
  int first_report = -1, reported = 0;
  test::Stats err;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Isometry3d T =
        test::cameraAbove(top, 0.75 - 0.01 * k, (20 + k) * kDeg, {0.06 - 0.002 * k, 0.02});
    scene.step(1.0 / 30.0);
    test::SceneView view;
    scene.view(T, view);
    const Percept& out = p.perceive(r, view.frame);
    qInfo("surface frame %2d: %-17s %s", k, statusOf(out).c_str(), out.reason.c_str());
    if (out.packet.status != VisionStatus::ObjectOnSurface) {
      QVERIFY2(first_report < 0, "a confirmed object was lost again");
      continue;
    }
    if (first_report < 0)
      first_report = k;
    ++reported;
    err.add((out.packet.p_camera_target - test::boxTopTruth(scene, T).p_camera_centre).norm());
    QVERIFY(out.graspable.has_value());
    QVERIFY(!*out.graspable);  // 19 × 12 cm: wider than Grip_width every way
  }
  qInfo("surface: first reported at frame %d, reported %d, centre error mean %.1f mm max %.1f mm",
        first_report, reported, err.mean * 1000, err.max * 1000);
  QVERIFY2(first_report >= p.settings().surface_confirm_frames - 1,
           "reported before enough frames agreed");
  QVERIFY2(reported >= 8, qPrintable(QString::number(reported)));
  QVERIFY2(err.max < 0.01, qPrintable(QString::number(err.max)));

  // Another object's id: never reported, with a reason. An id not in the database: a reason.
  // A textured object of the database that is not in this scene.
  r.object_id = -1;
  for (const int id : {1, 4, 15, 16, 17, 18}) {
    bool present = false;
    for (const auto& o : scene.world().objects())
      present = present || o->spec().id == id;
    if (!present) {
      r.object_id = id;
      break;
    }
  }
  QVERIFY(r.object_id > 0);
  test::SceneView view;
  scene.view(test::cameraAbove(top, 0.6, 0.5), view);
  for (int k = 0; k < 4; ++k)
    QCOMPARE(p.perceive(r, view.frame).packet.status, VisionStatus::Lost);
  // purple-box: textureless, in the database by its solid (solid_object_detector.h), and not
  // on this table: never another object instead, with the reason.
  r.object_id = 12;
  for (int k = 0; k < 4; ++k) {
    const Percept& absent = p.perceive(r, view.frame);
    QCOMPARE(absent.packet.status, VisionStatus::Lost);
    QVERIFY2(absent.reason.find("fits the object") != std::string::npos, absent.reason.c_str());
  }
  r.object_id = 99;
  const Percept& unknown = p.perceive(r, view.frame);
  QCOMPARE(unknown.packet.status, VisionStatus::Lost);
  QVERIFY2(unknown.reason.find("not in the database") != std::string::npos, unknown.reason.c_str());
}

void TestPerceptionVision::nearestBodyPointIsTheBodyNotTheArm() {
  // SF_body (000 §3D). In leaning-in the torso comes 0.3 m toward the robot, the hand with it.
  // Views: the camera where a normal approach had it (the object 0.8–1.0 m ahead before the
  // lean, 0.5–0.7 m after it), and views of the leaned-in hand from 1.0 to 0.5 m: the object
  // and the arm are in range and must not be taken for the body.
  VisionPerception& p = sharedPerception();
  Request r;
  r.goal = Goal::CarriedObject;
  test::Stats lean_err;
  double lean_nearest_sum = 0.0;
  int lean_fixed = 0;
  test::VisionScene natural(scenario("natural-giver"));
  const Eigen::Vector3d object_before = natural.taskObjectCentre();
  test::VisionScene leaning(scenario("leaning-in", {}, {}, 7.0));  // leaned from 4 to 5.5 s
  const Eigen::Vector3d object_after = leaning.taskObjectCentre();
  qInfo("leaning-in moved the object by %.3f m", (object_after - object_before).norm());
  std::vector<Eigen::Isometry3d> poses;
  for (const View& v : {View{0.8, {0.0, 0.0}}, View{0.9, {0.05, 0.05}}, View{1.0, {-0.05, 0.0}}})
    poses.push_back(test::VisionScene::cameraFacing(object_before, v.distance_m, v.shift_yz));
  const int fixed_poses = static_cast<int>(poses.size());
  for (const View& v : kApproach)
    poses.push_back(test::VisionScene::cameraFacing(object_after, v.distance_m, v.shift_yz));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    test::SceneView view;
    leaning.view(poses[i], view);
    p.reset();
    r.p_world_expected = object_after;  // where the engine's tracker holds the target
    const Percept& out = p.perceive(r, view.frame);
    const std::optional<Eigen::Vector3d> truth = test::trueNearestBody(view);
    QVERIFY(truth);
    QVERIFY2(out.p_world_nearest_body, "no body point in a view full of body");
    const double e = (*out.p_world_nearest_body - *truth).norm();
    const double d = (*out.p_world_nearest_body - poses[i].translation()).norm();
    const double d_true = (*truth - poses[i].translation()).norm();
    const double off_body = test::distanceToBody(view, *out.p_world_nearest_body);
    qInfo(
        "leaning-in view %zu: target %-16s body at %.3f m from the camera (truth %.3f), "
        "%.1f mm from the true nearest point, %.1f mm from the body",
        i, statusOf(out).c_str(), d, d_true, e * 1000, off_body * 1000);
    // On the body (not the arm or the object), and as near as the body's nearest point.
    QVERIFY2(off_body < 0.03,
             qPrintable(QString("view %1: %2 m off the body").arg(i).arg(off_body)));
    QVERIFY2(std::abs(d - d_true) < 0.03,
             qPrintable(QString("view %1: %2 vs %3").arg(i).arg(d).arg(d_true)));
    lean_err.add(e);
    if (static_cast<int>(i) < fixed_poses) {
      lean_nearest_sum += d;
      ++lean_fixed;
    }
  }
  // The same fixed camera poses in natural-giver: the body is farther by about the lean.
  double natural_sum = 0.0;
  for (int i = 0; i < fixed_poses; ++i) {
    test::SceneView view;
    natural.view(poses[i], view);
    p.reset();
    r.p_world_expected = object_before;
    const Percept& out = p.perceive(r, view.frame);
    QVERIFY(out.p_world_nearest_body);
    const double d = (*out.p_world_nearest_body - poses[i].translation()).norm();
    const Eigen::Vector3d truth = *test::trueNearestBody(view);
    const double d_true = (truth - poses[i].translation()).norm();
    const double off_body = test::distanceToBody(view, *out.p_world_nearest_body);
    qInfo(
        "natural-giver view %d: target %-16s body at %.3f m from the camera (truth %.3f), %.1f "
        "mm from the true nearest point, %.1f mm from the body",
        i, statusOf(out).c_str(), d, d_true, (*out.p_world_nearest_body - truth).norm() * 1000,
        off_body * 1000);
    QVERIFY2(off_body < 0.03, qPrintable(QString::number(off_body)));
    QVERIFY2(std::abs(d - d_true) < 0.03, qPrintable(QString("%1 vs %2").arg(d).arg(d_true)));
    natural_sum += d;
  }
  const double lean_nearest = lean_nearest_sum / lean_fixed;
  const double natural_nearest = natural_sum / fixed_poses;
  qInfo(
      "nearest body point: leaning-in error to the true nearest Body/Face point mean %.1f mm, "
      "max %.1f mm; from the fixed approach poses natural-giver %.3f m, leaning-in %.3f m, "
      "difference %.3f m",
      lean_err.mean * 1000, lean_err.max * 1000, natural_nearest, lean_nearest,
      natural_nearest - lean_nearest);
  QVERIFY2(std::abs((natural_nearest - lean_nearest) - 0.3) < 0.08,
           qPrintable(QString::number(natural_nearest - lean_nearest)));
}

void TestPerceptionVision::noGoalFindsNothingButTheBody() {
  test::VisionScene scene(scenario("natural-giver"));
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.7), view);
  VisionPerception& p = sharedPerception();
  p.reset();
  const Percept& out = p.perceive(Request{}, view.frame);
  QCOMPARE(out.packet.status, VisionStatus::Lost);
  QVERIFY(!out.frame_invalid);
  QVERIFY(!out.reason.empty());
  QVERIFY(out.p_world_nearest_body);
  QCOMPARE(out.stamp_s, view.frame.stamp_s);
  QVERIFY(out.T_world_camera.isApprox(view.frame.T_world_camera));
}

QTEST_GUILESS_MAIN(TestPerceptionVision)
#include "test_perception_vision.moc"
