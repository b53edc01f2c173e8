#include "sim/render/unit_meshes.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/render/box_net.h"

namespace handover::sim::detail {
namespace {

void push(MeshData& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n, float s, float t,
          float w) {
  m.vertices.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {s, t}, w});
}

MeshData makeBox(TextureLayout layout) {
  MeshData m;
  struct Face {
    Eigen::Vector3f normal, up;
  };
  const Face faces[] = {{{1, 0, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}},
                        {{0, -1, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}},  {{0, 0, -1}, {1, 0, 0}}};
  for (const Face& f : faces) {
    // right × up = outward normal, so the image reads unmirrored from outside.
    const Eigen::Vector3f right = f.up.cross(f.normal);
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // (right, up), CCW.
    Eigen::Vector2f origin(0.0f, 0.0f);
    float cell = 1.0f;
    if (layout == TextureLayout::BoxNet) {
      int axis = 0;
      f.normal.cwiseAbs().maxCoeff(&axis);
      origin = boxNetCellOrigin(axis);
      cell = kBoxNetCell;
    }
    for (const auto& c : corners) {
      const Eigen::Vector3f p = f.normal + c[0] * right + c[1] * f.up;
      push(m, p, f.normal, origin.x() + cell * 0.5f * (c[0] + 1.0f),
           origin.y() + cell * 0.5f * (1.0f - c[1]), 1.0f);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
      m.indices.push_back(base + i);
  }
  return m;
}

// Longitude θ ∈ [-π, π] about z maps to s = 0.5 + θ/2π: the texture centre faces +x and the
// image runs left-to-right as seen from outside.
float longitudeToS(float theta) {
  return 0.5f + theta / (2.0f * std::numbers::pi_v<float>);
}

MeshData makeSphere(int slices) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  const int stacks = slices / 2;
  for (int i = 0; i <= stacks; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(stacks);
    const float polar = t * pi;
    for (int j = 0; j <= slices; ++j) {  // Seam column duplicated for s = 0 and s = 1.
      const float theta = -pi + 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      const Eigen::Vector3f p{std::sin(polar) * std::cos(theta), std::sin(polar) * std::sin(theta),
                              std::cos(polar)};
      push(m, p, p, longitudeToS(theta), t, 1.0f);
    }
  }
  const auto n_slices = static_cast<std::uint32_t>(slices),
             n_stacks = static_cast<std::uint32_t>(stacks);
  const std::uint32_t row = n_slices + 1;
  for (std::uint32_t i = 0; i < n_stacks; ++i) {
    for (std::uint32_t j = 0; j < n_slices; ++j) {
      const std::uint32_t a = i * row + j, b = a + row;  // a above b; j grows with θ.
      if (i != 0)
        m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (i + 1 != n_stacks)
        m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  return m;
}

MeshData makeCylinder(int segments) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  const auto n_segments = static_cast<std::uint32_t>(segments);
  for (int j = 0; j <= segments; ++j) {
    const float theta = -pi + 2.0f * pi * static_cast<float>(j) / static_cast<float>(segments);
    const Eigen::Vector3f n{std::cos(theta), std::sin(theta), 0.0f};
    push(m, n + Eigen::Vector3f::UnitZ(), n, longitudeToS(theta), 0.0f, 1.0f);
    push(m, n - Eigen::Vector3f::UnitZ(), n, longitudeToS(theta), 1.0f, 1.0f);
  }
  for (std::uint32_t j = 0; j < n_segments; ++j) {
    const std::uint32_t top = 2 * j, bottom = top + 1;
    m.indices.insert(m.indices.end(), {top, bottom, bottom + 2, top, bottom + 2, top + 2});
  }
  for (const float side : {1.0f, -1.0f}) {  // Caps: plain albedo (texture weight 0).
    const Eigen::Vector3f n{0.0f, 0.0f, side};
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    push(m, n, n, 0.5f, 0.5f, 0.0f);
    for (int j = 0; j < segments; ++j) {
      const float theta = 2.0f * pi * static_cast<float>(j) / static_cast<float>(segments);
      push(m, {std::cos(theta), std::sin(theta), side}, n, 0.5f, 0.5f, 0.0f);
    }
    for (std::uint32_t j = 0; j < n_segments; ++j) {
      const std::uint32_t a = centre + 1 + j, b = centre + 1 + (j + 1) % n_segments;
      if (side > 0)
        m.indices.insert(m.indices.end(), {centre, a, b});
      else
        m.indices.insert(m.indices.end(), {centre, b, a});
    }
  }
  return m;
}

}  // namespace

MeshData makeUnitMesh(MeshShape shape, int segments, TextureLayout layout) {
  segments = std::max(segments, 4);
  switch (shape) {
    case MeshShape::Box:
      return makeBox(layout);
    case MeshShape::Sphere:
      return makeSphere(segments + segments % 2);  // Even: as many stacks above as below.
    case MeshShape::Cylinder:
      return makeCylinder(segments);
  }
  return makeBox(layout);
}

}  // namespace handover::sim::detail
