// handover-vision: runs one detector over saved frames (RGB PNGs and 16-bit depth PNGs in mm,
// as handover-sim dumps them, or real photographs), prints one JSON line per frame — the packet
// of 000 Eq. 1, the status and the detector's own fields — and writes overlay images.
//
// Exit status: 0 when every frame was processed (whatever was found), 2 on bad input.

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/robot/depth_io.h"
#include "engine/vision/tools/tool_detector.h"

using namespace handover;
using namespace handover::vision;

namespace {

const char* kUsage =
    "usage: handover-vision --detector surface|skin|wrist|hand|pointing\n"
    "                       [--db DIR | --object-image FILE] [--object ID|NAME]\n"
    "                       --rgb FILE... [--depth FILE...] [--out DIR]\n"
    "                       [--intrinsics FX,FY,CX,CY] [--fps HZ]\n"
    "\n"
    "  --detector      surface: a database object on a flat surface (SIFT, 000 Fig. 6)\n"
    "                  skin: object carried by a hand, skin colour (000 Eq. 2)\n"
    "                  wrist: object carried by a hand, depth-only wrist model (000 Eq. 3)\n"
    "                  hand: the load-free hand and its middle point (000 Fig. 4d)\n"
    "                  pointing: the object a finger points at (002 Fig. 8)\n"
    "  --db DIR        object database (surface; default: the shipped resources/object_db)\n"
    "  --object-image  one photograph is the whole database (surface)\n"
    "  --object        the object to look for, by ID or name (surface; default: any)\n"
    "  --rgb/--depth   frames, paired in order; depth PNGs hold millimetres (0 = none)\n"
    "  --out DIR       write <frame>_overlay.png for each frame\n"
    "  --intrinsics    pinhole of the frames (default: Kinect 525 px at 640x480, scaled)\n"
    "  --fps           frame rate for time_dif (default 30)\n";

struct Arguments {
  tool::ToolOptions tool;
  std::vector<std::string> rgb, depth;
  std::string out;
  std::string intrinsics;
  double fps = 30.0;
};

[[noreturn]] void badInput(const std::string& message) {
  std::cerr << "handover-vision: " << message << "\n";
  std::exit(2);
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
      badInput(flag + " needs a value");
    return argv[++i];
  };
  auto values = [&](int& i, std::vector<std::string>& out, const std::string& flag) {
    const std::size_t before = out.size();
    while (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
      out.emplace_back(argv[++i]);
    if (out.size() == before)
      badInput(flag + " needs at least one file");
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (arg == "--detector") {
      a.tool.detector = QString::fromStdString(value(i, arg));
    } else if (arg == "--db") {
      a.tool.db_dir = QString::fromStdString(value(i, arg));
    } else if (arg == "--object-image") {
      a.tool.object_image = QString::fromStdString(value(i, arg));
    } else if (arg == "--object") {
      a.tool.target = QString::fromStdString(value(i, arg));
    } else if (arg == "--rgb") {
      values(i, a.rgb, arg);
    } else if (arg == "--depth") {
      values(i, a.depth, arg);
    } else if (arg == "--out") {
      a.out = value(i, arg);
    } else if (arg == "--intrinsics") {
      a.intrinsics = value(i, arg);
    } else if (arg == "--fps") {
      const std::string v = value(i, arg);
      try {
        a.fps = std::stod(v);
      } catch (const std::exception&) {
        badInput("--fps: '" + v + "' is not a number");
      }
      if (!(a.fps > 0.0))
        badInput("--fps must be positive");
    } else {
      badInput("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.tool.detector.isEmpty())
    badInput("--detector is required (surface, skin, wrist, hand or pointing)");
  if (!a.tool.db_dir.isEmpty() && !a.tool.object_image.isEmpty())
    badInput("give either --db or --object-image, not both");
  if (a.rgb.empty() && a.depth.empty())
    badInput("no frames: give --rgb FILE... and/or --depth FILE...");
  if (!a.rgb.empty() && !a.depth.empty() && a.rgb.size() != a.depth.size()) {
    badInput(std::to_string(a.rgb.size()) + " rgb files but " + std::to_string(a.depth.size()) +
             " depth files: they are paired in order");
  }
  for (const auto* list : {&a.rgb, &a.depth}) {
    for (const std::string& f : *list) {
      if (!std::filesystem::is_regular_file(f))
        badInput("no such file: " + f);
    }
  }
  return a;
}

CameraIntrinsics intrinsicsFor(const Arguments& a, cv::Size size) {
  CameraIntrinsics K = kinectIntrinsics();
  if (!a.intrinsics.empty()) {
    double fx, fy, cx, cy;
    if (std::sscanf(a.intrinsics.c_str(), "%lf,%lf,%lf,%lf", &fx, &fy, &cx, &cy) != 4 ||
        !(fx > 0) || !(fy > 0)) {
      badInput("--intrinsics: expected FX,FY,CX,CY in pixels, got '" + a.intrinsics + "'");
    }
    K.fx = fx, K.fy = fy, K.cx = cx, K.cy = cy;
  } else if (size.width != K.width || size.height != K.height) {
    // A photograph of another size: the Kinect's field of view, centred.
    const double s = static_cast<double>(size.width) / K.width;
    K.fx *= s, K.fy *= s;
    K.cx = (size.width - 1) / 2.0, K.cy = (size.height - 1) / 2.0;
  }
  K.width = size.width;
  K.height = size.height;
  return K;
}

std::unique_ptr<tool::ToolDetector> makeDetector(const tool::ToolOptions& o) {
  if (o.detector == "surface")
    return tool::makeSurfaceTool(o);
  if (o.detector == "skin")
    return tool::makeSkinTool(o);
  if (o.detector == "hand")
    return tool::makeHandTool(o);
  if (o.detector == "wrist")
    return tool::makeWristTool(o);
  if (o.detector == "pointing")
    return tool::makePointingTool(o);
  badInput("unknown detector '" + o.detector.toStdString() +
           "' (surface, skin, wrist, hand or pointing)");
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const Arguments args = parse(argc, argv);
  std::unique_ptr<tool::ToolDetector> detector;
  try {
    detector = makeDetector(args.tool);
  } catch (const std::exception& e) {
    badInput(e.what());
  }
  const FrameNeeds needs = detector->needs();
  if (needs != FrameNeeds::Depth && args.rgb.empty())
    badInput("the " + args.tool.detector.toStdString() + " detector needs --rgb frames");
  if (needs != FrameNeeds::Rgb && args.depth.empty())
    badInput("the " + args.tool.detector.toStdString() + " detector needs --depth frames");
  if (!args.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out, ec);
    if (ec)
      badInput("cannot create --out " + args.out + ": " + ec.message());
  }

  const std::size_t n = std::max(args.rgb.size(), args.depth.size());
  RgbdFrame frame;
  cv::Mat overlay;
  for (std::size_t i = 0; i < n; ++i) {
    QJsonObject line;
    line["frame"] = static_cast<int>(i);
    frame.bgr.release();
    frame.depth_m.release();
    try {
      if (!args.rgb.empty()) {
        frame.bgr = cv::imread(args.rgb[i], cv::IMREAD_COLOR);
        if (frame.bgr.empty())
          badInput("cannot read an image from " + args.rgb[i]);
        line["rgb"] = QString::fromStdString(args.rgb[i]);
      }
      if (!args.depth.empty()) {
        frame.depth_m = readDepthPngMm(args.depth[i]);
        line["depth"] = QString::fromStdString(args.depth[i]);
      }
    } catch (const std::exception& e) {
      badInput(e.what());
    }
    const cv::Mat& any = frame.bgr.empty() ? frame.depth_m : frame.bgr;
    frame.intrinsics = intrinsicsFor(args, any.size());
    frame.stamp_s = static_cast<double>(i) / args.fps;
    if (!frame.bgr.empty())
      frame.bgr.copyTo(overlay);
    else
      colourMapDepth(frame.depth_m, overlay);
    detector->run(frame, line, overlay);
    std::cout << QJsonDocument(line).toJson(QJsonDocument::Compact).toStdString() << std::endl;
    if (!args.out.empty()) {
      const std::filesystem::path source(args.rgb.empty() ? args.depth[i] : args.rgb[i]);
      const std::filesystem::path file =
          std::filesystem::path(args.out) / (source.stem().string() + "_overlay.png");
      if (!cv::imwrite(file.string(), overlay))
        badInput("cannot write " + file.string());
    }
  }
  return 0;
}
