#pragma once
// The box net: how a printed carton's texture is laid out (TextureLayout::BoxNet). The faces
// normal to each object axis — a pair of opposite faces, wearing the same print as real cartons
// of this kind do — take one quarter of the texture each, so every pair has its own picture at
// its own aspect: x faces the top-left quarter, y faces the top-right, z faces the bottom-left
// (the bottom-right is unused). Within a cell the face reads as on every box face
// (unit_meshes.h): image top towards +z (on the z faces towards +x), unmirrored from outside.

#include <Eigen/Core>

namespace handover::sim {

/// Top-left corner of the cell of the faces normal to object axis `axis` (0 x, 1 y, 2 z), in
/// texture coordinates (s right, t down, 0..1); every cell is kBoxNetCell wide and high.
constexpr float kBoxNetCell = 0.5f;
inline Eigen::Vector2f boxNetCellOrigin(int axis) {
  return axis == 0   ? Eigen::Vector2f(0.0f, 0.0f)
         : axis == 1 ? Eigen::Vector2f(0.5f, 0.0f)
                     : Eigen::Vector2f(0.0f, 0.5f);
}

/// A face's extent (across, down) in metres on a box of `size_m`, as its cell shows it:
/// x faces y × z, y faces x × z, z faces y × x (right = up × normal, unit_meshes.h).
inline Eigen::Vector2d boxNetFaceSize(int axis, const Eigen::Vector3d& size_m) {
  return axis == 0   ? Eigen::Vector2d(size_m.y(), size_m.z())
         : axis == 1 ? Eigen::Vector2d(size_m.x(), size_m.z())
                     : Eigen::Vector2d(size_m.y(), size_m.x());
}

}  // namespace handover::sim
