// The safety supervisor: every trip fires exactly at its threshold with a reason naming the
// numbers, is latched until reset, and the settings cannot raise a force limit above
// ISO/TS 15066's 140 N. The speed scale is monotonic in the separation. No allocation per cycle.
#include <QTest>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

#include "engine/safety/safety_supervisor.h"
#include "engine/safety/separation_scale.h"
#include "tests/safety/safety_fixture.h"

// Counts heap allocations while `g_counting` is set (the per-cycle allocation test).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

using namespace handover;
using namespace handover::safety;
using handover::safety::test::healthyInputs;

namespace {

constexpr double kEps = 1e-6;

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

/// A supervisor armed at t = 0 with a healthy cycle, so the watchdogs count from there.
struct Armed {
  explicit Armed(const SafetySettings& settings = {}) : sup(settings) {
    sup.evaluate(healthyInputs(0.0));
  }
  SafetySupervisor sup;
};

}  // namespace

class TestSafetyMonitors : public QObject {
  Q_OBJECT

 private slots:
  void tripNamesAreTheOutcomeNames();
  void healthyCycleRunsAtFullSpeed();
  void nothingMovesBeforeTheFirstEvaluation();
  void bodyTripsExactlyAtItsLimit();
  void bodyNearTheCameraTripsOnlyWhileTheRobotClosesOnIt();
  void bodyInsideTheWorkspaceTripsAlways();
  void handoverZoneExcludesTheHandOnlyNearTheHuman();
  void forceTripsExactlyAtEachLimit();
  void directionTowardTheHumanFallsBackToTheTarget();
  void saturatedOrNonFiniteForceTrips();
  void forceCeilingCannotBeExceededBySettings();
  void otherSettingsAreClampedIntoSafeRanges();
  void handTripsOnlyWhenAboutToClose();
  void visionLossSlowsDownThenTripsAtTheTimeout();
  void staleFramesTripVisionLost();
  void watchdogTripsLinkLost();
  void staleStateTripsAndReportsLinkLost();
  void tripsAreLatchedUntilResetAndCounted();
  void separationScaleIsMonotonicAndOneBeyondFull();
  void supervisorScalesWithTheBodyDistance();
  void perceptHelperSkipsInvalidFramesAndTellsDegraded();
  void evaluateNeverAllocates();
};

void TestSafetyMonitors::tripNamesAreTheOutcomeNames() {
  QCOMPARE(tripName(Trip::None), std::string_view(""));
  QCOMPARE(tripName(Trip::Body), std::string_view("safety_body"));
  QCOMPARE(tripName(Trip::Hand), std::string_view("safety_hand"));
  QCOMPARE(tripName(Trip::Force), std::string_view("safety_force"));
  QCOMPARE(tripName(Trip::VisionLost), std::string_view("vision_lost"));
  QCOMPARE(tripName(Trip::LinkLost), std::string_view("link_lost"));
  QCOMPARE(tripName(Trip::StaleState), std::string_view("link_lost"));
}

void TestSafetyMonitors::healthyCycleRunsAtFullSpeed() {
  Armed a;
  const SafetyVerdict& v = a.sup.evaluate(healthyInputs(0.01));
  QCOMPARE(v.trip, Trip::None);
  QCOMPARE(v.speed_scale, 1.0);
  QVERIFY(!v.forbid_close);
  QVERIFY(v.reason.empty());
  QVERIFY(std::isinf(v.body_distance_m));
  QCOMPARE(a.sup.totalTrips(), 0);
}

void TestSafetyMonitors::nothingMovesBeforeTheFirstEvaluation() {
  SafetySupervisor sup;
  QCOMPARE(sup.verdict().speed_scale, 0.0);
  QVERIFY(sup.verdict().forbid_close);
  QCOMPARE(sup.verdict().trip, Trip::None);
}

void TestSafetyMonitors::bodyTripsExactlyAtItsLimit() {
  const SafetySettings s;
  const double limit = s.body_limit_from_camera_m;
  QVERIFY(limit > kKinectMinDepthM);  // a limit inside the Kinect's blind zone could never trip
  // Away from the robot base, so that only the camera limit matters.
  const SafetyInputs base = healthyInputs(0.01);
  const Eigen::Vector3d dir =
      Eigen::Vector3d(base.p_world_camera.x(), base.p_world_camera.y(), 0.0).normalized();
  for (bool near_human : {false, true}) {
    Armed a;
    SafetyInputs in = base;
    in.near_human = near_human;
    in.p_world_target = Eigen::Vector3d(5.0, 5.0, 5.0);  // zone far away: it must not matter
    in.v_world_tcp_commanded = 0.1 * dir;                // the robot moves toward the body
    in.p_world_nearest_body = in.p_world_camera + (limit + kEps) * dir;
    QVERIFY(in.p_world_nearest_body->head<2>().norm() > s.body_limit_from_base_m);
    QCOMPARE(a.sup.evaluate(in).trip, Trip::None);
    in.p_world_nearest_body = in.p_world_camera + (limit - kEps) * dir;
    const SafetyVerdict& v = a.sup.evaluate(in);
    // Near the human, the camera limit gives way (the torso is close at every grasp).
    QCOMPARE(v.trip, near_human ? Trip::None : Trip::Body);
    if (!near_human) {
      QVERIFY2(contains(v.reason, "SF_body") && contains(v.reason, "< 0.500 m"), v.reason.c_str());
      QCOMPARE(v.speed_scale, 0.0);
    }
  }
}

void TestSafetyMonitors::bodyNearTheCameraTripsOnlyWhileTheRobotClosesOnIt() {
  // Population 2026 (truth): the home move after a handover and the move from home to the table
  // view pass a person standing near at 0.41 m from the camera while moving away from them;
  // SF_body tripped on 27 such draws. A robot holding still or going away does not run into a
  // body; coming at it, however slowly beyond body_closing_speed_m_s, it trips.
  const SafetySettings s;
  const SafetyInputs base = healthyInputs(0.01);
  const Eigen::Vector3d dir =
      Eigen::Vector3d(base.p_world_camera.x(), base.p_world_camera.y(), 0.0).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(dir);
  struct Case {
    Eigen::Vector3d v;
    bool trips;
  };
  const double vc = s.body_closing_speed_m_s;
  const Case cases[] = {
      {Eigen::Vector3d::Zero(), false},                 // holding still
      {-0.2 * dir, false},                              // going away
      {0.2 * across - 0.01 * dir, false},               // past it, and a little away
      {(vc - 1e-4) * dir + 0.2 * across, false},        // past it, hardly closing
      {(vc + 1e-4) * dir, true},                        // closing, slowly
      {0.2 * dir, true},                                // coming at it
      {Eigen::Vector3d::Constant(std::nan("")), true},  // not known: counts as closing
  };
  for (const Case& c : cases) {
    Armed a;
    SafetyInputs in = base;
    in.p_world_target = Eigen::Vector3d(5.0, 5.0, 5.0);
    in.p_world_nearest_body = in.p_world_camera + (s.body_limit_from_camera_m - 0.01) * dir;
    QVERIFY(in.p_world_nearest_body->head<2>().norm() > s.body_limit_from_base_m);
    in.v_world_tcp_commanded = c.v;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, c.trips ? Trip::Body : Trip::None);
    if (c.trips) {
      QVERIFY2(contains(v.reason, "closing on it"), v.reason.c_str());
    }
  }
  // The setting cannot switch the check off.
  SafetySettings wanted;
  wanted.body_closing_speed_m_s = 1.0;
  QCOMPARE(checkSettings(wanted).settings.body_closing_speed_m_s, kMaxBodyClosingSpeedMS);
  wanted.body_closing_speed_m_s = -1.0;
  QCOMPARE(checkSettings(wanted).settings.body_closing_speed_m_s, vc);
}

void TestSafetyMonitors::bodyInsideTheWorkspaceTripsAlways() {
  const SafetySettings s;
  const Eigen::Vector3d dir = Eigen::Vector3d(0.8, 0.6, 0.0);  // unit, horizontal
  for (bool near_human : {false, true}) {
    for (double dr : {+kEps, -kEps}) {
      Armed a;
      SafetyInputs in = healthyInputs(0.01);
      in.near_human = near_human;
      in.p_world_target = Eigen::Vector3d(5.0, 5.0, 5.0);
      in.p_world_camera = Eigen::Vector3d(-0.5, -0.5, 0.5);  // far from the point
      in.p_world_nearest_body = (s.body_limit_from_base_m + dr) * dir + Eigen::Vector3d(0, 0, 1.2);
      const SafetyVerdict& v = a.sup.evaluate(in);
      QVERIFY(v.body_distance_m > s.body_limit_from_camera_m);
      QCOMPARE(v.trip, dr > 0 ? Trip::None : Trip::Body);
      if (dr < 0) {
        QVERIFY2(contains(v.reason, "robot base") && contains(v.reason, "< 0.700 m"),
                 v.reason.c_str());
      }
    }
  }
}

void TestSafetyMonitors::handoverZoneExcludesTheHandOnlyNearTheHuman() {
  const SafetySettings s;
  const Eigen::Vector3d target(0.65, 0.15, 0.80);
  // A point 0.30 m in front of the camera (inside the SF_body limit), at the zone's rim.
  for (double rim : {s.handover_zone_radius_m - kEps, s.handover_zone_radius_m + kEps}) {
    for (bool near_human : {true, false}) {
      Armed a;
      SafetyInputs in = healthyInputs(0.01);
      in.p_world_target = target;
      in.p_world_camera = target - Eigen::Vector3d(rim + 0.30, 0.0, 0.0);
      in.p_world_nearest_body = target - Eigen::Vector3d(rim, 0.0, 0.0);
      in.near_human = near_human;
      const bool excluded = near_human && rim < s.handover_zone_radius_m;
      QCOMPARE(a.sup.evaluate(in).trip, excluded ? Trip::None : Trip::Body);
    }
  }
}

void TestSafetyMonitors::forceTripsExactlyAtEachLimit() {
  const SafetySettings s;
  QVERIFY(s.force_limit_toward_human_n <= 25.0);
  struct Case {
    Eigen::Vector3d v;
    bool expect_contact;
    double limit;
    const char* says;
  };
  const Case cases[] = {
      {{0.05, 0.0, 0.0}, false, s.force_limit_toward_human_n, "while moving toward the human"},
      {{0.05, 0.0, 0.0}, true, s.force_limit_toward_human_n, "while moving toward the human"},
      {{1e-9, 0.2, 0.0}, true, s.force_limit_toward_human_n, "while moving toward the human"},
      {{-0.05, 0.0, 0.0}, false, s.force_limit_free_n, "in free motion"},
      {{0.0, 0.1, 0.0}, false, s.force_limit_free_n, "in free motion"},
      {{0.0, 0.0, -0.02}, true, s.force_limit_contact_n, "in a phase expecting contact"},
      {{0.0, 0.0, 0.0}, true, s.force_limit_contact_n, "in a phase expecting contact"},
  };
  const Eigen::Vector3d f_dir = Eigen::Vector3d(-1.0, 0.2, 0.4).normalized();
  for (const Case& c : cases) {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.v_world_tcp_commanded = c.v;
    in.expect_contact = c.expect_contact;
    in.f_world_tool = (c.limit - kEps) * f_dir;
    const SafetyVerdict& below = a.sup.evaluate(in);
    QCOMPARE(below.trip, Trip::None);
    QCOMPARE(below.force_limit_n, c.limit);
    in.f_world_tool = (c.limit + kEps) * f_dir;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, Trip::Force);
    QVERIFY2(contains(v.reason, "SF_force") && contains(v.reason, c.says), v.reason.c_str());
  }
  // The named example: 31.2 N toward the human.
  Armed a;
  SafetyInputs in = healthyInputs(0.01);
  in.v_world_tcp_commanded = {0.1, 0.0, 0.0};
  in.f_world_tool = {-31.2, 0.0, 0.0};
  QCOMPARE(a.sup.evaluate(in).reason,
           std::string("wrist force 31.2 N > 25 N while moving toward the human (SF_force)"));
}

void TestSafetyMonitors::directionTowardTheHumanFallsBackToTheTarget() {
  SafetyInputs in = healthyInputs(0.01);
  in.u_world_toward_human.setZero();
  in.p_world_tcp = {0.3, 0.15, 0.8};
  in.p_world_target = Eigen::Vector3d(0.3, 0.65, 0.8);  // the human is along +y now
  in.f_world_tool = {0.0, 0.0, 20.0};                   // between the free and contact limits
  in.expect_contact = true;
  {
    Armed a;
    in.v_world_tcp_commanded = {0.1, 0.0, 0.0};  // sideways to the human: contact limit
    const SafetyVerdict& v = a.sup.evaluate(in);
    QVERIFY(v.u_world_toward_human.isApprox(Eigen::Vector3d::UnitY()));
    QVERIFY(!v.moving_toward_human);
  }
  {
    Armed a;
    in.f_world_tool = {0.0, 0.0, 26.0};
    in.v_world_tcp_commanded = {0.0, 0.01, 0.0};  // toward +y: the human limit
    QCOMPARE(a.sup.evaluate(in).trip, Trip::Force);
  }
  {
    // Neither a direction nor a target: every motion counts as toward the human.
    Armed a;
    in.p_world_target.reset();
    in.v_world_tcp_commanded = {-0.1, 0.0, 0.0};
    const SafetyVerdict& v = a.sup.evaluate(in);
    QVERIFY(v.moving_toward_human);
    QCOMPARE(v.trip, Trip::Force);
    QVERIFY(v.u_world_toward_human.isZero());
    QVERIFY(!v.retreat_allowed);  // away cannot be told
  }
}

void TestSafetyMonitors::saturatedOrNonFiniteForceTrips() {
  {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.sensor_saturated = true;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, Trip::Force);
    QVERIFY(contains(v.reason, "saturated"));
  }
  {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.f_world_tool = {std::nan(""), 0.0, 0.0};
    QCOMPARE(a.sup.evaluate(in).trip, Trip::Force);
  }
  {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.p_world_nearest_body = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
    QCOMPARE(a.sup.evaluate(in).trip, Trip::Body);
  }
}

void TestSafetyMonitors::forceCeilingCannotBeExceededBySettings() {
  SafetySettings wanted;
  wanted.force_limit_toward_human_n = 500.0;
  wanted.force_limit_free_n = 1e9;
  wanted.force_limit_contact_n = std::numeric_limits<double>::infinity();
  const CheckedSettings checked = checkSettings(wanted);
  QCOMPARE(checked.settings.force_limit_toward_human_n, kHandContactCeilingN);
  QCOMPARE(checked.settings.force_limit_free_n, kHandContactCeilingN);
  // Not finite is not a limit at all: the default, not the ceiling.
  QCOMPARE(checked.settings.force_limit_contact_n, SafetySettings{}.force_limit_contact_n);
  QCOMPARE(checked.notes.size(), std::size_t(3));
  QVERIFY2(
      contains(checked.notes[0], "clamped to 140 N") && contains(checked.notes[0], "ISO/TS 15066"),
      checked.notes[0].c_str());
  // In use: every motion kind trips just above 140 N, none just below.
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(-0.1, 0, 0), Eigen::Vector3d(0, 0, 0)}) {
    for (bool contact : {false, true}) {
      wanted.force_limit_contact_n = 1e6;
      Armed a(wanted);
      QCOMPARE(a.sup.settingsNotes().size(), std::size_t(3));
      SafetyInputs in = healthyInputs(0.01);
      in.v_world_tcp_commanded = v;
      in.expect_contact = contact;
      in.f_world_tool = {0.0, 0.0, kHandContactCeilingN - kEps};
      QCOMPARE(a.sup.evaluate(in).trip, Trip::None);
      in.f_world_tool = {0.0, 0.0, kHandContactCeilingN + kEps};
      QCOMPARE(a.sup.evaluate(in).trip, Trip::Force);
    }
  }
  // Defaults need no correction.
  QVERIFY(checkSettings(SafetySettings{}).notes.empty());
}

void TestSafetyMonitors::otherSettingsAreClampedIntoSafeRanges() {
  SafetySettings wanted;
  wanted.body_limit_from_camera_m = 0.2;  // inside the Kinect's blind zone
  wanted.handover_zone_radius_m = 1.0;    // would swallow the torso
  wanted.state_stale_s = -1.0;
  wanted.degraded_speed_scale = 2.0;
  wanted.separation_full_speed_m = 0.3;  // below the stop distance
  const CheckedSettings c = checkSettings(wanted);
  QCOMPARE(c.settings.body_limit_from_camera_m, kMinBodyLimitM);
  QCOMPARE(c.settings.handover_zone_radius_m, kMaxHandoverZoneRadiusM);
  QCOMPARE(c.settings.state_stale_s, SafetySettings{}.state_stale_s);
  QCOMPARE(c.settings.degraded_speed_scale, SafetySettings{}.degraded_speed_scale);
  QCOMPARE(c.settings.separation_full_speed_m, c.settings.separation_stop_m);
  QCOMPARE(c.notes.size(), std::size_t(5));
  QVERIFY(contains(c.notes[0], "Kinect"));
}

void TestSafetyMonitors::handTripsOnlyWhenAboutToClose() {
  {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.fingers_in_grasp_area = true;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, Trip::None);  // the phase does not close now: only forbidden
    QVERIFY(v.forbid_close);
    QCOMPARE(v.speed_scale, 1.0);
    in.about_to_close = true;
    QCOMPARE(a.sup.evaluate(in).trip, Trip::Hand);
    QVERIFY(contains(a.sup.verdict().reason, "SF_hand"));
    QVERIFY(a.sup.verdict().forbid_close);
  }
  {
    Armed a;
    SafetyInputs in = healthyInputs(0.01);
    in.about_to_close = true;
    in.fingers_in_grasp_area = false;
    QVERIFY(!a.sup.evaluate(in).forbid_close);
    in.fingers_in_grasp_area.reset();  // cannot tell: no trip, but no close either
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, Trip::None);
    QVERIFY(v.forbid_close);
    QVERIFY(contains(v.reason, "unknown"));
  }
  {
    SafetySettings s;
    s.forbid_close_when_fingers_unknown = false;
    Armed a(s);
    SafetyInputs in = healthyInputs(0.01);
    in.fingers_in_grasp_area.reset();
    QVERIFY(!a.sup.evaluate(in).forbid_close);
  }
}

void TestSafetyMonitors::visionLossSlowsDownThenTripsAtTheTimeout() {
  const SafetySettings s;
  QCOMPARE(s.vision_loss_timeout_s, 1.5);
  const double last_seen = 0.2;
  for (bool needs : {true, false}) {
    Armed a;
    double t = last_seen;
    SafetyInputs in = healthyInputs(t);
    in.needs_target = needs;
    a.sup.evaluate(in);
    in.target_seen = false;
    in.target_last_seen_s = last_seen;
    for (; t < last_seen + s.vision_loss_timeout_s - 0.01; t += 0.004) {
      in.now_s = t;
      in.state_stamp_s = t;
      in.percept_stamp_s = t;  // frames keep coming, the target is not in them
      const SafetyVerdict& v = a.sup.evaluate(in);
      QCOMPARE(v.trip, Trip::None);
      QCOMPARE(v.speed_scale, needs ? s.degraded_speed_scale : 1.0);  // 004: slows down
    }
    for (double dt : {-kEps, +kEps}) {
      t = last_seen + s.vision_loss_timeout_s + dt;
      in.now_s = t;
      in.state_stamp_s = t;
      in.percept_stamp_s = t;
      a.sup.evaluate(in);
    }
    QCOMPARE(a.sup.verdict().trip, needs ? Trip::VisionLost : Trip::None);
    if (needs) {
      QVERIFY2(
          contains(a.sup.verdict().reason, "004") && contains(a.sup.verdict().reason, "> 1.500 s"),
          a.sup.verdict().reason.c_str());
      QCOMPARE(a.sup.tripCount(Trip::VisionLost), 1);
    }
  }
  // Seen again before the time-out: full speed, no trip.
  Armed a;
  SafetyInputs in = healthyInputs(1.0);
  in.needs_target = true;
  in.target_seen = false;
  in.target_last_seen_s = 0.0;
  QCOMPARE(a.sup.evaluate(in).speed_scale, s.degraded_speed_scale);
  in.target_seen = true;
  in.target_last_seen_s = 1.0;
  QCOMPARE(a.sup.evaluate(in).speed_scale, 1.0);
}

void TestSafetyMonitors::staleFramesTripVisionLost() {
  const double limit = SafetySettings{}.frame_stale_s;
  for (double dt : {-kEps, +kEps}) {
    Armed a;
    SafetyInputs in = healthyInputs(2.0);
    in.percept_stamp_s = 2.0 - limit - dt;
    a.sup.evaluate(in);
    QCOMPARE(a.sup.verdict().trip, dt < 0 ? Trip::None : Trip::VisionLost);
    if (dt > 0) {
      QVERIFY2(contains(a.sup.verdict().reason, "camera frame"), a.sup.verdict().reason.c_str());
    }
  }
  // No frame ever: counted from the first evaluation.
  SafetySupervisor sup;
  SafetyInputs in = healthyInputs(10.0);
  in.percept_stamp_s.reset();
  QCOMPARE(sup.evaluate(in).trip, Trip::None);
  in.now_s = in.state_stamp_s.emplace(10.0 + limit + kEps);
  QCOMPARE(sup.evaluate(in).trip, Trip::VisionLost);
}

void TestSafetyMonitors::watchdogTripsLinkLost() {
  const double limit = SafetySettings{}.state_stale_s;
  QCOMPARE(limit, 0.05);
  for (double dt : {-kEps, +kEps}) {
    Armed a;
    SafetyInputs in = healthyInputs(0.0);
    in.link_answered = false;  // the state stays the one from t = 0
    in.percept_stamp_s = limit;
    for (double t = 0.001; t < limit - 0.001; t += 0.001) {
      in.now_s = t;
      QCOMPARE(a.sup.evaluate(in).trip, Trip::None);
    }
    in.now_s = limit + dt;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, dt < 0 ? Trip::None : Trip::LinkLost);
    if (dt > 0) {
      QVERIFY2(contains(v.reason, "silent"), v.reason.c_str());
      QCOMPARE(tripName(v.trip), std::string_view("link_lost"));
      QVERIFY(!v.retreat_allowed);  // where the arm is, is not known
    }
  }
  // Never any answer since the first evaluation.
  SafetySupervisor sup;
  SafetyInputs in = healthyInputs(3.0);
  in.link_answered = false;
  in.state_stamp_s.reset();
  QCOMPARE(sup.evaluate(in).trip, Trip::None);
  in.now_s = 3.0 + limit + kEps;
  QCOMPARE(sup.evaluate(in).trip, Trip::LinkLost);
}

void TestSafetyMonitors::staleStateTripsAndReportsLinkLost() {
  const double limit = SafetySettings{}.state_stale_s;
  for (double dt : {-kEps, +kEps}) {
    Armed a;
    SafetyInputs in = healthyInputs(1.0);
    in.state_stamp_s = 1.0 - limit - dt;  // the link answers with an old sample
    QCOMPARE(a.sup.evaluate(in).trip, dt < 0 ? Trip::None : Trip::StaleState);
  }
  Armed a;
  SafetyInputs in = healthyInputs(1.0);
  in.state_stamp_s = 1.0 + limit + kEps;  // from the future: the clocks disagree
  QCOMPARE(a.sup.evaluate(in).trip, Trip::StaleState);
  QVERIFY(contains(a.sup.verdict().reason, "ahead"));
  QCOMPARE(tripName(a.sup.verdict().trip), std::string_view("link_lost"));
}

void TestSafetyMonitors::tripsAreLatchedUntilResetAndCounted() {
  Armed a;
  SafetyInputs in = healthyInputs(0.01);
  in.v_world_tcp_commanded = {0.1, 0.0, 0.0};
  in.f_world_tool = {30.0, 0.0, 0.0};
  a.sup.evaluate(in);
  QCOMPARE(a.sup.verdict().trip, Trip::Force);
  const std::string reason = a.sup.verdict().reason;
  // Everything healthy again, and another feature failing: still the first trip.
  for (int i = 0; i < 50; ++i) {
    SafetyInputs ok = healthyInputs(0.01 + 0.004 * i);
    if (i == 25) {
      ok.p_world_nearest_body = ok.p_world_camera + Eigen::Vector3d(0.1, 0, 0);
    }
    const SafetyVerdict& v = a.sup.evaluate(ok);
    QCOMPARE(v.trip, Trip::Force);
    QCOMPARE(v.reason, reason);
    QCOMPARE(v.speed_scale, 0.0);
    QVERIFY(v.forbid_close);
    QVERIFY(v.retreat_allowed);
  }
  QCOMPARE(a.sup.tripCount(Trip::Force), 1);
  QCOMPARE(a.sup.totalTrips(), 1);
  a.sup.reset();
  QCOMPARE(a.sup.verdict().trip, Trip::None);
  QCOMPARE(a.sup.verdict().speed_scale, 0.0);  // until evaluated again
  QCOMPARE(a.sup.evaluate(healthyInputs(0.5)).speed_scale, 1.0);
  SafetyInputs body = healthyInputs(0.504);
  body.p_world_nearest_body = body.p_world_camera + Eigen::Vector3d(0.3, 0, 0);
  QCOMPARE(a.sup.evaluate(body).trip, Trip::Body);
  QCOMPARE(a.sup.tripCount(Trip::Body), 1);
  QCOMPARE(a.sup.totalTrips(), 2);  // counts survive reset: they belong to the episode log
}

void TestSafetyMonitors::separationScaleIsMonotonicAndOneBeyondFull() {
  const SafetySettings s;
  // The ramp bottoms out between the Kinect's blind zone and the camera limit: near the human,
  // where the camera limit gives way, the robot still slows all the way down.
  QVERIFY(s.separation_stop_m >= kKinectMinDepthM &&
          s.separation_stop_m <= s.body_limit_from_camera_m);
  double previous = -1.0;
  for (double d = 0.0; d <= 2.0; d += 0.001) {
    const double k = separationSpeedScale(d, s.separation_stop_m, s.separation_full_speed_m,
                                          s.separation_min_scale);
    QVERIFY(k >= previous);
    QVERIFY(k >= s.separation_min_scale && k <= 1.0);
    if (d >= s.separation_full_speed_m) {
      QCOMPARE(k, 1.0);
    }
    if (d <= s.separation_stop_m) {
      QCOMPARE(k, s.separation_min_scale);
    }
    previous = k;
  }
  const double mid = 0.5 * (s.separation_stop_m + s.separation_full_speed_m);
  QVERIFY(std::abs(separationSpeedScale(mid, s.separation_stop_m, s.separation_full_speed_m,
                                        s.separation_min_scale) -
                   0.5 * (1.0 + s.separation_min_scale)) < 1e-12);
  QCOMPARE(separationSpeedScale(std::nan(""), 0.45, 0.8, 0.25), 0.25);
  QCOMPARE(separationSpeedScale(0.5, 0.45, 0.45, 0.25), 1.0);  // a step when d_full == d_stop
}

void TestSafetyMonitors::supervisorScalesWithTheBodyDistance() {
  const SafetySettings s;
  Armed a;
  double previous = 0.0;
  const SafetyInputs base = healthyInputs(0.01);
  const Eigen::Vector3d dir =
      Eigen::Vector3d(base.p_world_camera.x(), base.p_world_camera.y(), 0.0).normalized();
  for (double d = s.body_limit_from_camera_m + 0.001; d < 1.2; d += 0.01) {
    SafetyInputs in = base;
    in.p_world_nearest_body = in.p_world_camera + d * dir;
    const SafetyVerdict& v = a.sup.evaluate(in);
    QCOMPARE(v.trip, Trip::None);
    QVERIFY(std::abs(v.body_distance_m - d) < 1e-12);
    QVERIFY(v.speed_scale >= previous);
    QVERIFY(v.speed_scale < 1.0 || d >= s.separation_full_speed_m);
    previous = v.speed_scale;
  }
  // Near the human the ramp goes on down to its stop distance.
  SafetyInputs near = base;
  near.near_human = true;
  near.p_world_target = Eigen::Vector3d(5.0, 5.0, 5.0);
  near.p_world_camera = Eigen::Vector3d(0.5, 0.25, 0.9);
  near.p_world_nearest_body = near.p_world_camera + s.separation_stop_m * dir;
  QCOMPARE(a.sup.evaluate(near).trip, Trip::None);
  QCOMPARE(a.sup.evaluate(near).speed_scale, s.separation_min_scale);
  QCOMPARE(previous, 1.0);
  // Degraded vision and a near body: the slower of the two.
  SafetyInputs in = healthyInputs(0.01);
  in.p_world_nearest_body = in.p_world_camera + Eigen::Vector3d(0, 0.7, 0);
  in.needs_target = true;
  in.target_seen = false;
  const double sep = separationSpeedScale(0.7, s.separation_stop_m, s.separation_full_speed_m,
                                          s.separation_min_scale);
  QVERIFY(std::abs(a.sup.evaluate(in).speed_scale - std::min(sep, s.degraded_speed_scale)) < 1e-12);
}

void TestSafetyMonitors::perceptHelperSkipsInvalidFramesAndTellsDegraded() {
  SafetyInputs in;
  perception::Percept p;
  p.stamp_s = 1.0;
  p.T_world_camera.translation() = Eigen::Vector3d(0.2, 0.1, 0.9);
  p.packet.status = vision::VisionStatus::HandOnly;
  p.packet.p_camera_target = Eigen::Vector3d(0.0, 0.0, 0.5);
  p.fingers_in_grasp_area = true;
  p.p_world_nearest_body = Eigen::Vector3d(1.0, 0.0, 1.0);
  updateFromPercept(p, in);
  QCOMPARE(*in.percept_stamp_s, 1.0);
  QVERIFY(in.target_seen);
  QCOMPARE(*in.target_last_seen_s, 1.0);
  QVERIFY(in.p_world_target->isApprox(Eigen::Vector3d(0.2, 0.1, 1.4)));
  QVERIFY(*in.fingers_in_grasp_area);

  perception::Percept degraded = p;
  degraded.stamp_s = 1.1;
  degraded.packet.status = vision::VisionStatus::Degraded;
  degraded.packet.p_camera_target = Eigen::Vector3d(0.0, 0.0, 0.6);
  updateFromPercept(degraded, in);
  QVERIFY(!in.target_seen);
  QCOMPARE(*in.target_last_seen_s, 1.0);  // 004: the estimate is not a sighting
  QVERIFY(in.p_world_target->isApprox(Eigen::Vector3d(0.2, 0.1, 1.5)));

  perception::Percept invalid;
  invalid.stamp_s = 1.2;
  invalid.frame_invalid = true;
  updateFromPercept(invalid, in);
  QCOMPARE(*in.percept_stamp_s, 1.1);  // its staleness grows
  QVERIFY(in.p_world_nearest_body.has_value());

  RobotState state;
  state.stamp_s = 2.0;
  state.faults = kFaultSensorSaturated;
  state.T_world_tcp.translation() = Eigen::Vector3d(0.5, 0.0, 0.5);
  updateFromState(true, state, in);
  QVERIFY(in.link_answered && in.sensor_saturated);
  QCOMPARE(*in.state_stamp_s, 2.0);
  state.stamp_s = 3.0;
  updateFromState(false, state, in);
  QVERIFY(!in.link_answered);
  QCOMPARE(*in.state_stamp_s, 2.0);
}

void TestSafetyMonitors::evaluateNeverAllocates() {
  Armed a;
  SafetyInputs in = healthyInputs(0.0);
  in.needs_target = true;
  g_allocations = 0;
  g_counting = true;
  // A cycle mix that writes every kind of reason, and a trip.
  for (int i = 1; i <= 2000; ++i) {
    in.now_s = in.state_stamp_s.emplace(0.001 * i);
    in.percept_stamp_s = in.now_s;
    in.target_seen = (i / 100) % 2 == 0;
    in.target_last_seen_s = in.target_seen ? in.now_s : 0.001 * (i / 100) * 100;
    in.fingers_in_grasp_area =
        (i % 3 == 0) ? std::optional<bool>() : std::optional<bool>(i % 3 == 1);
    in.p_world_nearest_body = in.p_world_camera + Eigen::Vector3d(0.5 + 0.0001 * i, 0, 0);
    in.f_world_tool = {0.0, 0.0, i == 1500 ? 40.0 : 1.0};
    in.v_world_tcp_commanded = {0.01, 0.0, 0.0};
    a.sup.evaluate(in);
  }
  g_counting = false;
  QCOMPARE(a.sup.verdict().trip, Trip::Force);
  QCOMPARE(g_allocations.load(), 0L);
  // The counter itself works (so that 0 means something).
  const long counted = g_allocations.load();
  g_counting = true;
  auto probe = std::make_unique<double>(1.0);
  g_counting = false;
  QCOMPARE(g_allocations.load(), counted + 1);
  probe.reset();
}

QTEST_GUILESS_MAIN(TestSafetyMonitors)
#include "test_safety_monitors.moc"
