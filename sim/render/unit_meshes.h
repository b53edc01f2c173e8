#pragma once
// CPU geometry of the unit primitives of draw_item.h, with the texture layout documented there.

#include <cstdint>
#include <vector>

#include "sim/render/draw_item.h"

namespace handover::sim::detail {

struct MeshVertex {
  float position[3];
  float normal[3];
  float uv[2];           ///< t = 0 is the image's top row (cv::Mat row 0 is uploaded first).
  float texture_weight;  ///< 1 where the texture applies, 0 for plain albedo (cylinder caps).
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  ///< Triangles, counter-clockwise seen from outside.
};

/// Box: each face shows the whole texture (Stretched) or its face pair's cell (BoxNet), upright
/// (image top towards +z; on the ±z faces towards +x) and unmirrored seen from outside. Cylinder:
/// texture wrapped once round the side, its centre column facing +x, caps plain. Sphere:
/// equirectangular, centre column facing +x, top row at +z. `segments` (≥ 4) is the number of
/// segments round the cylinder's axis and the sphere's slices (the sphere has half as many stacks);
/// the box ignores it. `layout` matters for the box only: BoxNet maps each face pair onto its cell
/// of box_net.h.
MeshData makeUnitMesh(MeshShape shape, int segments,
                      TextureLayout layout = TextureLayout::Stretched);

}  // namespace handover::sim::detail
