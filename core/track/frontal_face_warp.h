#pragma once
// The pose-stabilised frontal face (what the cloning pipeline tracks expressions in): the
// cylinder's face side as it looked at the reference pose, sampled from a frame in which the
// head is at `pose`. Each output pixel is ray-cast onto the cylinder at the reference pose
// and the surface point re-projected at the current pose; cv::remap does the sampling.

#include "core/track/cylinder_model.h"

#include <opencv2/core.hpp>

namespace fc {

struct FrontalWarpMaps {
  cv::Mat mapX, mapY;  // CV_32F, region-sized; −1 where the cylinder is missed or turned away
  cv::Rect region;     // the output's place in the reference image
};

// region: the part of the reference view to produce (e.g. projectedFaceRect at the
// reference pose). minFacing: surface turned further away than this at `pose` is left black.
FrontalWarpMaps frontalWarpMaps(const CylinderModel& cyl, const HeadPose& reference, const HeadPose& pose,
                                const PinholeCamera& cam, const cv::Rect& region, double minFacing = 0.15);

cv::Mat warpToFrontal(const cv::Mat& frame, const FrontalWarpMaps& maps);

}  // namespace fc
