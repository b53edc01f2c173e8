#pragma once
// Headless off-screen RGB-D renderer of the simulated cameras (OpenGL 4.5 core on EGL/llvmpipe).
//
// Projection is the exact pinhole of CameraIntrinsics in OpenCV's pixel convention: integer
// (u, v) is the *centre* of pixel column u / row v, so a camera-frame point p shows in the pixel
// round(K.project(p)) — column floor(u + 0.5), row floor(v + 0.5). Row 0 of the output is the
// image top (v = 0); nothing is mirrored.

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <span>

#include "engine/robot/camera_intrinsics.h"
#include "sim/render/draw_item.h"
#include "sim/render/lighting.h"
#include "sim/render/render_error.h"

namespace handover::sim {

class Renderer {
 public:
  static constexpr double kNearM = 0.05;    ///< Nearer surfaces are clipped away.
  static constexpr double kFarM = 10.0;     ///< Farther surfaces are not drawn (depth 0).
  /// Textures are resampled to this square size: a box net's cell (box_net.h) is then 512 px for
  /// faces of up to 0.3 m, 1700 px/m, finer than the camera sees a face from 0.3 m (1750 px/m).
  static constexpr int kTextureSize = 1024;

  /// Creates the EGL context and frame buffers for images up to max_width × max_height.
  /// Throws RenderError. Use from the thread that created it.
  explicit Renderer(int max_width = 640, int max_height = 480);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// CV_8UC3 BGR of any size; returns the id for Material::texture. Mipmapped, repeat-wrapped.
  /// Throws RenderError for an empty image or another type.
  int addTexture(const cv::Mat& bgr);
  int textureCount() const;

  /// Draws items seen from T_world_camera (optical frame: z forward, x right, y down).
  /// bgr_out: CV_8UC3 K.height × K.width; depth_out: CV_32FC1 metres along the optical axis,
  /// 0 where nothing was drawn. Both are reused when already of that size and type, so a loop
  /// does not allocate. Items with visible = false are skipped; visible_in_depth = false items
  /// show in colour (over what lies behind them) but leave the depth of what lies behind.
  void render(std::span<const DrawItem> items, const CameraIntrinsics& K,
              const Eigen::Isometry3d& T_world_camera, const Lighting& light, cv::Mat& bgr_out,
              cv::Mat& depth_out);

  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string rendererName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handover::sim
