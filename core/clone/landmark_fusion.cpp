#include "core/clone/landmark_fusion.h"

#include <algorithm>
#include <cmath>

namespace fc {
namespace {

bool present(const cv::Point2f& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void LandmarkFusion::reset(const std::vector<cv::Point2f>& neutral, double iodPx) {
  neutral_ = neutral;
  iodPx_ = iodPx > 0 ? iodPx : 1;
  networkNeutral_.assign(neutral.size(), cv::Point2f(0, 0));
  neutralFrames_ = 0;
}

void LandmarkFusion::addNeutral(const std::vector<cv::Point2f>& network) {
  ++neutralFrames_;
  for (size_t i = 0; i < networkNeutral_.size() && i < network.size(); ++i)
    networkNeutral_[i] += (network[i] - networkNeutral_[i]) / float(neutralFrames_);
}

std::vector<TrackedPoint> LandmarkFusion::fuse(const std::vector<TrackedPoint>& lk,
                                               const std::vector<cv::Point2f>& network) const {
  std::vector<TrackedPoint> out = lk;
  if (!hasNeutral()) return out;
  const double a = opt_.deadZoneIod * iodPx_, b = std::max(opt_.fullTrustIod * iodPx_, a + 1e-6);
  for (size_t i = 0; i < out.size() && i < neutral_.size() && i < network.size(); ++i) {
    if (!present(neutral_[i]) || !present(network[i])) continue;
    if (!opt_.points.empty() && std::find(opt_.points.begin(), opt_.points.end(), int(i)) == opt_.points.end()) continue;
    const cv::Point2f dNet = float(opt_.networkGain) * (network[i] - networkNeutral_[i]);
    const cv::Point2f dLk = lk[i].position - neutral_[i];
    const cv::Point2f r = dNet - dLk;
    const double w = lk[i].source == TrackedPoint::Source::Held ? 1.0 : std::clamp((cv::norm(r) - a) / (b - a), 0.0, 1.0);
    out[i].position = lk[i].position + float(w) * r;
    if (w >= 1) out[i].confidence = std::max(out[i].confidence, 0.5f);
  }
  return out;
}

}  // namespace fc
