#include "core/clone/feature_tracker.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/features/feature_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {
namespace {

bool present(const cv::Point2f& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void FeatureTracker::buildPyramid(const cv::Mat& grey, std::vector<cv::Mat>& pyr) const {
  const int side = std::max({opt_.window, opt_.eyelidWindow, opt_.browWindow, opt_.mouthCornerExtrapolationWindow});  // the pyramid's border serves the larger window
  const cv::Size win(side, side);
  if (opt_.highPassSigma <= 0) {
    cv::buildOpticalFlowPyramid(grey, pyr, win, opt_.pyramidLevels);
    return;
  }
  cv::Mat blur, highPass;
  if (!mask_.empty() && mask_.size() == grey.size()) {
    cv::Mat g, num;
    grey.convertTo(g, CV_32F);
    cv::GaussianBlur(g.mul(mask_), num, cv::Size(), opt_.highPassSigma);
    cv::Mat hp = (g - num / cv::max(maskBlur_, 1e-3)).mul(mask_) + 128.0;
    hp.convertTo(highPass, CV_8U);
    cv::buildOpticalFlowPyramid(highPass, pyr, win, opt_.pyramidLevels);
    return;
  }
  cv::GaussianBlur(grey, blur, cv::Size(), opt_.highPassSigma);
  // grey − blur, centred on mid-grey; 8-bit keeps LK on its fast integer path.
  cv::addWeighted(grey, 1.0, blur, -1.0, 128.0, highPass);
  cv::buildOpticalFlowPyramid(highPass, pyr, win, opt_.pyramidLevels);
}

void FeatureTracker::reset(const cv::Mat& neutral, const std::vector<cv::Point2f>& neutralPoints,
                           const cv::Mat& surfaceMask) {
  mask_.release();
  if (opt_.maskNoSurface && opt_.highPassSigma > 0 && !surfaceMask.empty() && surfaceMask.size() == neutral.size()) {
    cv::Mat m = surfaceMask != 0;
    m.convertTo(mask_, CV_32F, 1.0 / 255);
    cv::GaussianBlur(mask_, maskBlur_, cv::Size(), opt_.highPassSigma);
  }
  neutral_ = neutralPoints;
  neutralPyr_.clear();
  buildPyramid(neutral, neutralPyr_);
  prevPyr_ = neutralPyr_;
  points_.assign(neutral_.size(), TrackedPoint{});
  for (size_t i = 0; i < neutral_.size(); ++i) {
    points_[i].position = neutral_[i];
    points_[i].confidence = present(neutral_[i]) ? 1.f : 0.f;
  }
}

void FeatureTracker::trackFb(const std::vector<cv::Mat>& pyrA, const std::vector<cv::Mat>& pyrB,
                             const std::vector<cv::Point2f>& from, std::vector<cv::Point2f>& seed,
                             std::vector<float>& fb, int window) {
  const cv::Size win(window, window);
  const cv::TermCriteria crit(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, opt_.maxIterations, opt_.epsilon);
  std::vector<uchar> st1, st2;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(pyrA, pyrB, from, seed, st1, err, win, opt_.pyramidLevels, crit,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  std::vector<cv::Point2f> back = from;  // the backward pass starts where the point came from
  cv::calcOpticalFlowPyrLK(pyrB, pyrA, seed, back, st2, err, win, opt_.pyramidLevels, crit,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  fb.resize(from.size());
  for (size_t i = 0; i < from.size(); ++i)
    fb[i] = (st1[i] && st2[i]) ? float(cv::norm(back[i] - from[i])) : std::numeric_limits<float>::infinity();
}

void FeatureTracker::reseed(const std::vector<cv::Point2f>& positions) {
  for (size_t i = 0; i < points_.size() && i < positions.size(); ++i)
    if (present(neutral_[i]) && present(positions[i])) points_[i].position = positions[i];
}

int FeatureTracker::windowOf(size_t point) const {
  const bool eyelid = point >= size_t(kMajorFeatureCount) && point < size_t(kMajorFeatureCount + 4);
  if (eyelid && opt_.eyelidWindow > 0) return opt_.eyelidWindow;
  const bool brow = point < 4;  // extendedFeaturePoints(): the four brow points first
  if (brow && opt_.browWindow > 0) return opt_.browWindow;
  return opt_.window;
}

const std::vector<TrackedPoint>& FeatureTracker::track(const cv::Mat& stabilised) {
  std::vector<cv::Mat> pyr;
  buildPyramid(stabilised, pyr);
  // One LK pass per window size (the eyelids and the brows may have their own).
  std::vector<int> windows;
  for (size_t i = 0; i < neutral_.size(); ++i)
    if (std::find(windows.begin(), windows.end(), windowOf(i)) == windows.end()) windows.push_back(windowOf(i));
  for (int w : windows) trackGroup(pyr, w);
  if (opt_.mouthCornerExtrapolationWindow > 0) extrapolateMouthCorners(pyr);
  prevPyr_ = std::move(pyr);
  return points_;
}

void FeatureTracker::extrapolateMouthCorners(const std::vector<cv::Mat>& pyr) {
  std::vector<size_t> idx;
  std::vector<cv::Point2f> from, seed;
  const int wide = opt_.mouthCornerExtrapolationWindow;
  for (size_t i : {size_t(kMouthCornerRight), size_t(kMouthCornerLeft)})
    // Only a match that came home from the neutral template: a frame-to-frame or held point
    // has no neutral-anchored motion to extrapolate.
    if (i < neutral_.size() && present(neutral_[i]) && points_[i].source == TrackedPoint::Source::Anchored &&
        windowOf(i) < wide) {
      idx.push_back(i);
      from.push_back(neutral_[i]);
      seed.push_back(points_[i].position);
    }
  if (idx.empty()) return;
  std::vector<float> fb;
  trackFb(neutralPyr_, pyr, from, seed, fb, wide);
  for (size_t j = 0; j < idx.size(); ++j) {
    if (!(fb[j] <= float(opt_.fbThresholdPx))) continue;  // the wide match is not trusted: keep the narrow one
    TrackedPoint& p = points_[idx[j]];
    const double w1 = windowOf(idx[j]), w2 = wide;
    const float a = float(w2 * w2 / (w2 * w2 - w1 * w1));  // d0 = a·d1 + (1 − a)·d2
    const cv::Point2f d1 = p.position - from[j], d2 = seed[j] - from[j];
    p.position = from[j] + a * d1 + (1 - a) * d2;
  }
}

void FeatureTracker::trackGroup(const std::vector<cv::Mat>& pyr, int window) {
  std::vector<size_t> idx;
  std::vector<cv::Point2f> from, seed, prevPos;
  for (size_t i = 0; i < neutral_.size(); ++i)
    if (present(neutral_[i]) && windowOf(i) == window) {
      idx.push_back(i);
      from.push_back(neutral_[i]);
      seed.push_back(points_[i].position);
      prevPos.push_back(points_[i].position);
    }
  if (!idx.empty()) {
    // Two seeds per point: where it was last frame (the usual case) and its neutral position
    // (recovers a point that drifted onto moving texture as soon as its neighbourhood looks
    // neutral again). The seed whose match comes home best wins. A point within half a pixel
    // of neutral has one seed in effect, so it is tracked once (at rest that is most points).
    const size_t n = idx.size();
    std::vector<float> fb;
    trackFb(neutralPyr_, pyr, from, seed, fb, window);
    // The neutral seed only where the last position's match did not come home well: in
    // smooth motion the first match is good, and LK's cost is per tracked point.
    std::vector<size_t> second;  // j of the points that also try the neutral seed
    std::vector<cv::Point2f> from2, seed2;
    for (size_t j = 0; j < n; ++j)
      if (cv::norm(prevPos[j] - from[j]) > 0.5 && !(fb[j] <= float(opt_.secondSeedAboveFbPx))) {
        second.push_back(j);
        from2.push_back(from[j]);
        seed2.push_back(from[j]);
      }
    if (!second.empty()) {
      std::vector<float> fb2;
      trackFb(neutralPyr_, pyr, from2, seed2, fb2, window);
      for (size_t k = 0; k < second.size(); ++k) {
        const size_t j = second[k];
        if (fb2[k] < fb[j]) {
          seed[j] = seed2[k];
          fb[j] = fb2[k];
        }
      }
    }
    const float thr = float(opt_.fbThresholdPx);

    std::vector<size_t> retry;
    for (size_t j = 0; j < idx.size(); ++j) {
      TrackedPoint& p = points_[idx[j]];
      if (fb[j] <= thr) {
        p.position = seed[j];
        p.fbErrorPx = fb[j];
        p.confidence = 1.f / (1.f + (fb[j] / thr) * (fb[j] / thr));
        p.source = TrackedPoint::Source::Anchored;
      } else {
        retry.push_back(j);
      }
    }
    if (!retry.empty()) {
      std::vector<cv::Point2f> f2, s2;
      for (size_t j : retry) {
        f2.push_back(prevPos[j]);
        s2.push_back(prevPos[j]);
      }
      std::vector<float> fb2;
      trackFb(prevPyr_, pyr, f2, s2, fb2, window);
      for (size_t r = 0; r < retry.size(); ++r) {
        TrackedPoint& p = points_[idx[retry[r]]];
        if (fb2[r] <= thr) {
          p.position = s2[r];
          p.fbErrorPx = fb2[r];
          p.confidence = 0.5f / (1.f + (fb2[r] / thr) * (fb2[r] / thr));
          p.source = TrackedPoint::Source::FrameToFrame;
        } else {
          p.fbErrorPx = std::isfinite(fb2[r]) ? fb2[r] : fb[retry[r]];
          p.confidence *= 0.5f;
          p.source = TrackedPoint::Source::Held;
          // Held for several frames: its last position is no longer evidence of anything;
          // fall back to neutral rather than show a stale expression.
          if (p.confidence < 0.1f) p.position = neutral_[idx[retry[r]]];
        }
      }
    }
  }
}

}  // namespace fc
