#include "sim/world/contact_recorder.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>

#include "sim/physics/bt_convert.h"

namespace handover::sim {
namespace {

// Below this a contact is resting noise, not something a person would feel.
constexpr double kHumanLogThresholdN = 0.05;

}  // namespace

void ContactRecorder::tag(const btCollisionObject* object, BodyTag tag) {
  tags_[object] = std::move(tag);
}

void ContactRecorder::untag(const btCollisionObject* object) {
  tags_.erase(object);
}

const BodyTag* ContactRecorder::tagOf(const btCollisionObject* object) const {
  const auto it = tags_.find(object);
  return it == tags_.end() ? &unknown_ : &it->second;
}

void ContactRecorder::record(btDispatcher& dispatcher, double t_s, double dt_s) {
  current_.clear();
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    double impulse = 0.0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    int touching_points = 0;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      if (pt.getDistance() > 1e-3)
        continue;  // speculative point, not touching yet
      impulse += pt.getAppliedImpulse();
      point += 0.5 * (toEigen(pt.getPositionWorldOnA()) + toEigen(pt.getPositionWorldOnB()));
      ++touching_points;
    }
    if (touching_points == 0)
      continue;
    Contact c;
    c.object_a = m->getBody0();
    c.object_b = m->getBody1();
    c.a = tagOf(c.object_a);
    c.b = tagOf(c.object_b);
    c.normal_force_n = impulse / dt_s;
    c.point_world = point / touching_points;
    current_.push_back(c);

    // Keyed by tag address (stable until untag) so the hot path builds no strings.
    double& peak = peak_by_pair_[std::minmax(c.a, c.b)];
    peak = std::max(peak, c.normal_force_n);
  }
  recordHumanContacts(t_s);
}

void ContactRecorder::recordHumanContacts(double t_s) {
  // What a person feels is the total force a body part gets from one thing: the robot as a
  // whole (both fingers pressing the palm are one push), an object, a piece of furniture.
  step_totals_.clear();
  for (const Contact& c : current_) {
    const bool a_human = c.a->owner == BodyOwner::Human;
    const bool b_human = c.b->owner == BodyOwner::Human;
    if (a_human == b_human)
      continue;
    const BodyTag* part = a_human ? c.a : c.b;
    const BodyTag* other = a_human ? c.b : c.a;
    // Both branches string_views: a mixed ternary would make a temporary std::string.
    const std::string_view other_name = other->owner == BodyOwner::Robot
                                            ? std::string_view("robot")
                                            : std::string_view(other->name);
    auto it = std::find_if(step_totals_.begin(), step_totals_.end(), [&](const StepTotal& s) {
      return s.part == part && s.other == other_name;
    });
    if (it == step_totals_.end()) {
      step_totals_.push_back({part, other_name, c.normal_force_n});
    } else {
      it->force_n += c.normal_force_n;
    }
  }
  for (const StepTotal& s : step_totals_) {
    if (s.force_n <= kHumanLogThresholdN)
      continue;
    human_log_.push_back({t_s, s.part->name, std::string(s.other), s.force_n});
    max_human_force_n_ = std::max(max_human_force_n_, s.force_n);
  }
}

std::map<std::string, double> ContactRecorder::peakForceByPair() const {
  std::map<std::string, double> named;
  for (const auto& [pair, force] : peak_by_pair_) {
    const auto [a, b] = std::minmax(pair.first->name, pair.second->name);
    double& peak = named[a + "|" + b];
    peak = std::max(peak, force);
  }
  return named;
}

double ContactRecorder::forceBetween(const btCollisionObject* x, const btCollisionObject* y) const {
  double force = 0.0;
  for (const Contact& c : current_) {
    if ((c.object_a == x && c.object_b == y) || (c.object_a == y && c.object_b == x)) {
      force += c.normal_force_n;
    }
  }
  return force;
}

bool ContactRecorder::touching(const btCollisionObject* x, const btCollisionObject* y) const {
  return std::any_of(current_.begin(), current_.end(), [&](const Contact& c) {
    return (c.object_a == x && c.object_b == y) || (c.object_a == y && c.object_b == x);
  });
}

}  // namespace handover::sim
