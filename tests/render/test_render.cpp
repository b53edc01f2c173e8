// The renderer draws where CameraIntrinsics projects, with metric depth; the Kinect model's range,
// noise and determinism; lighting presets; textures that vision can use (faces, keypoints).

#include <QtTest>
#include <filesystem>
#include <fstream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>
#include <vector>

#include "engine/robot/depth_io.h"
#include "sim/render/kinect_model.h"
#include "sim/render/renderer.h"
#include "sim/render/textures.h"

using handover::CameraIntrinsics;
using namespace handover;
using namespace handover::sim;

namespace {

/// Camera at `position` looking along world +x (optical z = +x, x = −y, y = −z).
Eigen::Isometry3d cameraLookingAlongX(const Eigen::Vector3d& position = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.linear() = R;
  T.translation() = position;
  return T;
}

DrawItem box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw = 0.0) {
  DrawItem d;
  d.shape = MeshShape::Box;
  d.T_world_body.translation() = centre;
  d.T_world_body.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d.scale = half;
  return d;
}

/// An odd camera: off-centre principal point, fx ≠ fy, so conventions cannot cancel out.
CameraIntrinsics oddCamera() {
  CameraIntrinsics K;
  K.fx = 500.0;
  K.fy = 530.0;
  K.cx = 310.25;
  K.cy = 245.75;
  return K;
}

Eigen::Vector3d toCamera(const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& p) {
  return T_world_camera.inverse() * p;
}

double meanOf(const cv::Mat& m, const cv::Mat& mask = {}) {
  return cv::mean(m, mask)[0];
}

}  // namespace

class TestRender : public QObject {
  Q_OBJECT

 private:
  std::optional<Renderer> renderer_;
  cv::Mat bgr_, depth_;

  void render(const std::vector<DrawItem>& items, const CameraIntrinsics& K,
              const Eigen::Isometry3d& T, LightingPreset preset = LightingPreset::Normal) {
    renderer_->render(items, K, T, lightingFor(preset), bgr_, depth_);
  }

 private slots:
  void initTestCase() { renderer_.emplace(640, 480); }

  void lightingPresetNames() {
    for (LightingPreset p : {LightingPreset::Normal, LightingPreset::Dark, LightingPreset::Warm,
                             LightingPreset::Cold}) {
      QCOMPARE(parseLightingPreset(toString(p)), std::optional<LightingPreset>(p));
    }
    QVERIFY(!parseLightingPreset("sunny").has_value());
    const Lighting warm = lightingFor(LightingPreset::Warm),
                   cold = lightingFor(LightingPreset::Cold);
    QVERIFY(warm.key_rgb.x() > warm.key_rgb.z());  // Warm: red over blue.
    QVERIFY(cold.key_rgb.z() > cold.key_rgb.x());  // Cold: blue over red.
  }

  // A fronto-parallel box face: pixels just inside the projected corners are drawn, just outside
  // are not, and its depth is the face's z.
  void boxAppearsWhereProjected() {
    const CameraIntrinsics K = oddCamera();
    const Eigen::Isometry3d T = cameraLookingAlongX();
    const DrawItem b = box({1.2, 0.07, -0.04}, {0.1, 0.15, 0.1});
    render({b}, K, T);
    QCOMPARE(bgr_.type(), CV_8UC3);
    QCOMPARE(depth_.type(), CV_32FC1);
    QCOMPARE(bgr_.size(), cv::Size(640, 480));
    const double face_x = 1.2 - 0.1;
    const Eigen::Vector2d centre = K.project(toCamera(T, {face_x, 0.07, -0.04}));
    const int cu = static_cast<int>(std::lround(centre.x())),
              cv_ = static_cast<int>(std::lround(centre.y()));
    QCOMPARE(depth_.at<float>(cv_, cu), static_cast<float>(face_x));  // Exact up to float.
    QVERIFY(std::abs(depth_.at<float>(cv_, cu) - face_x) < 1e-3);
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        const Eigen::Vector2d c =
            K.project(toCamera(T, {face_x, 0.07 + sy * 0.15, -0.04 + sz * 0.1}));
        // Image direction towards the face centre from this corner.
        const int du = c.x() < centre.x() ? 1 : -1, dv = c.y() < centre.y() ? 1 : -1;
        const int u = static_cast<int>(std::lround(c.x())),
                  v = static_cast<int>(std::lround(c.y()));
        QVERIFY2(depth_.at<float>(v + dv, u + du) > 0.0f, "1 px inside a corner is drawn");
        QVERIFY2(depth_.at<float>(v - dv, u - du) == 0.0f, "1 px outside a corner is empty");
      }
    }
    // Through the Kinect model the face stays within 1 cm (median over the face).
    const KinectDepthModel kinect(7);
    cv::Mat noisy;
    kinect.apply(depth_, noisy, 0);
    const cv::Mat patch = noisy(cv::Rect(cu - 10, cv_ - 10, 21, 21));
    QVERIFY(std::abs(meanOf(patch) - face_x) < 0.01);
    QVERIFY(cv::countNonZero(patch) == patch.rows * patch.cols);
  }

  // The pixel convention to sub-pixel: a pixel is drawn iff its centre (integer u in OpenCV's
  // convention) lies inside the projected face.
  void pixelCentreConvention() {
    const CameraIntrinsics K = oddCamera();
    const Eigen::Isometry3d T = cameraLookingAlongX();
    const double z = 1.0;
    for (double edge_u : {200.3, 199.7}) {
      // Left edge of a face at depth z projecting to column edge_u: camera x = (u − cx)·z/fx.
      const double x_left = (edge_u - K.cx) * z / K.fx;
      // Camera x = −world y; the face spans camera x ∈ [x_left, x_left + 0.2].
      const double y_world_centre = -(x_left + 0.1);
      render({box({z + 0.05, y_world_centre, 0.0}, {0.05, 0.1, 0.1})}, K, T);
      const int row = static_cast<int>(std::lround(K.cy));
      const bool drawn200 = depth_.at<float>(row, 200) > 0.0f;
      QCOMPARE(drawn200, edge_u < 200.0);
      QVERIFY(depth_.at<float>(row, 201) > 0.0f);
      QVERIFY(depth_.at<float>(row, 199) == 0.0f);
    }
    // A small sphere's drawn centroid is its projected centre within a quarter pixel.
    DrawItem s;
    s.shape = MeshShape::Sphere;
    s.scale = {0.02, 0.02, 0.02};
    s.T_world_body.translation() = Eigen::Vector3d(1.3, -0.23, 0.11);
    render({s}, K, T);
    const cv::Moments m = cv::moments(depth_ > 0.0f, true);
    const Eigen::Vector2d uv = K.project(toCamera(T, s.T_world_body.translation()));
    QVERIFY(m.m00 > 50);
    QVERIFY2(std::abs(m.m10 / m.m00 - uv.x()) < 0.25, "column centroid");
    QVERIFY2(std::abs(m.m01 / m.m00 - uv.y()) < 0.25, "row centroid");
  }

  // Quadrant texture on the +x face seen from +x: upright and not mirrored.
  void boxTextureIsUpright() {
    cv::Mat quad(64, 64, CV_8UC3);
    quad(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(0, 0, 255));   // Top-left red.
    quad(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));  // Top-right green.
    quad(cv::Rect(0, 32, 32, 32)).setTo(cv::Scalar(255, 0, 0));  // Bottom-left blue.
    quad(cv::Rect(32, 32, 32, 32)).setTo(cv::Scalar(255, 255, 255));
    const int tex = renderer_->addTexture(quad);
    // Camera on +x looking towards −x: optical z = −x, x = +y, y = −z.
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    R << 0, 0, -1, 1, 0, 0, 0, -1, 0;
    T.linear() = R;
    T.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
    DrawItem b = box({0, 0, 0}, {0.2, 0.2, 0.2});
    b.material.texture = tex;
    b.material.albedo_rgb = {1, 1, 1};
    b.material.specular = 0.0f;
    const CameraIntrinsics K;
    render({b}, K, T);
    const auto colour = [&](int du, int dv) {
      return bgr_.at<cv::Vec3b>(static_cast<int>(K.cy) + dv, static_cast<int>(K.cx) + du);
    };
    const cv::Vec3b tl = colour(-40, -40), tr = colour(40, -40), bl = colour(-40, 40);
    // Lit from behind this face: ambient only, so compare channels rather than levels.
    QVERIFY2(tl[2] > 60 && tl[1] < tl[2] / 4 && tl[0] < tl[2] / 4, "top-left is red");
    QVERIFY2(tr[1] > 60 && tr[2] < tr[1] / 4 && tr[0] < tr[1] / 4, "top-right is green");
    QVERIFY2(bl[0] > 60 && bl[1] < bl[0] / 4 && bl[2] < bl[0] / 4, "bottom-left is blue");
  }

  // Box net (box_net.h): a texture whose x, y and z cells are red, green and blue shows red on
  // the +x face, green on the −y face and blue on the top, each cell filling its face.
  void boxNetGivesEachFacePairItsCell() {
    cv::Mat net(64, 64, CV_8UC3, cv::Scalar(255, 255, 255));
    net(cv::Rect(0, 0, 32, 32)).setTo(cv::Scalar(0, 0, 255));
    net(cv::Rect(32, 0, 32, 32)).setTo(cv::Scalar(0, 255, 0));
    net(cv::Rect(0, 32, 32, 32)).setTo(cv::Scalar(255, 0, 0));
    const int tex = renderer_->addTexture(net);
    DrawItem b = box({0, 0, 0}, {0.2, 0.2, 0.2});
    b.material.texture = tex;
    b.material.layout = TextureLayout::BoxNet;
    b.material.albedo_rgb = {1, 1, 1};
    b.material.specular = 0.0f;
    const CameraIntrinsics K;
    struct Case {
      Eigen::Vector3d eye;  // looking at the origin from here
      int channel;          // the BGR channel the face shows
    };
    const Case cases[] = {{{1.0, 0.0, 0.0}, 2}, {{0.0, -1.0, 0.0}, 1}, {{0.0, 0.0, 1.0}, 0}};
    for (const Case& c : cases) {
      const Eigen::Vector3d up =
          c.eye.z() != 0.0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d z = -c.eye.normalized(), x = (-up).cross(z).normalized();
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() << x, z.cross(x), z;
      T.translation() = c.eye;
      render({b}, K, T);
      for (const auto& [du, dv] : {std::pair{0, 0}, std::pair{-45, -45}, std::pair{45, 45}}) {
        const cv::Vec3b px =
            bgr_.at<cv::Vec3b>(static_cast<int>(K.cy) + dv, static_cast<int>(K.cx) + du);
        for (int ch = 0; ch < 3; ++ch)
          if (ch != c.channel)
            QVERIFY2(px[c.channel] > 40 && px[ch] < px[c.channel] / 4,
                     qPrintable(QString("eye %1 %2 %3: %4 %5 %6")
                                    .arg(c.eye.x())
                                    .arg(c.eye.y())
                                    .arg(c.eye.z())
                                    .arg(px[0])
                                    .arg(px[1])
                                    .arg(px[2])));
      }
    }
  }

  // The objects' prints: every face pair of a box its own, and features enough on each.
  void cartonPrintHasAFacePerCell() {
    const cv::Mat print = makeCartonPrint(1101, {0.065, 0.04, 0.13}, 512);
    QCOMPARE(print.size(), cv::Size(512, 512));
    QCOMPARE(cv::norm(print, makeCartonPrint(1101, {0.065, 0.04, 0.13}, 512), cv::NORM_INF), 0.0);
    const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
    for (const cv::Rect cell :
         {cv::Rect(0, 0, 256, 256), cv::Rect(256, 0, 256, 256), cv::Rect(0, 256, 256, 256)}) {
      std::vector<cv::KeyPoint> k;
      sift->detect(print(cell), k);
      QVERIFY2(k.size() > 100, qPrintable(QString::number(k.size())));
    }
    QVERIFY(cv::norm(print(cv::Rect(0, 0, 256, 256)), print(cv::Rect(256, 0, 256, 256))) > 1000);
    const cv::Mat label = makeLabelPrint(1118, 0.2356, 0.12, 512);
    std::vector<cv::KeyPoint> k;
    sift->detect(label, k);
    QVERIFY(k.size() > 200);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, makeCartonPrint(1, {0.1, 0.0, 0.1}, 512));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, makeLabelPrint(1, -0.1, 0.1, 512));
  }

  void visibilityFlags() {
    const CameraIntrinsics K;
    const Eigen::Isometry3d T = cameraLookingAlongX();
    DrawItem wall = box({2.0, 0, 0}, {0.01, 2, 2});
    wall.material.albedo_rgb = {0.2f, 0.2f, 0.2f};
    DrawItem glass = box({1.0, 0, 0}, {0.01, 0.2, 0.2});
    glass.material.albedo_rgb = {1.0f, 1.0f, 0.0f};
    glass.visible_in_depth = false;
    render({wall, glass}, K, T);
    const cv::Vec3b c = bgr_.at<cv::Vec3b>(240, 320);
    QVERIFY2(c[2] > 100 && c[1] > 100 && c[0] < 30, "glass shows in colour (yellow)");
    QVERIFY2(std::abs(depth_.at<float>(240, 320) - (2.0f - 0.01f)) < 1e-3f, "depth sees the wall");
    glass.visible = false;
    glass.visible_in_depth = true;
    render({wall, glass}, K, T);
    const cv::Vec3b w = bgr_.at<cv::Vec3b>(240, 320);
    QVERIFY2(w[0] == w[2], "invisible item not drawn");
  }

  void kinectRangeGate() {
    const CameraIntrinsics K;
    const Eigen::Isometry3d T = cameraLookingAlongX();
    const KinectDepthModel kinect(1);
    cv::Mat noisy;
    for (double z : {0.3, 4.5}) {
      render({box({z + 0.5, 0, 0}, {0.5, 5, 5})}, K, T);
      QVERIFY(std::abs(depth_.at<float>(240, 320) - z) < 1e-3);  // Ideal depth is there...
      kinect.apply(depth_, noisy, 3);
      QCOMPARE(cv::countNonZero(noisy), 0);  // ...but the sensor sees nothing.
    }
    render({box({2.5, 0, 0}, {0.5, 5, 5})}, K, T);
    kinect.apply(depth_, noisy, 3);
    QCOMPARE(cv::countNonZero(noisy), 640 * 480);
  }

  // Khoshelham & Elberink: σ ∝ z², so doubling the distance quadruples the noise.
  void kinectNoiseGrowsWithZSquared() {
    const CameraIntrinsics K;
    const Eigen::Isometry3d T = cameraLookingAlongX();
    const KinectDepthModel kinect(11);
    cv::Mat noisy, diff;
    double sigma[2];
    for (int i = 0; i < 2; ++i) {
      const double z = 1.0 + i;
      render({box({z + 0.5, 0, 0}, {0.5, 5, 5})}, K, T);
      kinect.apply(depth_, noisy, 0);
      cv::subtract(noisy, depth_, diff);
      cv::Scalar mean, stddev;
      cv::meanStdDev(diff, mean, stddev);
      sigma[i] = stddev[0];
      QVERIFY(std::abs(mean[0]) < 0.2 * sigma[i] + 1e-4);  // Unbiased.
    }
    qInfo("sigma(1 m) = %.2f mm, sigma(2 m) = %.2f mm", 1e3 * sigma[0], 1e3 * sigma[1]);
    QVERIFY(sigma[0] > 1.2e-3 && sigma[0] < 2.2e-3);  // 1.425 mm noise ⊕ 0.83 mm quantisation.
    const double ratio = sigma[1] / sigma[0];
    QVERIFY2(ratio > 3.4 && ratio < 4.6, qPrintable(QString("ratio %1").arg(ratio)));
  }

  void kinectIsDeterministic() {
    const CameraIntrinsics K;
    render({box({1.5, 0, 0}, {0.3, 5, 5})}, K, cameraLookingAlongX());
    cv::Mat a, b, c, d;
    KinectDepthModel(5).apply(depth_, a, 17);
    KinectDepthModel(5).apply(depth_, b, 17);
    KinectDepthModel(5).apply(depth_, c, 18);
    KinectDepthModel(6).apply(depth_, d, 17);
    QCOMPARE(cv::norm(a, b, cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(a, c, cv::NORM_INF) > 0.0);
    QVERIFY(cv::norm(a, d, cv::NORM_INF) > 0.0);
    const uchar* before = a.data;  // Reused output: no reallocation.
    KinectDepthModel(5).apply(depth_, a, 19);
    QCOMPARE(a.data, before);
    cv::Mat rgb1 = bgr_.clone(), rgb2 = bgr_.clone();
    RgbNoiseModel(3).apply(rgb1, 4);
    RgbNoiseModel(3).apply(rgb2, 4);
    QCOMPARE(cv::norm(rgb1, rgb2, cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(rgb1, bgr_, cv::NORM_INF) > 0.0);
  }

  void darkPresetKeepsDepth() {
    const CameraIntrinsics K;
    const Eigen::Isometry3d T = cameraLookingAlongX({0, 0, 0.3});
    std::vector<DrawItem> scene = {box({2.0, 0, 0}, {0.01, 2, 2}),
                                   box({1.0, 0.2, 0}, {0.1, 0.1, 0.1})};
    scene[0].material.albedo_rgb = {1, 1, 1};
    scene[1].material.texture = renderer_->addTexture(makePatternTexture(3));
    render(scene, K, T, LightingPreset::Normal);
    const cv::Mat depth_normal = depth_.clone();
    QVERIFY(cv::mean(bgr_)[0] > 60);
    render(scene, K, T, LightingPreset::Dark);
    const cv::Scalar m = cv::mean(bgr_);
    QVERIFY2((m[0] + m[1] + m[2]) / 3 < 15, qPrintable(QString("mean %1").arg(m[0])));
    QCOMPARE(cv::norm(depth_, depth_normal, cv::NORM_INF), 0.0);
  }

  void faceIsDetected_data() {
    QTest::addColumn<float>("r");
    QTest::addColumn<float>("g");
    QTest::addColumn<float>("b");
    QTest::addColumn<float>("wall_albedo");
    for (float wall : {0.3f, 0.7f}) {
      const QByteArray w = QByteArray::number(wall);
      QTest::newRow("light skin, wall " + w) << 0.95f << 0.80f << 0.70f << wall;
      QTest::newRow("medium skin, wall " + w) << 0.55f << 0.38f << 0.28f << wall;
      QTest::newRow("dark skin, wall " + w) << 0.35f << 0.22f << 0.15f << wall;
    }
  }

  void faceIsDetected() {
    QFETCH(float, r);
    QFETCH(float, g);
    QFETCH(float, b);
    QFETCH(float, wall_albedo);
    cv::CascadeClassifier cascade(
        "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml");
    QVERIFY2(!cascade.empty(), "stock frontal face cascade missing");
    const int tex = renderer_->addTexture(makeFaceTexture({r, g, b}));
    const CameraIntrinsics K;
    const Eigen::Isometry3d T = cameraLookingAlongX({0, 0, 1.6});
    QString missed;
    for (double distance : {0.8, 1.2, 1.5}) {
      // Head facing the camera: its +x face (the texture) turned towards −x; 0.18 × 0.22 m face.
      DrawItem head = box({distance + 0.1, 0, 1.6}, {0.1, 0.09, 0.11}, M_PI);
      head.material.texture = tex;
      head.material.albedo_rgb = {1, 1, 1};
      head.material.specular = 0.0f;
      DrawItem wall = box({3.0, 0, 1.5}, {0.01, 3, 2});
      wall.material.albedo_rgb = {wall_albedo, wall_albedo, wall_albedo};
      render({head, wall}, K, T);
      cv::Mat grey;
      cv::cvtColor(bgr_, grey, cv::COLOR_BGR2GRAY);
      // No global equalizeHist: with a bright wall it crushes darker faces; the cascade
      // normalises each window's variance itself.
      std::vector<cv::Rect> faces;
      cascade.detectMultiScale(grey, faces, 1.1, 3, 0, {24, 24});
      bool found = false;
      for (const cv::Rect& f : faces)
        found |= f.contains({320, 240});
      if (!found)
        missed += QString(" %1 m").arg(distance);
    }
    QVERIFY2(missed.isEmpty(), qPrintable("no face at" + missed));
  }

  void patternTextureHasKeypoints() {
    QCOMPARE(cv::norm(makePatternTexture(9), makePatternTexture(9), cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(makePatternTexture(9), makePatternTexture(10), cv::NORM_INF) > 0.0);
    DrawItem b = box({0.7 + 0.075, 0, 0}, {0.075, 0.075, 0.075});
    b.material.texture = renderer_->addTexture(makePatternTexture(21));
    b.material.albedo_rgb = {1, 1, 1};
    render({b}, CameraIntrinsics{}, cameraLookingAlongX());
    cv::Mat grey;
    cv::cvtColor(bgr_, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::KeyPoint> orb, sift;
    cv::ORB::create()->detect(grey, orb);
    cv::SIFT::create()->detect(grey, sift);
    qInfo("ORB %zu, SIFT %zu keypoints", orb.size(), sift.size());
    QVERIFY(orb.size() > 50);
    QVERIFY(sift.size() > 50);
  }

  void badTexturesThrow() {
    try {
      renderer_->addTexture(cv::Mat());
      QFAIL("empty texture accepted");
    } catch (const RenderError& e) {
      QVERIFY(QString(e.what()).contains("empty"));
    }
    try {
      renderer_->addTexture(cv::Mat(8, 8, CV_32FC3));
      QFAIL("float texture accepted");
    } catch (const RenderError& e) {
      QVERIFY(QString(e.what()).contains("CV_8UC3"));
    }
    CameraIntrinsics big;
    big.width = 1280;
    QVERIFY_THROWS_EXCEPTION(RenderError, render({}, big, Eigen::Isometry3d::Identity()));
  }

  void depthPngRoundTrip() {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::filesystem::path png = dir / "handover_test_depth.png";
    cv::Mat depth(4, 5, CV_32FC1, cv::Scalar(1.2346f));
    depth.at<float>(0, 0) = 0.0f;
    writeDepthPngMm(png, depth);
    const cv::Mat back = readDepthPngMm(png);
    QCOMPARE(back.type(), CV_32FC1);
    QVERIFY(std::abs(back.at<float>(1, 1) - 1.235f) < 1e-4f);
    QCOMPARE(back.at<float>(0, 0), 0.0f);
    std::filesystem::remove(png);
    const std::filesystem::path bad = dir / "handover_test_not_a_png.png";
    std::ofstream(bad) << "not an image";
    try {
      readDepthPngMm(bad);
      QFAIL("bad file accepted");
    } catch (const std::runtime_error& e) {
      QVERIFY(QString(e.what()).contains(QString::fromStdString(bad.string())));
    }
    std::filesystem::remove(bad);
    cv::Mat vis;
    colourMapDepth(depth, vis);
    QCOMPARE(vis.type(), CV_8UC3);
    QCOMPARE(vis.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  }
};

QTEST_APPLESS_MAIN(TestRender)
#include "test_render.moc"
