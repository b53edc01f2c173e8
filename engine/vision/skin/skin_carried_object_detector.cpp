#include "engine/vision/skin/skin_carried_object_detector.h"

#include <opencv2/imgproc.hpp>

#include "engine/vision/frame_check.h"
#include "engine/vision/skin/hand_point.h"

namespace handover::vision {

SkinCarriedObjectDetector::SkinCarriedObjectDetector(const SkinParams& params)
    : params_(params), face_(params.face, params.adapt) {
  kernel3_ = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  kernel5_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
}

void SkinCarriedObjectDetector::reset() {
  face_.reset();
  clock_.reset();
  out_ = {};
}

void SkinCarriedObjectDetector::finishInvalid(const std::string& reason) {
  out_.packet.status = VisionStatus::InvalidInput;
  out_.reason = reason;
}

const CarriedObjectDetection& SkinCarriedObjectDetector::detect(const RgbdFrame& frame) {
  out_.packet = {};
  out_.reason.clear();
  out_.stamp_s = frame.stamp_s;
  out_.grasp = {};
  out_.roi = {};
  out_.z_front_m = 0.0;
  out_.face_seen = false;
  out_.face_detector_ran = false;
  out_.skin = face_.range();
  out_.mean_value = 0.0;
  out_.packet.time_dif_s = clock_.tick(frame.stamp_s);
  if (const std::string bad = prepareFrame(frame, FrameNeeds::RgbAndDepth, depth_); !bad.empty()) {
    finishInvalid(bad);
    return out_;
  }
  out_.object_mask.create(depth_.size());
  out_.hand_mask.create(depth_.size());
  out_.object_mask.setTo(0);
  out_.hand_mask.setTo(0);
  segment(frame);
  out_.face_px = face_.face();
  return out_;
}

void SkinCarriedObjectDetector::segment(const RgbdFrame& frame) {
  const CameraIntrinsics& K = frame.intrinsics;
  const NearRegion& near = foreground_.find(depth_, frame.bgr, face_.range(), params_.foreground);
  if (!near.found) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = near.reason;
    return;
  }
  out_.roi = near.roi;
  out_.z_front_m = near.z_front_m;
  const double adapted_at = face_.range().updated_at_s;
  out_.face_detector_ran =
      face_.update(frame.bgr, depth_, K, near.roi, near.z_front_m, frame.stamp_s);
  out_.face_seen = out_.face_detector_ran && face_.faceSeen();
  out_.skin = face_.range();
  if (face_.range().updated_at_s != adapted_at)
    foreground_.reskin(out_.skin);
  const cv::Rect r = near.roi;
  if (out_.skin.adapted() && recentreSkinRange(foreground_.hsv()(r), foreground_.nearMask()(r),
                                               params_.adapt, mode_ws_, out_.skin))
    foreground_.reskin(out_.skin);

  const cv::Mat1b near_r = foreground_.nearMask()(r);
  out_.mean_value = cv::mean(foreground_.hsv()(r), near_r)[2];
  if (out_.mean_value < params_.min_mean_value) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "too dark for skin colour: mean brightness " +
                  std::to_string(static_cast<int>(out_.mean_value)) + " < " +
                  std::to_string(static_cast<int>(params_.min_mean_value));
    return;
  }

  // The hand: skin ∧ near, cleaned (000 §3A: "segment the human hand … using skin color mask").
  cv::Mat1b hand = out_.hand_mask(r);
  cv::morphologyEx(foreground_.skinMask()(r), hand, cv::MORPH_OPEN, kernel3_);
  cv::morphologyEx(hand, hand, cv::MORPH_CLOSE, kernel5_);
  cv::bitwise_and(hand, near_r, hand);
  const int hand_px = cv::countNonZero(hand);
  non_skin_.create(depth_.size());
  hand_near_.create(depth_.size());
  labels_.create(depth_.size());
  if (hand_px < params_.min_hand_px) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason =
        "no skin-coloured hand in the foreground (" + std::to_string(hand_px) + " px; gloves?)";
    out_.hand_mask.setTo(0);
    return;
  }

  // A real hand is skin almost everywhere inside its cleaned outline; speckle that morphology
  // merged into a blob (a shirt under a warm lamp) is not.
  cv::bitwise_and(hand, foreground_.skinMask()(r), hand_near_(r));
  const double solid = static_cast<double>(cv::countNonZero(hand_near_(r))) / hand_px;
  if (solid < params_.min_hand_solidity) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "skin mask is fragmented (" + std::to_string(static_cast<int>(solid * 100)) +
                  " % solid): skin colour is unreliable here (lighting?)";
    out_.hand_mask.setTo(0);
    return;
  }
  const cv::Rect hand_box = cv::boundingRect(hand);
  const double extent_m = std::max(hand_box.width / K.fx, hand_box.height / K.fy) * near.z_front_m;
  if (extent_m > params_.max_hand_extent_m) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "skin-coloured area of " + std::to_string(extent_m).substr(0, 4) +
                  " m is too large for a hand: skin colour is unreliable here (lighting?)";
    out_.hand_mask.setTo(0);
    return;
  }

  // The object: the near, non-skin components that adjoin the hand at the hand's depth.
  cv::Mat1b non_skin = non_skin_(r);
  cv::Mat1b hand_near = hand_near_(r);
  cv::Mat1i labels = labels_(r);
  cv::bitwise_not(hand, non_skin);
  cv::bitwise_and(non_skin, near_r, non_skin);
  // Slivers along the hand's outline (shading between fingers, mixed edge pixels) are not
  // the object.
  cv::morphologyEx(non_skin, non_skin, cv::MORPH_OPEN, kernel5_);
  cv::dilate(hand, hand_near, kernel5_);
  const int n = cv::connectedComponentsWithStats(non_skin, labels, stats_, centroids_, 8, CV_32S);
  touch_per_label_.assign(n, 0);
  depth_n_per_label_.assign(n, 0);
  depth_sum_per_label_.assign(n, 0.0);
  const cv::Mat1f depth_r = depth_(r);
  for (int v = 0; v < r.height; ++v) {
    const int* l = labels[v];
    const unsigned char* h = hand_near[v];
    const float* z = depth_r[v];
    for (int u = 0; u < r.width; ++u) {
      if (l[u] == 0)
        continue;
      touch_per_label_[l[u]] += h[u] != 0;
      if (z[u] > 0.0f) {
        ++depth_n_per_label_[l[u]];
        depth_sum_per_label_[l[u]] += z[u];
      }
    }
  }
  cv::Mat1b object = out_.object_mask(r);
  accepted_.assign(n, 0);
  int object_px = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    if (area < params_.min_object_px || touch_per_label_[i] == 0 || depth_n_per_label_[i] == 0)
      continue;
    const double z = depth_sum_per_label_[i] / depth_n_per_label_[i];
    if (z > near.z_front_m + params_.object_depth_tolerance_m)
      continue;  // behind the hand: sleeve, body
    accepted_[i] = 1;
    object_px += area;
  }
  if (object_px > 0) {
    // A hand holds its object with fingers around it: the skin reaches at least as near as the
    // object's middle. An object (or a glove) far in front of the nearest skin is not held by
    // that skin — a gloved hand with its bare forearm behind.
    double z_sum = 0.0;
    int z_n = 0;
    for (int i = 1; i < n; ++i) {
      if (accepted_[i]) {
        z_sum += depth_sum_per_label_[i];
        z_n += depth_n_per_label_[i];
      }
    }
    const double ahead_m = near.z_front_m - z_sum / z_n;
    if (ahead_m > params_.max_object_ahead_of_skin_m) {
      out_.packet.status = VisionStatus::Lost;
      out_.reason = "the nearest part of the hand is not skin-coloured (" +
                    std::to_string(static_cast<int>(ahead_m * 100)) +
                    " cm in front of the skin): a gloved hand?";
      out_.hand_mask.setTo(0);
      return;
    }
  }
  if (object_px == 0) {
    HandPoint hp = handMiddlePoint(hand, depth_r, r.tl(), K, grasp_ws_.depths);
    out_.packet.status = hp.valid ? VisionStatus::HandOnly : VisionStatus::Lost;
    out_.packet.p_camera_target = hp.p_camera;
    if (!hp.valid)
      out_.reason = "the hand has no depth";
    return;
  }
  for (int v = 0; v < r.height; ++v) {
    const int* l = labels[v];
    unsigned char* o = object[v];
    for (int u = 0; u < r.width; ++u)
      o[u] = accepted_[l[u]] ? 255 : 0;
  }
  // 000 Eq. 4–5: graspability and the tracking point of the segmented object.
  // Depth only from the object's inside: its outline's pixels mix with the fingers and the
  // background (the Kinect's worst), and Eq. 5's nearest point would pick them.
  object_depth_.create(depth_.size());
  object_depth_.setTo(0.0f);
  cv::erode(object, object_core_, kernel3_);
  depth_r.copyTo(object_depth_(r), object_core_);
  out_.grasp = measureGraspArea(out_.object_mask, object_depth_, K, params_.gripper, grasp_ws_);
  out_.packet.status = VisionStatus::ObjectSegmented;
  if (out_.grasp.band_px.area() > 0) {
    out_.packet.p_camera_target = out_.grasp.p_camera_tracking;
  } else {
    // No row fits between the fingers: still the object, pointed at by its middle.
    const HandPoint mid = handMiddlePoint(object, depth_r, r.tl(), K, grasp_ws_.depths);
    out_.packet.p_camera_target = mid.p_camera;
    out_.reason = "object wider than the gripper everywhere: not graspable";
  }
}

}  // namespace handover::vision
