#pragma once
// 003 §III-B.2: an RBF-kernel SVM over the held-object box's features (48 colour bins + the
// box height) that tells what the hand holds, or that it is empty. The model is an OpenCV SVM
// file plus a small sidecar naming the classes (see sidecarPath()).

#include <filesystem>
#include <opencv2/ml.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/vision/herb/held_object_box.h"

namespace handover::vision::herb {

/// The class of a hand that holds nothing.
inline constexpr std::string_view kEmptyHandClass = "empty-hand";

struct SvmTrainOptions {
  bool use_height = true;  ///< 003 Table I: 48 colour features, or 48 + height.
  bool auto_tune = true;   ///< Grid search of C and γ by k-fold cross-validation (trainAuto).
  int k_fold = 5;
  double C = 10.0;  ///< Used when not auto-tuned.
  double gamma = 1.0;
};

struct HeldObjectPrediction {
  int class_index = -1;
  std::string label;     ///< A class name; kEmptyHandClass for an empty hand.
  bool holding = false;  ///< Anything but the empty hand.
};

class HeldObjectClassifier {
 public:
  /// The height feature enters the SVM multiplied by this (1/m): 20 cm becomes 1, the scale
  /// of a histogram bin, so neither drowns the other in the RBF distance.
  static constexpr double kHeightScale = 5.0;

  /// Reads a model and its sidecar. Throws std::runtime_error naming the file that is missing,
  /// unreadable or inconsistent.
  static HeldObjectClassifier load(const std::filesystem::path& model_file);
  /// `features`: one row of kHeldObjectFeatures values per sample (HeldObjectFeatures order);
  /// `labels`: indices into `class_names`.
  static HeldObjectClassifier train(const cv::Mat1f& features, const std::vector<int>& labels,
                                    const std::vector<std::string>& class_names,
                                    const SvmTrainOptions& options = {});
  /// k-fold cross-validated accuracy of an SVM with fixed C and γ on these samples (folds are
  /// contiguous blocks of rows: keep one scene's samples together).
  static double crossValidate(const cv::Mat1f& features, const std::vector<int>& labels,
                              int class_count, const SvmTrainOptions& options);

  /// Writes the model and its sidecar; throws std::runtime_error naming the file on failure.
  void save(const std::filesystem::path& model_file) const;
  HeldObjectPrediction predict(const HeldObjectFeatures& features) const;
  /// Fraction of rows predicted as their label.
  double accuracy(const cv::Mat1f& features, const std::vector<int>& labels) const;

  const std::vector<std::string>& classNames() const { return names_; }
  bool usesHeight() const { return use_height_; }
  double C() const { return svm_->getC(); }
  double gamma() const { return svm_->getGamma(); }

  /// "dir/held_object_svm.yml.gz" → "dir/held_object_svm.classes.txt".
  static std::filesystem::path sidecarPath(const std::filesystem::path& model_file);

 private:
  HeldObjectClassifier() = default;
  int predictRow(const float* values) const;

  cv::Ptr<cv::ml::SVM> svm_;
  std::vector<std::string> names_;
  bool use_height_ = true;
  mutable cv::Mat1f row_;  // the SVM's input, reused
};

/// The SVM's input row for 49 feature values (height scaled; dropped unless `use_height`).
void svmInput(const float* values, bool use_height, float* out);
inline int svmInputSize(bool use_height) {
  return use_height ? kHeldObjectFeatures : kColourFeatures;
}

}  // namespace handover::vision::herb
