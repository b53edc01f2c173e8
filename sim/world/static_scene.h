#pragma once
// The fixed furniture: floor, wall, side table with place markers, conveyor, and the
// scenario's obstacle (if any). All static bodies, tagged for contact ground truth.

#include <memory>
#include <optional>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/world/contact_recorder.h"
#include "sim/world/rigid_body.h"

namespace handover::sim {

class StaticScene {
 public:
  StaticScene(btDynamicsWorld& world, ContactRecorder& contacts,
              const std::optional<ObstacleParams>& obstacle);
  ~StaticScene();
  StaticScene(const StaticScene&) = delete;
  StaticScene& operator=(const StaticScene&) = delete;

  void appendDrawItems(std::vector<DrawItem>& items) const;
  const RigidBody* obstacle() const { return obstacle_.get(); }

 private:
  struct Part {
    std::unique_ptr<RigidBody> body;
    Eigen::Vector3f rgb;
  };
  void add(const char* name, MeshShape shape, const Eigen::Vector3d& scale,
           const Eigen::Vector3d& centre_world, const Eigen::Vector3f& rgb);

  btDynamicsWorld& world_;
  ContactRecorder& contacts_;
  std::vector<Part> parts_;
  std::unique_ptr<RigidBody> obstacle_;
  bool obstacle_visible_ = false;
};

}  // namespace handover::sim
