// Cost of one simulated Kinect frame: 640×480 RGB + depth rendered and read back, the Kinect
// depth model, and the 320×240 case. Prints medians and p90 over many frames.
// Run pinned as the simulation runs: `taskset -c 0 ./bench_render` (optionally LP_NUM_THREADS=1).

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "engine/robot/depth_io.h"
#include "sim/render/kinect_model.h"
#include "sim/render/renderer.h"
#include "sim/render/textures.h"

using handover::CameraIntrinsics;
using namespace handover;
using namespace handover::sim;

namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

DrawItem item(MeshShape shape, const Eigen::Isometry3d& T, const Eigen::Vector3d& scale,
              const Eigen::Vector3f& albedo, int texture = -1) {
  DrawItem d;
  d.shape = shape;
  d.T_world_body = T;
  d.scale = scale;
  d.material.albedo_rgb = albedo;
  d.material.texture = texture;
  return d;
}

/// A handover cell: room, table, clutter of textured objects, a person, the arm.
std::vector<DrawItem> makeScene(Renderer& r) {
  std::vector<int> tex;
  for (std::uint64_t s = 1; s <= 4; ++s)
    tex.push_back(r.addTexture(makePatternTexture(s)));
  std::vector<DrawItem> items;
  const Eigen::Vector3f grey{0.6f, 0.6f, 0.6f};
  items.push_back(item(MeshShape::Box, pose(2.0, 0, -0.01), {3, 3, 0.01}, {0.5f, 0.45f, 0.4f}));
  items.push_back(item(MeshShape::Box, pose(4.0, 0, 1.5), {0.01, 3, 1.5}, {0.8f, 0.8f, 0.75f}));
  items.push_back(item(MeshShape::Box, pose(2.0, 2.5, 1.5), {3, 0.01, 1.5}, {0.7f, 0.75f, 0.8f}));
  items.push_back(item(MeshShape::Box, pose(1.2, 0, 0.72), {0.4, 0.7, 0.02}, {0.55f, 0.35f, 0.2f}));
  for (int i = 0; i < 4; ++i) {  // Table legs.
    items.push_back(item(MeshShape::Cylinder,
                         pose(0.85 + 0.7 * (i % 2), -0.6 + 1.2 * (i / 2), 0.35),
                         {0.025, 0.025, 0.35}, grey));
  }
  for (int i = 0; i < 24; ++i) {  // Clutter on the table.
    const double x = 1.0 + 0.08 * (i % 5), y = -0.55 + 0.05 * i;
    items.push_back(item(MeshShape::Box, pose(x, y, 0.78, 0.3 * i), {0.03, 0.04, 0.04},
                         {0.9f, 0.9f, 0.9f}, tex[static_cast<std::size_t>(i % 4)]));
  }
  for (int i = 0; i < 12; ++i) {
    items.push_back(item(MeshShape::Cylinder, pose(1.35, -0.5 + 0.09 * i, 0.8), {0.03, 0.03, 0.06},
                         {0.2f + 0.05f * i, 0.4f, 0.7f}, i % 3 == 0 ? tex[0] : -1));
  }
  for (int i = 0; i < 4; ++i) {
    items.push_back(item(MeshShape::Sphere, pose(0.95, -0.3 + 0.2 * i, 0.78), {0.035, 0.035, 0.035},
                         {0.9f, 0.3f, 0.2f}, tex[2]));
  }
  // Person across the table: head, torso, arms.
  items.push_back(
      item(MeshShape::Sphere, pose(1.9, 0, 1.6), {0.09, 0.08, 0.11}, {0.95f, 0.8f, 0.7f}));
  items.push_back(
      item(MeshShape::Cylinder, pose(1.9, 0, 1.15), {0.18, 0.18, 0.3}, {0.2f, 0.3f, 0.6f}));
  for (int s : {-1, 1}) {
    items.push_back(item(MeshShape::Cylinder, pose(1.75, 0.22 * s, 1.1), {0.04, 0.04, 0.25},
                         {0.2f, 0.3f, 0.6f}));
  }
  // Robot arm: base, links, gripper.
  items.push_back(item(MeshShape::Cylinder, pose(0.5, 0, 0.8), {0.08, 0.08, 0.08}, grey));
  for (int i = 0; i < 4; ++i) {
    items.push_back(item(MeshShape::Box, pose(0.55 + 0.1 * i, 0.05, 0.95 + 0.05 * i, 0.4),
                         {0.05, 0.04, 0.1}, {0.85f, 0.85f, 0.85f}));
  }
  items.push_back(item(MeshShape::Sphere, pose(0.95, 0.05, 1.15), {0.05, 0.05, 0.05}, grey));
  return items;
}

std::size_t triangleCount(const std::vector<DrawItem>& items) {
  std::size_t n = 0;
  for (const DrawItem& d : items) {
    n += d.shape == MeshShape::Box ? 12u : d.shape == MeshShape::Cylinder ? 96u : 528u;
  }
  return n;
}

struct Stats {
  double median_ms, p90_ms;
  double cpu_ms;  ///< Process CPU time per frame, all threads: robust to other load on the box.
};

double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

Stats timeIt(int frames, const std::function<void(int)>& f) {
  for (int i = 0; i < 10; ++i)
    f(i);  // Warm-up: shader JIT, first-touch of buffers.
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(frames));
  const double cpu0 = cpuMs();
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f(i);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const double cpu = (cpuMs() - cpu0) / frames;
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[ms.size() * 9 / 10], cpu};
}

}  // namespace

int main() {
  cpu_set_t set;
  CPU_ZERO(&set);
  sched_getaffinity(0, sizeof set, &set);
  const char* lp = std::getenv("LP_NUM_THREADS");
  Renderer renderer(640, 480);
  const std::vector<DrawItem> items = makeScene(renderer);
  std::printf("renderer: %s\n", renderer.rendererName().c_str());
  std::printf("llvmpipe threads: %s (CPUs in affinity mask: %d)\n",
              lp ? lp : "default = CPUs Mesa detects", CPU_COUNT(&set));
  std::printf(
      "scene: %zu items, %zu triangles at full tessellation (LOD draws fewer), %d textures\n",
      items.size(), triangleCount(items), renderer.textureCount());

  CameraIntrinsics K;  // Kinect 640×480.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  // Camera 0.3 m behind the arm base at 1.4 m, looking along +x and 30° down.
  Eigen::Matrix3d R_world_optical;
  R_world_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_world_camera.linear() =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_world_optical;
  T_world_camera.translation() = Eigen::Vector3d(0.2, 0, 1.4);
  const Lighting light = lightingFor(LightingPreset::Normal);

  cv::Mat bgr, depth, noisy;
  const int frames = 200;
  const Stats full =
      timeIt(frames, [&](int) { renderer.render(items, K, T_world_camera, light, bgr, depth); });
  if (const char* dir = std::getenv("HANDOVER_BENCH_DUMP")) {  // Look at what was timed.
    cv::Mat depth_vis;
    colourMapDepth(depth, depth_vis);
    cv::imwrite(std::string(dir) + "/bench_bgr.png", bgr);
    cv::imwrite(std::string(dir) + "/bench_depth.png", depth_vis);
  }
  std::printf("640x480 RGB+depth render+readback: median %.2f ms, p90 %.2f ms, CPU %.2f ms\n",
              full.median_ms, full.p90_ms, full.cpu_ms);

  const Stats empty =
      timeIt(frames, [&](int) { renderer.render({}, K, T_world_camera, light, bgr, depth); });
  std::printf("640x480 empty scene (clear + read-back only): median %.2f ms, CPU %.2f ms\n",
              empty.median_ms, empty.cpu_ms);
  renderer.render(items, K, T_world_camera, light, bgr, depth);

  const KinectDepthModel kinect(42);
  const Stats model =
      timeIt(frames, [&](int i) { kinect.apply(depth, noisy, static_cast<std::uint64_t>(i)); });
  std::printf("Kinect depth model 640x480: median %.2f ms, p90 %.2f ms, CPU %.2f ms\n",
              model.median_ms, model.p90_ms, model.cpu_ms);
  const RgbNoiseModel rgb_noise(42);
  const Stats rgb =
      timeIt(frames, [&](int i) { rgb_noise.apply(bgr, static_cast<std::uint64_t>(i)); });
  std::printf("RGB noise model 640x480: median %.2f ms, p90 %.2f ms, CPU %.2f ms\n", rgb.median_ms,
              rgb.p90_ms, rgb.cpu_ms);

  CameraIntrinsics half;
  half.width = 320;
  half.height = 240;
  half.fx = K.fx / 2;
  half.fy = K.fy / 2;
  half.cx = (K.cx + 0.5) / 2 - 0.5;
  half.cy = (K.cy + 0.5) / 2 - 0.5;
  cv::Mat bgr_half, depth_half;
  const Stats small = timeIt(frames, [&](int) {
    renderer.render(items, half, T_world_camera, light, bgr_half, depth_half);
  });
  std::printf("320x240 RGB+depth render+readback: median %.2f ms, p90 %.2f ms, CPU %.2f ms\n",
              small.median_ms, small.p90_ms, small.cpu_ms);
  return 0;
}
