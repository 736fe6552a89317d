#include "core/track/frontal_face_warp.h"

#include <opencv2/imgproc.hpp>

namespace fc {

FrontalWarpMaps frontalWarpMaps(const CylinderModel& cyl, const HeadPose& reference, const HeadPose& pose,
                                const PinholeCamera& cam, const cv::Rect& region, double minFacing) {
  FrontalWarpMaps m;
  m.region = region;
  m.mapX.create(region.size(), CV_32F);
  m.mapY.create(region.size(), CV_32F);
  for (int y = 0; y < region.height; ++y) {
    float* mx = m.mapX.ptr<float>(y);
    float* my = m.mapY.ptr<float>(y);
    for (int x = 0; x < region.width; ++x) {
      mx[x] = my[x] = -1;
      const auto hit = cyl.rayHit(reference, cam, region.x + x, region.y + y);
      if (!hit || cyl.facing(pose, *hit) < minFacing) continue;
      const Eigen::Vector3d X = pose.apply(*hit);
      if (X.z() <= 1) continue;
      const Eigen::Vector2d u = cam.project(X);
      mx[x] = float(u.x());
      my[x] = float(u.y());
    }
  }
  return m;
}

cv::Mat warpToFrontal(const cv::Mat& frame, const FrontalWarpMaps& maps) {
  cv::Mat out;
  cv::remap(frame, out, maps.mapX, maps.mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace fc
