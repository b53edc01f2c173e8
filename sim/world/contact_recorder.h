#pragma once
// Ground truth of who touches whom, and how hard: read from Bullet's contact manifolds after
// every step. Every contact force on the human is kept, because the human's safety is what
// the whole system is judged by.

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace handover::sim {

enum class BodyOwner { Robot, Human, Object, Scene };

struct BodyTag {
  std::string name;  ///< e.g. "finger_left", "human_palm", "object:3:red-cube", "table".
  BodyOwner owner = BodyOwner::Scene;
  int object_id = -1;  ///< For objects: the catalogue ID.
};

struct Contact {
  const BodyTag* a = nullptr;
  const BodyTag* b = nullptr;
  const btCollisionObject* object_a = nullptr;
  const btCollisionObject* object_b = nullptr;
  double normal_force_n = 0.0;  ///< Sum over the manifold's points of impulse / dt.
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();  ///< Mean contact point.
};

/// One sample of a contact force acting on the human: the total one body part receives from
/// one thing ("robot" for all robot parts together, else the object's or furniture's name).
struct HumanContactSample {
  double t_s;
  std::string human_part;
  std::string other;
  double force_n;
};

class ContactRecorder {
 public:
  void tag(const btCollisionObject* object, BodyTag tag);
  void untag(const btCollisionObject* object);
  const BodyTag* tagOf(const btCollisionObject* object) const;

  /// Reads every manifold; call once after each physics step.
  void record(btDispatcher& dispatcher, double t_s, double dt_s);

  const std::vector<Contact>& current() const { return current_; }
  /// Normal force between two bodies in the last step (0 when they do not touch).
  double forceBetween(const btCollisionObject* x, const btCollisionObject* y) const;
  bool touching(const btCollisionObject* x, const btCollisionObject* y) const;

  /// Human contact samples above the recording threshold, in time order.
  const std::vector<HumanContactSample>& humanContacts() const { return human_log_; }
  double maxHumanContactForce() const { return max_human_force_n_; }
  /// Largest force seen per pair "a|b" (names sorted) over the whole run.
  std::map<std::string, double> peakForceByPair() const;

 private:
  struct StepTotal {
    const BodyTag* part;
    std::string_view other;
    double force_n;
  };
  void recordHumanContacts(double t_s);

  std::unordered_map<const btCollisionObject*, BodyTag> tags_;
  std::vector<StepTotal> step_totals_;
  BodyTag unknown_{"unknown", BodyOwner::Scene, -1};
  std::vector<Contact> current_;
  std::vector<HumanContactSample> human_log_;
  std::map<std::pair<const BodyTag*, const BodyTag*>, double> peak_by_pair_;
  double max_human_force_n_ = 0.0;
};

}  // namespace handover::sim
