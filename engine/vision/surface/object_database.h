#pragma once
// The object database of the surface task (000 §3A, Fig. 6): per catalogue object, the SIFT
// features of one or more images of it, each with its metric size (so that a homography can be
// turned into metres) and the object's outline in that image.
//
// On disk (resources/object_db/): object_db.yml.gz (OpenCV FileStorage: everything the detector
// needs) and index.yml (id, name, image file, size: for people). Saving writes temporary files
// and renames them, so a crash never leaves a half-written database.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/flann.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/surface/sift_features.h"

namespace handover::vision {

/// One image of an object: its features, metric size and outline, in that image's pixels.
struct ObjectView {
  std::string face;        ///< "top", "side", "photo" or "taught": which part of the object.
  std::string image_file;  ///< Source image, relative to the database folder (may be empty).
  cv::Size image_size;     ///< Pixels of the image the features were computed from.
  double width_m = 0.0;    ///< Metric extent along image x; 0 when unknown (a mere photograph).
  double height_m = 0.0;   ///< Along image y.
  /// > 0: the image is an upright cylinder's label of this radius; the detector then reports
  /// the cylinder's axis, not the label's surface. With points_object_m the label is the whole
  /// unwrapped side (see addCylinderLabel); without, an old-style flat chord image.
  double radius_m = 0.0;
  cv::Point2f centre_px;                ///< The point whose 3D position the detector reports.
  std::vector<cv::Point2f> outline_px;  ///< Closed polygon of the object in the image.
  std::vector<cv::Point2f> keypoints_px;
  cv::Mat descriptors;  ///< CV_32F, one 128-float SIFT row per keypoint.
  /// Per keypoint its 3D point in the object's frame (m), for views of a curved surface that a
  /// homography cannot map (a cylinder's label): the detector then solves PnP. Empty: planar.
  std::vector<cv::Point3f> points_object_m;
  cv::Mat image;  ///< Kept for views taught at run time, so save() can write them.
  /// Median colour (B, G, R on 0–255) of the image inside its outline: the object's look under
  /// the light its images were made in, which ObjectDatabase::referenceSurfaceBgr() gives for
  /// the workcell's surface. Zero when unknown (a database written before it was kept).
  cv::Vec3f median_bgr{0.0f, 0.0f, 0.0f};

  bool hasMetricSize() const { return width_m > 0.0 && height_m > 0.0; }
  /// A view without features: an untextured face, known by its size and colour only.
  bool plain() const { return keypoints_px.empty(); }
  bool hasColour() const { return median_bgr[0] + median_bgr[1] + median_bgr[2] > 0.0f; }
  bool hasObjectPoints() const { return !points_object_m.empty(); }
  /// Corners of the image rectangle (TL, TR, BR, BL): what the detector maps into the frame.
  std::array<cv::Point2f, 4> imageCorners() const;
};

/// An object's solid as its views' metric sizes give it: what the solid detector
/// (solid_object_detector.h) looks for on the table, texture or not. Objects stand upright.
struct ObjectSolid {
  bool cylinder = false;  ///< An upright cylinder (a view has radius_m), else a box.
  /// A box: its x, y, z extents (boxSizeOf); a cylinder: diameter, diameter, height.
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  /// Median colour (B, G, R, 0–255) of its top view, else of all its views: zero when unknown.
  cv::Vec3f median_bgr{0.0f, 0.0f, 0.0f};
  bool hasColour() const { return median_bgr[0] + median_bgr[1] + median_bgr[2] > 0.0f; }
};

struct ObjectEntry {
  int id = -1;
  std::string name;
  std::vector<ObjectView> views;
  /// From the views (a box's three face pairs, a cylinder's label or side): empty when they do
  /// not give the whole solid.
  std::optional<ObjectSolid> solid;
  /// It has SIFT features: the homography/upright-pose search applies (else only the solid).
  bool textured() const { return !all_descriptors.empty(); }

  // The matcher of 000 §3A, built once: all views' descriptors in one FLANN kd-tree, so a frame's
  // descriptors are matched in one search. Shared: an index is immutable once built.
  cv::Mat all_descriptors;       ///< Rows of every view, stacked (the index points into it).
  std::vector<int> row_view;     ///< View of each row of all_descriptors.
  std::vector<int> row_feature;  ///< Keypoint of each row within its view.
  std::shared_ptr<cv::flann::Index> index;
};

class ObjectDatabase {
 public:
  static constexpr const char* kDatabaseFile = "object_db.yml.gz";
  static constexpr const char* kIndexFile = "index.yml";
  static constexpr int kMaxFeaturesPerImage = 1000;  ///< Per scale.
  /// Scales of each image its features are computed at (see addImage).
  static constexpr double kDatabaseScales[] = {1.0, 0.6, 0.36};
  /// A cylinder's label image is its whole circumference, of which a view shows a third at
  /// 0.45–0.8 m: 4–6× smaller than the unwrapped image, so its features come from smaller copies.
  static constexpr double kLabelScales[] = {1.0, 0.6, 0.36, 0.22};
  /// A simulated tilt: the image is compressed by x and y before SIFT (ASIFT, Morel & Yu 2009),
  /// so that a view seen at a slant finds descriptors computed on a slanted copy.
  struct Tilt {
    double x = 1.0, y = 1.0;
  };
  static constexpr Tilt kNoTilt[] = {{1.0, 1.0}};
  /// A label seen from 50–60° above the horizontal is squeezed 0.5–0.65 along its height, past
  /// what SIFT's descriptor tolerates: its features are also computed on a squeezed copy.
  static constexpr Tilt kLabelTilts[] = {{1.0, 1.0}, {1.0, 0.55}};

  /// Reads dir/object_db.yml.gz. Throws std::runtime_error naming the file and what is wrong
  /// (missing, unreadable, a field absent or inconsistent).
  static ObjectDatabase load(const std::filesystem::path& dir);
  /// A one-image database from a photograph (features over the whole image). Without a metric
  /// size the detector still finds and outlines it; its 3D position then comes from depth.
  static ObjectDatabase fromImage(const cv::Mat& bgr, int id, std::string name,
                                  double width_m = 0.0, double height_m = 0.0);

  /// Adds an image of a known size: features of `bgr` inside `mask` (empty: all of it), outline
  /// = the mask's outer contour (or the image rectangle). Throws std::invalid_argument when the
  /// image is empty or has too few features to be recognised again.
  void addImage(int id, const std::string& name, const std::string& face, const cv::Mat& bgr,
                double width_m, double height_m, const cv::Mat& mask = {},
                const std::string& image_file = {}, double radius_m = 0.0);
  /// Adds an untextured object's view: no features (the object has no print to match), its
  /// metric size and its median colour, from which the entry's solid follows. Faces as for
  /// addImage ("top", "end", "side" of a box); a cylinder (radius_m > 0) has a "top" — its cap,
  /// the disc inscribed in the image, which is its outline — and a "side" (width 2r × height).
  /// Throws std::invalid_argument on an empty image or a size ≤ 0. An object's views are either
  /// all textured or all plain.
  void addPlainImage(int id, const std::string& name, const std::string& face, const cv::Mat& bgr,
                     double width_m, double height_m, const std::string& image_file = {},
                     double radius_m = 0.0);
  /// The workcell's surface (the table top) photographed under the light of the objects'
  /// images: its median colour is the white reference the solid detector balances a frame's
  /// colours with (the frame's table against it). Throws std::invalid_argument on an empty
  /// image.
  void setReferenceSurface(const cv::Mat& bgr, const std::string& image_file = {});
  /// B, G, R on 0–255; nullopt when the database has no reference surface.
  const std::optional<cv::Vec3f>& referenceSurfaceBgr() const { return surface_bgr_; }
  /// Adds an upright cylinder's label (face "label"): `bgr` is its side unwrapped as the
  /// renderer maps it (sim/render/unit_meshes.cpp): columns [margin_px, cols − margin_px) span
  /// longitude θ = −π … π about the object's z (s = 0.5 + θ/2π: the centre column faces the
  /// object's +x), row 0 is the top (z = +h/2), the last row the bottom; the margins repeat the
  /// opposite end (the seam's wrap) so that features on the seam are found. Features whose
  /// centre lies in a margin are dropped (their twins inside are kept); every kept feature gets
  /// its 3D point P = (r cos θ, r sin θ, h/2 − t h). width_m is then the circumference 2πr.
  /// Throws std::invalid_argument on a bad size or too few features.
  void addCylinderLabel(int id, const std::string& name, const cv::Mat& bgr, double radius_m,
                        double height_m, int margin_px, const std::string& image_file = {});
  /// Teaches an object from a captured RGB-D view: the operator shows it, `mask` (CV_8UC1,
  /// 255 = object) says where it is; its metric size comes from the median depth in the mask
  /// (none when the frame has no depth there). Throws std::invalid_argument naming the problem.
  void addFromView(int id, const std::string& name, const RgbdFrame& frame, const cv::Mat& mask);

  /// Writes object_db.yml.gz and index.yml into `dir` (created if needed), each through a
  /// temporary file and a rename. Taught views' images are written beside them. Throws
  /// std::runtime_error on I/O failure.
  void save(const std::filesystem::path& dir) const;

  /// By id (all digits) or by name (case-insensitive); nullptr if absent.
  const ObjectEntry* find(std::string_view id_or_name) const;
  const std::vector<ObjectEntry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }

 private:
  ObjectEntry& entryFor(int id, const std::string& name);
  /// Adds a view with SIFT features (an entry holds either textured or plain views, not both).
  void addTexturedView(int id, const std::string& name, ObjectView&& view);
  static void buildIndex(ObjectEntry& entry);
  /// The entry's solid and colour from its views (called whenever a view is added).
  static void updateSolid(ObjectEntry& entry);
  /// SIFT of `gray` inside `mask` at each of `scales` for each of `tilts`, keypoints in
  /// full-size pixels (a tilted copy's keypoints mapped back: the matcher then takes the copies
  /// of a spot for one spot, not rivals).
  static void extractFeatures(const cv::Mat& gray, const cv::Mat& mask, ObjectView& view,
                              std::span<const double> scales = kDatabaseScales,
                              std::span<const Tilt> tilts = kNoTilt);

  std::vector<ObjectEntry> entries_;
  std::optional<cv::Vec3f> surface_bgr_;
  std::string surface_image_file_;
};

/// Median B, G, R (0–255) of `bgr` where `mask` is set (empty: everywhere); zero when none.
cv::Vec3f medianBgr(const cv::Mat& bgr, const cv::Mat& mask = {});

}  // namespace handover::vision
