// SF_hand's cue (000 §3D; engine/perception/fingers_in_grasp_area.h), one test per cause of the
// false safety_hand trips with vision (issue 18) and the misses beside them:
//  - the closing area was 7 cm tall (the pads' 5 cm length, which lies along the tool axis, taken
//    as their height) about GA's centre: on a short object (the 9 cm cup, 9.5 cm mug, 10 cm
//    sponge, 11.5 cm can of cold-light, late-release, sudden-jump, warm-light, distracted,
//    hand-hidden) it reached the fingers that hold it below. Now: the pads' 2.5 cm height
//    (gripper.json pad_depth_m: across the closing axis, vertical with the tool horizontal);
//  - GA's centre, where the pads went, lies as low as GA reaches — onto the giver's top finger
//    on a short object. Now: grip_below_top_m below the object's top, as on the table and in the
//    truth perception;
//  - the hand pixels came from the detectors' masks: the wrist model's depth split puts a
//    short object's lower part into the "hand" and fingers across it into the "object", and skin
//    colour sees a skin-coloured object or shirt and misses gloves, warm light and darkness.
//    Now: depth alone — fingers across the object stand in front of its face;
//  - the area sat on GA, which with fingers across the object's upper part is what lies below
//    them: missed. Now: the band below the top of what the hand holds;
//  - a frame whose "object" is another part of the hand (the wrist model on a 4.5 cm bottle at
//    0.45 m, 3–13 cm off) flagged its own band. Now: no cue off the engine's expected point.
// Synthetic frames give each geometric case exactly; rendered ones each skin tone (Fitzpatrick
// I–VI) with either arm, gloves, shirts and light.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/perception/fingers_in_grasp_area.h"
#include "engine/perception/vision_perception.h"
#include "engine/resources.h"
#include "engine/vision/vision_status.h"
#include "runner/vision_settings.h"
#include "sim/link/truth_perception.h"
#include "tests/perception/perception_fixture.h"

using namespace handover;
using namespace handover::perception;

namespace {

// --- Synthetic: a box face 0.5 m ahead of a level camera, and what lies across it ----------

constexpr double kFaceRange = 0.50;  // m, along world x
constexpr double kTop = 0.99;        // the box's top, world z
constexpr double kBottom = 0.84;
constexpr double kHalfWidth = 0.03;  // a 6 cm face
constexpr double kFinger = 0.016;    // fingers' thickness (sim/world/human_drawing.cpp)

/// A layer in front of (negative) or behind the face: world heights [z0, z1], |y| ≤ half_y.
struct Layer {
  double z0, z1, offset_m, half_y = kHalfWidth * 0.9;
};

struct Synthetic {
  RgbdFrame frame;
  cv::Mat1b object, held;
  vision::GraspArea grasp;
  std::optional<Eigen::Vector3d> p_camera_grip;
};

/// The camera at 1.05 m looking level along +x (the engine's camera rides above the tool axis).
/// `tilt_rad`: the face leans back, its lower part farther. `cut_below`: below this height the
/// face is absent from its columns and `behind` (a palm behind the object's edge) is seen there.
Synthetic syntheticFrame(const std::vector<Layer>& layers, double tilt_rad = 0.0,
                         std::optional<double> cut_below = std::nullopt) {
  Synthetic s;
  RgbdFrame& f = s.frame;
  f.intrinsics = kinectIntrinsics();
  f.T_world_camera = opticalLookAt({0.0, 0.0, 1.05}, {1.0, 0.0, 1.05});
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.5f));
  s.object = cv::Mat1b(480, 640, static_cast<unsigned char>(0));
  s.held = cv::Mat1b(480, 640, static_cast<unsigned char>(0));
  const Eigen::Isometry3d& T = f.T_world_camera;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray = T.linear() * f.intrinsics.backproject(u, v, 1.0);
      const Eigen::Vector3d o = T.translation();
      double best = 1e9;
      bool on_object = false;
      // The face: x = range + (top − z)·tan(tilt).
      {
        const double k = std::tan(tilt_rad);
        const double t = (kFaceRange + (kTop - o.z()) * k) / (ray.x() + ray.z() * k);
        const Eigen::Vector3d p = o + t * ray;
        const bool present = !cut_below || p.z() >= *cut_below;
        if (t > 0 && p.z() <= kTop && p.z() >= kBottom && std::abs(p.y()) <= kHalfWidth &&
            present) {
          best = t;
          on_object = true;
        }
      }
      for (const Layer& l : layers) {
        const double t = (kFaceRange + l.offset_m) / ray.x();
        const Eigen::Vector3d p = o + t * ray;
        if (p.z() >= l.z0 && p.z() <= l.z1 && std::abs(p.y()) <= l.half_y && t < best) {
          best = t;
          on_object = false;
          s.held(v, u) = 255;
        }
      }
      if (best < 1e8) {
        f.depth_m.at<float>(v, u) = static_cast<float>(best * (T.linear().transpose() * ray).z());
        if (on_object)
          s.object(v, u) = 255;
        s.held(v, u) = 255;
      }
    }
  }
  vision::GraspAreaWorkspace ws;
  s.grasp = vision::measureGraspArea(s.object, f.depth_m, f.intrinsics, {}, ws);
  s.p_camera_grip = heldGraspPoint(s.grasp, s.held, f.depth_m, f.intrinsics, T);
  return s;
}

FingersInGraspArea check(const Synthetic& s) {
  FingersWorkspace ws;
  return checkFingersInGraspArea(s.grasp, *s.p_camera_grip, s.held, s.frame.depth_m,
                                 s.frame.intrinsics, s.frame.T_world_camera, ws);
}

// The pads' band with the defaults: 1.75–4.25 cm below the top.
constexpr double kBandTop = kTop - 0.0175, kBandBottom = kTop - 0.0425;

// --- Rendered: variations of natural-giver -------------------------------------------------

struct Person {
  const char* name;
  std::vector<double> skin_rgb;
  const char* arm = "right";
  const char* object = "cyan-cup";
  std::vector<double> shirt_rgb{};
  std::vector<double> glove_rgb{};
  const char* lighting = "normal";
};

QJsonArray jsonArray(const std::vector<double>& v) {
  QJsonArray a;
  for (const double x : v)
    a.append(x);
  return a;
}

/// natural-giver as `p` holds it (or with the fingers across the grasp area), written to `dir`.
std::string writeScenario(const QTemporaryDir& dir, const Person& p, bool across) {
  QFile in(QString::fromStdString((resourceDir() / "scenarios" / "natural-giver.json").string()));
  if (!in.open(QIODevice::ReadOnly))
    qFatal("cannot read natural-giver.json");
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  const QString name = QString("sfhand-%1%2").arg(p.name).arg(across ? "-across" : "");
  root["name"] = name;
  root["object"] = p.object;
  root["lighting"] = p.lighting;
  QJsonObject human = root["human"].toObject();
  human["skin_rgb"] = jsonArray(p.skin_rgb);
  human["arm"] = p.arm;
  if (!p.shirt_rgb.empty())
    human["shirt_rgb"] = jsonArray(p.shirt_rgb);
  if (!p.glove_rgb.empty())
    human["glove_rgb"] = jsonArray(p.glove_rgb);
  root["human"] = human;
  QJsonObject behaviour = root["behaviour"].toObject();
  QJsonObject hold = behaviour["hold_out"].toObject();
  QJsonArray palm = hold["palm_m"].toArray();
  if (std::string(p.arm) == "left")
    palm[1] = -palm[1].toDouble();  // the left hand held out on its own side
  hold["palm_m"] = palm;
  behaviour["hold_out"] = hold;
  QJsonObject give = behaviour["give"].toObject();
  give["fingers_across_grasp_area"] = across;
  behaviour["give"] = give;
  root["behaviour"] = behaviour;
  const QString path = dir.filePath(name + ".json");
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly))
    qFatal("cannot write %s", qPrintable(path));
  out.write(QJsonDocument(root).toJson());
  return path.toStdString();
}

struct Cue {
  int reported = 0, flagged = 0;
  double max_cover = 0.0, min_cover = 1.0;
};

/// The approach the engine's camera makes (0.75 → 0.47 m, from up to 8 cm above the grasp
/// point), asking as the engine asks: about the body tracker's palm first, then about the mean
/// of its last sightings (TargetEstimator's SightingMean).
Cue cueOnApproach(const std::string& scenario_file, VisionPerception& p) {
  test::VisionSceneOptions o;
  o.scenario = scenario_file;
  test::VisionScene scene(o);
  p.reset();
  Cue cue;
  std::vector<Eigen::Vector3d> sightings;
  const struct {
    double d, dy, dz;
  } views[] = {{0.75, 0.0, 0.04},   {0.65, 0.03, 0.08}, {0.6, 0.0, 0.08},
               {0.55, -0.02, 0.08}, {0.5, 0.0, 0.06},   {0.47, 0.02, 0.08}};
  double stamp = 0.0;
  for (const auto& view_pose : views) {
    scene.step(0.1);
    stamp += 0.1;
    const Eigen::Isometry3d T =
        test::VisionScene::cameraFacing(scene.taskObjectCentre(), view_pose.d,
                                        {view_pose.dy, view_pose.dz}, {0.0, 0.0, view_pose.dz / 2});
    test::SceneView view;
    scene.view(T, view);
    view.frame.stamp_s = stamp;
    Request r;
    r.goal = Goal::CarriedObject;
    r.p_world_expected = scene.palmCentre();
    if (!sightings.empty()) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& q : sightings)
        mean += q;
      r.p_world_expected = mean / static_cast<double>(sightings.size());
    }
    const Percept& out = p.perceive(r, view.frame);
    if (vision::hasTarget(out.packet.status) && out.p_camera_grasp_centre) {
      sightings.push_back(T * *out.p_camera_grasp_centre);
      if (sightings.size() > 10)
        sightings.erase(sightings.begin());
    }
    if (!out.fingers_in_grasp_area)
      continue;
    ++cue.reported;
    cue.flagged += *out.fingers_in_grasp_area;
    if (p.fingersCheck().known && !p.fingersCheck().off_target) {  // measured, not held
      cue.max_cover = std::max(cue.max_cover, p.fingersCheck().cover_fraction);
      cue.min_cover = std::min(cue.min_cover, p.fingersCheck().cover_fraction);
    }
  }
  return cue;
}

VisionPerception& sharedPerception() {
  static VisionPerception p(vision::defaultObjectDbDir(), runner::shippedVisionSettings());
  return p;
}

// Fitzpatrick I–VI as the simulator draws them (sim/scenario/population.cpp's bins).
const std::vector<double> kSkin[] = {{0.96, 0.82, 0.72}, {0.92, 0.74, 0.62}, {0.84, 0.63, 0.49},
                                     {0.68, 0.48, 0.34}, {0.48, 0.32, 0.22}, {0.30, 0.20, 0.14}};
const char* const kTone[] = {"i", "ii", "iii", "iv", "v", "vi"};
// The objects of the catalogue scenarios that tripped (and one tall box).
const char* const kObject[] = {"cyan-cup",      "orange-can", "blue-mug",
                               "yellow-sponge", "purple-box", "juice-box"};

void addPeople(bool with_variations) {
  QTest::addColumn<QString>("scenario_name");
  QTest::addColumn<int>("index");
  int i = 0;
  for (int t = 0; t < 6; ++t)
    for (const char* arm : {"right", "left"})
      QTest::newRow(qPrintable(QString("skin-%1-%2-arm").arg(kTone[t]).arg(arm)))
          << QString() << i++;
  if (with_variations)
    for (const char* v : {"glove-blue", "glove-tan", "glove-white", "shirt-skinlike", "shirt-white",
                          "light-warm", "light-cold", "light-dark"})
      QTest::newRow(v) << QString(v) << i++;
}

Person personOf(int index) {
  if (index < 12) {
    const int t = index / 2;
    Person p{"", kSkin[t], index % 2 == 0 ? "right" : "left", kObject[index % 6]};
    return p;
  }
  const std::vector<double> skin3 = kSkin[2];
  switch (index - 12) {
    case 0:
      return {"glove-blue", skin3, "right", "orange-can", {}, {0.25, 0.45, 0.85}};
    case 1:
      return {"glove-tan", skin3, "left", "wooden-block", {}, {0.72, 0.52, 0.38}};
    case 2:
      return {"glove-white", skin3, "right", "blue-mug", {}, {0.92, 0.92, 0.90}};
    case 3:
      return {"shirt-skinlike", skin3, "right", "cyan-cup", {0.80, 0.60, 0.46}};
    case 4:
      return {"shirt-white", skin3, "left", "yellow-sponge", {0.95, 0.95, 0.93}};
    case 5:
      return {"light-warm", skin3, "right", "yellow-sponge", {}, {}, "warm"};
    case 6:
      return {"light-cold", skin3, "right", "cyan-cup", {}, {}, "cold"};
    default:
      return {"light-dark", skin3, "right", "orange-can", {}, {}, "dark"};
  }
}

}  // namespace

class TestFingersInGraspArea : public QObject {
  Q_OBJECT

 private slots:
  void graspPointIsBelowTheTop();
  void fingersAcrossThePadsBandAreFlagged();
  void handBelowTheBandIsNotFlagged();
  void tiltedObjectIsNotFingers();
  void palmBehindTheObjectIsNotFingers();
  void fingersAcrossTheTopAreFound();
  void normalHoldIsNotFlagged_data() { addPeople(true); }
  void normalHoldIsNotFlagged();
  void fingersAcrossAreFlagged_data() { addPeople(true); }
  void fingersAcrossAreFlagged();
  void shortObjectsAreGrippedAboveTheHand();
  void offTargetFrameGivesNoCue();
  void fingersTooNearToSeeAreStillReported();

 private:
  QTemporaryDir dir_;
};

void TestFingersInGraspArea::graspPointIsBelowTheTop() {
  const Synthetic s = syntheticFrame({});
  QVERIFY(s.p_camera_grip.has_value());
  const Eigen::Vector3d p = s.frame.T_world_camera * *s.p_camera_grip;
  qInfo("grip %.4f m below the top (gripper.json: 0.03), GA centre %.4f m below it", kTop - p.z(),
        kTop - (s.frame.T_world_camera * s.grasp.p_camera_centre).z());
  QVERIFY2(std::abs(kTop - p.z() - 0.03) < 0.003, qPrintable(QString::number(kTop - p.z())));
  QVERIFY(std::abs(p.x() - kFaceRange) < 0.003);  // on the near face
}

void TestFingersInGraspArea::fingersAcrossThePadsBandAreFlagged() {
  // Two fingers (1.8 cm, 0.6 cm apart, as the simulator draws them) across the band, 1.6 cm
  // in front of the face.
  const Synthetic s = syntheticFrame({{kBandBottom - 0.004, kBandBottom + 0.014, -kFinger},
                                      {kBandBottom + 0.020, kBandBottom + 0.038, -kFinger}});
  const FingersInGraspArea f = check(s);
  qInfo("fingers across: cover %.2f", f.cover_fraction);
  QVERIFY(f.known);
  QVERIFY2(f.fingers && f.cover_fraction > 0.6, qPrintable(QString::number(f.cover_fraction)));
}

void TestFingersInGraspArea::handBelowTheBandIsNotFlagged() {
  // A natural giver: the fingers wrap the object's front up to 1 cm below the pads' band.
  const Synthetic s = syntheticFrame({{kBottom, kBandBottom - 0.01, -kFinger}});
  const FingersInGraspArea f = check(s);
  qInfo("hand below: cover %.2f", f.cover_fraction);
  QVERIFY(f.known);
  QVERIFY2(!f.fingers && f.cover_fraction < 0.05, qPrintable(QString::number(f.cover_fraction)));
  // ...and one that reaches 1 cm into the band (a 9 cm cup's top finger): not across it.
  const FingersInGraspArea g = check(syntheticFrame({{kBottom, kBandBottom + 0.01, -kFinger}}));
  qInfo("hand 1 cm into the band: cover %.2f", g.cover_fraction);
  QVERIFY2(!g.fingers, qPrintable(QString::number(g.cover_fraction)));
}

void TestFingersInGraspArea::tiltedObjectIsNotFingers() {
  // The 0.95 kg jar sags 10° in the hand (its bottom 2.5 cm farther than its top): measured
  // against the whole column, its own front stood "in front" of its bottom.
  const FingersInGraspArea f = check(syntheticFrame({}, 10.0 * 3.14159265 / 180.0));
  qInfo("tilted 10 degrees: cover %.2f", f.cover_fraction);
  QVERIFY(f.known);
  QVERIFY2(!f.fingers && f.cover_fraction < 0.05, qPrintable(QString::number(f.cover_fraction)));
}

void TestFingersInGraspArea::palmBehindTheObjectIsNotFingers() {
  // An object held in front of the palm (a hand behind it, not across it): the palm, 3 cm
  // behind the face and wider than the object, shows beside it and below its bottom. The face
  // is looked for a pads' height about each band pixel, so a palm seen lower down does not make
  // the object's own front "in front" (limit: an object shorter than the grip depth below its
  // top plus two pads' heights, 6.75 cm, would show it within reach).
  const double bottom = kBandBottom - 0.03;
  const Synthetic s =
      syntheticFrame({{kBottom - 0.05, kTop - 0.01, 0.03, kHalfWidth + 0.04}}, 0.0, bottom);
  const FingersInGraspArea f = check(s);
  qInfo("palm behind: cover %.2f", f.cover_fraction);
  QVERIFY(f.known);
  QVERIFY2(!f.fingers && f.cover_fraction < 0.05, qPrintable(QString::number(f.cover_fraction)));
}

void TestFingersInGraspArea::fingersAcrossTheTopAreFound() {
  // Fingers across the object's upper part are hand to the detectors, and GA (the object's
  // mask) lies below them: the band is still placed below the top of what the hand holds.
  const Synthetic s = syntheticFrame(
      {{kTop - 0.022, kTop + 0.004, -kFinger}, {kTop - 0.046, kTop - 0.028, -kFinger}});
  QVERIFY(s.p_camera_grip.has_value());
  const double grip_z = (s.frame.T_world_camera * *s.p_camera_grip).z();
  const FingersInGraspArea f = check(s);
  qInfo("fingers over the top: GA top %.3f m below the top, grip %.3f below it, cover %.2f",
        kTop - (s.frame.T_world_camera * s.grasp.p_camera_upper).z(), kTop - grip_z,
        f.cover_fraction);
  QVERIFY2(std::abs(kTop + 0.004 - grip_z - 0.03) < 0.004, qPrintable(QString::number(grip_z)));
  QVERIFY2(f.fingers, qPrintable(QString::number(f.cover_fraction)));
}

void TestFingersInGraspArea::normalHoldIsNotFlagged() {
  QFETCH(int, index);
  const Person person = personOf(index);
  const Cue c = cueOnApproach(writeScenario(dir_, person, false), sharedPerception());
  qInfo("%s, %s arm, %s: %d of %d views flagged (cover ≤ %.2f)", QTest::currentDataTag(),
        person.arm, person.object, c.flagged, c.reported, c.max_cover);
  QVERIFY2(c.reported >= 3, qPrintable(QString::number(c.reported)));
  QCOMPARE(c.flagged, 0);
}

void TestFingersInGraspArea::fingersAcrossAreFlagged() {
  QFETCH(int, index);
  const Person person = personOf(index);
  const Cue c = cueOnApproach(writeScenario(dir_, person, true), sharedPerception());
  qInfo("%s, %s arm, %s, fingers across: %d of %d views flagged (cover ≥ %.2f)",
        QTest::currentDataTag(), person.arm, person.object, c.flagged, c.reported, c.min_cover);
  QVERIFY2(c.reported >= 3, qPrintable(QString::number(c.reported)));
  // The engine holds the cue for 1 s of sightings: one view unflagged does not close.
  QVERIFY2(c.flagged >= c.reported - 1,
           qPrintable(QString("%1/%2").arg(c.flagged).arg(c.reported)));
}

void TestFingersInGraspArea::shortObjectsAreGrippedAboveTheHand() {
  // Where the pads go against where the truth perception puts them (3 cm below the top), and
  // against GA's centre (where they went): on a short object GA's centre lies on the hand.
  for (const char* object : {"cyan-cup", "blue-mug", "yellow-sponge", "orange-can"}) {
    test::VisionSceneOptions o;
    o.object = object;
    test::VisionScene scene(o);
    VisionPerception& p = sharedPerception();
    p.reset();
    const Eigen::Isometry3d T = test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.55,
                                                                {0.0, 0.06}, {0.0, 0.0, 0.03});
    test::SceneView view;
    scene.view(T, view);
    Request r;
    r.goal = Goal::CarriedObject;
    r.p_world_expected = scene.palmCentre();
    const Percept& out = p.perceive(r, view.frame);
    QVERIFY2(out.p_camera_grasp_centre.has_value(), out.reason.c_str());
    const Eigen::Vector3d truth =
        sim::trueGraspCentre(scene.world().taskObject(), T.linear().col(2));
    const Eigen::Vector3d grip = T * *out.p_camera_grasp_centre;
    const vision::WristDetection* w = p.wristDetection();
    const double ga_centre_z =
        w != nullptr && p.source() == "wrist" ? (T * w->grasp.p_camera_centre).z() : grip.z();
    qInfo("%-14s grip %+.1f mm vertically off the truth (GA's centre %+.1f mm)", object,
          (grip.z() - truth.z()) * 1e3, (ga_centre_z - truth.z()) * 1e3);
    QVERIFY2(std::abs(grip.z() - truth.z()) < 0.01, object);
  }
}

void TestFingersInGraspArea::offTargetFrameGivesNoCue() {
  test::VisionSceneOptions o;
  o.scenario = "fingers-in-grasp-area";
  test::VisionScene scene(o);
  const Eigen::Isometry3d T = test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.55,
                                                              {0.0, 0.06}, {0.0, 0.0, 0.03});
  test::SceneView view;
  scene.view(T, view);
  VisionPerception& p = sharedPerception();
  p.reset();
  // Expected about the body tracker's palm (FindTargetPhase), 10–15 cm below the grasp point:
  // the frame's band is not where the engine's target is, and nothing was seen before — no cue.
  Request r;
  r.goal = Goal::CarriedObject;
  r.p_world_expected = scene.palmCentre();
  const Percept& first = p.perceive(r, view.frame);
  QVERIFY2(first.p_camera_grasp_centre.has_value(), first.reason.c_str());
  QVERIFY(p.fingersCheck().known && p.fingersCheck().fingers && p.fingersCheck().off_target);
  QVERIFY(!first.fingers_in_grasp_area.has_value());
  const Eigen::Vector3d grip = T * *first.p_camera_grasp_centre;
  // Where the engine expects the grasp point: the cue is given, and it sees the fingers.
  r.p_world_expected = grip;
  view.frame.stamp_s += 1.0 / 30.0;
  const Percept& on = p.perceive(r, view.frame);
  QVERIFY(on.fingers_in_grasp_area.has_value());
  QVERIFY(*on.fingers_in_grasp_area);
  // 4 cm from it (another part of the hand than the engine's target): this frame says nothing,
  // and the fingers last seen across the grasp area are still reported.
  r.p_world_expected = grip + Eigen::Vector3d(0.0, 0.0, -0.04);
  view.frame.stamp_s += 1.0 / 30.0;
  const Percept& off = p.perceive(r, view.frame);
  QVERIFY(vision::hasTarget(off.packet.status));
  QVERIFY(p.fingersCheck().off_target);
  QVERIFY(off.fingers_in_grasp_area.value_or(false));
}

void TestFingersInGraspArea::fingersTooNearToSeeAreStillReported() {
  // Nearer than the depth sensor reads plus a finger's thickness the fingers are not in the
  // depth image (Kinect: 0.4 m): no check; fingers seen a moment before are still reported.
  test::VisionSceneOptions o;
  o.scenario = "fingers-in-grasp-area";
  test::VisionScene scene(o);
  VisionPerception& p = sharedPerception();
  p.reset();
  Request r;
  r.goal = Goal::CarriedObject;
  std::optional<bool> far_cue, near_cue;
  bool near_known = true;
  double stamp = 0.0;
  for (const double d : {0.55, 0.445}) {
    const Eigen::Isometry3d T =
        test::VisionScene::cameraFacing(scene.taskObjectCentre(), d, {0.0, 0.05}, {0.0, 0.0, 0.03});
    test::SceneView view;
    scene.view(T, view);
    view.frame.stamp_s = stamp += 0.1;
    const Percept& out = p.perceive(r, view.frame);
    QVERIFY2(vision::hasTarget(out.packet.status), out.reason.c_str());
    (d > 0.5 ? far_cue : near_cue) = out.fingers_in_grasp_area;
    if (d < 0.5) {
      near_known = p.fingersCheck().known;
      // ...because the face (the grasp point's depth) is within a finger of the sensor's range.
      QVERIFY(out.p_camera_grasp_centre && out.p_camera_grasp_centre->z() - 0.02 < 0.40);
    }
    qInfo("d=%.3f: grasp point %.3f m ahead, check %s, cue %s", d,
          out.p_camera_grasp_centre ? out.p_camera_grasp_centre->z() : 0.0,
          p.fingersCheck().known ? "made" : "not made",
          out.fingers_in_grasp_area ? (*out.fingers_in_grasp_area ? "fingers" : "none")
                                    : "none given");
  }
  QVERIFY(far_cue.value_or(false));
  QVERIFY(!near_known);
  QVERIFY(near_cue.value_or(false));
}

QTEST_GUILESS_MAIN(TestFingersInGraspArea)
#include "test_fingers_in_grasp_area.moc"
