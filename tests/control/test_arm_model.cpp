// The engine's arm model against the simulator's true arm: the exact file reproduces it, the
// default file is off by the few cm and degrees of 004 §V, the Jacobian is the derivative of the
// forward kinematics, and a bad file is refused with its name and the field.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <numbers>
#include <random>
#include <vector>

#include "engine/control/arm_model.h"
#include "engine/resources.h"
#include "sim/physics/arm_geometry.h"
#include "sim/physics/arm_kinematics.h"

using namespace handover;
using namespace handover::control;

namespace {

std::filesystem::path exactPath() {
  return resourceDir() / "robot" / "arm_model_exact.json";
}

/// Uniform joint positions within the model's limits, at most half_range from centre.
std::vector<Vector6d> randomJoints(const ArmModel& model, int n, unsigned seed,
                                   const Vector6d& centre = Vector6d::Zero(),
                                   double half_range = std::numbers::pi) {
  std::mt19937 rng(seed);
  std::vector<Vector6d> out;
  for (int k = 0; k < n; ++k) {
    Vector6d q;
    for (int i = 0; i < kArmJoints; ++i) {
      const JointModel& j = model.joints[static_cast<std::size_t>(i)];
      std::uniform_real_distribution<double> u(std::max(j.lower_rad, centre(i) - half_range),
                                               std::min(j.upper_rad, centre(i) + half_range));
      q(i) = u(rng);
    }
    out.push_back(q);
  }
  return out;
}

constexpr double kDegToRad = std::numbers::pi / 180.0;

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

double poseDiff(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(), angleBetween(a.linear(), b.linear()));
}

/// Orientation change from R_b to R_a as a rotation vector in world.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::AngleAxisd aa(R_a * R_b.transpose());
  return aa.angle() * aa.axis();
}

QJsonObject readJson(const std::filesystem::path& path) {
  QFile f(QString::fromStdString(path.string()));
  if (!f.open(QIODevice::ReadOnly)) {
    qFatal("cannot read %s", path.string().c_str());
  }
  return QJsonDocument::fromJson(f.readAll()).object();
}

std::filesystem::path writeJson(const QTemporaryDir& dir, const char* name, const QJsonObject& o) {
  const std::filesystem::path path = std::filesystem::path(dir.path().toStdString()) / name;
  QFile f(QString::fromStdString(path.string()));
  if (!f.open(QIODevice::WriteOnly)) {
    qFatal("cannot write %s", path.string().c_str());
  }
  f.write(QJsonDocument(o).toJson());
  return path;
}

/// The loader's message, or "" when it did not throw.
std::string loadError(const std::filesystem::path& path) {
  try {
    (void)loadArmModel(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class TestArmModel : public QObject {
  Q_OBJECT

 private slots:
  void exactModelIsTheSimulatorsArm();
  void exactToolMassIsWhatTheSensorCarries();
  void jacobianIsTheDerivativeOfForwardKinematics();
  void defaultModelIsOffByAFewCentimetresAndDegrees();
  void loaderNamesFileAndField();
};

void TestArmModel::exactModelIsTheSimulatorsArm() {
  const ArmModel model = loadArmModel(exactPath());
  const sim::ArmParams params;
  const sim::ArmKinematics truth(params);
  for (int i = 0; i < kArmJoints; ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    const sim::JointSpec& s = params.joints[static_cast<std::size_t>(i)];
    QVERIFY(std::abs(j.lower_rad - s.lower_rad) < 1e-12);
    QVERIFY(std::abs(j.upper_rad - s.upper_rad) < 1e-12);
    QVERIFY(std::abs(j.max_speed_rad_s - s.max_speed_rad_s) < 1e-12);
    QVERIFY(std::abs(j.max_accel_rad_s2 - s.max_accel_rad_s2) < 1e-12);
    QCOMPARE(j.zero_offset_rad, 0.0);
  }
  QVERIFY((model.home_q - params.home_q).norm() < 1e-12);
  QVERIFY(poseDiff(model.T_flange_tcp, truth.T_flange_tcp()) < 1e-12);
  QVERIFY(poseDiff(model.T_flange_sensor, truth.T_flange_sensor()) < 1e-12);
  QVERIFY(poseDiff(model.T_flange_camera, truth.T_flange_camera()) < 1e-12);

  ArmData data;
  double worst_pose = 0.0;
  double worst_jacobian = 0.0;
  std::vector<Vector6d> qs = randomJoints(model, 2000, 7);
  qs.push_back(model.home_q);
  qs.push_back(Vector6d::Zero());
  for (const Vector6d& q : qs) {
    computeTcpJacobian(model, data, q);
    const auto frames = truth.jointFrames(q);
    for (std::size_t i = 0; i < 6; ++i) {
      worst_pose = std::max(worst_pose, poseDiff(data.T_world_joint[i], frames[i]));
    }
    const Eigen::Isometry3d T_flange = truth.T_base_flange(q);
    worst_pose = std::max(worst_pose, poseDiff(data.T_world_flange, T_flange));
    worst_pose = std::max(worst_pose, poseDiff(data.T_world_tcp, truth.T_base_tcp(q)));
    worst_pose =
        std::max(worst_pose, poseDiff(data.T_world_sensor, T_flange * truth.T_flange_sensor()));
    worst_pose =
        std::max(worst_pose, poseDiff(data.T_world_camera, T_flange * truth.T_flange_camera()));
    worst_jacobian =
        std::max(worst_jacobian, (data.J_world_tcp - truth.jacobianTcp(q)).cwiseAbs().maxCoeff());
  }
  qInfo("exact model vs sim over %zu q: worst pose %.3g (m|rad), worst Jacobian entry %.3g",
        qs.size(), worst_pose, worst_jacobian);
  QVERIFY(worst_pose < 1e-9);
  QVERIFY(worst_jacobian < 1e-9);
}

void TestArmModel::exactToolMassIsWhatTheSensorCarries() {
  // The sensor reads the tool link (sensor body, gripper palm, camera) and both fingers.
  const ArmModel model = loadArmModel(exactPath());
  const sim::ArmParams params;
  const sim::ArmGeometry geometry = sim::makeArmGeometry(params);
  const sim::BodyGeometry& tool = geometry.links[sim::kToolLink];
  const double finger_mass =
      geometry.links[sim::kFingerLeftLink].mass_kg + geometry.links[sim::kFingerRightLink].mass_kg;
  const double mass = tool.mass_kg + finger_mass;
  // Fingers open symmetrically about the tool axis: their joint COM is at the pads' mid-point.
  const Eigen::Vector3d fingers_com =
      0.5 * (geometry.finger_left_origin_flange + geometry.finger_right_origin_flange);
  const Eigen::Vector3d com = (tool.mass_kg * tool.com_joint + finger_mass * fingers_com) / mass;
  qInfo("tool: %.3f kg at (%.4f %.4f %.4f) m in the flange frame", mass, com.x(), com.y(), com.z());
  QVERIFY(std::abs(model.tool_mass_kg - mass) < 1e-12);
  QVERIFY((model.p_flange_tool_com_m - com).norm() < 1e-9);
}

void TestArmModel::jacobianIsTheDerivativeOfForwardKinematics() {
  // The default model, with its zero offsets and off-axis pivot, exercises every term.
  const ArmModel model = loadArmModel(defaultArmModelPath());
  ArmData data;
  ArmData plus;
  ArmData minus;
  constexpr double h = 1e-6;
  double worst_linear = 0.0;
  double worst_angular = 0.0;
  for (const Vector6d& q : randomJoints(model, 300, 11)) {
    computeTcpJacobian(model, data, q);
    for (int i = 0; i < kArmJoints; ++i) {
      Vector6d dq = Vector6d::Zero();
      dq(i) = h;
      forwardKinematics(model, plus, q + dq);
      forwardKinematics(model, minus, q - dq);
      const Eigen::Vector3d v =
          (plus.T_world_tcp.translation() - minus.T_world_tcp.translation()) / (2.0 * h);
      const Eigen::Vector3d w =
          rotationVector(plus.T_world_tcp.linear(), minus.T_world_tcp.linear()) / (2.0 * h);
      worst_linear = std::max(worst_linear, (v - data.J_world_tcp.block<3, 1>(0, i)).norm());
      worst_angular = std::max(worst_angular, (w - data.J_world_tcp.block<3, 1>(3, i)).norm());
    }
  }
  qInfo("Jacobian vs central differences: worst linear %.3g m/rad, angular %.3g rad/rad",
        worst_linear, worst_angular);
  QVERIFY(worst_linear < 1e-7);
  QVERIFY(worst_angular < 1e-7);
}

void TestArmModel::defaultModelIsOffByAFewCentimetresAndDegrees() {
  const ArmModel belief = loadArmModel(defaultArmModelPath());
  const sim::ArmKinematics truth{sim::ArmParams{}};
  ArmData data;

  forwardKinematics(belief, data, belief.home_q);
  const Eigen::Isometry3d T_true_home = truth.T_base_tcp(belief.home_q);
  const double home_cm =
      100.0 * (data.T_world_tcp.translation() - T_true_home.translation()).norm();
  const double home_deg =
      angleBetween(data.T_world_tcp.linear(), T_true_home.linear()) * 180.0 / std::numbers::pi;
  const Eigen::Isometry3d T_true_camera =
      truth.T_base_flange(belief.home_q) * truth.T_flange_camera();
  const double camera_cm =
      100.0 * (data.T_world_camera.translation() - T_true_camera.translation()).norm();
  qInfo("default model at home: tcp off by %.2f cm and %.2f deg, camera by %.2f cm", home_cm,
        home_deg, camera_cm);
  QVERIFY(home_cm > 1.0 && home_cm < 6.0);
  QVERIFY(home_deg > 0.5 && home_deg < 5.0);

  std::vector<double> cm;
  std::vector<double> deg;
  // Where the arm works: within 30° of home on every joint.
  for (const Vector6d& q : randomJoints(belief, 2000, 3, belief.home_q, 30.0 * kDegToRad)) {
    forwardKinematics(belief, data, q);
    const Eigen::Isometry3d T_true = truth.T_base_tcp(q);
    cm.push_back(100.0 * (data.T_world_tcp.translation() - T_true.translation()).norm());
    deg.push_back(angleBetween(data.T_world_tcp.linear(), T_true.linear()) * 180.0 /
                  std::numbers::pi);
  }
  std::sort(cm.begin(), cm.end());
  // (Over the whole joint space the errors partly cancel in some poses and add up in others.)
  std::sort(deg.begin(), deg.end());
  const auto at = [](const std::vector<double>& v, double p) {
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
  };
  qInfo(
      "default model over %zu random q within 30 deg of home: tcp off by %.2f / %.2f / %.2f cm "
      "(min/median/max), "
      "%.2f / %.2f / %.2f deg",
      cm.size(), cm.front(), at(cm, 0.5), cm.back(), deg.front(), at(deg, 0.5), deg.back());
  // "A few cm and degrees" (004 §V): never exact, never wildly off.
  QVERIFY(cm.front() > 1.0);
  QVERIFY(cm.back() < 6.0);
  QVERIFY(deg.front() > 0.5);
  QVERIFY(deg.back() < 5.0);
}

void TestArmModel::loaderNamesFileAndField() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QJsonObject good = readJson(exactPath());
  QVERIFY(loadError(writeJson(dir, "good.json", good)).empty());

  // Missing field inside a joint.
  {
    QJsonObject o = good;
    QJsonArray joints = o["joints"].toArray();
    QJsonObject j3 = joints[2].toObject();
    j3.remove("lower_deg");
    joints[2] = j3;
    o["joints"] = joints;
    const auto path = writeJson(dir, "missing.json", o);
    const std::string e = loadError(path);
    qInfo("%s", e.c_str());
    QVERIFY(contains(e, path.string()));
    QVERIFY(contains(e, "joints[2].lower_deg"));
    QVERIFY(contains(e, "missing"));
  }
  // Wrong type.
  {
    QJsonObject o = good;
    QJsonObject tool = o["tool"].toObject();
    tool["mass_kg"] = "heavy";
    o["tool"] = tool;
    const auto path = writeJson(dir, "type.json", o);
    const std::string e = loadError(path);
    qInfo("%s", e.c_str());
    QVERIFY(contains(e, path.string()));
    QVERIFY(contains(e, "tool.mass_kg"));
    QVERIFY(contains(e, "number"));
  }
  // Wrong array length.
  {
    QJsonObject o = good;
    o["home_q_deg"] = QJsonArray{0, 0, 0};
    const std::string e = loadError(writeJson(dir, "short.json", o));
    QVERIFY(contains(e, "home_q_deg"));
  }
  // Unknown key (a typo must not silently fall back to a default).
  {
    QJsonObject o = good;
    QJsonObject cam = o["T_flange_camera"].toObject();
    cam["rpy_rad"] = QJsonArray{0, 0, 0};
    o["T_flange_camera"] = cam;
    const auto path = writeJson(dir, "unknown.json", o);
    const std::string e = loadError(path);
    qInfo("%s", e.c_str());
    QVERIFY(contains(e, path.string()));
    QVERIFY(contains(e, "T_flange_camera.rpy_rad"));
    QVERIFY(contains(e, "unknown"));
  }
  // Nonsense value.
  {
    QJsonObject o = good;
    QJsonArray joints = o["joints"].toArray();
    QJsonObject j5 = joints[4].toObject();
    j5["axis"] = QJsonArray{0, 0, 0};
    joints[4] = j5;
    o["joints"] = joints;
    const std::string e = loadError(writeJson(dir, "axis.json", o));
    QVERIFY(contains(e, "joints[4].axis"));
  }
  // Not JSON, and no file at all.
  {
    const std::filesystem::path path = std::filesystem::path(dir.path().toStdString()) / "bad.json";
    QFile f(QString::fromStdString(path.string()));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"units\": ");
    f.close();
    const std::string e = loadError(path);
    qInfo("%s", e.c_str());
    QVERIFY(contains(e, path.string()));
    QVERIFY(contains(e, "JSON"));
  }
  {
    const std::filesystem::path path =
        std::filesystem::path(dir.path().toStdString()) / "none.json";
    const std::string e = loadError(path);
    qInfo("%s", e.c_str());
    QVERIFY(contains(e, path.string()));
  }
}

QTEST_GUILESS_MAIN(TestArmModel)
#include "test_arm_model.moc"
