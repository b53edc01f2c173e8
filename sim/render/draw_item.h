#pragma once
// What the renderer draws: a unit primitive placed, scaled and coloured in the world.
// Physics and rendering meet only here, so either side can change without the other.

#include <Eigen/Geometry>

namespace handover::sim {

/// Unit primitives: Box has half-extents 1 (scale = half-extents in m); Sphere has radius 1
/// (scale = radii); Cylinder has radius 1 and half-height 1 along its local z
/// (scale = {radius, radius, half-height}).
enum class MeshShape { Box, Sphere, Cylinder };

/// What a drawn pixel shows, for ground-truth label images (the renderer ignores it).
enum class SceneLabel : unsigned char {
  Background = 0,  ///< Nothing drawn.
  Scene = 1,       ///< Table, conveyor, wall, floor, obstacles.
  Robot = 2,       ///< Arm, gripper, fingers.
  TaskObject = 3,  ///< The object the scenario's task is about.
  OtherObject = 4,
  Hand = 5,     ///< The active palm and its fingers (also fingers across a held object).
  Forearm = 6,  ///< The active forearm (bare skin).
  Face = 7,
  Body = 8,  ///< Everything else of the person: torso, legs, head, neck, the resting arm.
};
constexpr int kSceneLabelCount = 9;

/// How a box's faces take its texture (spheres and cylinders have one way each: unit_meshes.h).
enum class TextureLayout {
  Stretched,  ///< Every face shows the whole texture (the face plate, test quads).
  BoxNet,     ///< A printed carton: each pair of opposite faces wears its own cell (box_net.h).
};

struct Material {
  Eigen::Vector3f albedo_rgb{0.7f, 0.7f, 0.7f};  ///< Linear 0..1; multiplied with the texture.
  int texture = -1;                              ///< Renderer::addTexture id, -1 for none.
  float specular = 0.1f;
  TextureLayout layout = TextureLayout::Stretched;
};

struct DrawItem {
  MeshShape shape = MeshShape::Box;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale{1.0, 1.0, 1.0};
  Material material;
  bool visible_in_depth = true;  ///< False for what a depth sensor does not see (glass).
  bool visible = true;           ///< False for what no camera sees at all.
  SceneLabel label = SceneLabel::Scene;
};

}  // namespace handover::sim
