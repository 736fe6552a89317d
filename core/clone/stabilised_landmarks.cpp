#include "core/clone/stabilised_landmarks.h"

#include "core/detect/cnn_landmarks.h"
#include "core/features/feature_points.h"

#include <cmath>

namespace fc {
namespace {

// The other network point on the same eyelid as a feature's own iBUG point (1-based), or 0:
// the lids' middles lie between iBUG 38–39, 44–45, 41–42, 47–48.
int lidPartner(int ibug) {
  switch (ibug) {
    case 38: return 39;
    case 45: return 44;
    case 42: return 41;
    case 47: return 48;
    default: return 0;
  }
}

}  // namespace

bool StabilisedLandmarks::available() { return LandmarkNet68::available(); }

StabilisedLandmarks::StabilisedLandmarks(bool mirror) : net_(std::make_unique<LandmarkNet68>()), mirror_(mirror) {}

void StabilisedLandmarks::setNeutral(const cv::Mat& neutral, const cv::Rect2f& faceBox,
                                     const std::vector<cv::Point2f>& pts) {
  roll_ = 0;
  if (pts.size() > size_t(kLeftEyeOuter) && std::isfinite(pts[kRightEyeOuter].x) && std::isfinite(pts[kLeftEyeOuter].x)) {
    const cv::Point2f d = pts[kLeftEyeOuter] - pts[kRightEyeOuter];
    roll_ = std::atan2(d.y, d.x);
  }
  // Two passes at neutral only: the box's framing is whatever found the face (a detector's, a
  // silhouette's); the second square is the network's own framing of this face.
  const auto first = net_->run(neutral, landmarkCropFromBox(faceBox), roll_);
  crop_ = landmarkCropFromPoints(first);
}

StabilisedLandmarks::Reading StabilisedLandmarks::read(const cv::Mat& stab) {
  std::vector<cv::Point2f> ibug, mirrored;
  if (mirror_) {
    auto both = net_->runBoth(stab, crop_, roll_);
    ibug = std::move(both.first);
    mirrored = std::move(both.second);
  } else {
    ibug = net_->run(stab, crop_, roll_);
  }
  const double iod = cv::norm(ibug[36] - ibug[45]) + 1e-6;
  Reading r;
  for (const auto& d : extendedFeaturePoints()) {
    const int a = d.ibug68, b = lidPartner(a);
    auto at = [&](const std::vector<cv::Point2f>& v) { return b ? (v[size_t(a - 1)] + v[size_t(b - 1)]) * 0.5f : v[size_t(a - 1)]; };
    const cv::Point2f p = at(ibug);
    if (mirror_) {
      const cv::Point2f m = at(mirrored);
      r.points.push_back((p + m) * 0.5f);
      r.disagreement.push_back(float(cv::norm(p - m) / iod));
    } else {
      r.points.push_back(p);
      r.disagreement.push_back(0.f);
    }
  }
  return r;
}

}  // namespace fc
