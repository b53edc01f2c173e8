// The assembled world against its own ground truth: forces a person would feel, what the
// cameras see, the human's reactions to the robot, and determinism.
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>

#include "sim/render/textures.h"
#include "sim/scenario/human_geometry.h"
#include "sim/scenario/population.h"
#include "sim/scenario/scenario.h"
#include "sim/world/ground_truth.h"
#include "sim/world/hand_watch.h"
#include "sim/world/scene_layout.h"
#include "sim/world/scripted_robot.h"
#include "sim/world/sim_world.h"

using namespace handover;
using namespace handover::sim;

namespace {

/// Drives the tcp toward a goal with the true Jacobian for at most `seconds`.
bool moveTcp(SimWorld& world, const Eigen::Isometry3d& goal, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / world.dt_s()); ++i) {
    const Eigen::Isometry3d T = world.arm().T_world_tcp();
    Eigen::Vector3d v = 2.0 * (goal.translation() - T.translation());
    if (v.norm() > 0.3)
      v *= 0.3 / v.norm();
    const Eigen::AngleAxisd err(goal.linear() * T.linear().transpose());
    Twist twist;
    twist << v, 2.0 * err.angle() * err.axis();
    world.arm().commandTcpTwist(twist);
    world.step();
    if ((goal.translation() - T.translation()).norm() < 2e-3 && err.angle() < 0.01)
      return true;
  }
  return false;
}

double forceOnHuman(const SimWorld& world, std::string_view part) {
  double f = 0.0;
  for (const Contact& c : world.contacts().current()) {
    const bool a = c.a->name == part && c.b->owner == BodyOwner::Robot;
    const bool b = c.b->name == part && c.a->owner == BodyOwner::Robot;
    if (a || b)
      f += c.normal_force_n;
  }
  return f;
}

/// The catalogue's natural giver with another object, holding it out with `arm`.
Scenario naturalGiverWith(const char* object, Arm arm) {
  Scenario s = loadScenario("natural-giver");
  s.object = object;
  s.human.active_arm = arm;
  s.behaviour.hold_out.palm_human = human::mirrored(s.behaviour.hold_out.palm_human, arm);
  return s;
}

}  // namespace

class TestWorld : public QObject {
  Q_OBJECT

 private slots:
  void pushingThePalmReadsTheForce();
  void taskObjectAppearsWhereTruthSaysAndAtItsDepth();
  void faceIsDetectedAtHandoverDistances();
  void giverLetsGoAfterTheRobotGrips();
  void neverReleasingGiverKeepsHolding();
  void regripHoldsTheObjectOutOfThePalm();
  void sameSeedGivesIdenticalTrajectories();
  void unknownObjectIsNamedInTheError();
  void darknessKeepsDepth();
  void everyScenarioBuildsAndSteps();
  void cameraRunsAtThirtyHertz();
  void eyeInHandDepthIsTheIdealThroughTheKinectModel();
  void fingersAcrossTheGraspAreaAreSeen();
  void groundTruthSaysWhoTouchesWhom();
  void aCameraFollowingTheHandWatchesIt();
  void bigObjectsStayInTheGiversHand();
  void aReceiverKeepsPullingAsTheRobotYields();
  void aGiverLeavesTheTopOfAShortObjectFree();
};

void TestWorld::pushingThePalmReadsTheForce() {
  // The receiver holds an open palm out; the robot, tool level and fingers nearly closed, pushes
  // into the hand toward the person until its wrist sensor reads 20 N (an admittance loop).
  // The contact force the palm receives and the sensor must agree (issue 2: 20 N ± 10 %).
  SimWorld world(loadScenario("natural-receiver"));
  world.arm().commandGripper(0.02, 20.0);
  world.stepFor(0.5);
  const Eigen::Isometry3d T_world_palm = world.human().T_world_palm();
  const Eigen::Vector3d toward_human =
      world.human().T_world_human().linear() * -Eigen::Vector3d::UnitX();
  Eigen::Isometry3d start = world.arm().T_world_tcp();
  start.translation() = T_world_palm.translation() - 0.16 * toward_human;
  QVERIFY(moveTcp(world, start, 6.0));
  world.arm().protectiveStop();
  world.stepFor(0.5);
  const Eigen::Vector3d tare = world.arm().wristWrench().head<3>();

  double measured = 0.0;
  double sensor_sum = 0.0, palm_sum = 0.0;
  int samples = 0;
  for (int i = 0; i < 8000; ++i) {
    measured = (world.arm().wristWrench().head<3>() - tare).norm();
    Twist twist = Twist::Zero();
    twist.head<3>() = toward_human * std::clamp(0.002 * (20.0 - measured), -0.04, 0.04);
    world.arm().commandTcpTwist(twist);
    world.step();
    if (i >= 6000) {  // settled: average the last two seconds
      sensor_sum += measured;
      palm_sum += forceOnHuman(world, "human_palm");
      ++samples;
    }
  }
  const double sensor = sensor_sum / samples, on_palm = palm_sum / samples;
  qInfo("sensor %.2f N, contact on the palm %.2f N", sensor, on_palm);
  QVERIFY2(std::abs(on_palm - 20.0) < 2.0, "the robot pushes the palm with about 20 N");
  QVERIFY2(std::abs(sensor - on_palm) < 0.1 * on_palm, "the wrist sensor reads it within 10 %");
  // The push is on record as the robot's, on the palm.
  const auto& log = world.contacts().humanContacts();
  QVERIFY(std::any_of(log.begin(), log.end(), [](const HumanContactSample& c) {
    return c.human_part == "human_palm" && c.other == "robot" && c.force_n > 15.0;
  }));
  QVERIFY(world.contacts().maxHumanContactForce() >= on_palm);
}

void TestWorld::taskObjectAppearsWhereTruthSaysAndAtItsDepth() {
  SimWorld world(loadScenario("natural-receiver"));
  world.stepFor(0.3);
  const SimObject& object = world.taskObject();
  const Eigen::Isometry3d T_world_object = object.T_world_object();
  const Eigen::Vector3d top =
      T_world_object * Eigen::Vector3d(0, 0, object.spec().halfExtents().z());
  const Eigen::Isometry3d T_world_camera =
      opticalLookAt(top + Eigen::Vector3d(-0.35, -0.15, 0.55), top);
  RgbdFrame frame;
  world.renderFrom(T_world_camera, frame);
  const Eigen::Vector3d p_camera = T_world_camera.inverse() * top;
  const Eigen::Vector2d uv = frame.intrinsics.project(p_camera);
  QVERIFY(frame.intrinsics.contains(uv));
  const float depth = frame.depth_m.at<float>(static_cast<int>(std::lround(uv.y())),
                                              static_cast<int>(std::lround(uv.x())));
  qInfo("top centre at (%.1f, %.1f) px: depth %.4f m, truth %.4f m", uv.x(), uv.y(), depth,
        p_camera.z());
  QVERIFY(std::abs(depth - p_camera.z()) < 0.01);
  // Its colour is the object's, not the table's.
  const cv::Vec3b bgr = frame.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())),
                                                static_cast<int>(std::lround(uv.x())));
  const cv::Vec3b table = frame.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())) + 60,
                                                  static_cast<int>(std::lround(uv.x())) + 90);
  QVERIFY(cv::norm(cv::Vec3d(bgr) - cv::Vec3d(table)) > 20.0);
}

void TestWorld::faceIsDetectedAtHandoverDistances() {
  cv::CascadeClassifier cascade(
      "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml");
  QVERIFY2(!cascade.empty(), "opencv-data's frontal face cascade is installed");
  for (const char* name : {"natural-giver", "gloved-giver"}) {
    SimWorld world(loadScenario(name));
    world.stepFor(0.1);
    const Eigen::Isometry3d T_world_face = world.human().T_world_face();
    const Eigen::Vector3d face = T_world_face.translation();
    const Eigen::Vector3d forward = T_world_face.linear().col(0);
    for (double distance : {0.8, 1.2, 1.5}) {
      RgbdFrame frame;
      world.renderFrom(opticalLookAt(face + forward * distance, face), frame);
      cv::Mat gray;
      cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
      std::vector<cv::Rect> faces;
      cascade.detectMultiScale(gray, faces, 1.1, 3, 0, cv::Size(24, 24));
      const Eigen::Vector2d uv = frame.intrinsics.project(Eigen::Vector3d(0, 0, distance));
      const bool found = std::any_of(faces.begin(), faces.end(), [&](const cv::Rect& r) {
        return r.contains(cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y())));
      });
      if (!found)
        qWarning("%s: no face at %.1f m (%zu detections)", name, distance, faces.size());
      QVERIFY(found);
    }
  }
}

void TestWorld::giverLetsGoAfterTheRobotGrips() {
  // The scripted robot grips the held object; the natural giver lets go ~0.3 s after feeling it.
  SimWorld world(loadScenario("natural-giver"));
  ScriptedRobot robot(world);
  double gripped_at = -1.0, released_at = -1.0;
  while (world.time_s() < 20.0 && released_at < 0.0) {
    robot.update();
    world.step();
    if (gripped_at < 0.0 && world.arm().gripperForce() > 5.0)
      gripped_at = world.time_s();
    if (world.human().held() == nullptr)
      released_at = world.time_s();
  }
  qInfo("gripped at %.3f s, released at %.3f s", gripped_at, released_at);
  QVERIFY(gripped_at > 0.0);
  QVERIFY(released_at > gripped_at);
  // 0.3 s reaction (the scenario's delay) plus the time for the grip force to build up.
  QVERIFY(released_at - gripped_at < 1.0);
  // Released, the object hangs in the gripper: it is not on the floor.
  world.stepFor(1.0);
  QVERIFY(world.taskObject().T_world_object().translation().z() > kTableTopZ);
  QVERIFY(world.human().held() == nullptr);
  // The run's peak per pair names the grip, names sorted.
  const std::string grip_pair =
      "finger_left|object:" + std::to_string(world.taskObject().spec().id) + ":" +
      world.taskObject().spec().name;
  const auto peaks = world.contacts().peakForceByPair();
  QVERIFY(peaks.count(grip_pair) == 1);
  QVERIFY(peaks.at(grip_pair) > 5.0);
}

void TestWorld::neverReleasingGiverKeepsHolding() {
  SimWorld world(loadScenario("never-releases"));
  ScriptedRobot robot(world);
  double gripped_at = -1.0;
  while (world.time_s() < 20.0 && (gripped_at < 0.0 || world.time_s() < gripped_at + 6.0)) {
    // Once gripped, the robot holds still: the human keeps holding, whatever the grip force.
    if (gripped_at < 0.0)
      robot.update();
    world.step();
    if (gripped_at < 0.0 && world.arm().gripperForce() > 5.0)
      gripped_at = world.time_s();
  }
  QVERIFY(gripped_at > 0.0);
  QVERIFY(world.human().held() == &world.taskObject());
}

void TestWorld::regripHoldsTheObjectOutOfThePalm() {
  // A hand going behind the back knocks the object it holds against the torso: the grip gives
  // way and the hand grips again where the object touches it. It must hold it there, not pushed
  // into the soft palm, or the overlap grows with every re-grip (1.7, 3.8 … 19 mm) and springs
  // back against the object the moment the hand lets go: 40–50 N on the palm, charged to the
  // robot that grips the object then (population 2026 #166, #252, #258, all `hidden`). Since
  // the holding arm no longer collides with what it holds (bigObjectsStayInTheGiversHand),
  // these three are the from-human `hidden` draws of the first 500 that still knock it out of
  // the grip. The robot stays at home here.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const auto paths =
      writePopulation({drawScenario(2026, 23), drawScenario(2026, 252), drawScenario(2026, 266)},
                      dir.path().toStdString());
  int all_regrips = 0;
  for (const auto& path : paths) {
    SimWorld world(loadScenario(path.string()));
    const auto offsetAlongPalmNormal = [&world] {
      const Eigen::Isometry3d T_palm = world.human().T_world_palm();
      const Eigen::Vector3d d =
          world.taskObject().T_world_object().translation() - T_palm.translation();
      return std::abs(d.dot(T_palm.linear().col(2)));
    };
    QVERIFY(world.human().held() == &world.taskObject());
    const double start_m = offsetAlongPalmNormal();
    int regrips = 0;  // steps ending with the object out of the hand, then held again
    const SimObject* was_held = world.human().held();
    while (world.time_s() < 16.0) {  // the hand is back out well before
      world.step();
      const SimObject* held = world.human().held();
      if (held != nullptr && was_held == nullptr)
        ++regrips;
      was_held = held;
    }
    QVERIFY(world.human().held() == &world.taskObject());
    // Held out again with nothing pushing: where the last grip holds it.
    const double deeper_m = start_m - offsetAlongPalmNormal();
    qInfo(
        "%s: out of the hand %d times; held out again, the object %.1f mm deeper in the palm than "
        "at the "
        "start",
        path.stem().string().c_str(), regrips, 1e3 * deeper_m);
    all_regrips += regrips;
    QVERIFY(deeper_m < 0.002);
  }
  // #266's red cube, held with its top free since aGiverLeavesTheTopOfAShortObjectFree, no
  // longer knocks out of the grip; #23 and #252 still do.
  QVERIFY2(all_regrips > 0, "the draws no longer knock the object out of the grip");
}

void TestWorld::sameSeedGivesIdenticalTrajectories() {
  auto trajectory = [](std::uint64_t seed) {
    SimWorldOptions options;
    options.seed = seed;
    SimWorld world(loadScenario("wandering-giver"), options);
    ScriptedRobot robot(world);
    std::vector<double> samples;
    for (int i = 0; i < 3000; ++i) {
      robot.update();
      world.step();
      if (i % 10 == 0) {
        const Vector6d q = world.arm().q();
        samples.insert(samples.end(), q.data(), q.data() + 6);
        const Eigen::Vector3d palm = world.human().T_world_palm().translation();
        samples.insert(samples.end(), palm.data(), palm.data() + 3);
        const Eigen::Vector3d obj = world.taskObject().T_world_object().translation();
        samples.insert(samples.end(), obj.data(), obj.data() + 3);
        samples.push_back(world.arm().wristWrench()[2]);
      }
    }
    return samples;
  };
  const std::vector<double> a = trajectory(7), b = trajectory(7), c = trajectory(8);
  QCOMPARE(a.size(), b.size());
  QVERIFY2(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0, "bit-identical");
  QVERIFY(a != c);
}

void TestWorld::unknownObjectIsNamedInTheError() {
  Scenario scenario = loadScenario("natural-giver");
  scenario.object = "no-such-thing";
  try {
    SimWorld world(scenario);
    QFAIL("expected a ScenarioError");
  } catch (const ScenarioError& e) {
    QCOMPARE(QString::fromStdString(e.field), QString("object"));
    QVERIFY(QString(e.what()).contains("no-such-thing"));
  }
}

void TestWorld::darknessKeepsDepth() {
  RgbdFrame normal, dark;
  {
    SimWorld world(loadScenario("natural-giver"));
    world.renderEyeInHandIdeal(normal);
  }
  {
    Scenario scenario = loadScenario("natural-giver");
    scenario.lighting = "dark";
    SimWorld world(scenario);
    world.renderEyeInHandIdeal(dark);
  }
  QVERIFY(cv::mean(dark.bgr)[0] + cv::mean(dark.bgr)[1] + cv::mean(dark.bgr)[2] < 45.0);
  QVERIFY(cv::countNonZero(dark.depth_m > 0.0f) > 0.5 * dark.depth_m.total());
  QVERIFY(cv::norm(normal.depth_m, dark.depth_m, cv::NORM_INF) < 1e-6);
}

void TestWorld::everyScenarioBuildsAndSteps() {
  const std::vector<std::string> names = scenarioNames();
  QVERIFY(names.size() >= 20);
  RgbdFrame frame;
  for (const std::string& name : names) {
    SimWorld world(loadScenario(name));
    ScriptedRobot robot(world);
    for (int i = 0; i < 500; ++i) {
      robot.update();
      world.step();
    }
    world.renderEyeInHand(frame);
    QVERIFY2(world.arm().q().allFinite(), name.c_str());
    QVERIFY2(world.human().T_world_palm().translation().allFinite(), name.c_str());
    QVERIFY2(cv::countNonZero(frame.depth_m > 0.0f) > 0, name.c_str());
    const QJsonObject truth = groundTruthJson(world);
    QCOMPARE(truth["scenario"].toString(), QString::fromStdString(name));
  }
}

void TestWorld::fingersAcrossTheGraspAreaAreSeen() {
  // Fraction of skin-hued pixels over the upper two thirds of the held object's robot-facing
  // side, seen from where the robot would grasp: SF_hand's case must show fingers there.
  auto skinOverGraspArea = [](const char* scenario_name) {
    SimWorld world(loadScenario(scenario_name));
    world.stepFor(0.2);
    const SimObject& object = world.taskObject();
    const Eigen::Isometry3d T_world_object = object.T_world_object();
    const Eigen::Vector3d half = object.spec().halfExtents();
    const Eigen::Vector3d centre = T_world_object.translation();
    const Eigen::Isometry3d T_world_camera =
        opticalLookAt(centre + Eigen::Vector3d(-0.6, 0, 0.05), centre);
    RgbdFrame frame;
    world.renderFrom(T_world_camera, frame);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        for (double sz : {-1.0 / 3.0, 1.0}) {
          const Eigen::Vector3d corner =
              T_world_object * Eigen::Vector3d(sx * half.x(), sy * half.y(), sz * half.z());
          const Eigen::Vector2d uv = frame.intrinsics.project(T_world_camera.inverse() * corner);
          lo = lo.cwiseMin(uv);
          hi = hi.cwiseMax(uv);
        }
      }
    }
    const cv::Rect box(cv::Point(static_cast<int>(lo.x()), static_cast<int>(lo.y())),
                       cv::Point(static_cast<int>(hi.x()), static_cast<int>(hi.y())));
    const cv::Rect roi = box & cv::Rect(0, 0, frame.bgr.cols, frame.bgr.rows);
    if (roi.area() < 100)
      qWarning("grasp area box %d %d %d %d", roi.x, roi.y, roi.width, roi.height);
    cv::Mat hsv;
    cv::cvtColor(frame.bgr(roi), hsv, cv::COLOR_BGR2HSV);
    cv::Mat skin;
    cv::inRange(hsv, cv::Scalar(0, 60, 60), cv::Scalar(25, 255, 255), skin);
    return static_cast<double>(cv::countNonZero(skin)) / static_cast<double>(skin.total());
  };
  const double across = skinOverGraspArea("fingers-in-grasp-area");
  const double normal = skinOverGraspArea("natural-giver");
  qInfo("skin over the grasp area: fingers across %.2f, natural giver %.2f", across, normal);
  QVERIFY(across > 0.3);
  QVERIFY(normal < 0.1);
}

void TestWorld::eyeInHandDepthIsTheIdealThroughTheKinectModel() {
  SimWorld world(loadScenario("natural-giver"));
  world.stepFor(0.2);
  RgbdFrame ideal, sensed;
  world.renderEyeInHandIdeal(ideal);
  world.renderEyeInHand(sensed);
  int compared = 0, differ = 0, outliers = 0;
  for (int v = 0; v < ideal.depth_m.rows; v += 4) {
    for (int u = 0; u < ideal.depth_m.cols; u += 4) {
      const float z = ideal.depth_m.at<float>(v, u), zs = sensed.depth_m.at<float>(v, u);
      if (z > 0.0f && z < 0.4f)
        QCOMPARE(zs, 0.0f);  // too near for a Kinect
      if (z < 0.5f || z > 3.5f || zs == 0.0f)
        continue;
      ++compared;
      if (zs != z)
        ++differ;
      // 5 σ of the axial noise plus a quantisation step (Khoshelham & Elberink 2012).
      if (std::abs(zs - z) > 5 * 1.425e-3 * z * z + z * z / (8 * 580 * 0.075))
        ++outliers;
    }
  }
  QVERIFY(compared > 1000);
  QVERIFY(differ > compared / 2);
  QVERIFY(outliers < compared / 100);
}

void TestWorld::cameraRunsAtThirtyHertz() {
  SimWorld world(loadScenario("natural-giver"));
  int frames = 0;
  for (int i = 0; i < 3000; ++i) {
    world.step();
    if (world.cameraFrameDue())
      ++frames;
  }
  QCOMPARE(frames, 90);
}

void TestWorld::groundTruthSaysWhoTouchesWhom() {
  SimWorld world(loadScenario("natural-giver"));
  world.stepFor(0.5);
  const QJsonObject truth = groundTruthJson(world);
  QCOMPARE(truth["human"].toObject()["holds_object_id"].toInt(), world.taskObject().spec().id);
  QVERIFY(truth["human"].toObject()["pointing_at_object_id"].isNull());
  {
    SimWorld pointing(loadScenario("pointing"));
    pointing.stepFor(2.0);
    QCOMPARE(groundTruthJson(pointing)["human"].toObject()["pointing_at_object_id"].toInt(),
             pointing.taskObject().spec().id);
  }
  bool object_on_table = false;
  for (const QJsonValue& c : truth["contacts"].toArray()) {
    const QString a = c["a"].toString(), b = c["b"].toString();
    if ((a == "table" && b.startsWith("object:")) || (b == "table" && a.startsWith("object:"))) {
      object_on_table = true;
      // Resting weight: ~m·g for objects of the catalogue (0.05–1 kg).
      QVERIFY(c["force_n"].toDouble() > 0.3 && c["force_n"].toDouble() < 10.0);
    }
  }
  QVERIFY(object_on_table);
  const QJsonArray tcp = truth["robot"].toObject()["T_world_tcp"].toObject()["p"].toArray();
  QCOMPARE(tcp.size(), 3);
  QVERIFY(std::abs(tcp[0].toDouble() - world.arm().T_world_tcp().translation().x()) < 1e-12);
}

void TestWorld::aCameraFollowingTheHandWatchesIt() {
  // What a hide "after the robot looks" waits for (HandWatch). dt: the physics step.
  constexpr double dt = 1.0 / 240.0;
  const auto watchedAfter = [&](double speed_m_s, double faces_for_s, double run_s) {
    HandWatch watch;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (double t = 0.0; t < run_s; t += dt) {
      p.x() += speed_m_s * dt;
      if (watch.update(dt, p, t < faces_for_s))
        return t;
    }
    return -1.0;
  };
  // Following a held-out hand (the step-zone tracking and the approach, 2-10 cm/s), never
  // still: watching after the dwell.
  for (double speed : {0.0, 0.02, 0.05, 0.095}) {
    const double t = watchedAfter(speed, 5.0, 5.0);
    QVERIFY2(t > HandWatch::kDwell_s - 0.02 && t < HandWatch::kDwell_s + 0.02,
             qPrintable(QString("%1 m/s: watching at %2 s").arg(speed).arg(t)));
  }
  // Carried past at transport speed, or a glance shorter than the dwell: not watching.
  QCOMPARE(watchedAfter(0.25, 5.0, 5.0), -1.0);
  QCOMPARE(watchedAfter(0.0, 0.2, 5.0), -1.0);
}

void TestWorld::bigObjectsStayInTheGiversHand() {
  // A box or a book held upright against the palm reaches over the forearm: it overlapped the
  // kinematic forearm by up to 14 mm and was shot away as the hand moved out (population 2026:
  // #87, #185, #286, #312, #475 — the giver held nothing and the robot found nothing). The
  // robot stays at home; the hand goes out and holds still.
  for (const char* object : {"book", "cereal-box", "cracker-box", "shoe-box", "juice-box"}) {
    for (const Arm arm : {Arm::Right, Arm::Left}) {
      SimWorld world(naturalGiverWith(object, arm));
      double farthest_m = 0.0;
      while (world.time_s() < 6.0) {
        world.step();
        QVERIFY2(world.human().held() == &world.taskObject(),
                 qPrintable(QString("%1, %2 arm: let go at %3 s")
                                .arg(object)
                                .arg(arm == Arm::Left ? "left" : "right")
                                .arg(world.time_s())));
        farthest_m = std::max(farthest_m, (world.taskObject().T_world_object().translation() -
                                           world.human().T_world_palm().translation())
                                              .norm());
      }
      // Within its own size of the palm: still in the hand, not beside it.
      QVERIFY2(farthest_m < world.taskObject().spec().size_m.norm(),
               qPrintable(QString("%1: %2 m from the palm").arg(object).arg(farthest_m)));
    }
  }
}

void TestWorld::aReceiverKeepsPullingAsTheRobotYields() {
  // The scripted robot lays the object on the natural receiver's palm and waits; once the hand
  // holds it and pulls, the robot keeps its grip and yields along the force as the engine's
  // wait-take does (an admittance: (|f| − 1.5 N) / 450 N·s/m, its damping). The person must still
  // pull with most of the pull: held to the hold-out point, the arm's own stiffness took it up
  // as the object gave (pop-2026-250: a 17.5 N pull, 3 N read, never let go).
  const Scenario s = loadScenario("natural-receiver");
  SimWorld world(s);
  ScriptedRobot robot(world);
  // The wrist's force on the sensor, in the world; tared in the air over the palm as the
  // engine's in-air reading is: what the person adds is the difference.
  const auto forceWorld = [&] {
    return Eigen::Vector3d(world.arm().T_world_sensor().linear() *
                           world.arm().wristWrench().head<3>());
  };
  std::optional<Eigen::Vector3d> in_air;
  while (world.time_s() < 40.0 && world.humanIntent().activity != "pulling") {
    if (!in_air && robot.stage() == "onto-palm")
      in_air = forceWorld();
    if (robot.stage() == "wait-take" && world.human().held() == &world.taskObject()) {
      world.arm().protectiveStop();  // keep the grip: the script would let go here
    } else {
      robot.update();
    }
    world.step();
  }
  QCOMPARE(QString::fromStdString(std::string(world.humanIntent().activity)),
           QStringLiteral("pulling"));
  QVERIFY(world.human().held() == &world.taskObject());
  QVERIFY(in_air.has_value());
  // The pull ramps up over its pull_ramp_s first.
  const Eigen::Vector3d toward_person =
      world.human().T_world_human().linear() * s.behaviour.receive->pull_direction;
  const Eigen::Vector3d p_start = world.arm().T_world_tcp().translation();
  world.stepFor(s.behaviour.receive->pull_ramp_s);
  double felt_n = 0.0;
  for (int i = 0; i < static_cast<int>(3.0 / world.dt_s()); ++i) {
    const Eigen::Vector3d f_person = forceWorld() - *in_air;
    Twist twist = Twist::Zero();
    if (f_person.norm() > 1.5)
      twist.head<3>() = f_person.normalized() * (f_person.norm() - 1.5) / 450.0;
    world.arm().commandTcpTwist(twist);
    world.step();
    felt_n = f_person.dot(toward_person);
  }
  const double yielded_m = (world.arm().T_world_tcp().translation() - p_start).dot(toward_person);
  qInfo("yielded %.3f m toward the person, the wrist reads a %.1f N pull of %.1f N", yielded_m,
        felt_n, s.behaviour.receive->pull_peak_n);
  QVERIFY2(yielded_m > 0.02, "the robot gave way to the pull");
  // Beyond the 5 N at which the engine lets go (000 §3E's desired force, release_pull_n) —
  // it read 3.2 N here. Not the whole 15 N: past ~7 N the object slides in the robot's 20 N
  // grip, and the soft grip of the hand gives a little.
  QVERIFY2(felt_n > 5.0, "the person still pulls after the robot gave way");
}

void TestWorld::aGiverLeavesTheTopOfAShortObjectFree() {
  // A giver holds an object by its lower part and offers its free top (000 Fig. 3). The palm's
  // top edge sat 6 cm above the bottom whatever the object: on the 5 cm red cube the 8.4 cm palm
  // covered its whole side and reached 1 cm over its top (population 2026: every red-cube giver
  // timed out after 2-5 closes squeezing palm and cube, pop-2026-411 38.2 N on the palm). Every
  // short object now keeps its top 3 cm above the palm (the 9 cm cups already had that), either
  // arm; a tall one is held as before, its bottom 6 cm under the palm's top.
  for (const char* object : {"red-cube", "white-pill-bottle", "cyan-cup", "purple-box"}) {
    for (const Arm arm : {Arm::Right, Arm::Left}) {
      SimWorld world(naturalGiverWith(object, arm));
      while (world.time_s() < 1.0)
        world.step();
      const Eigen::Isometry3d T_palm = world.human().T_world_palm();
      // The palm's y axis lies along its breadth (vertical for a medial palm): its top edge.
      const double palm_top_z =
          T_palm.translation().z() + 0.042 * std::abs(T_palm.linear().col(1).z());
      const double height = world.taskObject().spec().size_m.z();
      const double top_z = world.taskObject().T_world_object().translation().z() + 0.5 * height;
      const double free_m = top_z - palm_top_z;
      const QString where = QString("%1, %2 arm: %3 m of its top free")
                                .arg(object)
                                .arg(arm == Arm::Left ? "left" : "right")
                                .arg(free_m);
      QVERIFY2(free_m > 0.03 - 0.003, qPrintable(where));
      QVERIFY2(free_m < std::max(0.03, height - 0.06) + 0.003, qPrintable(where));
    }
  }
}

QTEST_GUILESS_MAIN(TestWorld)
#include "test_world.moc"
