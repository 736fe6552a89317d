#include "core/detect/landmark_evaluation.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>

namespace fc {

bool matchesTruth(const cv::Rect2f& d, const cv::Rect& t) {
  const cv::Point2f c(d.x + d.width / 2, d.y + d.height / 2);
  const float ratio = d.width / float(std::max(1, t.width));
  return cv::Rect2f(t).contains(c) && ratio > 0.5f && ratio < 2.f;
}

void forEachMatchedFace(const std::vector<AnnotatedImage>& images, FaceDetector& detector, const MatchedFaceUse& use,
                        const std::function<bool(const FaceCandidate&)>& accept) {
  for (const auto& img : images) {
    const cv::Mat bgr = cv::imread(img.file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw DetectError("cannot read image: " + img.file.string());
    const auto dets = detector.detect(bgr);
    for (const auto& f : img.faces) {
      if (f.ignore || f.ibug.size() != 68) continue;
      for (const auto& d : dets)
        if ((!accept || accept(d)) && matchesTruth(d.box, f.box)) {
          use(bgr, f, d);
          break;
        }
    }
  }
}

LandmarkEvaluation::ConfidenceSplit LandmarkEvaluation::errorByConfidence(float threshold) const {
  ConfidenceSplit c;
  for (const auto& f : faces)
    if (f.detected)
      for (int k = 0; k < kMajorFeatureCount; ++k) {
        if (f.confidence[size_t(k)] >= threshold) {
          c.meanAbove += f.pointError[size_t(k)];
          ++c.above;
        } else {
          c.meanBelow += f.pointError[size_t(k)];
          ++c.below;
        }
      }
  if (c.above) c.meanAbove /= c.above;
  if (c.below) c.meanBelow /= c.below;
  return c;
}

LandmarkEvaluation evaluateLandmarks(const std::vector<AnnotatedImage>& images, FaceDetector& detector,
                                     const FeatureInitOptions& options) {
  LandmarkEvaluation ev;
  for (const auto& img : images) {
    const cv::Mat bgr = cv::imread(img.file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw DetectError("cannot read image: " + img.file.string());
    ++ev.images;
    const auto dets = detector.detect(bgr);
    std::vector<bool> used(dets.size(), false);
    for (const auto& f : img.faces) {
      if (f.ignore || f.ibug.size() != 68) continue;
      FaceEvaluation fe;
      fe.truthBox = f.box;
      const auto truth = featurePointsFromIbug68(f.ibug);
      const double iod = interOcularDistance(truth);
      const cv::Point2f eyeMid = (truth[kRightEyeOuter] + truth[kLeftEyeOuter]) * 0.5f;
      fe.frontal = std::abs(f.ibug[30].x - eyeMid.x) < 0.1 * iod;  // iBUG 31 = nose tip
      // The best-scoring unused detection that matches (detections are sorted best first).
      for (size_t i = 0; i < dets.size(); ++i) {
        if (used[i] || !matchesTruth(dets[i].box, f.box)) continue;
        used[i] = true;
        fe.detected = true;
        const FeaturePoints2D fp = initFeaturePoints(bgr, dets[i], options);
        fe.eyesFound = fp.eyesFound || fp.keypointsAligned || fp.landmarkNet;
        fe.confidence = fp.confidence;
        for (size_t k = 0; k < truth.size(); ++k) fe.pointError.push_back(cv::norm(fp.points[k] - truth[k]) / iod);
        break;
      }
      ev.faces.push_back(fe);
    }
    for (size_t i = 0; i < dets.size(); ++i) {
      if (used[i]) continue;
      // Unannotated (ignored) faces do not count as false positives.
      bool onIgnored = false;
      for (const auto& f : img.faces) onIgnored |= matchesTruth(dets[i].box, f.box);
      if (!onIgnored) ++ev.falsePositives;
    }
  }
  return ev;
}

int LandmarkEvaluation::detectedCount() const {
  return int(std::count_if(faces.begin(), faces.end(), [](const FaceEvaluation& f) { return f.detected; }));
}

double LandmarkEvaluation::detectionRate() const { return faces.empty() ? 0.0 : double(detectedCount()) / faces.size(); }

std::vector<double> LandmarkEvaluation::meanErrorPerPoint(bool frontalOnly) const {
  std::vector<double> sum(extendedFeaturePoints().size(), 0.0);
  int n = 0;
  for (const auto& f : faces) {
    if (!f.detected || (frontalOnly && !f.frontal)) continue;
    for (size_t k = 0; k < sum.size(); ++k) sum[k] += f.pointError[k];
    ++n;
  }
  for (auto& s : sum) s = n ? s / n : NAN;
  return sum;
}

double LandmarkEvaluation::meanError(bool frontalOnly) const {
  const auto per = meanErrorPerPoint(frontalOnly);
  double s = 0;
  for (int k = 0; k < kMajorFeatureCount; ++k) s += per[k];
  return s / kMajorFeatureCount;
}

double LandmarkEvaluation::worstError(bool frontalOnly) const {
  double w = 0;
  for (const auto& f : faces)
    if (f.detected && (!frontalOnly || f.frontal))
      for (int k = 0; k < kMajorFeatureCount; ++k) w = std::max(w, f.pointError[k]);
  return w;
}

}  // namespace fc
