#pragma once
// Settings of the skin-colour detectors (000 §3A; 002 §3), paper values as defaults.

#include <string>

#include "engine/vision/grasp_area.h"
#include "engine/vision/skin/skin_range.h"

namespace handover::vision {

/// The near foreground: the person faces the robot's camera at 0.5–1.2 m, the hand (and what
/// it carries) held out in front of the body, nearest to the camera (000 §3A: "segment the
/// human body and carried object from the background, then … the area of interest").
struct ForegroundParams {
  double min_range_m = 0.4;  ///< The Kinect reads nothing nearer.
  double max_range_m = 3.0;
  double bin_m = 0.01;  ///< Depth histogram bin.
  /// Pixels the nearest depth bins must hold before they count as the front (not noise).
  int front_min_px = 120;
  /// Depth behind the front that still belongs to the hand and its object: a hand is
  /// ~10 cm deep, objects up to ~15 cm; the torso stands farther behind an outstretched hand.
  double band_m = 0.22;
  /// Depth before the hand's front that still belongs to it: an object held out in front.
  double ahead_m = 0.12;
  int min_region_px = 120;  ///< Smallest near region worth looking at.
  int roi_pad_px = 6;
};

/// Face detection (Haar, OpenCV's stock frontal cascade) and the skin range it adapts.
struct FaceParams {
  std::string cascade_path = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
  /// Face detection costs 75–145 ms on a full frame (DESIGN.md, Vision): run it at 2 Hz, in a
  /// region above the hand, at reduced scale.
  double period_s = 0.5;
  /// After the face is lost, keep its skin range this long (light and person change slowly).
  double hold_s = 5.0;
  /// Metric width of a Haar face box (~0.145 m on a head): anything else is not a face.
  double face_min_width_m = 0.09;
  double face_max_width_m = 0.22;
  /// How far behind the hand the face may be.
  double face_max_behind_m = 1.3;
  /// Resize the search region so the smallest plausible face has this many pixels (the
  /// cascade's window is 24 px; smaller faces are lost, larger ones cost more).
  double min_face_px_scaled = 28.0;
  double search_half_width_m = 0.5;  ///< Around the hand, sideways.
  /// The skin-ranged fraction of the face box's inner part a real face has (000 §3A).
  double min_skin_fraction = 0.3;
  double haar_scale_factor = 1.1;
  int haar_min_neighbours = 3;
};

struct SkinParams {
  ForegroundParams foreground;
  FaceParams face;
  SkinAdaptParams adapt;
  GripperGeometry gripper;
  int min_hand_px = 60;  ///< Smallest skin area that counts as a hand.
  /// A hand with the visible part of its forearm spans less than this (metres, either image
  /// axis); a larger skin-coloured area means the colour is unreliable here (a warm lamp
  /// turning the shirt and wall "skin", or skin saturated beyond Eq. 2).
  double max_hand_extent_m = 0.45;
  /// How far the object's middle may be nearer to the camera than the nearest skin.
  double max_object_ahead_of_skin_m = 0.04;
  /// Fraction of the cleaned hand mask that is skin-coloured before cleaning.
  double min_hand_solidity = 0.75;
  int min_object_px = 60;  ///< Smallest non-skin part that counts as the carried object.
  /// The object is held by the hand: its depth is within this of the hand's front.
  double object_depth_tolerance_m = 0.15;
  /// Below this mean brightness (V, 0–255) of the near foreground, colour says nothing about
  /// skin (000 §3A names darkness as the wrist model's case).
  double min_mean_value = 45.0;
};

}  // namespace handover::vision
