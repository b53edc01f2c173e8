#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/robot/depth_io.h"
#include "tests/vision/common/vision_scene.h"
using namespace handover;
int main(int argc, char** argv) {
  test::VisionSceneOptions o;
  if (argc > 1)
    o.scenario = argv[1];
  if (argc > 2)
    o.object = argv[2];
  test::VisionScene scene(o);
  test::SceneView v;
  double d = argc > 3 ? atof(argv[3]) : 0.8;
  scene.view(test::VisionScene::cameraFacing(scene.taskObjectCentre(), d), v);
  cv::imwrite("rgb.png", v.frame.bgr);
  cv::Mat c;
  colourMapDepth(v.frame.depth_m, c, 0.4f, 1.6f);
  cv::imwrite("depth.png", c);
  cv::Mat l;
  v.labels.convertTo(l, CV_8U, 28);
  cv::applyColorMap(l, l, cv::COLORMAP_JET);
  cv::imwrite("labels.png", l);
  cv::Mat all;
  cv::hconcat(std::vector<cv::Mat>{v.frame.bgr, c, l}, all);
  cv::resize(all, all, {}, 0.6, 0.6);
  cv::imwrite("all.png", all);
  auto palm = scene.world().human().T_world_palm();
  printf("palm %f %f %f\nobj %f %f %f\n", palm.translation().x(), palm.translation().y(),
         palm.translation().z(), scene.taskObjectCentre().x(), scene.taskObjectCentre().y(),
         scene.taskObjectCentre().z());
  std::cout << palm.linear() << std::endl;
}
