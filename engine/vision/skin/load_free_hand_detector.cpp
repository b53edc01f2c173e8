#include "engine/vision/skin/load_free_hand_detector.h"

#include <opencv2/imgproc.hpp>

#include "engine/vision/frame_check.h"
#include "engine/vision/skin/hand_point.h"

namespace handover::vision {

namespace {

FaceParams slowed(FaceParams face, double period_s) {
  face.period_s = period_s;
  return face;
}

}  // namespace

LoadFreeHandDetector::LoadFreeHandDetector(const LoadFreeHandParams& params) : params_(params) {
  if (params.use_face) {
    face_ = std::make_unique<FaceSkinModel>(slowed(params.skin.face, params.face_period_s),
                                            params.skin.adapt);
  }
  kernel3_ = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
}

void LoadFreeHandDetector::reset() {
  if (face_)
    face_->reset();
  clock_.reset();
  out_ = {};
}

const HandDetection& LoadFreeHandDetector::detect(const RgbdFrame& frame) {
  out_.packet = {};
  out_.reason.clear();
  out_.stamp_s = frame.stamp_s;
  out_.centre_px = {-1.0, -1.0};
  out_.roi = {};
  out_.face_detector_ran = false;
  out_.packet.time_dif_s = clock_.tick(frame.stamp_s);
  if (std::string bad = prepareFrame(frame, FrameNeeds::RgbAndDepth, depth_); !bad.empty()) {
    out_.packet.status = VisionStatus::InvalidInput;
    out_.reason = std::move(bad);
    return out_;
  }
  out_.hand_mask.create(depth_.size());
  out_.hand_mask.setTo(0);
  // The nearest skin-coloured region first; when it is not a hand, the next one behind it.
  double beyond_m = 0.0;
  for (int attempt = 0; attempt < params_.max_regions_tried; ++attempt) {
    if (find(frame, beyond_m) || out_.roi.area() == 0)
      break;
    beyond_m = foreground_.region().z_front_m + params_.skin.foreground.band_m;
  }
  out_.skin = face_ ? face_->range() : generalSkinRange();
  return out_;
}

bool LoadFreeHandDetector::find(const RgbdFrame& frame, double beyond_m) {
  const SkinParams& sp = params_.skin;
  const SkinRange range = face_ ? face_->range() : generalSkinRange();
  const NearRegion& near = foreground_.find(depth_, frame.bgr, range, sp.foreground, beyond_m);
  if (!near.found) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = near.reason;
    out_.roi = {};
    return false;
  }
  out_.roi = near.roi;
  if (face_) {
    const double adapted_at = face_->range().updated_at_s;
    out_.face_detector_ran =
        face_->update(frame.bgr, depth_, frame.intrinsics, near.roi, near.z_front_m, frame.stamp_s);
    if (face_->range().updated_at_s != adapted_at)
      foreground_.reskin(face_->range());
  }
  const cv::Rect r = near.roi;
  cv::Mat1b skin = out_.hand_mask(r);
  cv::morphologyEx(foreground_.skinMask()(r), skin, cv::MORPH_OPEN, kernel3_);
  // 002: the palm is the largest skin area (the face is behind the near band, and excluded
  // explicitly when the face detector has placed it).
  if (face_ && face_->faceSeen()) {
    const cv::Rect face_in_roi = face_->face() & r;
    if (face_in_roi.area() > 0)
      skin(face_in_roi - r.tl()).setTo(0);
  }
  labels_.create(depth_.size());
  cv::Mat1i labels = labels_(r);
  const int n = cv::connectedComponentsWithStats(skin, labels, stats_, centroids_, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (stats_.at<int>(i, cv::CC_STAT_AREA) > stats_.at<int>(best, cv::CC_STAT_AREA) || best == 0)
      best = i;
  }
  if (best == 0 || stats_.at<int>(best, cv::CC_STAT_AREA) < sp.min_hand_px) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "no skin-coloured hand in the foreground (gloves, or too dark?)";
    out_.hand_mask.setTo(0);
    return false;
  }
  const double extent_m = std::max(stats_.at<int>(best, cv::CC_STAT_WIDTH) / frame.intrinsics.fx,
                                   stats_.at<int>(best, cv::CC_STAT_HEIGHT) / frame.intrinsics.fy) *
                          near.z_front_m;
  if (extent_m > sp.max_hand_extent_m) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "skin-coloured area too large for a hand: skin colour is unreliable here";
    out_.hand_mask.setTo(0);
    return false;
  }
  cv::compare(labels, best, skin, cv::CMP_EQ);
  const HandPoint hp = handMiddlePoint(skin, depth_(r), r.tl(), frame.intrinsics, depths_);
  if (!hp.valid) {
    out_.packet.status = VisionStatus::Lost;
    out_.reason = "the hand has no depth";
    out_.hand_mask.setTo(0);
    return false;
  }
  out_.centre_px = hp.centre_px;
  out_.packet.p_camera_target = hp.p_camera;
  out_.packet.status = VisionStatus::HandOnly;
  out_.reason.clear();
  return true;
}

}  // namespace handover::vision
