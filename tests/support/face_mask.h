#pragma once
// Test helpers shared by the renderer tests: the pixels a SyntheticRenderer drew the face on,
// found without its internals (render the same pose over black and over white: the pixels
// that agree are the face's), and the overlap of two masks.
#include "core/synth/synthetic_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace fc::test {

inline cv::Mat faceMask(SyntheticRenderer& r, const Positions* deformed, const HeadPose& pose, SceneOptions scene) {
  scene.background = cv::Mat(scene.camera.height, scene.camera.width, CV_8UC3, cv::Scalar::all(0));
  const cv::Mat onBlack = r.render(deformed, pose, scene);
  scene.background.setTo(cv::Scalar::all(255));
  const cv::Mat onWhite = r.render(deformed, pose, scene);
  cv::Mat diff, mask;
  cv::absdiff(onBlack, onWhite, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  cv::compare(diff, 0, mask, cv::CMP_EQ);
  return mask;
}

inline double maskIoU(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  return double(cv::countNonZero(i)) / std::max(1, cv::countNonZero(u));
}

}  // namespace fc::test
