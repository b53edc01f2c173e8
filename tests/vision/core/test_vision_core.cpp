// The shared pieces of vision: frame validation and the ground-truth fixture itself.
#include <QTest>

#include "engine/vision/disjoint_sets.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/grasp_area.h"
#include "engine/vision/vision_status.h"
#include "sim/scenario/object_catalog.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision;

class TestVisionCore : public QObject {
  Q_OBJECT

 private slots:
  void badFramesAreNamed();
  void sanitizeTurnsHolesIntoZero();
  void prepareFrameRefusesDepthWithoutReadings();
  void disjointSetsKeepTheSmallestRoot();
  void labelsShowTheHeldObjectInFrontOfTheHand();
  void graspAreaOfARectangleIsAnalytic();
  void graspAreaIsTheNarrowBandOfATee();
  void graspAreaOfTheRealHeldObject();
  void graspabilityIsRightForEveryObject();
};

void TestVisionCore::graspAreaOfARectangleIsAnalytic() {
  const CameraIntrinsics K = kinectIntrinsics();
  cv::Mat1f depth(480, 640, 1.0f);
  cv::Mat1b mask(480, 640, static_cast<unsigned char>(0));
  mask(cv::Rect(300, 200, 40, 100)).setTo(255);
  depth(cv::Rect(310, 250, 5, 5)).setTo(0.9f);  // a nearer bump inside
  vision::GraspAreaWorkspace ws;
  const vision::GraspArea ga = vision::measureGraspArea(mask, depth, K, {}, ws);
  QVERIFY(ga.graspable);
  QCOMPARE(ga.band_px, cv::Rect(300, 200, 40, 100));
  QVERIFY(std::abs(ga.width_m - 40.0 / K.fx) < 1e-9);
  QVERIFY(std::abs(ga.height_m - 100.0 / K.fy) < 1e-9);
  // 000 Eq. 5: x of the left point, y of the upper point, z of the nearest point.
  QVERIFY(std::abs(ga.p_camera_tracking.x() - (300 - K.cx) / K.fx) < 1e-9);
  QVERIFY(std::abs(ga.p_camera_tracking.y() - (200 - K.cy) / K.fy) < 1e-9);
  QVERIFY(std::abs(ga.p_camera_tracking.z() - 0.9) < 1e-6);
  // 60 px at 1 m is 11.4 cm: wider than Grip_width.
  mask(cv::Rect(280, 200, 80, 100)).setTo(255);
  QVERIFY(!vision::measureGraspArea(mask, depth, K, {}, ws).graspable);
  // Nothing with depth: no point, not graspable.
  depth.setTo(0.0f);
  const vision::GraspArea none = vision::measureGraspArea(mask, depth, K, {}, ws);
  QVERIFY(!none.graspable);
  QCOMPARE(none.p_camera_tracking, Eigen::Vector3d::Zero().eval());
}

void TestVisionCore::graspAreaIsTheNarrowBandOfATee() {
  // A tee at 0.8 m: a 20 cm wide cap over a 5 cm wide, 12 cm tall stem. GA is the stem.
  const CameraIntrinsics K = kinectIntrinsics();
  const double z = 0.8;
  cv::Mat1f depth(480, 640, static_cast<float>(z));
  cv::Mat1b mask(480, 640, static_cast<unsigned char>(0));
  auto px = [&](double m) { return static_cast<int>(std::round(m * K.fx / z)); };
  mask(cv::Rect(320 - px(0.10), 150, px(0.20), px(0.03))).setTo(255);
  const int stem_top = 150 + px(0.03);
  mask(cv::Rect(320 - px(0.025), stem_top, px(0.05), px(0.12))).setTo(255);
  vision::GraspAreaWorkspace ws;
  const vision::GraspArea ga = vision::measureGraspArea(mask, depth, K, {}, ws);
  QVERIFY(ga.graspable);
  QCOMPARE(ga.band_px.y, stem_top);
  QVERIFY2(std::abs(ga.height_m - 0.12) < 0.003, qPrintable(QString::number(ga.height_m)));
  QVERIFY2(std::abs(ga.width_m - 0.05) < 0.003, qPrintable(QString::number(ga.width_m)));
  QVERIFY(ga.object_width_m > 0.19);
  // A cap alone (3 cm tall, 20 cm wide) has no grasp area.
  mask(cv::Rect(0, stem_top, 640, 480 - stem_top)).setTo(0);
  QVERIFY(!vision::measureGraspArea(mask, depth, K, {}, ws).graspable);
}

void TestVisionCore::graspAreaOfTheRealHeldObject() {
  // The purple box (6 × 6 × 15 cm) held upright, seen from 0.8 m: graspable, and the true
  // mask with the ideal depth gives its true size.
  test::VisionScene scene;
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.8), view);
  vision::GraspAreaWorkspace ws;
  const vision::GraspArea ga = vision::measureGraspArea(
      view.maskOf(sim::SceneLabel::TaskObject), view.ideal_depth_m, view.frame.intrinsics, {}, ws);
  QVERIFY(ga.graspable);
  QVERIFY2(ga.object_height_m > 0.10 && ga.object_height_m < 0.16,
           qPrintable(QString::number(ga.object_height_m)));
  QVERIFY2(ga.width_m > 0.05 && ga.width_m < 0.09, qPrintable(QString::number(ga.width_m)));
}

void TestVisionCore::badFramesAreNamed() {
  RgbdFrame f;
  QCOMPARE(QString::fromStdString(checkFrame(f, FrameNeeds::Rgb)), QString("rgb image is empty"));
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
  QVERIFY(checkFrame(f, FrameNeeds::Rgb).empty());
  QCOMPARE(QString::fromStdString(checkFrame(f, FrameNeeds::RgbAndDepth)),
           QString("depth image is empty"));
  f.depth_m = cv::Mat(240, 320, CV_32FC1, cv::Scalar(1.0));
  QCOMPARE(QString::fromStdString(checkFrame(f, FrameNeeds::RgbAndDepth)),
           QString("depth is 320x240 but rgb is 640x480"));
  f.depth_m = cv::Mat(480, 640, CV_16UC1, cv::Scalar(1000));
  QVERIFY(checkFrame(f, FrameNeeds::Depth).find("32-bit float") != std::string::npos);
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.0));
  QVERIFY(checkFrame(f, FrameNeeds::RgbAndDepth).empty());
  f.intrinsics.width = 320;
  QVERIFY(checkFrame(f, FrameNeeds::Depth).find("intrinsics are for 320x480") == 0);
}

void TestVisionCore::sanitizeTurnsHolesIntoZero() {
  cv::Mat depth(2, 3, CV_32FC1);
  depth.at<float>(0, 0) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(0, 1) = std::numeric_limits<float>::infinity();
  depth.at<float>(0, 2) = -1.0f;
  depth.at<float>(1, 0) = 0.0f;
  depth.at<float>(1, 1) = 0.8f;
  depth.at<float>(1, 2) = 2.5f;
  cv::Mat1f out;
  QCOMPARE(sanitizeDepth(depth, out), 2);
  QCOMPARE(out(0, 0), 0.0f);
  QCOMPARE(out(0, 1), 0.0f);
  QCOMPARE(out(0, 2), 0.0f);
  QCOMPARE(out(1, 1), 0.8f);
  QCOMPARE(statusName(VisionStatus::Degraded), std::string_view("degraded"));
}

void TestVisionCore::prepareFrameRefusesDepthWithoutReadings() {
  RgbdFrame f;
  f.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0));
  f.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  cv::Mat1f depth;
  QCOMPARE(QString::fromStdString(prepareFrame(f, FrameNeeds::RgbAndDepth, depth)),
           QString("depth has no valid reading"));
  QVERIFY(prepareFrame(f, FrameNeeds::Rgb, depth).empty());  // depth not needed: not looked at
  f.depth_m.at<float>(10, 10) = 1.5f;
  QVERIFY(prepareFrame(f, FrameNeeds::Depth, depth).empty());
  QCOMPARE(depth(10, 10), 1.5f);
  QCOMPARE(depth(0, 0), 0.0f);

  FrameClock clock;
  QCOMPARE(clock.tick(2.0), 0.0);
  QCOMPARE(clock.tick(2.1), 2.1 - 2.0);
  clock.reset();
  QCOMPARE(clock.tick(5.0), 0.0);
}

void TestVisionCore::disjointSetsKeepTheSmallestRoot() {
  vision::DisjointSets sets;
  sets.reset(3);
  QCOMPARE(sets.add(), 3);
  QCOMPARE(sets.add(), 4);
  sets.unite(4, 3);
  sets.unite(3, 1);
  QCOMPARE(sets.find(4), 1);
  QCOMPARE(sets.find(3), 1);
  QCOMPARE(sets.find(0), 0);
  QCOMPARE(sets.find(2), 2);
  sets.unite(2, 4);
  QCOMPARE(sets.find(2), 1);
  sets.reset(2);
  QCOMPARE(sets.size(), 2);
  QCOMPARE(sets.find(1), 1);
}

void TestVisionCore::labelsShowTheHeldObjectInFrontOfTheHand() {
  test::VisionScene scene;
  const Eigen::Vector3d target = scene.taskObjectCentre();
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(target, 0.8), view);
  QCOMPARE(view.labels.size(), view.frame.bgr.size());
  const int object_px = cv::countNonZero(view.maskOf(sim::SceneLabel::TaskObject));
  const int hand_px = cv::countNonZero(view.maskOf(sim::SceneLabel::Hand));
  QVERIFY2(object_px > 1000, qPrintable(QString::number(object_px)));
  QVERIFY2(hand_px > 200, qPrintable(QString::number(hand_px)));
  // The image centre looks at the object's centre: it is labelled so, and its ideal depth is
  // the distance minus the object's front half.
  QCOMPARE(view.labels.at<unsigned char>(240, 320),
           static_cast<unsigned char>(sim::SceneLabel::TaskObject));
  const float z = view.ideal_depth_m.at<float>(240, 320);
  QVERIFY2(z > 0.7f && z < 0.8f, qPrintable(QString::number(z)));
  QVERIFY(cv::countNonZero(view.maskOf(sim::SceneLabel::Face)) > 100);
}

void TestVisionCore::graspabilityIsRightForEveryObject() {
  // 000 Eq. 4 on every catalogue object standing on the table (the to-human task), seen level
  // from the robot's side at 0.8 m: the measured grasp area against the truth from the object's
  // size and pose. Truth: the fingers close along the camera's x axis, so the width is the
  // object's extent along it and the height its extent along the camera's y axis. (Held in a
  // hand, the fingers cover part of the object, and GA is rightly only what is free of them.)
  const std::vector<sim::ObjectSpec> catalog = sim::loadObjectCatalog();
  const vision::GripperGeometry gripper;
  int checked = 0;
  for (const sim::ObjectSpec& spec : catalog) {
    test::VisionSceneOptions options;
    options.scenario = "natural-receiver";
    options.object = spec.name;
    test::VisionScene scene(options);
    const Eigen::Isometry3d T_world_camera =
        test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.8);
    test::SceneView view;
    scene.view(T_world_camera, view);
    const Eigen::Matrix3d R_camera_object =
        T_world_camera.linear().transpose() * scene.world().taskObject().T_world_object().linear();
    const Eigen::Vector3d half = spec.halfExtents();
    auto extent = [&](int camera_axis) {
      const Eigen::Vector3d axis = R_camera_object.row(camera_axis).transpose();  // in object
      if (spec.shape == sim::ObjectShape::Box)
        return 2.0 * axis.cwiseAbs().dot(half);
      // Cylinder: radius across its axis (object z), half-height along it.
      const double along = std::abs(axis.z());
      return 2.0 * (half.z() * along + half.x() * std::sqrt(std::max(0.0, 1.0 - along * along)));
    };
    const double width = extent(0), height = extent(1);
    // Objects within 3 mm of a threshold are left out: a pixel at 0.8 m is 1.5 mm.
    if (std::abs(width - gripper.grip_width_m) < 0.003 ||
        std::abs(height - gripper.grip_height_m) < 0.003) {
      qInfo("%s: width %.3f m, height %.3f m — on a threshold, skipped", spec.name.c_str(), width,
            height);
      continue;
    }
    const bool truth = width < gripper.grip_width_m && height > gripper.grip_height_m;
    vision::GraspAreaWorkspace ws;
    const vision::GraspArea ga =
        vision::measureGraspArea(view.maskOf(sim::SceneLabel::TaskObject), view.ideal_depth_m,
                                 view.frame.intrinsics, gripper, ws);
    qInfo("%s: true width %.3f height %.3f → %s; measured %.3f × %.3f → %s", spec.name.c_str(),
          width, height, truth ? "graspable" : "not graspable", ga.width_m, ga.height_m,
          ga.graspable ? "graspable" : "not graspable");
    QVERIFY2(ga.graspable == truth, spec.name.c_str());
    ++checked;
  }
  QVERIFY2(checked == static_cast<int>(catalog.size()), qPrintable(QString::number(checked)));
}

QTEST_GUILESS_MAIN(TestVisionCore)
#include "test_vision_core.moc"
