#include "engine/vision/surface/object_database.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <system_error>

#include "engine/vision/frame_check.h"
#include "engine/vision/surface/upright_pose.h"

namespace handover::vision {
namespace {

constexpr int kFormat = 1;
constexpr int kMinFeatures = 8;  // a homography needs 4; RANSAC wants a margin

bool equalsNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

cv::Mat pointsToMat(const std::vector<cv::Point2f>& pts) {
  return cv::Mat(static_cast<int>(pts.size()), 2, CV_32F, const_cast<cv::Point2f*>(pts.data()))
      .clone();
}

std::vector<cv::Point2f> matToPoints(const cv::Mat& m, const std::string& what) {
  if (m.empty())
    return {};
  if (m.cols != 2 || m.type() != CV_32F)
    throw std::runtime_error(what + " must be an N×2 float matrix");
  std::vector<cv::Point2f> pts(static_cast<std::size_t>(m.rows));
  for (int i = 0; i < m.rows; ++i)
    pts[static_cast<std::size_t>(i)] = {m.at<float>(i, 0), m.at<float>(i, 1)};
  return pts;
}

/// Writes through a temporary sibling and renames it over `file` (atomic on POSIX). The
/// temporary keeps the extension so FileStorage picks the same format.
template <typename WriteFn>
void writeAtomically(const std::filesystem::path& file, WriteFn&& write) {
  const std::filesystem::path tmp =
      file.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + file.filename().string());
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot replace " + file.string() + ": " + ec.message());
  }
}

/// The view's outline filled, in its image's pixels.
cv::Mat1b outlineMask(const ObjectView& view) {
  cv::Mat1b mask(view.image_size, 0);
  std::vector<cv::Point> poly;
  for (const cv::Point2f& p : view.outline_px)
    poly.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  if (poly.size() >= 3)
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, 255);
  return mask;
}

}  // namespace

cv::Vec3f medianBgr(const cv::Mat& bgr, const cv::Mat& mask) {
  // Per channel, from a histogram: the median ignores a specular highlight and the few pixels
  // of an outline's edge that show what lies behind.
  int hist[3][256] = {};
  long n = 0;
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* px = bgr.ptr<cv::Vec3b>(v);
    const unsigned char* m = mask.empty() ? nullptr : mask.ptr<unsigned char>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      if (m != nullptr && m[u] == 0)
        continue;
      for (int c = 0; c < 3; ++c)
        ++hist[c][px[u][c]];
      ++n;
    }
  }
  cv::Vec3f out(0.0f, 0.0f, 0.0f);
  if (n == 0)
    return out;
  for (int c = 0; c < 3; ++c) {
    // Interpolated within the median's bin: a dark frame's channels are a few levels deep.
    long below = 0;
    for (int b = 0; b < 256; ++b) {
      if (2 * (below + hist[c][b]) >= n) {
        const double frac = hist[c][b] > 0 ? (0.5 * n - below) / hist[c][b] : 0.5;
        out[c] = static_cast<float>(b - 0.5 + std::clamp(frac, 0.0, 1.0));
        break;
      }
      below += hist[c][b];
    }
  }
  return out;
}

std::array<cv::Point2f, 4> ObjectView::imageCorners() const {
  const auto w = static_cast<float>(image_size.width), h = static_cast<float>(image_size.height);
  return {cv::Point2f(0, 0), cv::Point2f(w, 0), cv::Point2f(w, h), cv::Point2f(0, h)};
}

const ObjectEntry* ObjectDatabase::find(std::string_view id_or_name) const {
  if (id_or_name.empty())
    return nullptr;
  int id = -1;
  const auto [end, ec] =
      std::from_chars(id_or_name.data(), id_or_name.data() + id_or_name.size(), id);
  const bool numeric = ec == std::errc() && end == id_or_name.data() + id_or_name.size();
  for (const ObjectEntry& e : entries_) {
    if (numeric ? e.id == id : equalsNoCase(e.name, id_or_name))
      return &e;
  }
  return nullptr;
}

ObjectEntry& ObjectDatabase::entryFor(int id, const std::string& name) {
  if (id < 0)
    throw std::invalid_argument("object id must be >= 0, got " + std::to_string(id));
  if (name.empty())
    throw std::invalid_argument("object name is empty");
  for (ObjectEntry& e : entries_) {
    if (e.id == id) {
      if (!equalsNoCase(e.name, name))
        throw std::invalid_argument("object id " + std::to_string(id) + " is already '" + e.name +
                                    "', not '" + name + "'");
      return e;
    }
    if (equalsNoCase(e.name, name))
      throw std::invalid_argument("object name '" + name + "' already has id " +
                                  std::to_string(e.id));
  }
  entries_.push_back({});
  entries_.back().id = id;
  entries_.back().name = name;
  return entries_.back();
}

void ObjectDatabase::buildIndex(ObjectEntry& entry) {
  entry.row_view.clear();
  entry.row_feature.clear();
  std::vector<cv::Mat> blocks;
  for (std::size_t v = 0; v < entry.views.size(); ++v) {
    blocks.push_back(entry.views[v].descriptors);
    for (int i = 0; i < entry.views[v].descriptors.rows; ++i) {
      entry.row_view.push_back(static_cast<int>(v));
      entry.row_feature.push_back(i);
    }
  }
  entry.all_descriptors.release();
  entry.index.reset();
  for (auto it = blocks.begin(); it != blocks.end();)
    it = it->empty() ? blocks.erase(it) : it + 1;
  if (blocks.empty())
    return;  // an untextured object: found by its solid only
  cv::vconcat(blocks, entry.all_descriptors);
  // 4 randomised kd-trees: FLANN's usual choice for SIFT (Muja & Lowe). Their randomness
  // comes from cv::theRNG(), the thread's global generator: seeded here, so that the trees, and
  // with them the matches, do not depend on what the process did before (an episode run after
  // others in one process ended differently: natural-receiver in test_engine_episodes_vision).
  cv::RNG& rng = cv::theRNG();
  const cv::RNG saved = rng;
  rng = cv::RNG(0x5eed);
  entry.index =
      std::make_shared<cv::flann::Index>(entry.all_descriptors, cv::flann::KDTreeIndexParams(4));
  rng = saved;
}

void ObjectDatabase::addTexturedView(int id, const std::string& name, ObjectView&& view) {
  ObjectEntry& entry = entryFor(id, name);
  if (!entry.views.empty() && entry.views.front().plain())
    throw std::invalid_argument("'" + name +
                                "' has plain views: it cannot also have textured ones");
  entry.views.push_back(std::move(view));
  buildIndex(entry);
  updateSolid(entry);
}

void ObjectDatabase::addImage(int id, const std::string& name, const std::string& face,
                              const cv::Mat& bgr, double width_m, double height_m,
                              const cv::Mat& mask, const std::string& image_file, double radius_m) {
  if (bgr.empty())
    throw std::invalid_argument("image of '" + name + "' is empty");
  if (!mask.empty() && (mask.size() != bgr.size() || mask.type() != CV_8UC1))
    throw std::invalid_argument("mask of '" + name + "' must be CV_8UC1 and the image's size");
  ObjectView view;
  view.face = face;
  view.image_file = image_file;
  view.image_size = bgr.size();
  view.width_m = width_m;
  view.height_m = height_m;
  view.radius_m = radius_m;
  cv::Mat gray;
  toDetectionGray(bgr, gray);
  extractFeatures(gray, mask, view);
  if (static_cast<int>(view.keypoints_px.size()) < kMinFeatures)
    throw std::invalid_argument(
        "image of '" + name + "' has only " + std::to_string(view.keypoints_px.size()) +
        " SIFT features (needs " + std::to_string(kMinFeatures) + "): too little texture");
  if (mask.empty()) {
    const auto c = view.imageCorners();
    view.outline_px.assign(c.begin(), c.end());
    view.centre_px = {bgr.cols / 2.0f, bgr.rows / 2.0f};
  } else {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const auto largest = std::max_element(
        contours.begin(), contours.end(),
        [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
    std::vector<cv::Point> poly;
    cv::approxPolyDP(*largest, poly, 2.0, true);
    for (const cv::Point& p : poly)
      view.outline_px.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    const cv::Moments m = cv::moments(mask, true);
    view.centre_px = {static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)};
  }
  view.median_bgr = medianBgr(bgr, outlineMask(view));
  addTexturedView(id, name, std::move(view));
}

void ObjectDatabase::addPlainImage(int id, const std::string& name, const std::string& face,
                                   const cv::Mat& bgr, double width_m, double height_m,
                                   const std::string& image_file, double radius_m) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("image of '" + name + "' is empty or not 8-bit BGR");
  if (!(width_m > 0.0) || !(height_m > 0.0) || radius_m < 0.0)
    throw std::invalid_argument("image of '" + name + "' needs a metric size > 0");
  ObjectView view;
  view.face = face;
  view.image_file = image_file;
  view.image_size = bgr.size();
  view.width_m = width_m;
  view.height_m = height_m;
  view.radius_m = radius_m;
  view.centre_px = {bgr.cols / 2.0f, bgr.rows / 2.0f};
  if (radius_m > 0.0 && face == "top") {
    // A cylinder's cap: the disc inscribed in the image.
    constexpr int kSides = 32;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSides;
      view.outline_px.emplace_back(static_cast<float>(bgr.cols / 2.0 * (1.0 + std::cos(a))),
                                   static_cast<float>(bgr.rows / 2.0 * (1.0 + std::sin(a))));
    }
  } else {
    const auto c = view.imageCorners();
    view.outline_px.assign(c.begin(), c.end());
  }
  view.median_bgr = medianBgr(bgr, outlineMask(view));
  ObjectEntry& entry = entryFor(id, name);
  if (entry.textured())
    throw std::invalid_argument("'" + name +
                                "' has textured views: it cannot also have plain ones");
  entry.views.push_back(std::move(view));
  buildIndex(entry);
  updateSolid(entry);
}

void ObjectDatabase::setReferenceSurface(const cv::Mat& bgr, const std::string& image_file) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("the reference surface's image is empty or not 8-bit BGR");
  surface_bgr_ = medianBgr(bgr);
  surface_image_file_ = image_file;
}

void ObjectDatabase::updateSolid(ObjectEntry& entry) {
  entry.solid.reset();
  ObjectSolid solid;
  const ObjectView* top = nullptr;
  const ObjectView* round = nullptr;  // a cylinder's label or side: its diameter and height
  for (const ObjectView& v : entry.views) {
    if (v.face == "top")
      top = &v;
    if (v.radius_m > 0.0 && v.face != "top")
      round = &v;
  }
  if (round != nullptr) {
    solid.cylinder = true;
    solid.size_m = {2.0 * round->radius_m, 2.0 * round->radius_m, round->height_m};
  } else if (const auto box = boxSizeOf(entry)) {
    solid.size_m = *box;
  } else {
    return;
  }
  if (top != nullptr && top->hasColour()) {
    solid.median_bgr = top->median_bgr;
  } else {
    // Weighted by the views' areas: a box's large faces show most of it.
    double w = 0.0;
    cv::Vec3d sum(0.0, 0.0, 0.0);
    for (const ObjectView& v : entry.views)
      if (v.hasColour()) {
        const double a = v.hasMetricSize() ? v.width_m * v.height_m : 1.0;
        sum += a * cv::Vec3d(v.median_bgr);
        w += a;
      }
    if (w > 0.0)
      solid.median_bgr = cv::Vec3f(sum / w);
  }
  entry.solid = solid;
}

void ObjectDatabase::extractFeatures(const cv::Mat& gray, const cv::Mat& mask, ObjectView& view,
                                     std::span<const double> scales, std::span<const Tilt> tilts) {
  // Features at several scales of the image: an object seen from 0.4–0.8 m is often a third
  // of its database image's size, and a small face's fine print only survives as the coarse
  // blobs a downscaled image shows (SIFT's own pyramid starts from the full-size image).
  const cv::Ptr<cv::SIFT> sift = makeSift(SiftParams{}, kMaxFeaturesPerImage);
  std::vector<cv::Mat> blocks;
  for (const Tilt& tilt : tilts)
    for (const double scale : scales) {
      const double sx = scale * tilt.x, sy = scale * tilt.y;
      cv::Mat g = gray, m = mask;
      if (sx != 1.0 || sy != 1.0) {
        const cv::Size size(static_cast<int>(std::lround(gray.cols * sx)),
                            static_cast<int>(std::lround(gray.rows * sy)));
        if (std::min(size.width, size.height) < 24)
          continue;
        cv::resize(gray, g, size, 0, 0, cv::INTER_AREA);
        if (!mask.empty())
          cv::resize(mask, m, size, 0, 0, cv::INTER_NEAREST);
      }
      std::vector<cv::KeyPoint> keypoints;
      cv::Mat descriptors;
      sift->detectAndCompute(g, m, keypoints, descriptors);
      for (const cv::KeyPoint& k : keypoints)
        view.keypoints_px.emplace_back(static_cast<float>(k.pt.x / sx),
                                       static_cast<float>(k.pt.y / sy));
      if (!descriptors.empty())
        blocks.push_back(descriptors);
    }
  view.descriptors.release();
  if (!blocks.empty())
    cv::vconcat(blocks, view.descriptors);
}

void ObjectDatabase::addCylinderLabel(int id, const std::string& name, const cv::Mat& bgr,
                                      double radius_m, double height_m, int margin_px,
                                      const std::string& image_file) {
  if (bgr.empty())
    throw std::invalid_argument("label of '" + name + "' is empty");
  if (!(radius_m > 0.0) || !(height_m > 0.0))
    throw std::invalid_argument("label of '" + name + "' needs a radius and a height > 0");
  const int label_cols = bgr.cols - 2 * margin_px;
  if (margin_px < 0 || label_cols < 16)
    throw std::invalid_argument("label of '" + name + "': margin " + std::to_string(margin_px) +
                                " px leaves no label in " + std::to_string(bgr.cols) + " columns");
  ObjectView all;
  cv::Mat gray;
  toDetectionGray(bgr, gray);
  extractFeatures(gray, {}, all, kLabelScales, kLabelTilts);
  ObjectView view;
  view.face = "label";
  view.image_file = image_file;
  view.image_size = bgr.size();
  view.width_m = 2.0 * std::numbers::pi * radius_m;
  view.height_m = height_m;
  view.radius_m = radius_m;
  // Unwrapped geometry: column x ↦ s = (x − margin)/label_cols, θ = 2π(s − 0.5); row y ↦
  // t = y/rows (sim/render/unit_meshes.cpp makeCylinder).
  std::vector<int> keep;
  for (std::size_t i = 0; i < all.keypoints_px.size(); ++i) {
    const cv::Point2f p = all.keypoints_px[i];
    if (p.x < margin_px || p.x >= bgr.cols - margin_px)
      continue;  // its twin lies inside the label
    const double s = (p.x - margin_px) / label_cols, t = p.y / bgr.rows;
    const double theta = 2.0 * std::numbers::pi * (s - 0.5);
    keep.push_back(static_cast<int>(i));
    view.keypoints_px.push_back(p);
    view.points_object_m.emplace_back(static_cast<float>(radius_m * std::cos(theta)),
                                      static_cast<float>(radius_m * std::sin(theta)),
                                      static_cast<float>(height_m * (0.5 - t)));
  }
  if (static_cast<int>(keep.size()) < kMinFeatures)
    throw std::invalid_argument("label of '" + name + "' has only " + std::to_string(keep.size()) +
                                " SIFT features: too little texture");
  view.descriptors.create(static_cast<int>(keep.size()), all.descriptors.cols, CV_32F);
  for (std::size_t i = 0; i < keep.size(); ++i)
    all.descriptors.row(keep[i]).copyTo(view.descriptors.row(static_cast<int>(i)));
  const float m = static_cast<float>(margin_px), w = static_cast<float>(bgr.cols - margin_px),
              h = static_cast<float>(bgr.rows);
  view.outline_px = {{m, 0}, {w, 0}, {w, h}, {m, h}};
  view.centre_px = {0.5f * (m + w), 0.5f * h};  // θ = 0 at mid-height: the object's +x
  view.median_bgr = medianBgr(bgr, outlineMask(view));
  addTexturedView(id, name, std::move(view));
}

void ObjectDatabase::addFromView(int id, const std::string& name, const RgbdFrame& frame,
                                 const cv::Mat& mask) {
  if (const std::string bad = checkFrame(frame, FrameNeeds::Rgb); !bad.empty())
    throw std::invalid_argument("cannot teach '" + name + "': " + bad);
  if (mask.empty() || mask.type() != CV_8UC1 || mask.size() != frame.bgr.size())
    throw std::invalid_argument("cannot teach '" + name +
                                "': the mask must be CV_8UC1 and the frame's size");
  const cv::Rect box = cv::boundingRect(mask);
  if (box.area() < 16 * 16)
    throw std::invalid_argument("cannot teach '" + name + "': the mask is empty or tiny");
  const cv::Rect crop =
      (box + cv::Size(16, 16) - cv::Point(8, 8)) & cv::Rect(0, 0, frame.bgr.cols, frame.bgr.rows);
  // Metric size from depth: the view's extent at the median depth of the object (a face seen
  // roughly square-on, as the operator shows it).
  double width_m = 0.0, height_m = 0.0;
  if (!frame.depth_m.empty() && checkFrame(frame, FrameNeeds::RgbAndDepth).empty()) {
    cv::Mat1f depth;
    sanitizeDepth(frame.depth_m, depth);
    std::vector<float> z;
    for (int v = box.y; v < box.br().y; ++v)
      for (int u = box.x; u < box.br().x; ++u)
        if (mask.at<unsigned char>(v, u) != 0 && depth(v, u) > 0.0f)
          z.push_back(depth(v, u));
    if (z.size() >= 16) {
      std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
      const double z_med = z[z.size() / 2];
      width_m = crop.width * z_med / frame.intrinsics.fx;
      height_m = crop.height * z_med / frame.intrinsics.fy;
    }
  }
  const cv::Mat image = frame.bgr(crop).clone();
  const ObjectEntry* existing = find(std::to_string(id));
  const std::string file = "taught-" + std::to_string(id) + "-" +
                           std::to_string(existing ? existing->views.size() : 0) + ".png";
  addImage(id, name, "taught", image, width_m, height_m, mask(crop).clone(), file);
  entryFor(id, name).views.back().image = image;
}

ObjectDatabase ObjectDatabase::fromImage(const cv::Mat& bgr, int id, std::string name,
                                         double width_m, double height_m) {
  ObjectDatabase db;
  db.addImage(id, name, "photo", bgr, width_m, height_m);
  return db;
}

void ObjectDatabase::save(const std::filesystem::path& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  for (const ObjectEntry& e : entries_)
    for (const ObjectView& v : e.views)
      if (!v.image.empty() && !v.image_file.empty())
        writeAtomically(dir / v.image_file, [&](const std::filesystem::path& tmp) {
          if (!cv::imwrite(tmp.string(), v.image))
            throw std::runtime_error("cannot write " + (dir / v.image_file).string());
        });
  writeAtomically(dir / kDatabaseFile, [&](const std::filesystem::path& tmp) {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened())
      throw std::runtime_error("cannot write " + (dir / kDatabaseFile).string());
    fs << "format" << kFormat;
    if (surface_bgr_)
      fs << "reference_surface"
         << "{"
         << "image" << surface_image_file_ << "median_bgr" << cv::Vec3d(*surface_bgr_) << "}";
    fs << "objects"
       << "[";
    for (const ObjectEntry& e : entries_) {
      fs << "{"
         << "id" << e.id << "name" << e.name << "views"
         << "[";
      for (const ObjectView& v : e.views) {
        cv::Mat desc8;
        v.descriptors.convertTo(desc8, CV_8U);  // SIFT's values are 0..255 integers anyway
        fs << "{"
           << "face" << v.face << "image" << v.image_file << "width_px" << v.image_size.width
           << "height_px" << v.image_size.height << "width_m" << v.width_m << "height_m"
           << v.height_m << "radius_m" << v.radius_m << "centre_px" << v.centre_px << "outline_px"
           << pointsToMat(v.outline_px) << "keypoints_px" << pointsToMat(v.keypoints_px)
           << "descriptors" << desc8 << "median_bgr" << cv::Vec3d(v.median_bgr);
        if (v.hasObjectPoints())
          fs << "points_object_m"
             << cv::Mat(static_cast<int>(v.points_object_m.size()), 3, CV_32F,
                        const_cast<cv::Point3f*>(v.points_object_m.data()));
        fs << "}";
      }
      fs << "]"
         << "}";
    }
    fs << "]";
    fs.release();
  });
  writeAtomically(dir / kIndexFile, [&](const std::filesystem::path& tmp) {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened())
      throw std::runtime_error("cannot write " + (dir / kIndexFile).string());
    fs << "format" << kFormat << "database" << kDatabaseFile << "objects"
       << "[";
    for (const ObjectEntry& e : entries_)
      for (const ObjectView& v : e.views)
        fs << "{"
           << "id" << e.id << "name" << e.name << "face" << v.face << "image" << v.image_file
           << "width_m" << v.width_m << "height_m" << v.height_m << "features"
           << static_cast<int>(v.keypoints_px.size()) << "median_bgr" << cv::Vec3d(v.median_bgr)
           << "}";
    fs << "]";
    if (surface_bgr_)
      fs << "reference_surface"
         << "{"
         << "image" << surface_image_file_ << "median_bgr" << cv::Vec3d(*surface_bgr_) << "}";
    fs.release();
  });
}

ObjectDatabase ObjectDatabase::load(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kDatabaseFile;
  const std::string where = file.string();
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error(where + ": object database not found");
  ObjectDatabase db;
  try {
    cv::FileStorage fs(where, cv::FileStorage::READ);
    if (!fs.isOpened())
      throw std::runtime_error("cannot be opened");
    if (static_cast<int>(fs["format"]) != kFormat)
      throw std::runtime_error("format is not " + std::to_string(kFormat));
    const cv::FileNode objects = fs["objects"];
    if (!objects.isSeq() || objects.size() == 0)
      throw std::runtime_error("'objects' is missing or empty");
    if (const cv::FileNode surface = fs["reference_surface"]; !surface.empty()) {
      cv::Vec3d bgr;
      surface["median_bgr"] >> bgr;
      if (!(bgr[0] + bgr[1] + bgr[2] > 0.0))
        throw std::runtime_error("reference_surface needs a median_bgr");
      db.surface_bgr_ = cv::Vec3f(bgr);
      db.surface_image_file_ = static_cast<std::string>(surface["image"]);
    }
    int n = 0;
    for (const cv::FileNode& o : objects) {
      const std::string at = "objects[" + std::to_string(n++) + "]";
      if (!o["id"].isInt() || !o["name"].isString())
        throw std::runtime_error(at + " needs an integer id and a name");
      ObjectEntry& entry =
          db.entryFor(static_cast<int>(o["id"]), static_cast<std::string>(o["name"]));
      const cv::FileNode views = o["views"];
      if (!views.isSeq() || views.size() == 0)
        throw std::runtime_error(at + ".views is missing or empty");
      for (const cv::FileNode& vn : views) {
        ObjectView v;
        v.face = static_cast<std::string>(vn["face"]);
        v.image_file = static_cast<std::string>(vn["image"]);
        v.image_size = {static_cast<int>(vn["width_px"]), static_cast<int>(vn["height_px"])};
        v.width_m = static_cast<double>(vn["width_m"]);
        v.height_m = static_cast<double>(vn["height_m"]);
        v.radius_m = vn["radius_m"].empty() ? 0.0 : static_cast<double>(vn["radius_m"]);
        vn["centre_px"] >> v.centre_px;
        cv::Mat outline, keypoints, desc8;
        vn["outline_px"] >> outline;
        vn["keypoints_px"] >> keypoints;
        vn["descriptors"] >> desc8;
        v.outline_px = matToPoints(outline, at + ".outline_px");
        v.keypoints_px = matToPoints(keypoints, at + ".keypoints_px");
        if (v.image_size.width <= 0 || v.image_size.height <= 0)
          throw std::runtime_error(at + " has no image size");
        // A plain view (an untextured object's) has no features; a textured one enough.
        const bool plain = v.keypoints_px.empty() && desc8.empty();
        if (!plain && (desc8.cols != 128 || desc8.rows != static_cast<int>(v.keypoints_px.size()) ||
                       desc8.rows < kMinFeatures))
          throw std::runtime_error(at + ": descriptors must be N×128 with N = keypoints ≥ " +
                                   std::to_string(kMinFeatures));
        if (plain && !v.hasMetricSize())
          throw std::runtime_error(at + ": a view without features needs its metric size");
        if (!entry.views.empty() && entry.views.front().plain() != plain)
          throw std::runtime_error(at + ": an object's views are all textured or all plain");
        if (!vn["median_bgr"].empty()) {
          cv::Vec3d bgr;
          vn["median_bgr"] >> bgr;
          v.median_bgr = cv::Vec3f(bgr);
        }
        if (v.outline_px.size() < 3)
          throw std::runtime_error(at + ".outline_px needs 3 points or more");
        if (!plain)
          desc8.convertTo(v.descriptors, CV_32F);
        if (!vn["points_object_m"].empty()) {
          cv::Mat points;
          vn["points_object_m"] >> points;
          if (points.cols != 3 || points.type() != CV_32F || points.rows != desc8.rows)
            throw std::runtime_error(at + ".points_object_m must be N×3 float, N = keypoints");
          for (int i = 0; i < points.rows; ++i)
            v.points_object_m.emplace_back(points.at<float>(i, 0), points.at<float>(i, 1),
                                           points.at<float>(i, 2));
        }
        entry.views.push_back(std::move(v));
      }
      buildIndex(entry);
      updateSolid(entry);
    }
  } catch (const cv::Exception& e) {
    throw std::runtime_error(where + ": corrupt object database (" + e.msg + ")");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  return db;
}

}  // namespace handover::vision
