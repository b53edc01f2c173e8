// The camera panes' images (gui/session/frame_views.h) and the pane that shows them
// (gui/widgets/camera_pane.h): colour conversion on a real photograph, the depth colour map,
// the image pool's reuse, the processed view's geometry (000 §3C zone 0 at f·0.02/z) and its
// masks against the simulator's ground truth, and the pane's rate and painting.
#include <QApplication>
#include <QTest>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/perception/vision_perception.h"
#include "engine/vision/vision_status.h"
#include "gui/session/frame_views.h"
#include "gui/widgets/camera_pane.h"
#include "runner/vision_settings.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::console;

namespace {

const char* const kMessi = "/usr/share/doc/opencv-doc/examples/data/messi5.jpg";

/// True when the BGR pixel of `bgr` at (x, y) is shown unchanged in the RGB image.
bool samePixel(const cv::Mat& bgr, const QImage& rgb, int x, int y) {
  const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
  return rgb.pixel(x, y) == qRgb(c[2], c[1], c[0]);
}

int mismatches(const cv::Mat& bgr, const QImage& rgb) {
  int bad = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      bad += samePixel(bgr, rgb, x, y) ? 0 : 1;
  return bad;
}

/// Whether any pixel within `tol` px of p has exactly `colour`.
bool colourNear(const QImage& image, QPointF p, QRgb colour, int tol = 1) {
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  for (int y = v - tol; y <= v + tol; ++y)
    for (int x = u - tol; x <= u + tol; ++x)
      if (image.valid(x, y) && image.pixel(x, y) == colour)
        return true;
  return false;
}

/// Pixels of the circle about `centre` with radius `r`, sampled at 16 angles off the axes
/// (the cross lies on the axes), that have `colour` within 1 px.
int onCircle(const QImage& image, QPointF centre, double r, QRgb colour) {
  int hits = 0;
  for (int k = 0; k < 16; ++k) {
    const double a = (k + 0.5) * 2.0 * M_PI / 16.0;
    hits += colourNear(image, centre + r * QPointF(std::cos(a), std::sin(a)), colour) ? 1 : 0;
  }
  return hits;
}

RgbdFrame uniformFrame(cv::Scalar bgr) {
  RgbdFrame f;
  f.intrinsics = kinectIntrinsics();
  f.bgr = cv::Mat(f.intrinsics.height, f.intrinsics.width, CV_8UC3, bgr);
  f.depth_m = cv::Mat(f.intrinsics.height, f.intrinsics.width, CV_32FC1, cv::Scalar(1.0));
  return f;
}

/// `a` is `b` with half of `tint` blended in (±1 for rounding), and differs from it.
bool tinted(QRgb a, QRgb b, QRgb tint) {
  if (a == b)
    return false;
  const auto near = [](int x, int y) { return std::abs(x - y) <= 1; };
  return near(qRed(a), (qRed(b) + qRed(tint)) / 2) &&
         near(qGreen(a), (qGreen(b) + qGreen(tint)) / 2) &&
         near(qBlue(a), (qBlue(b) + qBlue(tint)) / 2);
}

perception::VisionPerception& sharedVision() {
  // Loads the object database once; the shipped workcell and gripper.
  static perception::VisionPerception vision(vision::defaultObjectDbDir(),
                                             runner::shippedVisionSettings());
  return vision;
}

PaneImage solidPane(QRgb colour, double stamp_s, std::uint64_t serial, QSize size = {64, 48}) {
  PaneImage p;
  p.image = QImage(size, QImage::Format_RGB888);
  p.image.fill(colour);
  p.stamp_s = stamp_s;
  p.serial = serial;
  return p;
}

}  // namespace

class TestConsoleFrameViews : public QObject {
  Q_OBJECT

 private slots:
  void bgrToRgbKeepsThePixels();
  void bgrToRgbOfANonContinuousRoi();
  void depthColoursNoReadingBlackNearAndFarApart();
  void poolReusesAReleasedImageAndNeverWritesAHeldOne();
  void processedViewDrawsCrossZoneAndTrackingPoint();
  void processedViewWithoutAnything();
  void processedViewTintsTheTrueHandAndObject();
  void processedViewOutlinesTheSurfaceObject();
  void paneRateFromExposureStamps();
  void panePaintsTheImageAndThePlaceholder();
};

void TestConsoleFrameViews::bgrToRgbKeepsThePixels() {
  const cv::Mat messi = cv::imread(kMessi, cv::IMREAD_COLOR);
  if (messi.empty())
    QSKIP("OpenCV's sample image is not installed");
  ImagePool pool;
  const QImage rgb = bgrToRgbImage(messi, pool);
  QCOMPARE(rgb.format(), QImage::Format_RGB888);
  QCOMPARE(rgb.size(), QSize(messi.cols, messi.rows));
  QCOMPARE(mismatches(messi, rgb), 0);
  // The photograph has colour (the pitch is green), so a swap of R and B could not pass.
  int coloured = 0;
  for (int y = 0; y < messi.rows; y += 4)
    for (int x = 0; x < messi.cols; x += 4) {
      const cv::Vec3b c = messi.at<cv::Vec3b>(y, x);
      coloured += std::abs(c[0] - c[2]) > 30 ? 1 : 0;
    }
  QVERIFY2(coloured > 1000, qPrintable(QString::number(coloured)));
  // Grey images are shown grey; other types give nothing.
  cv::Mat grey;
  cv::cvtColor(messi, grey, cv::COLOR_BGR2GRAY);
  ImagePool grey_pool;
  const QImage g = bgrToRgbImage(grey, grey_pool);
  const unsigned char v = grey.at<unsigned char>(100, 200);
  QCOMPARE(g.pixel(200, 100), qRgb(v, v, v));
  QVERIFY(bgrToRgbImage(cv::Mat(), pool).isNull());
  QVERIFY(bgrToRgbImage(cv::Mat(4, 4, CV_32FC3), pool).isNull());
}

void TestConsoleFrameViews::bgrToRgbOfANonContinuousRoi() {
  const cv::Mat messi = cv::imread(kMessi, cv::IMREAD_COLOR);
  if (messi.empty())
    QSKIP("OpenCV's sample image is not installed");
  // An odd width, so neither the source's nor the image's rows are 3·width bytes long.
  const cv::Mat roi = messi(cv::Rect(37, 21, 201, 133));
  QVERIFY(!roi.isContinuous());
  ImagePool pool;
  const QImage rgb = bgrToRgbImage(roi, pool);
  QCOMPARE(rgb.size(), QSize(201, 133));
  QVERIFY(rgb.bytesPerLine() != 201 * 3);
  QCOMPARE(mismatches(roi, rgb), 0);
}

void TestConsoleFrameViews::depthColoursNoReadingBlackNearAndFarApart() {
  cv::Mat1f depth(60, 80, 1.0f);
  depth(cv::Rect(0, 0, 20, 60)).setTo(0.0f);   // no reading
  depth(cv::Rect(20, 0, 20, 60)).setTo(0.5f);  // near
  depth(cv::Rect(40, 0, 20, 60)).setTo(4.0f);  // far
  depth(cv::Rect(60, 0, 20, 30)).setTo(std::numeric_limits<float>::quiet_NaN());
  depth(cv::Rect(60, 30, 20, 30)).setTo(9.0f);  // beyond far: far's colour
  ImagePool pool;
  const QImage a = depthToColourImage(depth, 0.5, 4.0, pool);
  QCOMPARE(a.format(), QImage::Format_RGB888);
  QCOMPARE(a.size(), QSize(80, 60));
  QCOMPARE(a.pixel(5, 5), qRgb(0, 0, 0));
  QCOMPARE(a.pixel(65, 5), qRgb(0, 0, 0));
  const QRgb near = a.pixel(25, 5), far = a.pixel(45, 5), beyond = a.pixel(70, 45);
  QVERIFY(near != qRgb(0, 0, 0));
  QVERIFY(far != qRgb(0, 0, 0));
  QVERIFY(near != far);
  QCOMPARE(beyond, far);
  const int distance = std::abs(qRed(near) - qRed(far)) + std::abs(qGreen(near) - qGreen(far)) +
                       std::abs(qBlue(near) - qBlue(far));
  QVERIFY2(distance > 100, qPrintable(QString::number(distance)));
  // Uniform regions stay uniform, and the same input gives the same image.
  QCOMPARE(a.pixel(39, 59), near);
  ImagePool other;
  const QImage b = depthToColourImage(depth, 0.5, 4.0, other);
  QCOMPARE(a, b);
  QVERIFY(depthToColourImage(cv::Mat(), 0.5, 4.0, pool).isNull());
  QVERIFY(depthToColourImage(cv::Mat(4, 4, CV_16UC1), 0.5, 4.0, pool).isNull());
}

void TestConsoleFrameViews::poolReusesAReleasedImageAndNeverWritesAHeldOne() {
  const cv::Mat red(48, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  const cv::Mat green(48, 64, CV_8UC3, cv::Scalar(0, 255, 0));
  const cv::Mat blue(48, 64, CV_8UC3, cv::Scalar(255, 0, 0));
  ImagePool pool(3);
  QImage first = bgrToRgbImage(red, pool);
  const uchar* first_bits = first.constBits();
  first = QImage();  // the GUI let go of it
  const QImage second = bgrToRgbImage(blue, pool);
  QCOMPARE(second.constBits(), first_bits);
  QCOMPARE(pool.allocations(), 1);
  // While `second` is held, the next frame goes elsewhere and `second` keeps its pixels.
  const QImage third = bgrToRgbImage(green, pool);
  QVERIFY(third.constBits() != second.constBits());
  QCOMPARE(second.pixel(10, 10), qRgb(0, 0, 255));
  QCOMPARE(third.pixel(10, 10), qRgb(0, 255, 0));
  QCOMPARE(pool.allocations(), 2);
  // More held than the pool keeps: a new image each time, the held ones untouched.
  const QImage fourth = bgrToRgbImage(red, pool);
  const QImage fifth = bgrToRgbImage(red, pool);
  QCOMPARE(pool.allocations(), 4);
  QCOMPARE(second.pixel(63, 47), qRgb(0, 0, 255));
  QCOMPARE(third.pixel(63, 47), qRgb(0, 255, 0));
  QCOMPARE(fourth.pixel(0, 0), qRgb(255, 0, 0));
  QCOMPARE(fifth.pixel(0, 0), qRgb(255, 0, 0));
  // Another size: a new image, not a written-over one of the wrong shape.
  const QImage small = bgrToRgbImage(red(cv::Rect(0, 0, 10, 10)), pool);
  QCOMPARE(small.size(), QSize(10, 10));
  QCOMPARE(second.size(), QSize(64, 48));
}

void TestConsoleFrameViews::processedViewDrawsCrossZoneAndTrackingPoint() {
  // A grey frame (BGR 200, 100, 50) and a target 0.5 m ahead, up and to the right.
  const RgbdFrame frame = uniformFrame(cv::Scalar(200, 100, 50));
  const CameraIntrinsics& K = frame.intrinsics;
  perception::Percept percept;
  percept.packet.status = vision::VisionStatus::ObjectSegmented;
  percept.packet.p_camera_target = Eigen::Vector3d(0.08, -0.05, 0.5);
  ProcessedOverlay overlay;
  overlay.percept = &percept;
  ProcessedViewWorkspace ws;
  ImagePool pool;
  const QImage image = drawProcessedView(frame, overlay, ws, pool);
  QCOMPARE(image.size(), QSize(640, 480));
  // The raw image dimmed, its channels in order.
  QCOMPARE(image.pixel(100, 100), qRgb(25, 50, 100));
  // The camera-centre cross: through the image centre, both ways.
  const QPointF centre(K.cx, K.cy);
  for (const QPointF d :
       {QPointF(-5, 0), QPointF(5, 0), QPointF(0, -5), QPointF(0, 5), QPointF(0, 0)})
    QVERIFY2(colourNear(image, centre + d, overlay::kCentreCross),
             qPrintable(QStringLiteral("cross at %1, %2").arg(d.x()).arg(d.y())));
  // Zone 0 (000 §3C): 2 cm at the target's depth, 525 · 0.02 / 0.5 = 21 px; nothing of it
  // 4 px inside or outside.
  const double r = K.fx * 0.02 / 0.5;
  QCOMPARE(onCircle(image, centre, r, overlay::kZone0), 16);
  QCOMPARE(onCircle(image, centre, r - 4, overlay::kZone0), 0);
  QCOMPARE(onCircle(image, centre, r + 4, overlay::kZone0), 0);
  // The tracking point: marked at its projection, a circle around it.
  const Eigen::Vector2d uv = K.project(percept.packet.p_camera_target);
  QVERIFY(colourNear(image, QPointF(uv.x(), uv.y()), overlay::kTrackingPoint, 0));
  QVERIFY(onCircle(image, QPointF(uv.x(), uv.y()), 8, overlay::kTrackingPoint) >= 14);
  QVERIFY(!colourNear(image, QPointF(uv.x() + 4, uv.y() + 4), overlay::kTrackingPoint, 0));

  // The body tracker's hand and the grasp centre get markers of their own.
  percept.p_camera_grasp_centre = Eigen::Vector3d(-0.1, 0.05, 0.6);
  overlay.p_camera_hand = Eigen::Vector3d(0.1, 0.12, 0.6);
  const QImage more = drawProcessedView(frame, overlay, ws, pool);
  const Eigen::Vector2d gc = K.project(*percept.p_camera_grasp_centre);
  const Eigen::Vector2d hand = K.project(*overlay.p_camera_hand);
  QVERIFY(colourNear(more, QPointF(gc.x(), gc.y()), overlay::kGraspCentre, 0));
  QVERIFY(colourNear(more, QPointF(hand.x() - 7, hand.y()), overlay::kHand));
  QVERIFY(colourNear(more, QPointF(hand.x(), hand.y() + 7), overlay::kHand));
  // The first image was handed out (still held here): the second went into another buffer.
  QVERIFY(more.constBits() != image.constBits());
  QVERIFY(!colourNear(image, QPointF(gc.x(), gc.y()), overlay::kGraspCentre, 0));
}

void TestConsoleFrameViews::processedViewWithoutAnything() {
  // Nothing perceived yet (and no vision pipeline): the frame, the cross, zone 0 at 0.6 m.
  const RgbdFrame frame = uniformFrame(cv::Scalar(0, 0, 0));
  const CameraIntrinsics& K = frame.intrinsics;
  ProcessedViewWorkspace ws;
  ImagePool pool;
  const QImage image = drawProcessedView(frame, ProcessedOverlay{}, ws, pool);
  const QPointF centre(K.cx, K.cy);
  QVERIFY(colourNear(image, centre, overlay::kCentreCross));
  const double r = K.fx * 0.02 / overlay::kZone0DefaultDepthM;
  QCOMPARE(onCircle(image, centre, r, overlay::kZone0), 16);
  QCOMPARE(onCircle(image, centre, r + 4, overlay::kZone0), 0);
  // A percept without a target: no tracking point, zone 0 still at the default depth.
  perception::Percept lost;
  lost.packet.status = vision::VisionStatus::Lost;
  lost.reason = "nothing in range";
  ProcessedOverlay overlay;
  overlay.percept = &lost;
  const QImage lost_image = drawProcessedView(frame, overlay, ws, pool);
  QCOMPARE(onCircle(lost_image, centre, r, overlay::kZone0), 16);
  int tracking = 0;
  for (int y = 0; y < lost_image.height(); ++y)
    for (int x = 0; x < lost_image.width(); ++x)
      tracking += lost_image.pixel(x, y) == overlay::kTrackingPoint ? 1 : 0;
  QCOMPARE(tracking, 0);
  // The status line writes something at the bottom; the top rows stay black.
  int lit = 0;
  for (int x = 0; x < 200; ++x)
    lit += qGray(lost_image.pixel(x, lost_image.height() - 8)) > 100 ? 1 : 0;
  QVERIFY(lit > 5);
  QCOMPARE(lost_image.pixel(5, 5), qRgb(0, 0, 0));
  // In steady state (the previous images released) nothing is allocated: the first draw
  // beside the two held images takes a new one, the next ones reuse it.
  QVERIFY(!drawProcessedView(frame, overlay, ws, pool).isNull());
  const int allocated = pool.allocations();
  QCOMPARE(allocated, 3);
  for (int k = 0; k < 5; ++k)
    QVERIFY(!drawProcessedView(frame, overlay, ws, pool).isNull());
  QCOMPARE(pool.allocations(), allocated);
  // Without colour the view is still drawn, on black.
  RgbdFrame depth_only = frame;
  depth_only.bgr.release();
  const QImage dark = drawProcessedView(depth_only, overlay, ws, pool);
  QCOMPARE(dark.size(), QSize(640, 480));
  QVERIFY(colourNear(dark, centre, overlay::kCentreCross));
}

void TestConsoleFrameViews::processedViewTintsTheTrueHandAndObject() {
  // The held-out hand of natural-giver with its object, seen through the real vision pipeline.
  test::VisionScene scene;
  test::SceneView view;
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.7), view);
  perception::VisionPerception& vision = sharedVision();
  vision.reset();
  perception::Request request;
  request.goal = perception::Goal::CarriedObject;
  const perception::Percept& percept = vision.perceive(request, view.frame);
  QVERIFY2(vision::hasTarget(percept.packet.status), percept.reason.c_str());
  QVERIFY(vision.wristDetection() != nullptr);

  ProcessedOverlay overlay;
  overlay.percept = &percept;
  overlay.wrist = vision.wristDetection();
  overlay.surface = vision.surfaceDetection();
  ProcessedViewWorkspace ws;
  ImagePool pool;
  const QImage with_masks = drawProcessedView(view.frame, overlay, ws, pool);
  overlay.wrist = nullptr;  // the same view as truth perception would draw it: no masks
  overlay.surface = nullptr;
  const QImage without = drawProcessedView(view.frame, overlay, ws, pool);

  const cv::Mat1b true_hand = view.maskOf(sim::SceneLabel::Hand);
  const cv::Mat1b true_object = view.maskOf(sim::SceneLabel::TaskObject);
  int hand = 0, hand_right = 0, object = 0, object_right = 0;
  for (int y = 0; y < with_masks.height(); ++y)
    for (int x = 0; x < with_masks.width(); ++x) {
      const QRgb a = with_masks.pixel(x, y), b = without.pixel(x, y);
      if (tinted(a, b, overlay::kHandTint)) {
        ++hand;
        hand_right += true_hand(y, x) != 0 ? 1 : 0;
      } else if (tinted(a, b, overlay::kObjectTint)) {
        ++object;
        object_right += true_object(y, x) != 0 ? 1 : 0;
      }
    }
  const QString counts = QStringLiteral("hand %1/%2 (truth %3), object %4/%5 (truth %6)")
                             .arg(hand_right)
                             .arg(hand)
                             .arg(cv::countNonZero(true_hand))
                             .arg(object_right)
                             .arg(object)
                             .arg(cv::countNonZero(true_object));
  qInfo("%s", qPrintable(counts));
  QVERIFY2(object > 0.5 * cv::countNonZero(true_object), qPrintable(counts));
  QVERIFY2(object_right > 0.9 * object, qPrintable(counts));
  QVERIFY2(hand > 0.2 * cv::countNonZero(true_hand), qPrintable(counts));
  QVERIFY2(hand_right > 0.7 * hand, qPrintable(counts));
  // The grasp area of Eq. 4 is drawn in its verdict's colour.
  const vision::GraspArea& ga = vision.wristDetection()->grasp;
  QVERIFY(ga.band_px.area() > 0);
  const QRgb verdict = ga.graspable ? overlay::kGraspable : overlay::kNotGraspable;
  QVERIFY(
      colourNear(with_masks, QPointF(ga.band_px.x, ga.band_px.y + ga.band_px.height / 2), verdict));
  QVERIFY(
      !colourNear(without, QPointF(ga.band_px.x, ga.band_px.y + ga.band_px.height / 2), verdict));
  QVERIFY(vision.surfaceDetection() == nullptr);  // not asked for a surface object
}

void TestConsoleFrameViews::processedViewOutlinesTheSurfaceObject() {
  // to-human pick: the cereal box (ID 5) on the table seen from above; its outline and ID are
  // drawn from the first SIFT hit, before the perception confirms it.
  test::VisionSceneOptions options;
  options.scenario = "natural-receiver";
  options.object = "cereal-box";
  options.settle_s = 0.5;
  test::VisionScene scene(options);
  perception::VisionPerception& vision = sharedVision();
  vision.reset();
  perception::Request request;
  request.goal = perception::Goal::SurfaceObject;
  request.object_id = 5;
  const Eigen::Vector3d top =
      scene.taskObjectCentre() +
      Eigen::Vector3d(0, 0, scene.world().taskObject().spec().size_m.z() / 2);
  const Eigen::Vector3d eye = top + Eigen::Vector3d(0.06, 0.02, 0.75);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = (top - eye).normalized();
  const Eigen::Vector3d x0(std::cos(0.35), std::sin(0.35), 0.0);
  const Eigen::Vector3d x = (x0 - x0.dot(z) * z).normalized();
  T.linear() << x, z.cross(x), z;
  T.translation() = eye;
  test::SceneView view;
  const vision::SurfaceDetection* hit = nullptr;
  const perception::Percept* percept = nullptr;
  for (int k = 0; k < 4 && hit == nullptr; ++k) {
    scene.view(T, view);
    percept = &vision.perceive(request, view.frame);
    if (vision.surfaceDetection() != nullptr && vision.surfaceDetection()->found())
      hit = vision.surfaceDetection();
  }
  QVERIFY2(hit != nullptr, percept->reason.c_str());
  QCOMPARE(hit->object_id, 5);
  ProcessedOverlay overlay;
  overlay.percept = percept;
  overlay.wrist = vision.wristDetection();
  overlay.surface = vision.surfaceDetection();
  overlay.object_label = QStringLiteral("cereal box");
  ProcessedViewWorkspace ws;
  ImagePool pool;
  const QImage image = drawProcessedView(view.frame, overlay, ws, pool);
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Point2f a = hit->corners_px[i], b = hit->corners_px[(i + 1) % 4];
    const QPointF mid((a.x + b.x) / 2, (a.y + b.y) / 2);
    QVERIFY2(colourNear(image, mid, overlay::kSurfaceOutline, 2),
             qPrintable(QStringLiteral("side %1 at %2, %3").arg(i).arg(mid.x()).arg(mid.y())));
  }
}

void TestConsoleFrameViews::paneRateFromExposureStamps() {
  CameraPane pane(QStringLiteral("eye"));
  QCOMPARE(pane.framesPerSecond(), 0.0);
  for (int k = 0; k < 45; ++k)
    pane.setImage(solidPane(qRgb(10, 20, 30), 100.0 + k / 30.0, static_cast<std::uint64_t>(k + 1)));
  QVERIFY2(std::abs(pane.framesPerSecond() - 30.0) < 1e-6,
           qPrintable(QString::number(pane.framesPerSecond())));
  // The same frame handed again (no new serial) does not count; a slower stream is 10 fps.
  pane.setImage(solidPane(qRgb(10, 20, 30), 100.0 + 44 / 30.0, 45));
  QVERIFY(std::abs(pane.framesPerSecond() - 30.0) < 1e-6);
  for (int k = 0; k < 30; ++k)
    pane.setImage(
        solidPane(qRgb(10, 20, 30), 200.0 + k / 10.0, static_cast<std::uint64_t>(100 + k)));
  QVERIFY2(std::abs(pane.framesPerSecond() - 10.0) < 1e-6,
           qPrintable(QString::number(pane.framesPerSecond())));
  // A new episode (the clock starts over) starts the rate over; so does clear().
  pane.setImage(solidPane(qRgb(10, 20, 30), 0.0, 1));
  QCOMPARE(pane.framesPerSecond(), 0.0);
  pane.setImage(solidPane(qRgb(10, 20, 30), 0.05, 2));
  QVERIFY(std::abs(pane.framesPerSecond() - 20.0) < 1e-6);
  pane.clear();
  QCOMPARE(pane.framesPerSecond(), 0.0);
  QVERIFY(!pane.hasImage());
}

void TestConsoleFrameViews::panePaintsTheImageAndThePlaceholder() {
  CameraPane pane(QStringLiteral("overview"));
  QCOMPARE(pane.sizeHint(), QSize(320, 240));
  QVERIFY(pane.hasHeightForWidth());
  QCOMPARE(pane.heightForWidth(400), 300);
  pane.resize(400, 200);  // wider than the image: bars left and right
  const QRgb colour = qRgb(200, 30, 90);
  pane.setImage(solidPane(colour, 1.0, 1, QSize(640, 480)));
  QImage shot = pane.grab().toImage();
  QCOMPARE(shot.pixel(shot.width() / 2, shot.height() / 2), colour);
  QCOMPARE(shot.pixel(shot.width() / 2, shot.height() - 3), colour);
  // Aspect kept: 200 px tall is 267 px wide, so the left and right edges are background.
  QVERIFY(shot.pixel(10, 100) != colour);
  QVERIFY(shot.pixel(390, 100) != colour);
  QVERIFY(shot.pixel(70, 100) == colour);
  // A new image replaces the old one (the scaled copy is redrawn).
  pane.setImage(solidPane(qRgb(20, 200, 40), 1.1, 2, QSize(640, 480)));
  shot = pane.grab().toImage();
  QCOMPARE(shot.pixel(shot.width() / 2, shot.height() / 2), qRgb(20, 200, 40));
  // The title and the rate are written in the top-left corner.
  int caption = 0;
  for (int y = 4; y < 20; ++y)
    for (int x = 70; x < 130; ++x)
      caption += shot.pixel(x, y) != qRgb(20, 200, 40) ? 1 : 0;
  QVERIFY2(caption > 100, qPrintable(QString::number(caption)));

  // Cleared: the placeholder text instead of the image.
  pane.clear();
  pane.setPlaceholder(QStringLiteral("no overview camera on a real robot"));
  QCOMPARE(pane.placeholder(), QStringLiteral("no overview camera on a real robot"));
  const QImage with_text = pane.grab().toImage();
  pane.setPlaceholder(QString());
  const QImage blank = pane.grab().toImage();
  int image_colour = 0, text = 0;
  for (int y = 60; y < 140; ++y)
    for (int x = 0; x < with_text.width(); ++x) {
      image_colour += with_text.pixel(x, y) == qRgb(20, 200, 40) ? 1 : 0;
      text += with_text.pixel(x, y) != blank.pixel(x, y) ? 1 : 0;
    }
  QCOMPARE(image_colour, 0);
  QVERIFY2(text > 50, qPrintable(QString::number(text)));
}

QTEST_MAIN(TestConsoleFrameViews)
#include "test_console_frame_views.moc"
