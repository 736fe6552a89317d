#include "core/detect/feature_point_init.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "core/detect/cascade_face_detector.h"
#include "core/detect/cnn_landmarks.h"
#include "core/detect/image_utils.h"
#include "core/detect/keypoint_shape.h"
#include "core/detect/lip_colour.h"
#include "core/detect/local_refinement.h"
#include "core/detect/mean_shape.h"

namespace fc {

namespace {

cv::CascadeClassifier& eyeCascade() {
  // One per thread: CascadeClassifier keeps per-call scratch state.
  thread_local cv::CascadeClassifier c = loadOpenCvCascade("haarcascades/haarcascade_eye.xml");
  return c;
}

cv::Point2f centre(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

}  // namespace

std::optional<std::pair<cv::Point2f, cv::Point2f>> findEyeCentres(const cv::Mat& grey, const cv::Rect2f& box) {
  // Search the band where eyes can be (top 15%..62% of the face box), slightly wider than the box.
  const cv::Rect image(0, 0, grey.cols, grey.rows);
  const cv::Rect band = cv::Rect(int(box.x - 0.05f * box.width), int(box.y + 0.15f * box.height),
                                 int(1.1f * box.width), int(0.47f * box.height)) & image;
  if (band.width < 20 || band.height < 10) return std::nullopt;
  // The eye cascade's window is 20 px: resample the band so the face box is kEyeSearchFace
  // px wide, which puts eyes (~0.22 of the box) at ~24 px whatever the face size. Small
  // faces are magnified (they would otherwise never be found), large ones reduced (speed).
  constexpr float kEyeSearchFace = 110.f;
  const float k = kEyeSearchFace / box.width;
  cv::Mat roi;
  cv::resize(grey(band), roi, cv::Size(), k, k, k > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
  cv::equalizeHist(roi, roi);
  std::vector<cv::Rect> found;
  eyeCascade().detectMultiScale(roi, found, 1.08, 2, 0, cv::Size(int(0.12f * kEyeSearchFace), int(0.12f * kEyeSearchFace)),
                                cv::Size(int(0.42f * kEyeSearchFace), int(0.42f * kEyeSearchFace)));
  std::vector<cv::Rect2f> eyes;
  for (const auto& e : found) eyes.emplace_back(e.x / k, e.y / k, e.width / k, e.height / k);
  // The best pair: one eye on each half of the box, similar size, about level, at a
  // plausible distance. Scored by how close the pair is to the textbook geometry.
  const float midX = box.x + box.width / 2;
  double bestCost = 1e9;
  std::optional<std::pair<cv::Point2f, cv::Point2f>> best;
  for (const auto& a : eyes)
    for (const auto& b : eyes) {
      const cv::Point2f ca = centre(a) + cv::Point2f(band.tl()), cb = centre(b) + cv::Point2f(band.tl());
      if (!(ca.x < midX && cb.x > midX)) continue;
      const float d = float(cv::norm(cb - ca));
      const float size = float(a.width + b.width) / 2;
      if (d < 0.25f * box.width || d > 0.65f * box.width) continue;
      if (std::abs(cb.y - ca.y) > 0.25f * d) continue;
      if (std::max(a.width, b.width) > 1.6f * std::min(a.width, b.width)) continue;
      const double cost = std::abs(d / box.width - 0.38) + std::abs((ca.x + cb.x) / 2 - midX) / box.width +
                          std::abs(size / box.width - 0.22) + std::abs(cb.y - ca.y) / d;
      if (cost < bestCost) bestCost = cost, best = std::make_pair(ca, cb);
    }
  return best;
}

FeaturePoints2D initFeaturePoints(const cv::Mat& image, const cv::Rect2f& box, const FeatureInitOptions& options) {
  return initFeaturePoints(image, FaceCandidate{box, 0.f, {}}, options);
}

LandmarkMethod defaultLandmarkMethod() { return LandmarkMethod::Cnn; }

const char* toString(LandmarkMethod m) { return m == LandmarkMethod::Cnn ? "cnn" : "geometric"; }

LandmarkMethod landmarkMethodFromString(const std::string& name) {
  if (name == "cnn") return LandmarkMethod::Cnn;
  if (name == "geometric") return LandmarkMethod::Geometric;
  throw std::invalid_argument("unknown landmark method '" + name + "' (cnn, geometric)");
}

FeaturePoints2D initFeaturePoints(const cv::Mat& image, const FaceCandidate& face, const FeatureInitOptions& options) {
  if (image.empty() || image.depth() != CV_8U) throw std::invalid_argument("initFeaturePoints: needs an 8-bit image");
  if (options.landmarks == LandmarkMethod::Cnn) {
    CnnLandmarkOptions co;
    co.mirror = options.cnnMirror, co.secondPass = options.cnnSecondPass;
    co.levelEyes = options.cnnLevelEyes;
    if (!options.cnnRelevel) co.relevelDegrees = 0;
    if (auto fp = cnnFeaturePoints(image, face, co)) return *fp;
  }
  const cv::Rect2f& box = face.box;
  const MeanShape& shape = MeanShape::current();
  auto toImage = [&](const cv::Point2f& u) { return cv::Point2f(box.x + u.x * box.width, box.y + u.y * box.height); };
  FeaturePoints2D fp;
  for (const auto& p : shape.points) fp.points.push_back(toImage(p));
  fp.confidence.assign(fp.points.size(), 0.3f);
  // An empty box puts every point at one spot: there is no face frame to refine in, so the
  // proportions are all there is (low confidence says so).
  if (!(box.width >= 1 && box.height >= 1)) return fp;
  const cv::Mat grey = detail::toGrey(image);

  const KeypointShape* kshape = KeypointShape::current();
  if (options.useKeypoints && kshape && face.keypoints.size() >= kshape->keypoints.size()) {
    fp.points = placeKeypointShape(*kshape, face.keypoints);
    for (auto& c : fp.confidence) c += 0.3f;
    fp.keypointsAligned = true;
  } else if (options.useEyeAlignment) {
    if (const auto eyes = findEyeCentres(grey, box)) {
      // The similarity transform taking the mean shape's eye centres onto the found ones.
      // Two correspondences fix a similarity exactly; in complex numbers z' = a·z + b, so
      // this is two lines rather than a least-squares call (cv::estimateAffinePartial2D
      // would add RANSAC we do not need).
      using C = std::complex<double>;
      const cv::Point2f m0 = toImage(shape.eyeRight), m1 = toImage(shape.eyeLeft);
      const C z0(m0.x, m0.y), z1(m1.x, m1.y), w0(eyes->first.x, eyes->first.y), w1(eyes->second.x, eyes->second.y);
      const C a = (w1 - w0) / (z1 - z0), b = w0 - a * z0;
      // Trust the eyes only if they do not tear the shape away from the box: a cascade hit
      // on a brow or a nostril gives an implausible scale or tilt.
      const double s = std::abs(a), angle = std::abs(std::arg(a)) * 180 / CV_PI;
      if (s > 0.7 && s < 1.4 && angle < 25) {
        for (auto& p : fp.points) {
          const C w = a * C(p.x, p.y) + b;
          p = cv::Point2f(float(w.real()), float(w.imag()));
        }
        for (auto& c : fp.confidence) c += 0.3f;
        fp.eyesFound = true;
      }
    }
  }

  LocalRefinementOptions lo;
  lo.eyes = options.refineEyes, lo.mouth = options.refineMouth, lo.brows = options.refineBrows;
  const PartTemplates* templates = PartTemplates::current();
  if (templates && (lo.eyes || lo.mouth || lo.brows)) {
    for (const PartMatch& m : refineFeaturePointsLocally(grey, fp.points, *templates, lo))
      if (m.moved)
        for (const auto& part : templates->parts)
          if (part.name == m.name)
            for (int i : part.points) fp.confidence[i] += 0.2f;
  }
  if (options.lipColour && refineMouthByLipColour(image, fp.points).found)
    for (int i : {8, 9, 10, 11}) fp.confidence[i] += 0.1f;
  // The mouth moves most between people and expressions: on dlib's training faces its points
  // err 6.5–13 % against the eye corners' 5–8 % under the same evidence (docs/detection.md).
  for (int i : {8, 9, 10, 11}) fp.confidence[i] -= 0.2f;
  for (auto& c : fp.confidence) c = std::clamp(c, 0.f, 1.f);
  return fp;
}

float interOcularDistance(const std::vector<cv::Point2f>& points) {
  CV_Assert(int(points.size()) > kLeftEyeOuter);
  return float(cv::norm(points[kRightEyeOuter] - points[kLeftEyeOuter]));
}

}  // namespace fc
