#include "sim/render/textures.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace handover::sim {
namespace {

cv::Scalar randomColour(cv::RNG& rng) {
  return {rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0)};
}

cv::Point randomPoint(cv::RNG& rng, int size) {
  return {rng.uniform(0, size), rng.uniform(0, size)};
}

}  // namespace

cv::Mat makePatternTexture(std::uint64_t seed, int size) {
  if (size < 16)
    throw std::invalid_argument("makePatternTexture: size must be >= 16");
  cv::RNG rng(seed);
  // Background: a diagonal two-colour gradient, so the pattern has no flat, featureless areas.
  cv::Mat img(size, size, CV_8UC3);
  const cv::Vec3d c0(rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0));
  const cv::Vec3d c1(rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0));
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const double t = 0.5 * (r + c) / size;
      const cv::Vec3d v = (1.0 - t) * c0 + t * c1;
      img.at<cv::Vec3b>(r, c) =
          cv::Vec3b(cv::saturate_cast<uchar>(v[0]), cv::saturate_cast<uchar>(v[1]),
                    cv::saturate_cast<uchar>(v[2]));
    }
  }
  const double s = size / 256.0;  // Shapes scale with the texture so the look is size-independent.
  for (int i = 0; i < 14; ++i) {
    std::vector<cv::Point> poly;
    const cv::Point centre = randomPoint(rng, size);
    const int n = rng.uniform(3, 7);
    for (int k = 0; k < n; ++k) {
      poly.push_back(centre + cv::Point(rng.uniform(-40, 40) * s, rng.uniform(-40, 40) * s));
    }
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, randomColour(rng), cv::LINE_AA);
  }
  for (int i = 0; i < 10; ++i) {
    cv::circle(img, randomPoint(rng, size), static_cast<int>(rng.uniform(4, 24) * s),
               randomColour(rng), rng.uniform(0, 2) == 0 ? cv::FILLED : static_cast<int>(2 * s) + 1,
               cv::LINE_AA);
  }
  static const char kAlphabet[] = "ABCDEFGHJKLMNPQRSTUVWXYZ0123456789#&%@";
  const int fonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_TRIPLEX,
                       cv::FONT_HERSHEY_COMPLEX};
  for (int i = 0; i < 16; ++i) {
    std::string text;
    for (int k = rng.uniform(2, 6); k > 0; --k)
      text += kAlphabet[rng.uniform(0, 37)];
    cv::putText(img, text, randomPoint(rng, size), fonts[rng.uniform(0, 4)],
                rng.uniform(0.5, 1.3) * s, randomColour(rng),
                static_cast<int>(rng.uniform(1, 3) * s) + 1, cv::LINE_AA);
  }
  for (int i = 0; i < 8; ++i) {
    cv::line(img, randomPoint(rng, size), randomPoint(rng, size), randomColour(rng),
             static_cast<int>(2 * s) + 1, cv::LINE_AA);
  }
  return img;
}

std::filesystem::path faceSourceImagePath() {
  return "/usr/share/doc/opencv-doc/examples/data/messi5.jpg";
}

cv::Mat makeFaceTexture(const Eigen::Vector3f& skin_rgb, int size) {
  const std::filesystem::path path = faceSourceImagePath();
  const cv::Mat photo = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (photo.empty()) {
    throw std::runtime_error("makeFaceTexture: cannot read the face photograph " + path.string() +
                             " (install the opencv-doc package)");
  }
  // The stock cascade finds this face at (227, 94, 37×37) in the 548×342 photo. The crop adds a
  // little hair above and chin below (the cascade's window looks at them) and fits a head box
  // face of ~0.18 × 0.22 m; crop margins and the lightness mapping below were chosen by sweeping
  // detection over the three reference skin tones at 0.8–1.5 m.
  const cv::Rect crop(227 - 3, 94 - 12, 37 + 2 * 3, 37 + 12 + 4);
  if ((crop & cv::Rect(0, 0, photo.cols, photo.rows)) != crop) {
    throw std::runtime_error("makeFaceTexture: " + path.string() + " is not the expected photo");
  }
  cv::Mat lab;
  photo(crop).convertTo(lab, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);

  // Skin reference: cheeks and nose, the lower-middle of the detected face box.
  const cv::Rect skin(3 + 9, 12 + 17, 19, 12);
  const cv::Scalar have = cv::mean(lab(skin));
  cv::Mat target(1, 1, CV_32FC3, cv::Scalar(skin_rgb.z(), skin_rgb.y(), skin_rgb.x()));
  cv::cvtColor(target, target, cv::COLOR_BGR2Lab);
  const cv::Vec3f want = target.at<cv::Vec3f>(0, 0);
  // Lightness scales (keeps the contrast ratios the Haar features, normalised by variance, see);
  // chroma shifts.
  const float l_gain = want[0] / static_cast<float>(std::max(have[0], 1.0));
  const float da = want[1] - static_cast<float>(have[1]);
  const float db = want[2] - static_cast<float>(have[2]);
  lab.forEach<cv::Vec3f>([&](cv::Vec3f& p, const int*) {
    p[0] = std::min(p[0] * l_gain, 100.0f);
    p[1] += da;
    p[2] += db;
  });
  cv::cvtColor(lab, lab, cv::COLOR_Lab2BGR);
  cv::Mat bgr;
  lab.convertTo(bgr, CV_8UC3, 255.0);
  cv::Mat out;
  cv::resize(bgr, out, {size, size}, 0, 0, cv::INTER_CUBIC);
  return out;
}

}  // namespace handover::sim
