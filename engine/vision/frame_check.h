#pragma once
// Validation of incoming frames: every detector calls this first, so bad input becomes an
// InvalidInput result with a reason, never a crash or a silent wrong answer.

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "engine/robot/rgbd_frame.h"

namespace handover::vision {

enum class FrameNeeds { Rgb, Depth, RgbAndDepth };

/// Empty when the frame has what `needs` asks for; else what is wrong, e.g.
/// "depth is 320x240 but rgb is 640x480". Checks types, sizes, intrinsics size.
std::string checkFrame(const RgbdFrame& frame, FrameNeeds needs);

/// Copies depth into `out` (reused) with NaN, ±inf and negative readings set to 0 ("no
/// reading"), as drivers differ in how they mark holes. Returns the number of valid pixels.
int sanitizeDepth(const cv::Mat& depth_m, cv::Mat1f& out);

/// checkFrame, then — when `needs` includes depth — sanitizeDepth into `depth`: the first step
/// of every detector. Empty when the frame is usable; else the reason, which includes a depth
/// image without a single valid reading.
std::string prepareFrame(const RgbdFrame& frame, FrameNeeds needs, cv::Mat1f& depth);

/// time_dif of the packet (000 Eq. 1): the time since the previous frame the detector was given,
/// usable or not — a controller receives a packet for every frame. 0 for the first frame.
class FrameClock {
 public:
  double tick(double stamp_s) {
    const double dt = last_s_ ? stamp_s - *last_s_ : 0.0;
    last_s_ = stamp_s;
    return dt;
  }
  void reset() { last_s_.reset(); }

 private:
  std::optional<double> last_s_;
};

}  // namespace handover::vision
