#pragma once
// Validation of incoming frames: every detector calls this first, so bad input becomes an
// InvalidInput result with a reason, never a crash or a silent wrong answer.

#include <opencv2/core.hpp>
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

}  // namespace handover::vision
