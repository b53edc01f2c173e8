#include "engine/vision/herb/held_object_classifier.h"

#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace handover::vision::herb {
namespace {

constexpr std::string_view kSidecarMagic = "handover-held-object-svm";
constexpr int kSidecarVersion = 1;

cv::Mat1f svmRows(const cv::Mat1f& features, bool use_height) {
  cv::Mat1f rows(features.rows, svmInputSize(use_height));
  for (int i = 0; i < features.rows; ++i)
    svmInput(features[i], use_height, rows[i]);
  return rows;
}

cv::Ptr<cv::ml::SVM> makeSvm(double C, double gamma) {
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);  // 003: RBF kernel
  svm->setC(C);
  svm->setGamma(gamma);
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-6));
  return svm;
}

void checkTrainingSet(const cv::Mat1f& features, const std::vector<int>& labels, int class_count) {
  if (features.cols != kHeldObjectFeatures)
    throw std::invalid_argument("held-object features need " + std::to_string(kHeldObjectFeatures) +
                                " columns");
  if (features.rows != static_cast<int>(labels.size()) || features.rows < 2)
    throw std::invalid_argument("held-object training needs one label per row, 2 rows or more");
  for (int l : labels) {
    if (l < 0 || l >= class_count)
      throw std::invalid_argument("held-object label " + std::to_string(l) + " has no class");
  }
}

}  // namespace

void svmInput(const float* values, bool use_height, float* out) {
  std::copy(values, values + kColourFeatures, out);
  if (use_height)
    out[kColourFeatures] =
        static_cast<float>(values[kColourFeatures] * HeldObjectClassifier::kHeightScale);
}

std::filesystem::path HeldObjectClassifier::sidecarPath(const std::filesystem::path& model_file) {
  std::string name = model_file.filename().string();
  for (std::string_view ext : {".yml.gz", ".yaml.gz", ".xml.gz", ".yml", ".yaml", ".xml"}) {
    if (name.size() > ext.size() && name.ends_with(ext)) {
      name.resize(name.size() - ext.size());
      break;
    }
  }
  return model_file.parent_path() / (name + ".classes.txt");
}

HeldObjectClassifier HeldObjectClassifier::train(const cv::Mat1f& features,
                                                 const std::vector<int>& labels,
                                                 const std::vector<std::string>& class_names,
                                                 const SvmTrainOptions& options) {
  checkTrainingSet(features, labels, static_cast<int>(class_names.size()));
  HeldObjectClassifier c;
  c.names_ = class_names;
  c.use_height_ = options.use_height;
  c.svm_ = makeSvm(options.C, options.gamma);
  const cv::Mat1i responses(labels, true);
  cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(svmRows(features, options.use_height),
                                                              cv::ml::ROW_SAMPLE, responses);
  if (options.auto_tune) {
    // Log grids around what colour histograms need (γ of 0.1–100 on a ~1-scale space).
    const cv::ml::ParamGrid c_grid(0.1, 3000.0, 3.1623);
    const cv::ml::ParamGrid gamma_grid(0.01, 300.0, 3.1623);
    c.svm_->trainAuto(data, options.k_fold, c_grid, gamma_grid,
                      cv::ml::SVM::getDefaultGrid(cv::ml::SVM::P),
                      cv::ml::SVM::getDefaultGrid(cv::ml::SVM::NU),
                      cv::ml::SVM::getDefaultGrid(cv::ml::SVM::COEF),
                      cv::ml::SVM::getDefaultGrid(cv::ml::SVM::DEGREE), /*balanced=*/true);
  } else {
    c.svm_->train(data);
  }
  return c;
}

double HeldObjectClassifier::crossValidate(const cv::Mat1f& features,
                                           const std::vector<int>& labels, int class_count,
                                           const SvmTrainOptions& options) {
  checkTrainingSet(features, labels, class_count);
  const int n = features.rows;
  const int k = std::clamp(options.k_fold, 2, n);
  const cv::Mat1f rows = svmRows(features, options.use_height);
  int correct = 0;
  for (int fold = 0; fold < k; ++fold) {
    // Contiguous folds: samples come in generation order, views of one scene together, so a
    // fold holds out whole scenes rather than near-copies of training views.
    cv::Mat1f train_x, test_x;
    std::vector<int> train_y, test_y;
    for (int i = 0; i < n; ++i) {
      if (static_cast<long>(i) * k / n == fold) {
        test_x.push_back(rows.row(i));
        test_y.push_back(labels[static_cast<std::size_t>(i)]);
      } else {
        train_x.push_back(rows.row(i));
        train_y.push_back(labels[static_cast<std::size_t>(i)]);
      }
    }
    cv::Ptr<cv::ml::SVM> svm = makeSvm(options.C, options.gamma);
    svm->train(train_x, cv::ml::ROW_SAMPLE, cv::Mat1i(train_y, true));
    for (int i = 0; i < test_x.rows; ++i)
      correct +=
          static_cast<int>(svm->predict(test_x.row(i))) == test_y[static_cast<std::size_t>(i)];
  }
  return static_cast<double>(correct) / n;
}

void HeldObjectClassifier::save(const std::filesystem::path& model_file) const {
  try {
    svm_->save(model_file.string());
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write held-object SVM " + model_file.string() + ": " +
                             e.what());
  }
  const std::filesystem::path sidecar = sidecarPath(model_file);
  std::ofstream out(sidecar);
  out << kSidecarMagic << ' ' << kSidecarVersion << '\n'
      << "use_height " << (use_height_ ? 1 : 0) << '\n'
      << "height_scale " << kHeightScale << '\n'
      << "classes " << names_.size() << '\n';
  for (const std::string& name : names_)
    out << name << '\n';
  if (!out)
    throw std::runtime_error("cannot write held-object SVM classes " + sidecar.string());
}

HeldObjectClassifier HeldObjectClassifier::load(const std::filesystem::path& model_file) {
  const std::string file = model_file.string();
  if (!std::filesystem::is_regular_file(model_file))
    throw std::runtime_error("held-object SVM model " + file + " does not exist");
  HeldObjectClassifier c;
  try {
    c.svm_ = cv::ml::SVM::load(file);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("held-object SVM model " + file + " is unreadable: " + e.what());
  }
  if (c.svm_.empty() || !c.svm_->isTrained() || !c.svm_->isClassifier())
    throw std::runtime_error("held-object SVM model " + file + " holds no trained classifier");

  const std::filesystem::path sidecar = sidecarPath(model_file);
  std::ifstream in(sidecar);
  if (!in)
    throw std::runtime_error("held-object SVM classes " + sidecar.string() + " do not exist");
  auto bad = [&](const std::string& what) {
    return std::runtime_error("held-object SVM classes " + sidecar.string() + ": " + what);
  };
  std::string magic, key;
  int version = 0, use_height = -1;
  double scale = 0.0;
  std::size_t count = 0;
  if (!(in >> magic >> version) || magic != kSidecarMagic || version != kSidecarVersion)
    throw bad("not a version-1 sidecar");
  if (!(in >> key >> use_height) || key != "use_height" || (use_height != 0 && use_height != 1))
    throw bad("bad use_height line");
  if (!(in >> key >> scale) || key != "height_scale" || scale != kHeightScale)
    throw bad("bad height_scale line (expected " + std::to_string(kHeightScale) + ")");
  if (!(in >> key >> count) || key != "classes" || count < 2 || count > 1000)
    throw bad("bad classes line");
  std::getline(in, key);
  for (std::size_t i = 0; i < count; ++i) {
    std::string name;
    if (!std::getline(in, name) || name.empty())
      throw bad("expected " + std::to_string(count) + " class names");
    c.names_.push_back(name);
  }
  c.use_height_ = use_height == 1;
  if (c.svm_->getVarCount() != svmInputSize(c.use_height_))
    throw std::runtime_error(
        "held-object SVM model " + file + " takes " + std::to_string(c.svm_->getVarCount()) +
        " features, the sidecar says " + std::to_string(svmInputSize(c.use_height_)));
  return c;
}

int HeldObjectClassifier::predictRow(const float* values) const {
  row_.create(1, svmInputSize(use_height_));
  svmInput(values, use_height_, row_[0]);
  return static_cast<int>(svm_->predict(row_));
}

HeldObjectPrediction HeldObjectClassifier::predict(const HeldObjectFeatures& features) const {
  HeldObjectPrediction p;
  p.class_index = predictRow(features.values.data());
  if (p.class_index >= 0 && p.class_index < static_cast<int>(names_.size())) {
    p.label = names_[static_cast<std::size_t>(p.class_index)];
    p.holding = p.label != kEmptyHandClass;
  }
  return p;
}

double HeldObjectClassifier::accuracy(const cv::Mat1f& features,
                                      const std::vector<int>& labels) const {
  if (features.rows == 0 || features.rows != static_cast<int>(labels.size()))
    return 0.0;
  int correct = 0;
  for (int i = 0; i < features.rows; ++i)
    correct += predictRow(features[i]) == labels[static_cast<std::size_t>(i)];
  return static_cast<double>(correct) / features.rows;
}

}  // namespace handover::vision::herb
