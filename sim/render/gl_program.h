#pragma once
// The renderer's shader programs: ambient + Lambert + a little Blinn-Phong (per vertex), the
// texture (textured variant); colour output only (depth is read from the depth buffer).
// Internal to the renderer.

#include <cstdint>

namespace handover::sim::detail {

/// Vertex attribute locations shared by the program and the VAO setup.
enum AttributeLocation : std::uint32_t {
  kPosition = 0,
  kNormal = 1,
  kUv = 2,
  kTextureWeight = 3,
  kModelView = 4,     ///< mat4: locations 4..7 (per instance).
  kNormalMatrix = 8,  ///< mat3: locations 8..10 (per instance).
  kAlbedoSpecular = 11,
  kLayer = 12,
};

struct GlProgram {
  std::uint32_t id = 0;
  int u_projection = -1;
  int u_ambient = -1;
  int u_key = -1;
  int u_to_light = -1;
  int u_texture = -1;
};

/// Compiles and links; throws RenderError with the driver's log on failure.
GlProgram buildProgram(bool textured);

}  // namespace handover::sim::detail
