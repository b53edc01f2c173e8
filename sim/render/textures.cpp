#include "sim/render/textures.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "sim/render/box_net.h"

namespace handover::sim {
namespace {

cv::Scalar randomColour(cv::RNG& rng) {
  return {rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0)};
}

cv::Point randomPoint(cv::RNG& rng, int size) {
  return {rng.uniform(0, size), rng.uniform(0, size)};
}

/// Prints are drawn at 0.25 mm a pixel, finer than any texture cell, then resampled into it.
constexpr double kPrintPxPerM = 4000.0;

cv::Scalar hsv(double hue_deg, double saturation, double value) {
  cv::Mat3f c(1, 1,
              cv::Vec3f(static_cast<float>(hue_deg), static_cast<float>(saturation),
                        static_cast<float>(value)));
  cv::cvtColor(c, c, cv::COLOR_HSV2BGR);
  const cv::Vec3f b = c(0, 0);
  return {255.0 * b[0], 255.0 * b[1], 255.0 * b[2]};
}

/// One face's print on `img` (its metric size is img's at kPrintPxPerM). Sizes are fractions of
/// the face's short side m, bounded below so that a small face's marks still span a few camera
/// pixels from 0.8 m (1.5 mm a pixel), and above so that a big face keeps fine detail too.
void drawPrint(cv::Mat& img, cv::RNG& rng) {
  const double w = img.cols / kPrintPxPerM, h = img.rows / kPrintPxPerM;
  const double m = std::min(w, h);
  const auto px = [](double metres) {
    return std::max(1, static_cast<int>(metres * kPrintPxPerM));
  };
  const auto offset = [](double dx_m, double dy_m) {
    return cv::Point(static_cast<int>(std::lround(dx_m * kPrintPxPerM)),
                     static_cast<int>(std::lround(dy_m * kPrintPxPerM)));
  };
  const auto point = [&](double margin_m) {
    const int mx = std::min(px(margin_m), img.cols / 3), my = std::min(px(margin_m), img.rows / 3);
    return cv::Point(rng.uniform(mx, img.cols - mx + 1), rng.uniform(my, img.rows - my + 1));
  };
  // Light or dark ground; marks alternate between the opposite lightness and a mid tone of
  // another hue, so that they differ from the ground in grey (what SIFT sees), not only in hue.
  const bool light_ground = rng.uniform(0.0, 1.0) < 0.7;
  const double ground_hue = rng.uniform(0.0, 360.0);
  img.setTo(light_ground ? hsv(ground_hue, rng.uniform(0.1, 0.5), rng.uniform(0.85, 1.0))
                         : hsv(ground_hue, rng.uniform(0.5, 1.0), rng.uniform(0.15, 0.3)));
  const auto mark = [&](int k) {
    const double hue = rng.uniform(0.0, 360.0);
    if (k % 3 == 2)
      return hsv(hue, rng.uniform(0.6, 1.0), rng.uniform(0.5, 0.7));
    return light_ground ? hsv(hue, rng.uniform(0.5, 1.0), rng.uniform(0.05, 0.35))
                        : hsv(hue, rng.uniform(0.0, 0.6), rng.uniform(0.85, 1.0));
  };

  // A backdrop: one large disc or band, the coarse structure seen from far.
  if (rng.uniform(0, 2) == 0) {
    cv::circle(img, point(0.0), px(rng.uniform(0.3, 0.6) * m), mark(2), cv::FILLED, cv::LINE_AA);
  } else {
    const int y0 = rng.uniform(0, img.rows), band = px(rng.uniform(0.15, 0.3) * m);
    const int slope = rng.uniform(-img.cols / 3, img.cols / 3 + 1);
    const std::vector<cv::Point> quad = {
        {0, y0}, {img.cols, y0 + slope}, {img.cols, y0 + slope + band}, {0, y0 + band}};
    cv::fillConvexPoly(img, quad, mark(2), cv::LINE_AA);
  }

  // Bold shapes, as many as the face's aspect holds (a long face gets more of them), then
  // small marks of 3–6 mm by area: the detail a close view locks on.
  const double r_lo = std::max(0.005, 0.06 * m), r_hi = std::max(0.009, 0.16 * m);
  const int shapes = std::clamp(static_cast<int>(10 + 12 * (w * h) / (m * m)), 16, 60);
  const int marks = static_cast<int>(w * h / (0.025 * 0.025));
  for (int i = 0; i < shapes + marks; ++i) {
    const cv::Point c = point(r_lo);
    const double r = i < shapes ? rng.uniform(r_lo, r_hi) : rng.uniform(0.003, 0.006);
    const cv::Scalar colour = mark(i);
    switch (rng.uniform(0, 5)) {
      case 0:
        cv::circle(img, c, px(r), colour, cv::FILLED, cv::LINE_AA);
        break;
      case 1:
        cv::circle(img, c, px(r), colour, std::max(2, px(0.25 * r)), cv::LINE_AA);
        break;
      case 2: {  // A star: sharp corners at two radii.
        std::vector<cv::Point> star;
        const int points = rng.uniform(4, 7);
        const double turn = rng.uniform(0.0, CV_PI);
        for (int k = 0; k < 2 * points; ++k) {
          const double a = turn + CV_PI * k / points, rr = k % 2 ? 0.45 * r : r;
          star.push_back(c + offset(rr * std::cos(a), rr * std::sin(a)));
        }
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{star}, colour, cv::LINE_AA);
        break;
      }
      case 3: {
        const cv::RotatedRect box(c, cv::Size2f(px(2 * r), px(rng.uniform(0.5, 1.2) * r)),
                                  static_cast<float>(rng.uniform(0.0, 180.0)));
        cv::Point2f v[4];
        box.points(v);
        const std::vector<cv::Point> quad(v, v + 4);
        cv::fillConvexPoly(img, quad, colour, cv::LINE_AA);
        break;
      }
      default: {  // An irregular polygon.
        std::vector<cv::Point> poly;
        for (int k = rng.uniform(3, 7); k > 0; --k)
          poly.push_back(c + offset(rng.uniform(-r, r), rng.uniform(-r, r)));
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, colour, cv::LINE_AA);
      }
    }
  }

  static const char kAlphabet[] = "ABCDEFGHJKLMNPQRSTUVWXYZ0123456789&%";
  const auto word = [&](int letters) {
    std::string text;
    for (int k = 0; k < letters; ++k)
      text += kAlphabet[rng.uniform(0, static_cast<int>(sizeof kAlphabet) - 1)];
    return text;
  };
  const int fonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_TRIPLEX,
                       cv::FONT_HERSHEY_COMPLEX};
  // Text of `height_m` capital height at a random place, scaled down to fit `max_width_m`.
  const auto text = [&](const std::string& t, double height_m, double max_width_m,
                        const cv::Scalar& colour, double weight) {
    const int font = fonts[rng.uniform(0, 4)];
    int base = 0;
    const cv::Size unit = cv::getTextSize(t, font, 1.0, 1, &base);
    double scale = px(height_m) / static_cast<double>(unit.height);
    scale = std::min(scale, px(max_width_m) / static_cast<double>(unit.width));
    const int thickness = std::max(1, static_cast<int>(weight * unit.height * scale));
    const cv::Size size = cv::getTextSize(t, font, scale, thickness, &base);
    const cv::Point at(rng.uniform(0, std::max(1, img.cols - size.width)),
                       rng.uniform(size.height, std::max(size.height + 1, img.rows - base)));
    cv::putText(img, t, at, font, scale, colour, thickness, cv::LINE_AA);
  };
  // The brand: one bold word across the face.
  text(word(rng.uniform(3, 6)), rng.uniform(0.18, 0.3) * m, 0.9 * w, mark(0), 0.16);
  // Small print: readable close up, a texture of corners from afar.
  const double small = std::max(0.004, 0.05 * m);
  for (int i = std::clamp(static_cast<int>(3 * (w * h) / (m * m)), 3, 12); i > 0; --i)
    text(word(rng.uniform(3, 8)), rng.uniform(1.0, 1.6) * small, 0.8 * w, mark(i), 0.12);
}

/// One face print of w_m × h_m resampled to `cell` (INTER_AREA: the canvas is finer).
cv::Mat facePrint(cv::RNG& rng, double w_m, double h_m, cv::Size cell) {
  cv::Mat canvas(std::max(8, static_cast<int>(h_m * kPrintPxPerM)),
                 std::max(8, static_cast<int>(w_m * kPrintPxPerM)), CV_8UC3);
  drawPrint(canvas, rng);
  cv::Mat out;
  cv::resize(canvas, out, cell, 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

cv::Mat makeCartonPrint(std::uint64_t seed, const Eigen::Vector3d& size_m, int size) {
  if (size < 16)
    throw std::invalid_argument("makeCartonPrint: size must be >= 16");
  if (!(size_m.minCoeff() > 0.0) || !size_m.allFinite())
    throw std::invalid_argument("makeCartonPrint: the box size must be positive");
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(128, 128, 128));
  const int cell = static_cast<int>(kBoxNetCell * size);
  for (int axis = 0; axis < 3; ++axis) {
    cv::RNG rng(seed * 3 + static_cast<std::uint64_t>(axis));
    const Eigen::Vector2d face = boxNetFaceSize(axis, size_m);
    const Eigen::Vector2f origin = boxNetCellOrigin(axis) * static_cast<float>(size);
    facePrint(rng, face.x(), face.y(), {cell, cell})
        .copyTo(
            img(cv::Rect(static_cast<int>(origin.x()), static_cast<int>(origin.y()), cell, cell)));
  }
  return img;
}

cv::Mat makeLabelPrint(std::uint64_t seed, double circumference_m, double height_m, int size) {
  if (size < 16)
    throw std::invalid_argument("makeLabelPrint: size must be >= 16");
  if (!(circumference_m > 0.0) || !(height_m > 0.0))
    throw std::invalid_argument("makeLabelPrint: the label size must be positive");
  cv::RNG rng(seed);
  return facePrint(rng, circumference_m, height_m, {size, size});
}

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
