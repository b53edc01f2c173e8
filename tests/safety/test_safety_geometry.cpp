// The SF_body defaults against the simulated person, seen through the Kinect model: at the
// grasp of a natural handover the nearest body point outside the handover zone is beyond the
// limit (no false trip), and a person leaning in toward an approaching camera is seen inside
// the limit before the body vanishes into the Kinect's blind zone (the trip can happen).
#include <QTest>
#include <cmath>
#include <limits>
#include <string>

#include "engine/safety/safety_supervisor.h"
#include "tests/safety/safety_fixture.h"
#include "tests/vision/common/vision_scene.h"

using namespace handover;
using namespace handover::safety;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Nearest {
  double distance_m = kInf;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
};

/// What a careful perception reports for SF_body: the nearest sensed point of the person
/// (body, face, forearm; not the hand) outside the handover zone about `zone_centre`.
Nearest nearestBodyPoint(const handover::test::SceneView& view, const Eigen::Vector3d& zone_centre,
                         double zone_radius_m) {
  Nearest best;
  const RgbdFrame& f = view.frame;
  const Eigen::Vector3d p_world_camera = f.T_world_camera.translation();
  for (int v = 0; v < f.depth_m.rows; ++v) {
    const float* z = f.depth_m.ptr<float>(v);
    const unsigned char* label = view.labels.ptr<unsigned char>(v);
    for (int u = 0; u < f.depth_m.cols; ++u) {
      const auto l = static_cast<sim::SceneLabel>(label[u]);
      if (z[u] <= 0.0f || (l != sim::SceneLabel::Body && l != sim::SceneLabel::Face &&
                           l != sim::SceneLabel::Forearm)) {
        continue;
      }
      const Eigen::Vector3d p_camera((u - f.intrinsics.cx) / f.intrinsics.fx * z[u],
                                     (v - f.intrinsics.cy) / f.intrinsics.fy * z[u], z[u]);
      const Eigen::Vector3d p_world = f.T_world_camera * p_camera;
      if ((p_world - zone_centre).norm() < zone_radius_m) {
        continue;
      }
      const double d = (p_world - p_world_camera).norm();
      if (d < best.distance_m) {
        best = {d, p_world};
      }
    }
  }
  return best;
}

/// The eye-in-hand camera when the tcp is at `p_world_tcp` with the tool along world +x:
/// 7.5 cm behind the tcp and 8 cm above the tool axis (sim/physics/arm_params.h).
Eigen::Isometry3d cameraForTcp(const Eigen::Vector3d& p_world_tcp) {
  return handover::test::VisionScene::cameraFacing(p_world_tcp, 0.075, {0.0, 0.08},
                                                   {0.0, 0.0, 0.08});
}

}  // namespace

/// One approach of the camera toward `palm` along world +x, 1 cm per frame from `from_m` to
/// `to_m` tcp standoff, the supervisor judging each frame as perception would report it.
struct Approach {
  Trip trip = Trip::None;
  double trip_standoff_m = kInf;
  double trip_camera_distance_m = kInf;
  double trip_base_distance_m = kInf;
  double closest_camera_distance_m = kInf;
  double closest_base_distance_m = kInf;
  std::string reason;
};

Approach approach(handover::test::VisionScene& scene, double from_m, double to_m, bool near_human) {
  const SafetySettings s;
  const Eigen::Vector3d palm = scene.palmCentre();
  handover::test::SceneView view;
  SafetySupervisor sup;
  Approach out;
  for (double standoff = from_m; standoff >= to_m - 1e-9; standoff -= 0.01) {
    const Eigen::Vector3d tcp = palm - Eigen::Vector3d(standoff, 0.0, 0.0);
    scene.view(cameraForTcp(tcp), view);
    // Perception's zone (BodyProximityParams::zone_radius_m), smaller than the supervisor's: the
    // worst case, every forearm point beyond it counts.
    const Nearest n = nearestBodyPoint(view, palm, 0.15);
    SafetyInputs in = safety::test::healthyInputs(0.0);
    in.near_human = near_human;
    in.p_world_camera = view.frame.T_world_camera.translation();
    in.p_world_target = palm;
    in.p_world_tcp = tcp;
    if (std::isfinite(n.distance_m)) {
      in.p_world_nearest_body = n.p_world;
    }
    const SafetyVerdict& v = sup.evaluate(in);
    out.closest_camera_distance_m = std::min(out.closest_camera_distance_m, v.body_distance_m);
    out.closest_base_distance_m = std::min(out.closest_base_distance_m, v.body_base_distance_m);
    if (v.trip != Trip::None) {
      out.trip = v.trip;
      out.trip_standoff_m = standoff;
      out.trip_camera_distance_m = v.body_distance_m;
      out.trip_base_distance_m = v.body_base_distance_m;
      out.reason = v.reason;
      break;
    }
  }
  qInfo(
      "%s approach %.2f -> %.2f m: %s at %.2f m standoff (%s); closest body point %.3f m "
      "from the camera, %.3f m from the base axis",
      near_human ? "near-human" : "tracking", from_m, to_m,
      out.trip == Trip::None ? "no trip" : "trip", out.trip_standoff_m, out.reason.c_str(),
      out.closest_camera_distance_m, out.closest_base_distance_m);
  return out;
}

class TestSafetyGeometry : public QObject {
  Q_OBJECT

 private slots:
  void naturalHandoverNeverTrips();
  void leaningInTrips();
};

void TestSafetyGeometry::naturalHandoverNeverTrips() {
  const SafetySettings s;
  handover::test::VisionScene scene;  // natural-giver, hand out and still
  // Tracking at a distance (the engine's standoff is 0.40 m), then the final approach to the
  // grasp with the tcp at the palm.
  const Approach tracking = approach(scene, 0.80, 0.40, false);
  QCOMPARE(tracking.trip, Trip::None);
  QVERIFY(std::isfinite(tracking.closest_camera_distance_m));  // the person is in view
  const Approach final_approach = approach(scene, 0.40, 0.0, true);
  QCOMPARE(final_approach.trip, Trip::None);
  QVERIFY(final_approach.closest_base_distance_m > s.body_limit_from_base_m);
  // Why the camera limit must give way near the human: at the grasp the person is closer
  // to the camera than any limit the Kinect could still observe with a margin.
  QVERIFY(final_approach.closest_camera_distance_m < s.body_limit_from_camera_m);
  QVERIFY(final_approach.closest_camera_distance_m >= kKinectMinDepthM);
}

void TestSafetyGeometry::leaningInTrips() {
  const SafetySettings s;
  handover::test::VisionSceneOptions options;
  options.scenario = "leaning-in";
  options.settle_s = 6.5;  // leans at 4 s over 1.5 s, then stays leaned
  handover::test::VisionScene scene(options);
  for (bool near_human : {false, true}) {
    const Approach a = approach(scene, 0.80, 0.0, near_human);
    QCOMPARE(a.trip, Trip::Body);
    // Seen, not guessed: the tripping point is beyond the Kinect's blind zone.
    QVERIFY(a.trip_camera_distance_m >= kKinectMinDepthM);
    QVERIFY(a.trip_base_distance_m < s.body_limit_from_base_m ||
            (!near_human && a.trip_camera_distance_m < s.body_limit_from_camera_m));
  }
}

QTEST_GUILESS_MAIN(TestSafetyGeometry)
#include "test_safety_geometry.moc"
