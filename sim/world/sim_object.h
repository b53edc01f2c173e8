#pragma once
// One catalogue object as a dynamic body in the world.

#include <memory>
#include <opencv2/core.hpp>

#include "sim/scenario/object_catalog.h"
#include "sim/world/rigid_body.h"

namespace handover::sim {

/// The texture a textured catalogue object wears: a box its carton print in the box-net layout,
/// a cylinder its label (sim/render/textures.h), at Renderer::kTextureSize. A pure function of
/// the spec: the world and the object-image tool (the database's source) draw the same print.
cv::Mat objectPrint(const ObjectSpec& spec);

class SimObject {
 public:
  SimObject(btDynamicsWorld& world, const ObjectSpec& spec,
            const Eigen::Isometry3d& T_world_object);

  const ObjectSpec& spec() const { return spec_; }
  RigidBody& body() { return *body_; }
  const RigidBody& body() const { return *body_; }
  const btCollisionObject* collider() const { return &body_->bt(); }
  Eigen::Isometry3d T_world_object() const { return body_->T_world_body(); }

  /// Renderer texture for textured objects; set once the renderer exists (-1 = plain colour).
  void setTexture(int texture_id) { texture_ = texture_id; }
  DrawItem drawItem() const;

 private:
  ObjectSpec spec_;
  std::unique_ptr<RigidBody> body_;
  int texture_ = -1;
};

}  // namespace handover::sim
