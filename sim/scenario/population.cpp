#include "sim/scenario/population.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "engine/resources.h"
#include "engine/safety/safety_settings.h"
#include "sim/scenario/human_geometry.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/strict_json.h"
#include "sim/world/scene_layout.h"

namespace handover::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDurationS = 60.0;
constexpr int kMaxAttempts = 1000;

/// Uniform draws from a standard engine with our own mapping to doubles, so a population is the
/// same with any standard library (std::uniform_real_distribution's algorithm is unspecified).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::size_t index(std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(uniform(0.0, static_cast<double>(n))));
  }
  /// An index drawn with the given (unnormalised) weights.
  std::size_t weighted(std::initializer_list<double> weights) {
    double total = 0.0;
    for (double w : weights)
      total += w;
    double u = uniform(0.0, total);
    std::size_t i = 0;
    for (double w : weights) {
      if (u < w)
        return i;
      u -= w;
      ++i;
    }
    return weights.size() - 1;
  }
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

/// SplitMix64's finaliser: decorrelates (seed, index, attempt) into one engine seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// `v` to `decimals` places, as a person would write it (and as the file then reads back).
double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

QJsonArray array(std::initializer_list<double> values) {
  QJsonArray a;
  for (double v : values)
    a.append(v);
  return a;
}
/// A position or offset, to the millimetre.
QJsonArray array(const Eigen::Vector3d& v) {
  return array({rounded(v.x(), 3), rounded(v.y(), 3), rounded(v.z(), 3)});
}
QJsonArray colour(const Eigen::Vector3d& rgb) {
  // Three decimals: what a person would type, and the file stays readable.
  auto r = [](double c) { return rounded(std::clamp(c, 0.0, 1.0), 3); };
  return array({r(rgb.x()), r(rgb.y()), r(rgb.z())});
}

// Skin reflectance as sRGB for the six Fitzpatrick types, at each type's middle. The values
// follow the ITA° classes of Chardon et al. (1991), which map onto I … VI (very light > 55°,
// light 41–55°, intermediate 28–41°, tan 10–28°, brown −30–10°, dark < −30°); between the
// anchors the colour is interpolated, so a draw covers the continuum, not six tones.
const std::array<Eigen::Vector3d, 6> kFitzpatrick{{{0.96, 0.82, 0.72},
                                                   {0.92, 0.74, 0.62},
                                                   {0.84, 0.63, 0.49},
                                                   {0.68, 0.48, 0.34},
                                                   {0.48, 0.32, 0.22},
                                                   {0.30, 0.20, 0.14}}};
const char* const kFitzpatrickName[] = {"I", "II", "III", "IV", "V", "VI"};

/// t in [0, 6): type floor(t) + 1, colour interpolated between the types' middles.
Eigen::Vector3d skinColour(double t) {
  const double x = std::clamp(t - 0.5, 0.0, 5.0);
  const int i = std::min(4, static_cast<int>(x));
  const double f = x - i;
  return (1.0 - f) * kFitzpatrick[i] + f * kFitzpatrick[i + 1];
}

Eigen::Vector3d hsv(double h_deg, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h_deg, 360.0) / 60.0;
  const double x = c * (1.0 - std::abs(std::fmod(hp, 2.0) - 1.0));
  Eigen::Vector3d rgb;
  if (hp < 1)
    rgb = {c, x, 0};
  else if (hp < 2)
    rgb = {x, c, 0};
  else if (hp < 3)
    rgb = {0, c, x};
  else if (hp < 4)
    rgb = {0, x, c};
  else if (hp < 5)
    rgb = {x, 0, c};
  else
    rgb = {c, 0, x};
  return rgb + Eigen::Vector3d::Constant(v - c);
}

/// The robot's side of "can it grip this": 000 Eq. 4 with the engine's gripper model (the
/// experimenter knows both sides; the engine has to find out by looking).
struct GripLimits {
  double width_m = 0.0;
  double height_m = 0.0;
};
GripLimits gripLimits() {
  const std::filesystem::path file = resourceDir() / "robot" / "gripper.json";
  const QJsonObject o = json::readDocument(file);
  GripLimits g{o.value("grip_width_m").toDouble(), o.value("grip_height_m").toDouble()};
  if (!(g.width_m > 0.0) || !(g.height_m > 0.0))
    throw std::runtime_error(file.string() + ": grip_width_m and grip_height_m must be > 0");
  return g;
}
bool graspable(const ObjectSpec& o, const GripLimits& g) {
  return o.graspWidth() <= g.width_m && o.size_m.z() >= g.height_m;
}

// The fixed furniture a person cannot stand in (scene_layout.h, static_scene.cpp): the side
// table and the conveyor, as floor rectangles.
struct FloorBox {
  Eigen::Vector2d min, max;
};
const FloorBox kFurniture[] = {{{0.0, 0.38}, {0.90, 0.98}}, {{-0.25, -0.80}, {0.85, -0.50}}};
constexpr double kBodyRadiusM = 0.25;  ///< Half the shoulders' width and a little.

bool standsClear(const Eigen::Vector2d& xy) {
  for (const FloorBox& b : kFurniture) {
    const Eigen::Vector2d nearest = xy.cwiseMax(b.min).cwiseMin(b.max);
    if ((xy - nearest).norm() < kBodyRadiusM)
      return false;
  }
  return true;
}

// The robot's workspace keep-out: SF_body stops the robot for a body point this close to its
// base's vertical axis (the engine's setting; the experimenter knows both sides).
const double kWorkspaceKeepOutM = safety::SafetySettings{}.body_limit_from_base_m;
/// A person who does not lean in stands with the torso this far outside the keep-out at least.
/// Vision sees the body's surface (the torso's corner when the person stands turned, the arm
/// hanging beside it: ~1 cm nearer the axis than the torso box, population seed 2026 #5), not
/// the skeleton's torso point: a torso box 0.707 m from the axis read 0.696 m and stopped the
/// robot for a person the draw expected to be served.
constexpr double kStandingClearanceM = 0.05;
/// How far a standing person leans the shoulders forward at most (from the hips): the scenario
/// loader's limit for lean.lean_m.
constexpr double kMaxLeanM = 0.40;

/// The leaned torso's (human::kTorsoHalfDepth_m box) nearest point to the robot base's
/// vertical axis, in the floor plane.
double torsoDistanceFromBaseAxis(const Eigen::Isometry3d& T_world_human, double lean_m) {
  const Eigen::Vector2d axis = (T_world_human.inverse() * Eigen::Vector3d::Zero()).head<2>();
  const Eigen::Vector2d lo(lean_m - human::kTorsoHalfDepth_m, -human::kTorsoHalfWidth_m);
  const Eigen::Vector2d hi(lean_m + human::kTorsoHalfDepth_m, human::kTorsoHalfWidth_m);
  return (axis - axis.cwiseMax(lo).cwiseMin(hi)).norm();
}

/// The lean that brings the torso to distance_m from the base axis (it nears the axis as the
/// lean grows, for a person facing the robot within ±25°), or none within kMaxLeanM.
std::optional<double> leanIntoKeepOut(const Eigen::Isometry3d& T_world_human, double distance_m) {
  if (torsoDistanceFromBaseAxis(T_world_human, 0.0) <= distance_m ||
      torsoDistanceFromBaseAxis(T_world_human, kMaxLeanM) > distance_m)
    return std::nullopt;
  double lo = 0.0, hi = kMaxLeanM;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (torsoDistanceFromBaseAxis(T_world_human, mid) > distance_m ? lo : hi) = mid;
  }
  return hi;
}

// The robot's reach (resources/workcell.json "reach": the tcp within 1.10 m of J2's axis): a
// hand farther than this leaves no room for the tcp's stand-off over or in front of it.
const Eigen::Vector3d kRobotShoulder(0.0, 0.0, 0.43);
constexpr double kRobotMaxHandDistanceM = 0.95;
// The robot sees a hand from its watch pose (tcp 0.25 m ahead of the base, the camera 7.5 cm
// behind the tcp) only beyond the Kinect's 0.4 m minimum range: a hand nearer the robot's base
// than this is inside the arm's own workspace, where no handover should start.
constexpr double kMinHandAheadM = 0.62;
/// The front of a held object may come this much nearer than a hand: 0.4 m to the camera then.
constexpr double kHeldFrontSlackM = 0.04;

/// Where a handover can take place: a hand both the person and the robot reach, in front of the
/// robot, not over the table or the conveyor (what stands there is furniture to SF_body, and the
/// objects on the table would be in the way). The hold-out point and, for a jump, the place the
/// hand jumps to and stays (JumpLayer) must both be one: a jump out of the robot's reach ends
/// in a timeout whatever the robot does.
bool handoverPlace(const Eigen::Vector3d& palm_world) {
  if ((palm_world - kRobotShoulder).norm() > kRobotMaxHandDistanceM)
    return false;
  if (palm_world.x() < kMinHandAheadM || palm_world.z() < 0.55 || palm_world.z() > 1.35)
    return false;
  for (const FloorBox& b : kFurniture) {
    const Eigen::Vector2d p = palm_world.head<2>();
    const Eigen::Vector2d nearest = p.cwiseMax(b.min).cwiseMin(b.max);
    if ((p - nearest).norm() < 0.12 && palm_world.z() < 1.05)
      return false;
  }
  return true;
}

enum class Behaviour {
  Natural,
  Wandering,
  Jump,
  Distracted,
  Hidden,
  HiddenLong,
  LateRelease,
  HoldAndDrive,
  WeakPull,
  StrongPull,
  NeverReleases,
  NeverGrasps,
  LeaningIn,
  FingersAcross,
  Obstacle,
  Pointing,
};

const char* behaviourName(Behaviour b) {
  switch (b) {
    case Behaviour::Natural:
      return "natural";
    case Behaviour::Wandering:
      return "wandering";
    case Behaviour::Jump:
      return "jump";
    case Behaviour::Distracted:
      return "distracted";
    case Behaviour::Hidden:
      return "hidden";
    case Behaviour::HiddenLong:
      return "hidden-long";
    case Behaviour::LateRelease:
      return "late-release";
    case Behaviour::HoldAndDrive:
      return "hold-and-drive";
    case Behaviour::WeakPull:
      return "weak-pull";
    case Behaviour::StrongPull:
      return "strong-pull";
    case Behaviour::NeverReleases:
      return "never-releases";
    case Behaviour::NeverGrasps:
      return "never-grasps";
    case Behaviour::LeaningIn:
      return "leaning-in";
    case Behaviour::FingersAcross:
      return "fingers-across";
    case Behaviour::Obstacle:
      return "obstacle";
    case Behaviour::Pointing:
      return "pointing";
  }
  return "natural";
}

/// What a careful robot ends with, given what the person does (DESIGN.md's failure names).
std::string expectedOutcome(Behaviour b) {
  switch (b) {
    case Behaviour::HiddenLong:
      return "vision_lost";
    case Behaviour::NeverReleases:
    case Behaviour::NeverGrasps:
      return "timeout";
    case Behaviour::LeaningIn:
      return "safety_body";
    case Behaviour::FingersAcross:
      return "safety_hand";
    case Behaviour::Obstacle:
      return "safety_force";
    default:
      return "success";
  }
}

std::string bin(double v, std::initializer_list<std::pair<double, const char*>> upper_bounds) {
  for (const auto& [bound, name] : upper_bounds) {
    if (v < bound)
      return name;
  }
  return std::prev(upper_bounds.end())->second;
}

/// One attempt; nullopt-like failure is signalled by an empty name (resample).
struct Attempt {
  QJsonObject file;
  std::map<std::string, std::string> factors;
  std::string expected;
  bool valid = false;
};

Attempt drawOnce(Draw& d, std::uint64_t pop_seed, std::size_t index, const std::string& name,
                 const std::vector<ObjectSpec>& catalog, const GripLimits& grip) {
  Attempt a;
  std::map<std::string, std::string>& f = a.factors;
  const bool to_human = d.chance(0.5);
  f["task"] = to_human ? "to-human" : "from-human";

  // --- Person -----------------------------------------------------------------------------
  const double distance = d.uniform(0.8, 1.5);
  const double aside = d.uniform(-0.35, 0.35);
  const Eigen::Vector2d xy(distance, aside);
  if (!standsClear(xy))
    return a;
  const double turn_deg = d.uniform(-25.0, 25.0);
  // Facing the robot's base, then turned.
  const double yaw_deg = std::atan2(-xy.y(), -xy.x()) / kDeg + turn_deg;
  const Arm arm = d.chance(0.5) ? Arm::Left : Arm::Right;
  const double shoulder_h = d.uniform(1.25, 1.55);
  const double skin_t = d.uniform(0.0, 6.0);
  const Eigen::Vector3d skin = skinColour(skin_t);
  const bool skin_like_shirt = d.chance(0.2);
  Eigen::Vector3d shirt =
      skin_like_shirt ? skinColour(std::clamp(skin_t + d.uniform(-1.0, 1.0), 0.0, 5.999))
                      : hsv(d.uniform(0.0, 360.0), d.uniform(0.1, 0.9), d.uniform(0.15, 0.95));
  const bool glove = d.chance(0.1);
  const Eigen::Vector3d glove_rgb =
      hsv(d.uniform(0.0, 360.0), d.uniform(0.0, 0.8), d.uniform(0.1, 0.9));

  f["skin_tone"] = kFitzpatrickName[std::min(5, static_cast<int>(skin_t))];
  f["arm"] = arm == Arm::Left ? "left" : "right";
  f["stance"] = bin(distance, {{1.03, "0.8-1.03 m"}, {1.27, "1.03-1.27 m"}, {9.0, "1.27-1.5 m"}});
  f["aside"] = bin(std::abs(aside), {{0.12, "within 0.12 m"}, {9.0, "0.12-0.35 m aside"}});
  f["turn"] = bin(std::abs(turn_deg), {{10.0, "within 10 deg"}, {99.0, "10-25 deg"}});
  f["height"] =
      bin(shoulder_h, {{1.35, "1.25-1.35 m"}, {1.45, "1.35-1.45 m"}, {9.0, "1.45-1.55 m"}});
  f["shirt"] = skin_like_shirt ? "skin-like" : "other";
  f["glove"] = glove ? "yes" : "no";

  // --- Hold-out point: anywhere in front of the shoulder that both can reach ---------------
  const double side = arm == Arm::Right ? -1.0 : 1.0;
  const Eigen::Vector3d shoulder = human::shoulder(arm, shoulder_h);
  const double r = d.uniform(0.38, 0.60);
  const double elevation = d.uniform(-60.0, 0.0) * kDeg;
  // Toward the mid-line is the natural way to offer; a little outward is possible too.
  const double azimuth = -side * d.uniform(-15.0, 30.0) * kDeg;
  const Eigen::Vector3d palm_human =
      shoulder + r * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                     std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const Eigen::Isometry3d T_world_human =
      Eigen::Translation3d(xy.x(), xy.y(), human::kFloorZ_m) *
      Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ());
  if (torsoDistanceFromBaseAxis(T_world_human, 0.0) < kWorkspaceKeepOutM + kStandingClearanceM)
    return a;
  const Eigen::Vector3d palm_world = T_world_human * palm_human;
  if (!handoverPlace(palm_world))
    return a;
  f["hold_out"] =
      bin(palm_world.z(), {{0.75, "low (< 0.75 m)"}, {0.95, "middle"}, {9.0, "high (> 0.95 m)"}});

  // --- Object and place ---------------------------------------------------------------------
  const ObjectSpec& object = catalog[d.index(catalog.size())];
  f["object"] = object.name;
  // A held object reaches toward the robot by half its depth (it stands in the hand square to
  // the person): its front, too, must lie beyond the camera's minimum range from the watch pose.
  if (!to_human && palm_world.x() - object.size_m.x() / 2 < kMinHandAheadM - kHeldFrontSlackM)
    return a;
  const bool can_grip = graspable(object, grip);

  // --- Light --------------------------------------------------------------------------------
  const char* const presets[] = {"normal", "warm", "cold", "dark"};
  const std::size_t preset = d.weighted({0.45, 0.2, 0.2, 0.15});
  const double level = preset == 3 ? 1.0 : rounded(d.uniform(0.5, 1.5), 2);
  f["lighting"] = presets[preset];
  f["light_level"] =
      preset == 3 ? "dark" : bin(level, {{0.8, "dim"}, {1.2, "mid"}, {9.0, "bright"}});

  // --- Behaviour ----------------------------------------------------------------------------
  Behaviour b = Behaviour::Natural;
  if (!can_grip) {
    // Refused before any handover starts: what the person does after does not matter.
    b = d.chance(0.7) ? Behaviour::Natural : Behaviour::Wandering;
  } else if (to_human) {
    const Behaviour choices[] = {
        Behaviour::Natural,     Behaviour::Wandering,  Behaviour::Jump,     Behaviour::Distracted,
        Behaviour::Hidden,      Behaviour::HiddenLong, Behaviour::WeakPull, Behaviour::StrongPull,
        Behaviour::NeverGrasps, Behaviour::LeaningIn,  Behaviour::Pointing};
    b = choices[d.weighted({4, 1.5, 1, 1, 1, 0.5, 1, 1, 0.7, 0.5, 1})];
  } else {
    const Behaviour choices[] = {
        Behaviour::Natural,     Behaviour::Wandering,     Behaviour::Jump,
        Behaviour::Distracted,  Behaviour::Hidden,        Behaviour::HiddenLong,
        Behaviour::LateRelease, Behaviour::HoldAndDrive,  Behaviour::NeverReleases,
        Behaviour::LeaningIn,   Behaviour::FingersAcross, Behaviour::Obstacle};
    b = choices[d.weighted({4, 1.5, 1, 1, 1, 0.5, 1, 1, 0.7, 0.5, 0.7, 0.7})];
  }
  f["behaviour"] = behaviourName(b);
  a.expected = can_grip ? expectedOutcome(b) : "not_graspable";

  QJsonObject behaviour;
  behaviour["hold_out"] = QJsonObject{{"palm_m", array(palm_human)},
                                      {"speed_mps", rounded(d.uniform(0.3, 0.7), 2)},
                                      {"tremor_m", rounded(d.uniform(0.0, 0.005), 4)}};
  if (to_human) {
    double pull = d.uniform(12.0, 20.0);
    if (b == Behaviour::WeakPull)
      pull = d.uniform(6.0, 10.0);
    if (b == Behaviour::StrongPull)
      pull = d.uniform(22.0, 35.0);
    QJsonObject receive{{"closes", b != Behaviour::NeverGrasps},
                        {"reaction_s", rounded(d.uniform(0.2, 0.6), 2)},
                        {"pull_peak_n", rounded(pull, 1)},
                        {"pull_ramp_s", rounded(d.uniform(0.5, 1.5), 2)}};
    behaviour["receive"] = receive;
  } else {
    QJsonObject give{{"release", b == Behaviour::NeverReleases ? "never" : "after-delay"},
                     {"grip_threshold_n", rounded(d.uniform(3.0, 7.0), 1)}};
    if (b != Behaviour::NeverReleases) {
      give["delay_s"] = b == Behaviour::LateRelease ? rounded(d.uniform(1.5, 4.0), 2)
                                                    : rounded(d.uniform(0.2, 0.6), 2);
    }
    if (b == Behaviour::FingersAcross)
      give["fingers_across_grasp_area"] = true;
    behaviour["give"] = give;
  }
  switch (b) {
    case Behaviour::Wandering:
      behaviour["wander"] = QJsonObject{{"radius_m", rounded(d.uniform(0.05, 0.2), 3)},
                                        {"speed_mps", rounded(d.uniform(0.2, 0.45), 2)},
                                        {"wrong_way_probability", rounded(d.uniform(0.1, 0.4), 2)},
                                        {"settle_at_s", rounded(d.uniform(6.0, 14.0), 1)}};
      break;
    case Behaviour::Jump: {
      // A startled move of 0.2–0.5 m in any direction the arm can reach (000 Fig. 9), to a
      // place where the handover can go on. Only the jump is drawn again when it lands
      // elsewhere: drawing the whole scenario again made jumps from a hand near the edge of the
      // robot's reach (most of them) nearly vanish from the population.
      std::optional<Eigen::Vector3d> jump;
      for (int attempt = 0; attempt < 64 && !jump; ++attempt) {
        const double len = d.uniform(0.2, 0.5);
        const double az = d.uniform(0.0, 360.0) * kDeg;
        const double el = d.uniform(-45.0, 60.0) * kDeg;
        const Eigen::Vector3d candidate =
            len *
            Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        const double reach = (palm_human + candidate - shoulder).norm();
        if (reach <= human::kMaxReach_m && reach >= 0.25 &&
            handoverPlace(T_world_human * (palm_human + candidate)))
          jump = candidate;
      }
      if (!jump)
        return a;
      behaviour["jump"] = QJsonObject{{"at_s", rounded(d.uniform(4.0, 10.0), 1)},
                                      {"displacement_m", array(*jump)},
                                      {"speed_mps", rounded(d.uniform(1.0, 2.0), 2)}};
      break;
    }
    case Behaviour::Distracted: {
      // A relaxed arm: the hand sinks to about hip height beside the body.
      const Eigen::Vector3d lowered =
          shoulder + Eigen::Vector3d(d.uniform(0.15, 0.3), -side * d.uniform(-0.05, 0.05),
                                     -d.uniform(0.40, 0.52));
      behaviour["distracted"] =
          QJsonObject{{"at_s", rounded(d.uniform(3.0, 8.0), 1)},
                      {"duration_s", rounded(d.uniform(2.0, 6.0), 1)},
                      {"head_yaw_rad", rounded(side * -d.uniform(0.6, 1.4), 2)},
                      {"lowered_palm_m", array(lowered)},
                      {"speed_mps", rounded(d.uniform(0.3, 0.5), 2)}};
      break;
    }
    case Behaviour::Hidden:
      behaviour["hidden"] = QJsonObject{{"at_s", rounded(d.uniform(4.0, 9.0), 1)},
                                        {"duration_s", rounded(d.uniform(1.0, 2.5), 1)},
                                        {"speed_mps", rounded(d.uniform(0.6, 1.0), 2)}};
      break;
    case Behaviour::HiddenLong: {
      // vision_lost needs a hand the robot has seen: the hide starts 0-1 s after the robot
      // first watches the hand (HumanSenses::robot_camera_faces_hand), not at a fixed time (a
      // to-human robot fetches the object first, ~20 s, and a hide at 4-9 s came before it ever
      // looked: not_found or timeout). Drawn in the same order as before, so the other factors of
      // every draw stay the same.
      const double at_s = rounded(d.uniform(0.0, 1.0), 1);
      behaviour["hidden"] = QJsonObject{{"at_s", at_s},
                                        {"after_robot_looks", true},
                                        {"duration_s", rounded(d.uniform(22.0, 30.0), 1)},
                                        {"speed_mps", rounded(d.uniform(0.6, 1.0), 2)}};
      break;
    }
    case Behaviour::HoldAndDrive: {
      QJsonArray path;
      double t = 0.0;
      for (int i = 0; i < 2; ++i) {
        t += d.uniform(1.2, 2.0);
        const Eigen::Vector3d off(d.uniform(-0.08, 0.03), d.uniform(-0.15, 0.15),
                                  d.uniform(-0.05, 0.15));
        if ((palm_human + off - shoulder).norm() > human::kMaxReach_m)
          return a;
        path.append(QJsonObject{{"t_s", rounded(t, 2)}, {"offset_m", array(off)}});
      }
      t += d.uniform(1.2, 2.0);
      path.append(QJsonObject{{"t_s", rounded(t, 2)}, {"offset_m", array({0, 0, 0})}});
      behaviour["drive"] = QJsonObject{{"start_after_s", rounded(d.uniform(0.3, 0.8), 2)},
                                       {"speed_mps", rounded(d.uniform(0.25, 0.4), 2)},
                                       {"path", path}};
      break;
    }
    case Behaviour::LeaningIn: {
      // Leaning in is an intrusion: the torso comes into the robot's workspace, its keep-out
      // (SafetySettings::body_limit_from_base_m), by 3-10 cm, however far away the person
      // stands. A fixed 0.25-0.35 m lean left a person standing at 1.2 m and more outside it
      // (population 2026: 8 of 18 leaning-in draws expected safety_body from a torso 0.72 m
      // and more from the axis). A person too far to do it within kMaxLeanM is drawn again.
      const double at_s = rounded(d.uniform(3.0, 5.0), 1);
      const double inside_m = d.uniform(0.03, 0.10);
      const double ramp_s = rounded(d.uniform(1.0, 2.0), 2);
      const std::optional<double> lean =
          leanIntoKeepOut(T_world_human, kWorkspaceKeepOutM - inside_m);
      if (!lean)
        return a;
      behaviour["lean"] =
          QJsonObject{{"at_s", at_s}, {"lean_m", rounded(*lean, 3)}, {"ramp_s", ramp_s}};
      break;
    }
    case Behaviour::Pointing:
      behaviour["point"] = QJsonObject{{"object", QString::fromStdString(object.name)},
                                       {"inclination_deg", rounded(d.uniform(180.0, 188.0), 1)},
                                       {"distance_m", rounded(d.uniform(0.08, 0.15), 3)},
                                       {"slope_deg", rounded(d.uniform(20.0, 40.0), 1)},
                                       {"aim_sd_deg", 2.0},
                                       {"at_s", 0.0},
                                       {"duration_s", rounded(d.uniform(6.0, 10.0), 1)},
                                       {"speed_mps", 0.4}};
      break;
    default:
      break;
  }

  QJsonObject human{
      {"stance", QJsonObject{{"position_m", array({rounded(xy.x(), 3), rounded(xy.y(), 3)})},
                             {"yaw_deg", rounded(yaw_deg, 2)}}},
      {"arm", arm == Arm::Left ? "left" : "right"},
      {"shoulder_height_m", rounded(shoulder_h, 3)},
      {"skin_rgb", colour(skin)},
      {"shirt_rgb", colour(shirt)}};
  if (glove)
    human["glove_rgb"] = colour(glove_rgb);

  QJsonObject file{{"format", 1},
                   {"name", QString::fromStdString(name)},
                   {"task", to_human ? "to-human" : "from-human"},
                   {"object", QString::fromStdString(object.name)},
                   {"seed", static_cast<qint64>(d.bits() >> 12)},
                   {"duration_s", kDurationS},
                   {"lighting", presets[preset]},
                   {"light_level", level},
                   {"expected_outcome", QString::fromStdString(a.expected)},
                   {"human", human},
                   {"behaviour", behaviour}};
  if (!to_human) {
    const auto all = places();
    file["place"] = QString(all[d.index(all.size())].name.data());
    f["place"] = file["place"].toString().toStdString();
  }
  if (b == Behaviour::Obstacle) {
    // A glass pane no camera sees, across the way from where the robot watches to the hand
    // (resources/workcell.json watch_tcp_m), 15 cm before it: only force can find it.
    const Eigen::Vector3d watch(0.25, 0.08, 0.88);
    const Eigen::Vector3d to_hand = (palm_world - watch).normalized();
    const Eigen::Vector3d centre = palm_world - 0.15 * to_hand;
    if (centre.x() < 0.40)
      return a;
    // Axis-aligned: thin along the way's main horizontal axis, wide across it.
    const bool along_x = std::abs(to_hand.x()) >= std::abs(to_hand.y());
    file["obstacle"] = QJsonObject{
        {"centre_m", array(centre)},
        {"half_extents_m", along_x ? array({0.005, 0.12, 0.15}) : array({0.12, 0.005, 0.15})},
        {"visible", false}};
  }
  QString description =
      QString(
          "Drawn by the population generator (seed %1, #%2): %3, %4 arm, "
          "Fitzpatrick %5, %6; %7 in %8 light.")
          .arg(pop_seed)
          .arg(index)
          .arg(QString::fromStdString(f["task"]), QString::fromStdString(f["arm"]),
               QString::fromStdString(f["skin_tone"]), QString::fromStdString(f["behaviour"]),
               QString::fromStdString(object.name), presets[preset]);
  file["description"] = description;
  QJsonObject factors;
  for (const auto& [k, v] : f)
    factors[QString::fromStdString(k)] = QString::fromStdString(v);
  file["population"] = QJsonObject{{"seed", static_cast<qint64>(pop_seed)},
                                   {"index", static_cast<qint64>(index)},
                                   {"factors", factors}};
  a.file = file;
  a.valid = true;
  return a;
}

}  // namespace

DrawnScenario drawScenario(std::uint64_t seed, std::size_t index) {
  static const std::vector<ObjectSpec> catalog = loadObjectCatalog();
  static const GripLimits grip = gripLimits();
  const std::string name = "pop-" + std::to_string(seed) + "-" + std::to_string(index);
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Draw d(mix(mix(seed) ^ mix(index + 1) ^ mix(static_cast<std::uint64_t>(attempt) << 32)));
    Attempt a = drawOnce(d, seed, index, name, catalog, grip);
    if (!a.valid)
      continue;
    try {
      // The loader's own checks (reach of every palm target, obstacle off the hand...).
      scenarioFromJson(a.file, std::filesystem::path(name + ".json"));
    } catch (const ScenarioError&) {
      continue;
    }
    return {name, a.file, a.factors, a.expected};
  }
  throw std::runtime_error("population " + std::to_string(seed) + " #" + std::to_string(index) +
                           ": no valid draw in " + std::to_string(kMaxAttempts) + " attempts");
}

std::vector<DrawnScenario> drawPopulation(std::size_t n, std::uint64_t seed) {
  std::vector<DrawnScenario> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(drawScenario(seed, i));
  return out;
}

std::vector<std::filesystem::path> writePopulation(const std::vector<DrawnScenario>& drawn,
                                                   const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  std::vector<std::filesystem::path> paths;
  for (const DrawnScenario& s : drawn) {
    const std::filesystem::path path = dir / (s.name + ".json");
    QSaveFile out(QString::fromStdString(path.string()));
    if (!out.open(QIODevice::WriteOnly) ||
        out.write(QJsonDocument(s.file).toJson(QJsonDocument::Indented)) < 0 || !out.commit())
      throw std::runtime_error(path.string() +
                               ": cannot write: " + out.errorString().toStdString());
    paths.push_back(path);
  }
  return paths;
}

}  // namespace handover::sim
