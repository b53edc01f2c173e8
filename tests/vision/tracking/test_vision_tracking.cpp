// Tracking fallback of 004 Eq. 3–4: estimates while vision is lost, the slow-down, the
// time-out, and recovery — on synthetic sequences whose truth is known exactly.
#include <QTest>
#include <random>

#include "engine/robot/camera_intrinsics.h"
#include "engine/vision/tracking/target_tracker.h"

using namespace handover;
using namespace handover::vision;

namespace {

// A camera that slides along world y while looking at +x, as the robot does while tracking.
Eigen::Isometry3d cameraAt(double t) {
  return opticalLookAt({0.0, 0.1 * t, 0.8}, {1.0, 0.1 * t, 0.8});
}

VisionPacket seen(const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& p_world) {
  VisionPacket p;
  p.p_camera_target = T_world_camera.inverse() * p_world;
  p.status = VisionStatus::ObjectSegmented;
  return p;
}

VisionPacket lost() {
  VisionPacket p;
  p.status = VisionStatus::Lost;
  return p;
}

}  // namespace

class TestVisionTracking : public QObject {
  Q_OBJECT

 private slots:
  void nothingSeenYetIsLost();
  void staticTargetIsHeldWhileTheCameraMoves();
  void movingHandFollowsTheSkeletonPlusOffset();
  void degradedSlowsDownThenTimesOut();
  void visionBackEndsTheDegradedState();
  void aSkeletonFarFromVisionIsNotTrusted();
};

void TestVisionTracking::nothingSeenYetIsLost() {
  TargetTracker tracker;
  const TrackedTarget& t = tracker.update(lost(), 0.0, cameraAt(0));
  QCOMPARE(t.packet.status, VisionStatus::Lost);
  QCOMPARE(t.speed_scale, 0.0);
  QVERIFY(!t.reason.empty());
}

void TestVisionTracking::staticTargetIsHeldWhileTheCameraMoves() {
  TargetTracker tracker;
  const Eigen::Vector3d p_world(0.7, 0.1, 0.85);
  tracker.update(seen(cameraAt(0), p_world), 0.0, cameraAt(0));
  for (int i = 1; i <= 30; ++i) {
    const double t = i / 30.0;
    const TrackedTarget& est = tracker.update(lost(), t, cameraAt(t));
    QCOMPARE(est.packet.status, VisionStatus::Degraded);
    QCOMPARE(est.basis, TrackedTarget::Basis::LastSeen);
    // The camera-frame point is where the static target now is relative to the moved camera.
    const Eigen::Vector3d truth = cameraAt(t).inverse() * p_world;
    QVERIFY((est.packet.p_camera_target - truth).norm() < 1e-12);
    QVERIFY(std::abs(est.degraded_for_s - t) < 1e-12);
    QVERIFY(std::abs(est.packet.time_dif_s - 1.0 / 30.0) < 1e-12);
  }
}

void TestVisionTracking::movingHandFollowsTheSkeletonPlusOffset() {
  // The hand moves at 0.2 m/s; the skeleton sees it 4 cm off (a tracker's bias) with 5 mm
  // noise. Eq. 4 keeps the error near the noise; holding the last sighting falls behind.
  TargetTracker with_skeleton, without;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  const Eigen::Vector3d bias(0.0, 0.04, -0.02);
  auto hand = [](double t) { return Eigen::Vector3d(0.7, 0.2 * t, 0.85); };
  double err_skeleton = 0.0, err_last = 0.0;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 30.0;
    const Eigen::Vector3d skeleton =
        hand(t) + bias + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const bool vision_ok = t < 1.0;
    const VisionPacket v = vision_ok ? seen(cameraAt(t), hand(t)) : lost();
    const TrackedTarget& a = with_skeleton.update(v, t, cameraAt(t), skeleton);
    const TrackedTarget& b = without.update(v, t, cameraAt(t));
    if (!vision_ok && t <= 1.4) {
      QCOMPARE(a.basis, TrackedTarget::Basis::SkeletonPlusOffset);
      err_skeleton = std::max(err_skeleton, (a.p_world_target - hand(t)).norm());
      err_last = std::max(err_last, (b.p_world_target - hand(t)).norm());
    }
  }
  QVERIFY2(err_skeleton < 0.03, qPrintable(QString::number(err_skeleton)));
  QVERIFY2(err_last > 0.07, qPrintable(QString::number(err_last)));
}

void TestVisionTracking::degradedSlowsDownThenTimesOut() {
  TargetTrackerParams params;
  params.max_degraded_s = 0.5;
  params.degraded_speed_scale = 0.25;
  TargetTracker tracker(params);
  const Eigen::Vector3d p_world(0.7, 0.0, 0.8);
  QCOMPARE(tracker.update(seen(cameraAt(0), p_world), 0.0, cameraAt(0)).speed_scale, 1.0);
  const TrackedTarget& d = tracker.update(lost(), 0.4, cameraAt(0.4));
  QCOMPARE(d.packet.status, VisionStatus::Degraded);
  QCOMPARE(d.speed_scale, 0.25);
  const TrackedTarget& gone = tracker.update(lost(), 0.6, cameraAt(0.6));
  QCOMPARE(gone.packet.status, VisionStatus::Lost);
  QCOMPARE(gone.speed_scale, 0.0);
  QVERIFY2(gone.reason.find("0.60 s (limit 0.50 s)") != std::string::npos, gone.reason.c_str());
  // An invalid frame is a miss too, never a sighting.
  VisionPacket invalid;
  invalid.status = VisionStatus::InvalidInput;
  QCOMPARE(tracker.update(invalid, 0.7, cameraAt(0.7)).packet.status, VisionStatus::Lost);
}

void TestVisionTracking::visionBackEndsTheDegradedState() {
  TargetTracker tracker;
  const Eigen::Vector3d p_world(0.7, 0.0, 0.8);
  tracker.update(seen(cameraAt(0), p_world), 0.0, cameraAt(0));
  QCOMPARE(tracker.update(lost(), 0.5, cameraAt(0.5)).packet.status, VisionStatus::Degraded);
  const Eigen::Vector3d moved(0.7, 0.05, 0.8);
  const TrackedTarget& back = tracker.update(seen(cameraAt(0.6), moved), 0.6, cameraAt(0.6));
  QCOMPARE(back.packet.status, VisionStatus::ObjectSegmented);
  QCOMPARE(back.degraded_for_s, 0.0);
  QVERIFY((back.p_world_target - moved).norm() < 1e-12);
  // A degraded packet from upstream does not count as a new sighting.
  VisionPacket degraded = seen(cameraAt(0.7), moved);
  degraded.status = VisionStatus::Degraded;
  QVERIFY(std::abs(tracker.update(degraded, 0.7, cameraAt(0.7)).degraded_for_s - 0.1) < 1e-9);
}

void TestVisionTracking::aSkeletonFarFromVisionIsNotTrusted() {
  TargetTracker tracker;
  const Eigen::Vector3d p_world(0.7, 0.0, 0.8);
  const Eigen::Vector3d other_hand(0.7, 0.5, 0.8);  // the tracker latched onto the other hand
  tracker.update(seen(cameraAt(0), p_world), 0.0, cameraAt(0), other_hand);
  const TrackedTarget& est = tracker.update(lost(), 0.1, cameraAt(0.1), other_hand);
  QCOMPARE(est.basis, TrackedTarget::Basis::LastSeen);
  QVERIFY((est.p_world_target - p_world).norm() < 1e-12);
}

QTEST_GUILESS_MAIN(TestVisionTracking)
#include "test_vision_tracking.moc"
