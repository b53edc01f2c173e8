#include "sim/render/renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/render/egl_context.h"
#include "sim/render/gl_program.h"
#include "sim/render/unit_meshes.h"

namespace handover::sim {
namespace {

// Spheres and cylinders come in several tessellations; each item gets the coarsest whose
// silhouette (a polygon inscribed in the circle) stays within kMaxSilhouetteErrorPx of the true
// outline. llvmpipe's cost grows with the triangles (setup, and the 4×4 blocks each one touches)
// as much as with the pixels: small round things at full tessellation cost more than the walls.
constexpr std::array<int, 4> kLodSegments = {8, 12, 16, 24};
constexpr int kLodCount = static_cast<int>(kLodSegments.size());
constexpr double kMaxSilhouetteErrorPx = 0.75;
// Box (stretched texture), box (box net), spheres by LOD, cylinders by LOD.
constexpr int kMeshCount = 2 + 2 * kLodCount;
constexpr int kBucketCount = 2 * kMeshCount * 2;  // (depth-visible?, mesh, textured?).

int meshIndex(MeshShape shape, int lod, TextureLayout layout = TextureLayout::Stretched) {
  switch (shape) {
    case MeshShape::Box:
      return layout == TextureLayout::BoxNet ? 1 : 0;
    case MeshShape::Sphere:
      return 2 + lod;
    case MeshShape::Cylinder:
      return 2 + kLodCount + lod;
  }
  return 0;
}

/// Coarsest LOD for a circle of radius_px pixels: r·(1 − cos(π/N)) ≤ the error bound.
int lodFor(double radius_px) {
  for (int l = 0; l + 1 < kLodCount; ++l) {
    const double n = kLodSegments[static_cast<std::size_t>(l)];
    if (radius_px * (1.0 - std::cos(M_PI / n)) <= kMaxSilhouetteErrorPx)
      return l;
  }
  return kLodCount - 1;
}

/// One item as the vertex shader reads it (per-instance attributes, 144 bytes).
struct Instance {
  float model_view[16];     // Column-major, camera frame ← unit body (scale included).
  float normal_matrix[12];  // Three vec4 columns (w unused) of R·S⁻¹.
  float albedo_specular[4];
  float layer;
  float depth_key;  // Camera z of the body origin: sorts front to back so early-z culls.
  float pad[2];
};

struct Mesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
};

void checkGl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    throw RenderError(std::string("GL: error 0x") + [e] {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%x", e);
      return std::string(buf);
    }() + " in " + where);
  }
}

/// Maps the camera frame to clip space so that window x = u + 0.5 and window y = v + 0.5: GL's
/// pixel i covers window [i, i+1), so OpenCV's pixel centre (u, v) lands in pixel (u, v), and
/// GL's bottom row (read back first) is image row 0. That flip makes outward faces clockwise.
/// Depth is reversed (glClipControl zero-to-one): window depth d = A + B/z, 1 at the near plane,
/// 0 at the far one, which keeps float depth precise far out; linearDepth() inverts it.
std::array<float, 16> projection(const CameraIntrinsics& K, double n, double f) {
  const double W = K.width, H = K.height;
  std::array<float, 16> P{};  // Column-major.
  P[0] = static_cast<float>(2.0 * K.fx / W);
  P[5] = static_cast<float>(2.0 * K.fy / H);
  P[8] = static_cast<float>((2.0 * K.cx + 1.0) / W - 1.0);
  P[9] = static_cast<float>((2.0 * K.cy + 1.0) / H - 1.0);
  P[10] = static_cast<float>(-n / (f - n));
  P[11] = 1.0f;
  P[14] = static_cast<float>(n * f / (f - n));
  return P;
}

/// Window depth of projection() (reversed, 0 = nothing drawn) → camera z in place:
/// z = n·f / ((f − n)·d + n). Branch-free so that it vectorises.
void linearDepth(cv::Mat& depth, double n, double f) {
  const auto nf = static_cast<float>(n * f), f_n = static_cast<float>(f - n),
             nn = static_cast<float>(n);
  for (int r = 0; r < depth.rows; ++r) {
    float* d = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const float z = nf / (f_n * d[c] + nn);
      d[c] = d[c] > 0.0f ? z : 0.0f;
    }
  }
}

/// Side planes of the view frustum through the camera centre, inward unit normals.
std::array<Eigen::Vector3d, 4> frustumPlanes(const CameraIntrinsics& K) {
  const double left = (-0.5 - K.cx) / K.fx, right = (K.width - 0.5 - K.cx) / K.fx;
  const double top = (-0.5 - K.cy) / K.fy, bottom = (K.height - 0.5 - K.cy) / K.fy;
  return {Eigen::Vector3d(1, 0, -left).normalized(), Eigen::Vector3d(-1, 0, right).normalized(),
          Eigen::Vector3d(0, 1, -top).normalized(), Eigen::Vector3d(0, -1, bottom).normalized()};
}

}  // namespace

struct Renderer::Impl {
  detail::EglContext context;
  int max_width = 0, max_height = 0;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  std::array<detail::GlProgram, 2> programs;  // [textured]
  std::array<Mesh, kMeshCount> meshes;
  GLuint instance_buffer = 0;
  GLsizeiptr instance_capacity = 0;
  GLuint texture_array = 0;
  int uploaded_textures = 0;
  std::vector<cv::Mat> textures;  // kTextureSize² BGR copies: the array is rebuilt when it grows.
  std::vector<Instance> instances;  // Reused per frame.
  cv::Mat rgba;                     // max_height × max_width read-back staging, CV_8UC4.
  // (depth-visible?, mesh, textured?) buckets: one instanced draw each.
  std::array<std::vector<Instance>, kBucketCount> buckets;
  struct Group {
    int mesh, textured, in_depth;
    std::size_t begin, end;
  };
  std::vector<Group> groups;

  Impl(int w, int h);
  ~Impl();
  void createMesh(int index, const detail::MeshData& data);
  void uploadTextures();
};

Renderer::Impl::Impl(int w, int h) : max_width(w), max_height(h) {
  if (w <= 0 || h <= 0)
    throw RenderError("Renderer: bad maximum size " + std::to_string(w) + "x" + std::to_string(h));
  rgba.create(h, w, CV_8UC4);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  // No MSAA: llvmpipe's cost is per sample, and depth must not blend across edges anyway.
  const auto attach = [&](GLuint& rb, GLenum format, GLenum attachment) {
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
  };
  attach(colour_rb, GL_RGBA8, GL_COLOR_ATTACHMENT0);
  // Float depth, read back and linearised on the CPU: cheaper than writing camera z to a second
  // (R32F) colour attachment per fragment.
  attach(depth_rb, GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("GL: off-screen framebuffer incomplete");
  }
  glDrawBuffer(GL_COLOR_ATTACHMENT0);

  programs = {detail::buildProgram(false), detail::buildProgram(true)};
  glGenBuffers(1, &instance_buffer);
  createMesh(meshIndex(MeshShape::Box, 0), detail::makeUnitMesh(MeshShape::Box, 0));
  createMesh(meshIndex(MeshShape::Box, 0, TextureLayout::BoxNet),
             detail::makeUnitMesh(MeshShape::Box, 0, TextureLayout::BoxNet));
  for (int l = 0; l < kLodCount; ++l) {
    const int n = kLodSegments[static_cast<std::size_t>(l)];
    createMesh(meshIndex(MeshShape::Sphere, l), detail::makeUnitMesh(MeshShape::Sphere, n));
    createMesh(meshIndex(MeshShape::Cylinder, l), detail::makeUnitMesh(MeshShape::Cylinder, n));
  }

  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // Reversed depth: see projection().
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // See projection(): the y flip mirrors the winding.
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  checkGl("Renderer setup");
}

Renderer::Impl::~Impl() {
  context.makeCurrent();
  for (Mesh& m : meshes) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
  }
  glDeleteBuffers(1, &instance_buffer);
  glDeleteTextures(1, &texture_array);
  for (const detail::GlProgram& p : programs)
    glDeleteProgram(p.id);
  glDeleteRenderbuffers(1, &colour_rb);
  glDeleteRenderbuffers(1, &depth_rb);
  glDeleteFramebuffers(1, &fbo);
}

void Renderer::Impl::createMesh(int index, const detail::MeshData& data) {
  Mesh& m = meshes[static_cast<std::size_t>(index)];
  m.index_count = static_cast<GLsizei>(data.indices.size());
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(data.vertices.size() * sizeof(detail::MeshVertex)),
               data.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &m.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  const auto vertex_attr = [](GLuint loc, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, sizeof(detail::MeshVertex),
                          reinterpret_cast<const void*>(offset));
  };
  vertex_attr(detail::kPosition, 3, offsetof(detail::MeshVertex, position));
  vertex_attr(detail::kNormal, 3, offsetof(detail::MeshVertex, normal));
  vertex_attr(detail::kUv, 2, offsetof(detail::MeshVertex, uv));
  vertex_attr(detail::kTextureWeight, 1, offsetof(detail::MeshVertex, texture_weight));

  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer);
  const auto instance_attr = [](GLuint loc, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, sizeof(Instance),
                          reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(loc, 1);
  };
  for (GLuint c = 0; c < 4; ++c) {
    instance_attr(detail::kModelView + c, 4, offsetof(Instance, model_view) + 16 * c);
  }
  for (GLuint c = 0; c < 3; ++c) {
    instance_attr(detail::kNormalMatrix + c, 3, offsetof(Instance, normal_matrix) + 16 * c);
  }
  instance_attr(detail::kAlbedoSpecular, 4, offsetof(Instance, albedo_specular));
  instance_attr(detail::kLayer, 1, offsetof(Instance, layer));
  glBindVertexArray(0);
}

void Renderer::Impl::uploadTextures() {
  const int n = static_cast<int>(textures.size());
  if (n == uploaded_textures)
    return;
  glDeleteTextures(1, &texture_array);
  glGenTextures(1, &texture_array);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_array);
  const int levels = static_cast<int>(std::log2(kTextureSize)) + 1;
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, levels, GL_RGBA8, kTextureSize, kTextureSize, n);
  for (int i = 0; i < n; ++i) {
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, i, kTextureSize, kTextureSize, 1, GL_BGR,
                    GL_UNSIGNED_BYTE, textures[static_cast<std::size_t>(i)].data);
  }
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  // Nearest mip level, bilinear within it: trilinear measured ~0.2 ms dearer per frame.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Sharper by one mip level: a print seen obliquely (a box's side, a label's curve) is blurred
  // by the isotropic level chosen for its foreshortened direction. Not anisotropic filtering:
  // llvmpipe's anisotropic loop was seen to spin for minutes on one frame (a console test, the
  // camera close to a textured object).
  glTexParameterf(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_LOD_BIAS, -1.0f);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  uploaded_textures = n;
  checkGl("texture upload");
}

Renderer::Renderer(int max_width, int max_height)
    : impl_(std::make_unique<Impl>(max_width, max_height)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::addTexture(const cv::Mat& bgr) {
  if (bgr.empty())
    throw RenderError("Renderer::addTexture: empty image");
  if (bgr.type() != CV_8UC3) {
    throw RenderError("Renderer::addTexture: expected CV_8UC3 (BGR), got " +
                      cv::typeToString(bgr.type()));
  }
  cv::Mat resized;
  const bool shrink = bgr.cols > kTextureSize || bgr.rows > kTextureSize;
  cv::resize(bgr, resized, {kTextureSize, kTextureSize}, 0, 0,
             shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  impl_->textures.push_back(resized);
  return static_cast<int>(impl_->textures.size()) - 1;
}

int Renderer::textureCount() const {
  return static_cast<int>(impl_->textures.size());
}

std::string Renderer::rendererName() const {
  impl_->context.makeCurrent();
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name != nullptr ? name : "unknown";
}

void Renderer::render(std::span<const DrawItem> items, const CameraIntrinsics& K,
                      const Eigen::Isometry3d& T_world_camera, const Lighting& light,
                      cv::Mat& bgr_out, cv::Mat& depth_out) {
  Impl& s = *impl_;
  if (K.width <= 0 || K.height <= 0 || K.width > s.max_width || K.height > s.max_height) {
    throw RenderError("Renderer::render: image " + std::to_string(K.width) + "x" +
                      std::to_string(K.height) + " outside 1x1.." + std::to_string(s.max_width) +
                      "x" + std::to_string(s.max_height));
  }
  s.context.makeCurrent();
  s.uploadTextures();

  // Instances in camera coordinates, computed in double: float world matrices lose mm far out.
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  const auto planes = frustumPlanes(K);
  const double focal_px = std::max(K.fx, K.fy);
  s.instances.clear();
  s.groups.clear();
  for (auto& b : s.buckets)
    b.clear();
  for (const DrawItem& item : items) {
    if (!item.visible)
      continue;
    const Eigen::Isometry3d T = T_camera_world * item.T_world_body;
    const Eigen::Vector3d c = T.translation();
    const double radius = item.scale.cwiseAbs().maxCoeff() * std::sqrt(3.0);
    if (c.z() + radius < kNearM || c.z() - radius > kFarM)
      continue;
    if (std::any_of(planes.begin(), planes.end(),
                    [&](const Eigen::Vector3d& p) { return p.dot(c) < -radius; })) {
      continue;
    }
    const int tex = item.material.texture;
    const bool textured = tex >= 0 && tex < static_cast<int>(s.textures.size());
    Instance in{};
    const Eigen::Matrix4f mv =
        (T.matrix() * Eigen::Vector4d(item.scale.x(), item.scale.y(), item.scale.z(), 1.0)
                          .asDiagonal()
                          .toDenseMatrix())
            .cast<float>();
    std::copy(mv.data(), mv.data() + 16, in.model_view);
    const Eigen::Matrix3f nm =
        (T.linear() * item.scale.cwiseInverse().asDiagonal().toDenseMatrix()).cast<float>();
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row)
        in.normal_matrix[4 * col + row] = nm(row, col);
    }
    const Eigen::Vector3f& a = item.material.albedo_rgb;
    in.albedo_specular[0] = a.x();
    in.albedo_specular[1] = a.y();
    in.albedo_specular[2] = a.z();
    in.albedo_specular[3] = item.material.specular;
    in.layer = textured ? static_cast<float>(tex) : 0.0f;
    in.depth_key = static_cast<float>(c.z());
    int lod = 0;
    if (item.shape != MeshShape::Box) {
      // Radius of the round outline over the camera z of the item's nearest bounding-box corner.
      const Eigen::Vector3d s_abs = item.scale.cwiseAbs();
      const double circle_radius =
          item.shape == MeshShape::Cylinder ? std::max(s_abs.x(), s_abs.y()) : s_abs.maxCoeff();
      const double z_near = c.z() - T.linear().row(2).cwiseAbs().dot(s_abs);
      lod = lodFor(focal_px * circle_radius / std::max(z_near, kNearM));
    }
    const int bucket = (item.visible_in_depth ? 0 : 2 * kMeshCount) +
                       meshIndex(item.shape, lod, item.material.layout) * 2 + (textured ? 1 : 0);
    s.buckets[static_cast<std::size_t>(bucket)].push_back(in);
  }
  for (int b = 0; b < kBucketCount; ++b) {  // Opaque first: glass must not hide them in depth.
    auto& v = s.buckets[static_cast<std::size_t>(b)];
    if (v.empty())
      continue;
    std::sort(v.begin(), v.end(),
              [](const Instance& l, const Instance& r) { return l.depth_key < r.depth_key; });
    const std::size_t begin = s.instances.size();
    s.instances.insert(s.instances.end(), v.begin(), v.end());
    s.groups.push_back(
        {(b % (2 * kMeshCount)) / 2, b % 2, b < 2 * kMeshCount ? 1 : 0, begin, s.instances.size()});
  }

  glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
  glViewport(0, 0, K.width, K.height);
  glDepthMask(GL_TRUE);
  const float bg[4] = {light.background_rgb.x(), light.background_rgb.y(), light.background_rgb.z(),
                       1.0f};
  glClearBufferfv(GL_COLOR, 0, bg);
  const float far_depth = 0.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);

  if (!s.instances.empty()) {
    const auto bytes = static_cast<GLsizeiptr>(s.instances.size() * sizeof(Instance));
    glBindBuffer(GL_ARRAY_BUFFER, s.instance_buffer);
    if (bytes > s.instance_capacity) {
      s.instance_capacity = std::max<GLsizeiptr>(bytes, 2 * s.instance_capacity);
      glBufferData(GL_ARRAY_BUFFER, s.instance_capacity, nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, s.instances.data());

    const auto P = projection(K, kNearM, kFarM);
    Eigen::Vector3d to_light = -(T_camera_world.linear() * light.key_direction_world);
    if (to_light.norm() > 0)
      to_light.normalize();
    for (const detail::GlProgram& p : s.programs) {
      glUseProgram(p.id);
      glUniformMatrix4fv(p.u_projection, 1, GL_FALSE, P.data());
      glUniform3f(p.u_ambient, light.ambient_rgb.x(), light.ambient_rgb.y(), light.ambient_rgb.z());
      glUniform3f(p.u_key, light.key_rgb.x(), light.key_rgb.y(), light.key_rgb.z());
      glUniform3f(p.u_to_light, static_cast<float>(to_light.x()), static_cast<float>(to_light.y()),
                  static_cast<float>(to_light.z()));
      if (p.u_texture >= 0)
        glUniform1i(p.u_texture, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, s.texture_array);
    for (const Impl::Group& g : s.groups) {
      if (!g.in_depth)  // Glass: colour only, and it hides nothing drawn after it.
        glDepthMask(GL_FALSE);
      glUseProgram(s.programs[static_cast<std::size_t>(g.textured)].id);
      const Mesh& m = s.meshes[static_cast<std::size_t>(g.mesh)];
      glBindVertexArray(m.vao);
      glDrawElementsInstancedBaseInstance(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr,
                                          static_cast<GLsizei>(g.end - g.begin),
                                          static_cast<GLuint>(g.begin));
    }
    glBindVertexArray(0);
  }

  bgr_out.create(K.height, K.width, CV_8UC3);
  depth_out.create(K.height, K.width, CV_32FC1);
  // RGBA straight from the renderbuffer (Mesa's memcpy path) and OpenCV's SIMD swizzle:
  // ~0.1 ms cheaper than asking glReadPixels for GL_BGR (a per-pixel byte loop in Mesa).
  const cv::Mat rgba = s.rgba(cv::Rect(0, 0, K.width, K.height));
  glPixelStorei(GL_PACK_ROW_LENGTH, s.max_width);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, K.width, K.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::cvtColor(rgba, bgr_out, cv::COLOR_RGBA2BGR);
  // Float window depth straight into depth_out, then camera z in place.
  glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(depth_out.step1()));
  glReadPixels(0, 0, K.width, K.height, GL_DEPTH_COMPONENT, GL_FLOAT, depth_out.data);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  linearDepth(depth_out, kNearM, kFarM);
  checkGl("Renderer::render");
}

}  // namespace handover::sim
