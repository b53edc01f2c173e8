// HERB's perception (003 §III) against the simulator's ground truth: hand correction and the
// merge filter (§III-A), the held-object box and SVM (§III-B.2), handoff intent (§III-B.1),
// and the simulated skeleton tracker they are fed by.
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <fstream>
#include <limits>
#include <numbers>

#include "engine/resources.h"
#include "engine/vision/herb/hand_correction.h"
#include "engine/vision/herb/hand_frame.h"
#include "engine/vision/herb/handoff_intent.h"
#include "engine/vision/herb/held_object_box.h"
#include "engine/vision/herb/held_object_classifier.h"
#include "engine/vision/herb/herb_perception.h"
#include "sim/world/sim_skeleton.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision;
using namespace handover::vision::herb;

namespace {

QString vec(const Eigen::Vector3d& v) {
  return QString("(%1 %2 %3)").arg(v.x(), 0, 'f', 3).arg(v.y(), 0, 'f', 3).arg(v.z(), 0, 'f', 3);
}

/// The true closest point of the hand (and what it holds) to the camera: ideal depth and labels.
Eigen::Vector3d trueFrontOfHand(const test::SceneView& view, const Eigen::Vector3d& p_world_palm) {
  const CameraIntrinsics& K = view.frame.intrinsics;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d front = p_world_palm;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const auto label = static_cast<sim::SceneLabel>(view.labels.at<unsigned char>(v, u));
      const float z = view.ideal_depth_m.at<float>(v, u);
      if ((label != sim::SceneLabel::Hand && label != sim::SceneLabel::TaskObject) || !(z > 0))
        continue;
      const Eigen::Vector3d p_camera = K.backproject(u, v, z);
      const Eigen::Vector3d p_world = view.frame.T_world_camera * p_camera;
      if ((p_world - p_world_palm).cwiseAbs().maxCoeff() > 0.15)
        continue;  // a table object behind, not the hand's
      if (p_camera.norm() < best) {
        best = p_camera.norm();
        front = p_world;
      }
    }
  }
  return front;
}

/// An arm in the world: shoulder, direction to the hand, elbow angle α (π = straight).
SkeletonArm scriptedArm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& direction,
                        double alpha) {
  const double a = 0.30, b = 0.27;  // upper arm, forearm
  const double d = std::sqrt(a * a + b * b - 2 * a * b * std::cos(alpha));
  const Eigen::Vector3d u = direction.normalized();
  const double beta = std::acos(std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0));
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  down = (down - down.dot(u) * u).normalized();
  SkeletonArm arm;
  arm.p_world_shoulder = shoulder;
  arm.p_world_elbow = shoulder + a * (std::cos(beta) * u + std::sin(beta) * down);
  arm.p_world_wrist = shoulder + d * u;
  arm.p_world_hand = arm.p_world_wrist + 0.08 * u;
  arm.hand_confidence = 1.0;
  return arm;
}

/// A person 1.1 m in front of the robot (the scenarios' stance), right arm as given.
Skeleton scriptedSkeleton(double stamp_s, const SkeletonArm& right) {
  Skeleton s;
  s.stamp_s = stamp_s;
  s.tracked = true;
  s.confidence = 1.0;
  s.p_world_torso = {1.1, 0.0, 0.91};
  s.p_world_neck = {1.1, 0.0, 1.25};
  s.p_world_head = {1.1, 0.0, 1.38};
  s.right = right;
  s.left = scriptedArm({1.1, -0.19, 1.17}, -Eigen::Vector3d::UnitZ(), std::numbers::pi);
  return s;
}

std::filesystem::path modelFile() {
  return resourceDir() / "vision" / "held_object_svm.yml.gz";
}

}  // namespace

class TestVisionHerb : public QObject {
  Q_OBJECT

 private slots:
  void correctionMovesLaggingEstimatesToTheHandFront();
  void correctionFollowsTheSimulatedTracker();
  void mergeFilterDiscardsWhenTheRobotHandIsInTheHumanCloud();
  void badInputIsInvalid();
  void heldObjectBoxHeightTellsObjectsApart();
  void robotHandInTheHandClusterBypassesDetection();
  void svmRecognisesFreshSimulatorSamples();
  void svmModelErrorsNameTheFile();
  void intentNeedsFiveConsecutivePoseFrames();
  void intentRejectsStraightElbowAndPointingAway();
  void intentWithoutSkeletonReportsThePoseCueAbsent();
  void simSkeletonIsNoisyAndDeterministic();
  void simSkeletonLagsFastMotion();
  void simSkeletonLosesTheHiddenHand();
};

void TestVisionHerb::correctionMovesLaggingEstimatesToTheHandFront() {
  for (const char* scenario : {"natural-giver", "natural-receiver"}) {
    test::VisionSceneOptions o;
    o.scenario = scenario;
    test::VisionScene scene(o);
    const Eigen::Vector3d palm = scene.palmCentre();
    test::SceneView view;
    scene.view(test::VisionScene::cameraFacing(palm, 0.6, {0.05, 0.1}), view);
    const Eigen::Vector3d front = trueFrontOfHand(view, palm);
    HandPositionCorrector corrector;
    // A good estimate (the tracker on the hand) is left nearly where it is.
    const HandCorrection good = corrector.correct(view.frame, front);
    QCOMPARE(good.packet.status, VisionStatus::HandOnly);
    QVERIFY2(good.shift_m < 0.015, qPrintable(QString::number(good.shift_m)));
    // Lagging or noisy estimates around it (tracker lag τ·v ≈ 7.5 cm at 0.5 m/s, plus noise);
    // the box (±12 cm) must still hold the hand's front for the correction to find it.
    for (const Eigen::Vector3d& off :
         {Eigen::Vector3d(0.06, 0.03, -0.04), Eigen::Vector3d(-0.05, -0.05, 0.05),
          Eigen::Vector3d(0.0, 0.08, 0.0), Eigen::Vector3d(0.03, -0.06, -0.03),
          Eigen::Vector3d(0.09, 0.0, 0.0)}) {
      const HandCorrection c = corrector.correct(view.frame, front + off);
      const double to_front = (c.p_world_hand - front).norm();
      const double to_palm = (c.p_world_hand - palm).norm();
      qInfo("%s: estimate front + %s: error %.3f -> %.3f m (%.3f m from the palm centre)", scenario,
            qPrintable(vec(off)), off.norm(), to_front, to_palm);
      QCOMPARE(c.packet.status, VisionStatus::HandOnly);
      QVERIFY2(to_front < 0.03, qPrintable(vec(c.p_world_hand) + " vs " + vec(front)));
      // The front is within a hand's length of the palm centre: an open hand's finger tips are
      // 12.5 cm from it, a held object's face ~8 cm.
      QVERIFY(to_palm < 0.14);
      // The packet carries the same point in the camera frame.
      QVERIFY((view.frame.T_world_camera * c.packet.p_camera_target - c.p_world_hand).norm() <
              1e-9);
    }
  }
}

void TestVisionHerb::correctionFollowsTheSimulatedTracker() {
  // A wandering hand (0.35 m/s): the tracker lags and is noisy; the correction is not.
  test::VisionSceneOptions o;
  o.scenario = "wandering-giver";
  o.settle_s = 2.0;
  test::VisionScene scene(o);
  sim::SimSkeletonSource tracker(scene.world());
  HandPositionCorrector corrector;
  test::SceneView view;
  std::vector<double> tracker_err, corrected_err;
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 12; ++i) {  // 0.4 s at 30 Hz
      scene.step(1.0 / 30.0);
      tracker.latest(scene.world().time_s());
    }
    const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
    QVERIFY(s.has_value());
    const Eigen::Vector3d palm = scene.palmCentre();
    scene.view(test::VisionScene::cameraFacing(palm, 0.6, {0.0, 0.1}), view);
    const Eigen::Vector3d front = trueFrontOfHand(view, palm);
    const HandCorrection c = corrector.correct(view.frame, s->right.p_world_hand);
    QCOMPARE(c.packet.status, VisionStatus::HandOnly);
    tracker_err.push_back((s->right.p_world_hand - front).norm());
    corrected_err.push_back((c.p_world_hand - front).norm());
    QVERIFY(c.packet.time_dif_s == 0.0 || std::abs(c.packet.time_dif_s - 0.4) < 0.02);
  }
  std::sort(tracker_err.begin(), tracker_err.end());
  std::sort(corrected_err.begin(), corrected_err.end());
  qInfo("hand front error, median (max): tracker %.3f (%.3f) m, corrected %.3f (%.3f) m",
        tracker_err[4], tracker_err.back(), corrected_err[4], corrected_err.back());
  QVERIFY(corrected_err[4] < 0.02);
  QVERIFY(corrected_err.back() < 0.04);
  QVERIFY(corrected_err[4] < 0.5 * tracker_err[4]);
}

void TestVisionHerb::mergeFilterDiscardsWhenTheRobotHandIsInTheHumanCloud() {
  // A synthetic cloud: a 30 × 30 cm surface 0.8 m in front of the camera (a hand and what it
  // merges with), the camera at the world origin looking along world +x.
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.T_world_camera = opticalLookAt({0, 0, 0}, {1, 0, 0});
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(128));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.0));
  const int half_px = static_cast<int>(0.15 * 525 / 0.8);
  f.depth_m(cv::Rect(320 - half_px, 240 - half_px, 2 * half_px, 2 * half_px)).setTo(0.8);
  const Eigen::Vector3d hand(0.8, 0.0, 0.0);  // on the surface
  HandPositionCorrector corrector;
  QCOMPARE(corrector.correct(f, hand).packet.status, VisionStatus::HandOnly);
  struct Case {
    Eigen::Vector3d robot;
    bool merged;
  };
  const Case cases[] = {
      {{0.80, 0.05, 0.00}, true},   // 5 cm away, inside the cloud
      {{0.80, 0.00, 0.12}, true},   // 12 cm away, inside
      {{0.80, 0.00, 0.20}, false},  // inside the cloud but 20 cm away: > 15 cm (003)
      {{0.73, 0.05, 0.00}, false},  // 7 cm in front of the surface: near but not embedded
      {{0.80, 0.14, 0.08}, true},   // inside the cloud but just beyond 15 cm
  };
  for (const Case& c : cases) {
    const HandCorrection r = corrector.correct(f, hand, c.robot);
    const double d = (c.robot - r.p_world_hand).norm();
    const bool expected = c.merged && d < 0.15;
    qInfo("robot hand %s, %.3f m from the hand: merged %d", qPrintable(vec(c.robot)), d,
          r.merged_with_robot);
    QCOMPARE(r.merged_with_robot, expected);
    QCOMPARE(r.packet.status, expected ? VisionStatus::Lost : VisionStatus::HandOnly);
    if (expected)
      QVERIFY(r.reason.find("discarded") != std::string::npos);
  }
}

void TestVisionHerb::badInputIsInvalid() {
  HandPositionCorrector corrector;
  HeldObjectBoxExtractor extractor;
  RgbdFrame empty;
  const HandCorrection a = corrector.correct(empty, {0.7, 0, 0.8});
  QCOMPARE(a.packet.status, VisionStatus::InvalidInput);
  QCOMPARE(QString::fromStdString(a.reason), QString("depth image is empty"));
  const HeldObjectBox b = extractor.extract(empty, Eigen::Isometry3d::Identity());
  QCOMPARE(b.packet.status, VisionStatus::InvalidInput);
  QCOMPARE(QString::fromStdString(b.reason), QString("rgb image is empty"));
  RgbdFrame nan;
  nan.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
  nan.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  QCOMPARE(corrector.correct(nan, {0.7, 0, 0.8}).packet.status, VisionStatus::InvalidInput);
  QCOMPARE(QString::fromStdString(corrector.correct(nan, {0.7, 0, 0.8}).reason),
           QString("depth has no valid reading"));
  QCOMPARE(extractor.extract(nan, Eigen::Isometry3d::Identity()).packet.status,
           VisionStatus::InvalidInput);
  nan.depth_m.setTo(1.0);
  const HandCorrection c = corrector.correct(nan, {std::nan(""), 0, 0});
  QCOMPARE(c.packet.status, VisionStatus::InvalidInput);
  QVERIFY(c.reason.find("not finite") != std::string::npos);
  // Nothing in the box: Lost, not invalid.
  QCOMPARE(corrector.correct(nan, {0.0, 0.0, -3.0}).packet.status, VisionStatus::Lost);
}

void TestVisionHerb::heldObjectBoxHeightTellsObjectsApart() {
  struct Case {
    const char* scenario;
    const char* object;
    double height_m;
  };
  // 003: the box height separates objects of similar colour but different height.
  double heights[3] = {};
  const Case cases[] = {{"natural-giver", "purple-box", 0.15},
                        {"natural-giver", "green-bottle", 0.20},
                        {"natural-receiver", "", 0.0}};
  for (int i = 0; i < 3; ++i) {
    test::VisionSceneOptions o;
    o.scenario = cases[i].scenario;
    o.object = cases[i].object;
    test::VisionScene scene(o);
    sim::SimSkeletonSource tracker(scene.world());
    const Skeleton truth = tracker.truth();
    test::SceneView view;
    scene.view(test::VisionScene::cameraFacing(scene.palmCentre(), 0.6, {0.05, 0.1}), view);
    HerbHandPerception perception;
    const HerbHandObservation obs = perception.observe(view.frame, truth.right);
    QVERIFY2(obs.box.has_features, obs.box.reason.c_str());
    QCOMPARE(obs.box.packet.status, VisionStatus::HandOnly);
    heights[i] = obs.box.height_m;
    float sum = 0;
    for (int k = 0; k < kColourFeatures; ++k)
      sum += obs.box.features.values[static_cast<std::size_t>(k)];
    QVERIFY(std::abs(sum - 3.0f) < 1e-4f);  // three histograms, each normalised
    QCOMPARE(obs.box.features.height_m(), static_cast<float>(obs.box.height_m));
    qInfo("%s %s: box height %.3f m (object %.2f m), %d points, %d clusters", cases[i].scenario,
          cases[i].object, obs.box.height_m, cases[i].height_m, obs.box.box_points,
          obs.box.clusters);
  }
  QVERIFY(heights[0] > 0.12 && heights[0] < 0.21);
  QVERIFY(heights[1] > heights[0] + 0.03);
  QVERIFY(heights[2] < 0.08);
}

void TestVisionHerb::robotHandInTheHandClusterBypassesDetection() {
  test::VisionScene scene;
  sim::SimSkeletonSource tracker(scene.world());
  const Skeleton truth = tracker.truth();
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(scene.palmCentre(), 0.6, {0.05, 0.1}), view);
  const Eigen::Isometry3d T_world_hand =
      handFrame(truth.right.p_world_shoulder, truth.right.p_world_hand);
  HeldObjectBoxExtractor extractor;
  const HeldObjectBox free_hand = extractor.extract(
      view.frame, T_world_hand, truth.right.p_world_wrist, Eigen::Vector3d(0.3, 0.0, 1.0));
  QVERIFY(!free_hand.robot_in_hand_cluster);
  QVERIFY(free_hand.has_features);
  // The robot's hand where the held object is (its fingers on it): step 5a.
  const HeldObjectBox merged = extractor.extract(
      view.frame, T_world_hand, truth.right.p_world_wrist, scene.taskObjectCentre());
  QVERIFY(merged.robot_in_hand_cluster);
  QVERIFY(!merged.has_features);
  QVERIFY(merged.reason.find("bypassed") != std::string::npos);
}

void TestVisionHerb::svmRecognisesFreshSimulatorSamples() {
  const HeldObjectClassifier classifier = HeldObjectClassifier::load(modelFile());
  QVERIFY(classifier.usesHeight());
  const std::vector<std::string>& names = classifier.classNames();
  QVERIFY(names.size() >= 7);
  QCOMPARE(QString::fromStdString(names[0]), QString(kEmptyHandClass.data()));
  // World seeds far from the tool's (100000 + …): scenes the model has never seen.
  const char* const lights[] = {"normal", "warm", "cold"};
  const Eigen::Vector3f skins[] = {{0.87f, 0.67f, 0.55f}, {0.55f, 0.38f, 0.26f}};
  HerbHandPerception perception({}, {}, &classifier);
  int total = 0, correct = 0, empty_right = 0, empty_total = 0;
  for (std::size_t label = 0; label < names.size(); ++label) {
    for (int scene_index = 0; scene_index < 2; ++scene_index) {
      test::VisionSceneOptions o;
      o.scenario = label == 0 ? "natural-receiver" : "natural-giver";
      if (label != 0)
        o.object = names[label];
      o.seed = 7000 + 10 * label + static_cast<std::uint64_t>(scene_index);
      o.lighting = lights[(label + static_cast<std::size_t>(scene_index)) % 3];
      o.skin_rgb = skins[scene_index];
      o.settle_s = 2.5;
      test::VisionScene scene(o);
      sim::SimSkeletonParams sp;
      sp.seed = *o.seed;
      sim::SimSkeletonSource tracker(scene.world(), sp);
      test::SceneView view;
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 5; ++i) {
          scene.step(1.0 / 30.0);
          tracker.latest(scene.world().time_s());
        }
        const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
        QVERIFY(s.has_value());
        scene.view(test::VisionScene::cameraFacing(scene.palmCentre(), 0.55 + 0.12 * k,
                                                   {0.1 * (k - 1), 0.05 + 0.05 * k}),
                   view);
        const HerbHandObservation obs = perception.observe(view.frame, s->right);
        QVERIFY2(obs.held.has_value(), obs.box.reason.c_str());
        ++total;
        correct += obs.held->class_index == static_cast<int>(label);
        if (label == 0) {
          ++empty_total;
          empty_right += !obs.held->holding;
        }
      }
    }
  }
  const double accuracy = static_cast<double>(correct) / total;
  qInfo(
      "held-object SVM on %d fresh samples: %.1f %% correct (003 Table I: 96.6 %%); empty "
      "hand %d/%d",
      total, 100.0 * accuracy, empty_right, empty_total);
  QVERIFY(accuracy >= 0.85);
}

void TestVisionHerb::svmModelErrorsNameTheFile() {
  QTemporaryDir dir;
  const std::filesystem::path missing = dir.filePath("none.yml.gz").toStdString();
  try {
    (void)HeldObjectClassifier::load(missing);
    QFAIL("a missing model loaded");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find(missing.string()) != std::string::npos, e.what());
  }
  const std::filesystem::path corrupt = dir.filePath("corrupt.yml").toStdString();
  std::ofstream(corrupt) << "%YAML:1.0\nthis is: [not an svm\n";
  try {
    (void)HeldObjectClassifier::load(corrupt);
    QFAIL("a corrupt model loaded");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find(corrupt.string()) != std::string::npos, e.what());
  }
  // A good model whose sidecar is missing, then one whose sidecar lies about the classes.
  const std::filesystem::path copy = dir.filePath("copy.yml.gz").toStdString();
  std::filesystem::copy_file(modelFile(), copy);
  const std::filesystem::path sidecar = HeldObjectClassifier::sidecarPath(copy);
  QCOMPARE(QString::fromStdString(sidecar.filename().string()), QString("copy.classes.txt"));
  try {
    (void)HeldObjectClassifier::load(copy);
    QFAIL("a model without its classes loaded");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find(sidecar.string()) != std::string::npos, e.what());
  }
  std::ofstream(sidecar) << "handover-held-object-svm 1\nuse_height 0\nheight_scale 5\n"
                            "classes 2\na\nb\n";
  try {
    (void)HeldObjectClassifier::load(copy);
    QFAIL("a model with the wrong feature count loaded");
  } catch (const std::runtime_error& e) {
    QVERIFY2(std::string(e.what()).find("features") != std::string::npos, e.what());
  }
  // Saving and loading round-trips.
  const HeldObjectClassifier c = HeldObjectClassifier::load(modelFile());
  const std::filesystem::path again = dir.filePath("again.yml.gz").toStdString();
  c.save(again);
  const HeldObjectClassifier d = HeldObjectClassifier::load(again);
  QCOMPARE(d.classNames().size(), c.classNames().size());
  HeldObjectFeatures f;
  f.values.fill(1.0f / kHistogramBins);
  f.values[kColourFeatures] = 0.15f;
  QCOMPARE(d.predict(f).class_index, c.predict(f).class_index);
}

void TestVisionHerb::intentNeedsFiveConsecutivePoseFrames() {
  const Eigen::Vector3d shoulder(1.1, 0.19, 1.17);
  RobotBodyPoints robot;
  robot.p_world_hand = {0.5, 0.15, 0.85};
  const SkeletonArm handing =
      scriptedArm(shoulder, robot.p_world_hand - shoulder, 130.0 * std::numbers::pi / 180);
  QVERIFY(std::abs(elbowAngle(handing) - 130.0 * std::numbers::pi / 180) < 1e-6);
  HeldObjectPrediction holding;
  holding.class_index = 1;
  holding.label = "purple-box";
  holding.holding = true;

  HandoffIntentDetector detector;
  double t = 0.0;
  for (int frame = 1; frame <= 4; ++frame) {
    t += 1.0 / 30.0;
    const HandoffIntent r = detector.update(t, scriptedSkeleton(t, handing), robot, holding);
    QVERIFY(r.in_pose && r.near && r.pointing && r.elbow_bent);
    QCOMPARE(r.consecutive, frame);
    QVERIFY(!r.pose_detected);
    QVERIFY(!r.handoff);
    // The same skeleton again (the tracker has no newer one) does not count twice.
    QCOMPARE(detector.update(t + 0.01, scriptedSkeleton(t, handing), robot, holding).consecutive,
             frame);
  }
  t += 1.0 / 30.0;
  const HandoffIntent fifth = detector.update(t, scriptedSkeleton(t, handing), robot, holding);
  QVERIFY(fifth.pose_detected);
  QVERIFY(fifth.handoff);
  QVERIFY(fifth.reason.empty());
  QCOMPARE(fifth.side, BodySide::Right);
  // An empty hand is no handoff (003: holding an object is required).
  HeldObjectPrediction empty;
  empty.class_index = 0;
  empty.label = std::string(kEmptyHandClass);
  t += 1.0 / 30.0;
  const HandoffIntent no_object = detector.update(t, scriptedSkeleton(t, handing), robot, empty);
  QVERIFY(no_object.pose_detected);
  QVERIFY(!no_object.handoff);
  // One frame out of pose restarts the count.
  t += 1.0 / 30.0;
  const SkeletonArm lowered = scriptedArm(shoulder, -Eigen::Vector3d::UnitZ(), 3.0);
  QCOMPARE(detector.update(t, scriptedSkeleton(t, lowered), robot, holding).consecutive, 0);
  t += 1.0 / 30.0;
  QCOMPARE(detector.update(t, scriptedSkeleton(t, handing), robot, holding).consecutive, 1);
}

void TestVisionHerb::intentRejectsStraightElbowAndPointingAway() {
  const Eigen::Vector3d shoulder(1.1, 0.19, 1.17);
  RobotBodyPoints robot;
  robot.p_world_hand = {0.5, 0.15, 0.85};
  const double deg = std::numbers::pi / 180;
  struct Case {
    const char* what;
    SkeletonArm arm;
    Eigen::Vector3d torso;
    bool fires;
  };
  const Eigen::Vector3d to_robot = robot.p_world_hand - shoulder;
  const Case cases[] = {
      {"bent 148 deg", scriptedArm(shoulder, to_robot, 148 * deg), {1.1, 0, 0.91}, true},
      {"straight 160 deg", scriptedArm(shoulder, to_robot, 160 * deg), {1.1, 0, 0.91}, false},
      {"points away", scriptedArm(shoulder, {1, 0.3, 0}, 120 * deg), {1.1, 0, 0.91}, false},
      {"points sideways", scriptedArm(shoulder, {-0.2, 1, 0}, 120 * deg), {1.1, 0, 0.91}, false},
      {"too far",
       scriptedArm(shoulder + Eigen::Vector3d(1.0, 0, 0), to_robot, 120 * deg),
       {2.1, 0, 0.91},
       false},
  };
  HeldObjectPrediction holding{1, "purple-box", true};
  for (const Case& c : cases) {
    HandoffIntentDetector detector;
    HandoffIntent r;
    for (int frame = 1; frame <= 10; ++frame) {
      Skeleton s = scriptedSkeleton(frame / 30.0, c.arm);
      s.p_world_torso = c.torso;
      r = detector.update(frame / 30.0, s, robot, holding);
    }
    qInfo("%s: elbow %.0f deg, pointing %.0f deg, %.2f m: handoff %d (%s)", c.what,
          r.elbow_angle_rad / deg, r.pointing_angle_rad / deg, r.distance_m, r.handoff,
          r.reason.c_str());
    QCOMPARE(r.handoff, c.fires);
    QCOMPARE(r.pose_detected, c.fires);
  }
  // An occluded hand (confidence 0) is no pose either.
  SkeletonArm hidden = scriptedArm(shoulder, to_robot, 120 * deg);
  hidden.hand_confidence = 0.0;
  HandoffIntentDetector detector;
  for (int frame = 1; frame <= 6; ++frame)
    QVERIFY(!detector.update(frame / 30.0, scriptedSkeleton(frame / 30.0, hidden), robot, holding)
                 .pose_detected);
}

void TestVisionHerb::intentWithoutSkeletonReportsThePoseCueAbsent() {
  HandoffIntentDetector detector;
  const RobotBodyPoints robot;
  const HeldObjectPrediction holding{1, "purple-box", true};
  const HandoffIntent r = detector.update(1.0, std::nullopt, robot, holding);
  QVERIFY(!r.pose_cue_available);
  QVERIFY(r.object_cue_available);
  QVERIFY(r.reason.find("pose cue absent") != std::string::npos);
  QVERIFY(r.handoff);  // the object cue alone decides when there is no tracker
  const HandoffIntent none = detector.update(1.1, std::nullopt, robot, std::nullopt);
  QVERIFY(!none.handoff);
  QVERIFY(none.reason.find("object cue absent") != std::string::npos);
  Skeleton lost;
  lost.tracked = false;
  QVERIFY(!detector.update(1.2, lost, robot, holding).pose_cue_available);
}

void TestVisionHerb::simSkeletonIsNoisyAndDeterministic() {
  auto run = [](std::uint64_t seed, std::vector<Eigen::Vector3d>& hands,
                std::vector<Eigen::Vector3d>& truths) {
    test::VisionSceneOptions o;
    o.settle_s = 1.0;
    test::VisionScene scene(o);
    sim::SimSkeletonParams p;
    p.seed = seed;
    p.lag_time_constant_s = 0.0;  // noise alone
    sim::SimSkeletonSource tracker(scene.world(), p);
    for (int i = 0; i < 60; ++i) {
      scene.step(1.0 / 30.0);
      const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
      QVERIFY(s.has_value());
      QCOMPARE(s->stamp_s, std::floor(scene.world().time_s() * 30.0 + 1e-9) / 30.0);
      hands.push_back(s->right.p_world_hand);
      truths.push_back(tracker.truth().right.p_world_hand);
    }
  };
  std::vector<Eigen::Vector3d> a, a_truth, b, b_truth, c, c_truth;
  run(1, a, a_truth);
  run(1, b, b_truth);
  run(2, c, c_truth);
  QVERIFY(a == b);  // same seed, same world: the same skeletons
  QVERIFY(a != c);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum2 += (a[i] - a_truth[i]).squaredNorm();
  const double sigma = std::sqrt(sum2 / (3.0 * a.size()));
  qInfo("skeleton hand noise: sigma %.4f m per axis (configured 0.02)", sigma);
  QVERIFY(sigma > 0.015 && sigma < 0.025);
}

void TestVisionHerb::simSkeletonLagsFastMotion() {
  // sudden-jump: at 8 s the hand jumps ~0.5 m at 1.5 m/s. Noise off, τ = 0.15 s.
  test::VisionSceneOptions o;
  o.scenario = "sudden-jump";
  o.settle_s = 7.5;
  test::VisionScene scene(o);
  sim::SimSkeletonParams p;
  p.noise_sigma_m = 0.0;
  sim::SimSkeletonSource tracker(scene.world(), p);
  std::vector<Eigen::Vector3d> reported, truth;
  double worst = 0.0;
  for (int i = 0; i < 60; ++i) {  // 7.5 … 9.5 s
    scene.step(1.0 / 30.0);
    const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
    QVERIFY(s.has_value());
    reported.push_back(s->right.p_world_hand);
    truth.push_back(tracker.truth().right.p_world_hand);
    worst = std::max(worst, (reported.back() - truth.back()).norm());
  }
  // The delay that best explains the reports: a first-order lag of τ trails a ramp by τ.
  int best_delay = 0;
  double best_err = 1e9;
  for (int d = 0; d <= 12; ++d) {
    double err = 0.0;
    for (std::size_t i = 15; i < reported.size(); ++i)
      err += (reported[i] - truth[i - static_cast<std::size_t>(d)]).norm();
    if (err < best_err) {
      best_err = err;
      best_delay = d;
    }
  }
  qInfo("jump: worst tracker error %.3f m, best-fitting delay %.3f s (tau %.2f s)", worst,
        best_delay / 30.0, p.lag_time_constant_s);
  QVERIFY(worst > 0.10);
  QVERIFY(best_delay >= 3 && best_delay <= 6);  // 0.10 … 0.20 s
  // Settled again at the end: caught up.
  QVERIFY((reported.back() - truth.back()).norm() < 0.02);
}

void TestVisionHerb::simSkeletonLosesTheHiddenHand() {
  // hand-hidden: at 4 s the hand goes behind the back for 2 s.
  test::VisionSceneOptions o;
  o.scenario = "hand-hidden";
  o.settle_s = 3.0;
  test::VisionScene scene(o);
  sim::SimSkeletonSource tracker(scene.world());
  bool tracked_at_start = tracker.latest(scene.world().time_s()).has_value();
  double lost_at = -1.0, back_at = -1.0;
  bool hand_unseen = false;
  while (scene.world().time_s() < 9.0) {
    scene.step(1.0 / 30.0);
    const std::optional<Skeleton> s = tracker.latest(scene.world().time_s());
    if (s && s->right.hand_confidence == 0.0)
      hand_unseen = true;
    if (!s && lost_at < 0)
      lost_at = scene.world().time_s();
    if (s && lost_at > 0 && back_at < 0)
      back_at = scene.world().time_s();
  }
  qInfo("hidden hand: confidence 0 seen %d, user lost at %.2f s, tracked again at %.2f s",
        hand_unseen, lost_at, back_at);
  QVERIFY(tracked_at_start);
  QVERIFY(hand_unseen);
  QVERIFY(lost_at > 4.0 && lost_at < 6.5);
  QVERIFY(back_at > 6.0 && back_at < 9.0);
}

QTEST_GUILESS_MAIN(TestVisionHerb)
#include "test_vision_herb.moc"
