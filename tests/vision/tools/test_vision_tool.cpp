// handover-vision end to end: frames written as the simulator dumps them (RGB PNG, 16-bit mm
// depth PNG) and real photographs go in, one JSON line per frame comes out, bad input exits 2.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "engine/robot/depth_io.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;

namespace {

const QString kTool = QStringLiteral(HANDOVER_VISION_TOOL);
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");

struct Run {
  int exit_code = -1;
  QList<QJsonObject> lines;
  QString err;
};

Run runTool(const QStringList& args) {
  QProcess p;
  p.start(kTool, args);
  Run r;
  if (!p.waitForFinished(120000))
    return r;
  r.exit_code = p.exitCode();
  r.err = QString::fromUtf8(p.readAllStandardError());
  for (const QByteArray& line : p.readAllStandardOutput().split('\n')) {
    if (!line.trimmed().isEmpty())
      r.lines.append(QJsonDocument::fromJson(line).object());
  }
  return r;
}

}  // namespace

class TestVisionTool : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void boxIsFoundInTheRealScene();
  void simulatorFramesGiveOnePacketPerFrame();
  void badInputExitsTwoAndSaysWhy();

 private:
  QTemporaryDir dir_;
  QStringList rgb_, depth_;
};

void TestVisionTool::initTestCase() {
  QVERIFY(dir_.isValid());
  // Two frames of the natural giver holding the purple box, 0.7 and 0.9 m away.
  test::VisionScene scene;
  test::SceneView view;
  for (int i = 0; i < 2; ++i) {
    scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), 0.7 + 0.2 * i), view);
    const QString rgb = dir_.filePath(QString("eye_%1_rgb.png").arg(i));
    const QString depth = dir_.filePath(QString("eye_%1_depth.png").arg(i));
    QVERIFY(cv::imwrite(rgb.toStdString(), view.frame.bgr));
    writeDepthPngMm(depth.toStdString(), view.frame.depth_m);
    rgb_ << rgb;
    depth_ << depth;
  }
}

void TestVisionTool::boxIsFoundInTheRealScene() {
  const QString out = dir_.filePath("box");
  const Run r = runTool({"--detector", "surface", "--object-image", kData + "box.png", "--rgb",
                         kData + "box_in_scene.png", "--out", out});
  QCOMPARE(r.exit_code, 0);
  QCOMPARE(r.lines.size(), 1);
  const QJsonObject& line = r.lines[0];
  QCOMPARE(line["packet"].toObject()["vision_status"].toString(), QString("object_on_surface"));
  QCOMPARE(line["object_id"].toInt(), 1);
  const QJsonArray corners = line["corners_px"].toArray();
  QCOMPARE(corners.size(), 4);
  // The box's top-left corner in box_in_scene.png (by eye: the pasta box's label corner).
  const QJsonArray tl = corners[0].toArray();
  QVERIFY2(std::hypot(tl[0].toDouble() - 119, tl[1].toDouble() - 162) < 8.0,
           qPrintable(QJsonDocument(tl).toJson()));
  QVERIFY(line["reason"].toString().contains("depth"));  // an RGB photo: no 3D, and it says so
  QVERIFY(QFile::exists(out + "/box_in_scene_overlay.png"));
}

void TestVisionTool::simulatorFramesGiveOnePacketPerFrame() {
  for (const QString& detector : {QString("skin"), QString("wrist"), QString("hand")}) {
    QStringList args{"--detector", detector};
    if (detector != "wrist")
      args << "--rgb" << rgb_;
    args << "--depth" << depth_ << "--out" << dir_.filePath(detector);
    const Run r = runTool(args);
    QVERIFY2(r.exit_code == 0, qPrintable(detector + ": " + r.err));
    QCOMPARE(r.lines.size(), 2);
    for (int i = 0; i < 2; ++i) {
      const QJsonObject packet = r.lines[i]["packet"].toObject();
      QVERIFY(packet.contains("obj_x_m") && packet.contains("time_dif_s"));
      const QString status = packet["vision_status"].toString();
      QVERIFY2(status != "invalid_input", qPrintable(detector + ": " + status));
      if (status == "object_segmented" || status == "hand_only")
        QVERIFY2(packet["obj_z_m"].toDouble() > 0.4, qPrintable(detector));
    }
    // time_dif is the frame period at the default 30 fps.
    QVERIFY(std::abs(r.lines[1]["packet"].toObject()["time_dif_s"].toDouble() - 1.0 / 30) < 1e-9);
    QVERIFY(QFile::exists(dir_.filePath(detector + "/eye_1_rgb_overlay.png")) ||
            QFile::exists(dir_.filePath(detector + "/eye_1_depth_overlay.png")));
  }
}

void TestVisionTool::badInputExitsTwoAndSaysWhy() {
  struct Case {
    QStringList args;
    QString says;
  };
  const QString missing = dir_.filePath("nope.png");
  QFile junk(dir_.filePath("junk.png"));
  QVERIFY(junk.open(QIODevice::WriteOnly));
  junk.write("not a png");
  junk.close();
  QTemporaryDir empty_db;
  const QList<Case> cases = {
      {{"--rgb", rgb_[0]}, "--detector is required"},
      {{"--detector", "magic", "--rgb", rgb_[0]}, "unknown detector 'magic'"},
      {{"--detector", "skin", "--rgb", missing, "--depth", depth_[0]}, "no such file"},
      {{"--detector", "skin", "--rgb", rgb_[0], rgb_[1], "--depth", depth_[0]}, "paired"},
      {{"--detector", "wrist", "--depth", rgb_[0]}, "not a 16-bit"},
      {{"--detector", "skin", "--rgb", junk.fileName(), "--depth", depth_[0]}, "cannot read"},
      {{"--detector", "surface", "--db", empty_db.path(), "--rgb", rgb_[0]}, "object_db"},
      {{"--detector", "surface", "--object", "unicorn", "--rgb", rgb_[0]}, "unicorn"},
      {{"--detector", "wrist", "--fps", "fast", "--depth", depth_[0]}, "not a number"},
  };
  for (const Case& c : cases) {
    const Run r = runTool(c.args);
    QVERIFY2(r.exit_code == 2, qPrintable(c.args.join(' ') + " → " + QString::number(r.exit_code)));
    QVERIFY2(r.err.contains(c.says), qPrintable(c.args.join(' ') + " said: " + r.err));
    QVERIFY(r.lines.isEmpty());
  }
}

QTEST_GUILESS_MAIN(TestVisionTool)
#include "test_vision_tool.moc"
