#pragma once
// Finds a database object standing on the table by its solid — its height, its footprint, box
// or cylinder, and its colour — whether or not it has a print for SIFT to match. 000 §3A's
// surface task is "any object located on a flat surface", and the objects of its experiments
// (Fig. 12) are textureless; SIFT (surface_object_detector.h) finds only printed ones. This is
// the depth and colour segmentation against the known workcell surface:
//  - the table is the dominant plane of the view (RANSAC, candidate_regions.h), checked to be
//    level in the world (the camera's pose from the robot's kinematics);
//  - what stands on it — 0.8 cm to 35 cm above it, and reaching down to it — is split into
//    regions connected smoothly in depth, per pixel;
//  - each region is measured against the plane: its top (a high percentile of its heights), its
//    footprint (the minimum-area rectangle of all its points projected onto the plane: an
//    upright solid's top and sides all project inside it), and how much of that rectangle its
//    projection fills (a box fills it, a cylinder's disc π/4 of it);
//  - its colour is the region's median over the table's median next to it, channel by channel:
//    both are lit by the same lamps, so the light's colour cancels (von Kries adaptation), and
//    the ratio's chromaticity is compared with the database's object over its reference surface
//    (ObjectDatabase::referenceSurfaceBgr). Where the object is too dark for colour (lights off,
//    a black object), the colour's tolerance widens with the noise it carries, and size decides;
//  - the region that fits the target best, within every tolerance, is the object. The reported
//    point is the centre of its top face.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/surface/candidate_regions.h"
#include "engine/vision/surface/object_database.h"
#include "engine/vision/surface/surface_detection.h"

namespace handover::vision {

struct SolidParams {
  /// The table plane: RANSAC on a subsampled cloud (candidate_regions.h's).
  CandidateParams plane;
  /// The plane's normal must lie within this of the world's vertical (a table is level).
  double max_plane_tilt_rad = 0.26;
  /// A pixel stands on the table between these heights above the plane (the plane's inlier band
  /// and Kinect noise below; the tallest catalogue object, 27 cm, and a margin above).
  double min_height_m = 0.008;
  double max_height_m = 0.35;
  /// A region stands on the table when its lowest points (2nd percentile) are this near it: a
  /// hand held over the table, the gripper's fingers, do not.
  double stands_within_m = 0.03;
  /// Neighbouring pixels of one region differ in depth by less than this: an object's faces are
  /// smooth (~3 mm a pixel on a top seen at 25° from 0.6 m), the edge where it overlaps another
  /// object behind it in the image is not.
  double max_depth_step_m = 0.015;
  /// Smaller regions are noise or an edge (a 4.5 cm pill bottle at 0.8 m shows ~900 px).
  int min_region_px = 120;
  /// The top: this percentile of the region's heights (the top face's many pixels, not an
  /// outlier's).
  double top_percentile = 0.95;
  /// Tolerances of a fit (each measured minus the database's): the height, each footprint side
  /// (sorted), the fill of the footprint's rectangle, the colour's chromaticity (sum-normalised
  /// ratio to the table). A region outside any one is not the target.
  /// Measured on every catalogue object from the table view in every light (explore_solids):
  /// heights within 1 mm, footprint sides within 3 mm; the catalogue's nearest pairs differ by
  /// 1 cm (the purple box and the wooden block, 6 × 6 × 15 and 5 × 5 × 14 cm).
  double height_tol_m = 0.008;
  double footprint_tol_m = 0.008;
  double fill_tol = 0.12;
  double chroma_tol = 0.07;
  /// The colour's tolerance grows where the object is dark: the chromaticity's error is about
  /// the sensor's noise (σ 2 levels of 255, and its rounding) over the sum of the object's three
  /// channels (a cyan cup in the dark ~16 levels; the black remote there ~3: no colour at all).
  double chroma_noise_levels = 2.0;
  /// ...and by this where a channel of the object or of the table is clipped (≥ 250 of 255: a
  /// bright lamp), which bends the ratio.
  double chroma_clipped_extra = 0.08;
  /// The table's colour is taken in this ring around the region (pixels on the plane only).
  int surface_ring_px = 20;
};

/// What the detector measured of one region (diagnostics; the best one is in the detection).
struct SolidRegion {
  cv::Rect box_px;
  int pixels = 0;
  double top_m = 0.0, low_m = 0.0;  ///< Above the plane.
  double long_side_m = 0.0, short_side_m = 0.0;
  double fill = 0.0;
  cv::Vec3f chroma{0, 0, 0};  ///< Sum-normalised B, G, R ratio to the table (zero: no colour).
  double table_level = 0.0;   ///< The table's median grey level next to it.
  double colour_off = -1.0;   ///< |chroma − the target's| (< 0: not compared).
  double colour_tol = 0.0;    ///< The tolerance it was compared with.
  bool stands = false;
  double cost = -1.0;  ///< Of the fit to the target (< 0: outside a tolerance).
  std::string why;     ///< Why it does not fit.
};

struct SolidWorkspace {
  CandidateWorkspace plane;
  cv::Mat1f height;    ///< Per pixel above the plane (NaN: no depth).
  cv::Mat1b above;     ///< Standing pixels.
  cv::Mat1b on_plane;  ///< The table's pixels.
  cv::Mat labels, stats;
  std::vector<cv::Point> stack;
  cv::Mat1b region, ring;
  std::vector<float> heights;
  std::vector<cv::Point2f> footprint, hull;
  std::vector<SolidRegion> regions;
};

/// The target's sorted footprint (long, short side), its height, whether it is a cylinder.
struct SolidTarget {
  double long_side_m = 0.0, short_side_m = 0.0, height_m = 0.0;
  bool cylinder = false;
  cv::Vec3f chroma{0, 0, 0};  ///< Zero: no colour known.
};

/// The database's solid of `entry` as the detector compares it; nullopt when the entry has none.
/// The chromaticity needs the database's reference surface.
std::optional<SolidTarget> solidTargetOf(const ObjectEntry& entry, const ObjectDatabase& db);

/// One frame (colour and depth, T_world_camera from the kinematics). Fills `out` (status
/// ObjectOnSurface with the top face's centre, mask, θz, the measured solid; else Lost with a
/// reason) and `ws.regions` (every region measured).
void detectSolid(const RgbdFrame& frame, const cv::Mat1f& depth_m, const SolidTarget& target,
                 const SolidParams& params, SolidWorkspace& ws, SurfaceDetection& out);

}  // namespace handover::vision
