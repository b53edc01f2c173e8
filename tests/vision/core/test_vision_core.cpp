// The shared pieces of vision: frame validation and the ground-truth fixture itself.
#include <QTest>

#include "engine/vision/frame_check.h"
#include "engine/vision/vision_status.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::vision;

class TestVisionCore : public QObject {
  Q_OBJECT

 private slots:
  void badFramesAreNamed();
  void sanitizeTurnsHolesIntoZero();
  void labelsShowTheHeldObjectInFrontOfTheHand();
};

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
  QCOMPARE(toString(VisionStatus::Degraded), std::string_view("degraded"));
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

QTEST_GUILESS_MAIN(TestVisionCore)
#include "test_vision_core.moc"
