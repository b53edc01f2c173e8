// Truth perception measures in the camera the simulator really had and reports through the
// pose the engine gave the frame — so the engine's arm-model error lands on what it sees, as
// with real images — and below the depth sensor's range it gives colour-only sightings.

#include <QtTest>
#include <stdexcept>
#include <string>

#include "runner/episode.h"
#include "sim/link/sim_robot_link.h"
#include "sim/link/truth_perception.h"
#include "sim/scenario/scenario.h"
#include "sim/world/sim_world.h"

using namespace handover;

namespace {

sim::TruthNoise noNoise() {
  sim::TruthNoise n;
  n.point_sd_m = n.body_sd_m = n.bearing_sd_rad = 0.0;
  return n;
}

/// natural-giver (truth perception) run until the approach begins: the camera sees the held
/// object at the tracking distance, and the engine's last frame carries its model's pose.
struct GiverAtApproach {
  runner::EpisodeRun run{[] {
    runner::EpisodeOptions o;
    o.scenario = "natural-giver";
    o.perception = runner::PerceptionMode::Truth;
    return o;
  }()};
  sim::SimWorld& world = run.world();
  sim::SimRobotLink& link = dynamic_cast<sim::SimRobotLink&>(run.link());
  CameraFrame frame;
  GiverAtApproach() {
    run.start();
    while (run.step() && std::string(run.engine().phaseName()) != "approach") {
    }
    frame = run.engine().lastFrame();
  }
  Eigen::Isometry3d trueCamera() const { return *link.trueCameraPose(frame.stamp_s); }
  Eigen::Vector3d trueGrasp() const {
    return sim::trueGraspCentre(*world.human().held(), trueCamera().linear().col(2));
  }
};

perception::Request carried() {
  perception::Request r;
  r.goal = perception::Goal::CarriedObject;
  return r;
}

}  // namespace

class TestTruthPerception : public QObject {
  Q_OBJECT

 private slots:
  void aCylindersGraspCentreIsOnItsRoundSide() {
    // cold-light's cyan cup, turned about its axis as the approach comes in: the near side is
    // one radius from the axis whatever the turn (the bounding box's corner, which the box
    // formula gave, lies up to 41 % farther out: 14 mm in front of the cup at 45°).
    runner::EpisodeOptions o;
    o.scenario = "cold-light";
    o.perception = runner::PerceptionMode::Truth;
    runner::EpisodeRun run(o);
    const sim::SimObject& cup = run.world().taskObject();
    QCOMPARE(cup.spec().shape, sim::ObjectShape::Cylinder);
    const Eigen::Isometry3d T = cup.T_world_object();
    const Eigen::Vector3d axis = T.linear().col(2);
    QVERIFY(axis.z() > 0.99);  // held upright
    const double radius = cup.spec().size_m.x() / 2;
    for (const double yaw_deg : {0.0, 20.0, 45.0, 70.0, 135.0, -100.0}) {
      const Eigen::Vector3d approach =
          Eigen::AngleAxisd(yaw_deg * 3.14159265358979 / 180.0, Eigen::Vector3d::UnitZ()) *
          (T.linear() * Eigen::Vector3d::UnitX());
      const Eigen::Vector3d d = sim::trueGraspCentre(cup, approach) - T.translation();
      const Eigen::Vector3d across = d - d.dot(axis) * axis;
      Eigen::Vector3d level = approach;
      level.z() = 0.0;
      QVERIFY2(std::abs(across.norm() - radius) < 1e-3,
               qPrintable(QString("%1 deg: %2 m from the axis").arg(yaw_deg).arg(across.norm())));
      QVERIFY(across.normalized().dot(-level.normalized()) > 0.99);  // on the side it comes from
    }
  }

  void measuresInTheTrueCameraAndReportsThroughTheEnginesPose() {
    GiverAtApproach s;
    QVERIFY(s.world.human().held());
    const Eigen::Isometry3d T_world_camera_true = s.trueCamera();
    const Eigen::Vector3d p_true = s.trueGrasp();
    // The engine's arm model (resources/robot/arm_model.json) is off by ~2 cm here.
    const CameraFrame& given = s.frame;
    QVERIFY((given.T_world_camera.translation() - T_world_camera_true.translation()).norm() > 0.01);
    sim::TruthPerception truth(s.world, s.link, 1, noNoise());
    const perception::Percept& p = truth.perceive(carried(), given);
    QVERIFY2(vision::hasTarget(p.packet.status), p.reason.c_str());
    // In the camera: where the true camera sees the point.
    QVERIFY((p.packet.p_camera_target - T_world_camera_true.inverse() * p_true).norm() < 1e-9);
    // In the engine's world: displaced by its pose error, not the truth (the old behaviour
    // measured through the given pose, so the engine saw the true point).
    const Eigen::Vector3d p_engine = p.T_world_camera * p.packet.p_camera_target;
    QVERIFY((p.T_world_camera.translation() - given.T_world_camera.translation()).norm() < 1e-12);
    QVERIFY((p_engine - given.T_world_camera * (T_world_camera_true.inverse() * p_true)).norm() <
            1e-9);
    QVERIFY((p_engine - p_true).norm() > 0.01);
    QVERIFY(!p.bearing_camera_grasp);
  }

  void colourOnlyBelowTheDepthRange() {
    GiverAtApproach s;
    const Eigen::Vector3d p_camera = s.trueCamera().inverse() * s.trueGrasp();
    QVERIFY(p_camera.z() > 0.4 && p_camera.z() < 0.5);
    // A depth sensor blind to beyond the target, a colour camera that still sees it.
    sim::TruthNoise n = noNoise();
    n.min_range_m = p_camera.z() + 0.1;
    n.colour_min_range_m = p_camera.z() - 0.1;
    sim::TruthPerception truth(s.world, s.link, 1, n);
    const perception::Percept& p = truth.perceive(carried(), s.frame);
    QVERIFY(!vision::hasTarget(p.packet.status));
    QVERIFY(p.bearing_camera_grasp);
    QVERIFY((*p.bearing_camera_grasp - p_camera.normalized()).norm() < 1e-9);
    // Nearer than the colour camera's limit too: nothing at all.
    n.colour_min_range_m = p_camera.z() + 0.05;
    sim::TruthPerception blind(s.world, s.link, 1, n);
    const perception::Percept& q = blind.perceive(carried(), s.frame);
    QVERIFY(!vision::hasTarget(q.packet.status));
    QVERIFY(!q.bearing_camera_grasp);
  }

  void aFrameTheLinkDidNotDeliverIsRefused() {
    GiverAtApproach s;
    CameraFrame other = s.frame;
    other.stamp_s += 0.5;
    sim::TruthPerception truth(s.world, s.link, 1);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, truth.perceive(carried(), other));
  }
};

QTEST_GUILESS_MAIN(TestTruthPerception)
#include "test_truth_perception.moc"
