#include "core/detect/cnn_landmarks.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/detect/blazeface_decoding.h"
#include "core/detect/cnn_point_offsets.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/landmark_net.h"

namespace fc {

namespace {

// Crop geometry, chosen on dlib's training faces (docs/detection.md, "landmark network"):
// the detector box's square moved down by 0.15 of its side (the network wants the chin in
// and less forehead than the cascade's framing gives); the second pass's square 1.2× the
// extent of the first pass's points, centred 0.1 of that extent below their middle.
constexpr double kBoxScale = 1.0;      // crop side / box side
constexpr double kBoxShiftY = 0.15;    // crop centre below box centre, in box sides
constexpr double kPointsScale = 1.2;   // crop side / extent of the 68 points
constexpr double kPointsShiftY = 0.1;  // crop centre below the points' middle, in extents
// Mirror disagreement (in eye distances) at which a point's confidence is 0.5. Set a priori
// at half the goal of 10 %; on the training faces points above 0.5 err 4.4 %, below 5.3 %.
constexpr double kHalfConfidence = 0.05;

LandmarkNet68* threadNet() {
  // One network per thread (cv::dnn::Net keeps per-call buffers); nullptr when the model
  // file is absent, so callers fall back to the geometric stages.
  thread_local std::unique_ptr<LandmarkNet68> net;
  thread_local bool tried = false;
  if (!tried) {
    tried = true;
    if (LandmarkNet68::available()) net = std::make_unique<LandmarkNet68>();
  }
  return net.get();
}

// Angle of the line between the centres of the 68 points' eyes (iBUG 37–42, 43–48).
double networkEyeLineRoll(const std::vector<cv::Point2f>& ibug) {
  cv::Point2f right(0, 0), left(0, 0);
  for (int i = 36; i < 42; ++i) right += ibug[i] / 6.f;
  for (int i = 42; i < 48; ++i) left += ibug[i] / 6.f;
  const cv::Point2f d = left - right;
  return std::atan2(d.y, d.x);
}

bool hasEyeKeypoints(const FaceCandidate& face) { return face.keypoints.size() >= size_t(kBfKeypointCount); }

}  // namespace

double eyeLineRoll(const FaceCandidate& face) {
  if (!hasEyeKeypoints(face)) return 0;
  const cv::Point2f d = face.keypoints[kBfLeftEye] - face.keypoints[kBfRightEye];
  // No dead zone: turning only above 3–8° made no difference on the training faces
  // (4.25–4.27 % against 4.28 %).
  return std::atan2(d.y, d.x);
}

cv::Rect2f landmarkCropFromBox(const cv::Rect2f& box) {
  const float side = float(kBoxScale * std::max(box.width, box.height));
  const float cx = box.x + box.width / 2, cy = float(box.y + box.height / 2 + kBoxShiftY * box.height);
  return {cx - side / 2, cy - side / 2, side, side};
}

cv::Rect2f landmarkCropFromPoints(const std::vector<cv::Point2f>& pts) {
  float x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const auto& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const float extent = std::max(x1 - x0, y1 - y0);
  const float side = float(kPointsScale * extent);
  const float cx = (x0 + x1) / 2, cy = float((y0 + y1) / 2 + kPointsShiftY * extent);
  return {cx - side / 2, cy - side / 2, side, side};
}

std::optional<CnnLandmarks> cnnLandmarks(const cv::Mat& bgr, const FaceCandidate& face, const CnnLandmarkOptions& o) {
  LandmarkNet68* net = threadNet();
  // No crop to take from an empty box: the geometric stages (proportions in the box) decide.
  if (!net || !(face.box.width >= 1 && face.box.height >= 1)) return std::nullopt;
  CnnLandmarks out;
  auto pass = [&](const cv::Rect2f& crop, double roll) {
    out.disagreement.assign(LandmarkNet68::kPoints, 0.f);
    if (!o.mirror) {
      out.ibug = net->run(bgr, crop, roll);
      return;
    }
    auto [plain, m] = net->runBoth(bgr, crop, roll);
    out.ibug = std::move(plain);
    const double iod = cv::norm(out.ibug[36] - out.ibug[45]) + 1e-6;  // outer eye corners
    for (size_t i = 0; i < m.size(); ++i) {
      out.disagreement[i] = float(cv::norm(out.ibug[i] - m[i]) / iod);
      out.ibug[i] = (out.ibug[i] + m[i]) * 0.5f;
    }
  };
  // The network was trained on upright faces: levelling the eyes first takes the roll out of
  // what it has to cope with (training faces 4.54 → 4.28 % mean, worst point of any face
  // 20.8 → 13.4 %). The turn rides in the crop's warp: no extra cost.
  double roll = o.levelEyes ? eyeLineRoll(face) : 0;
  const cv::Rect2f crop = landmarkCropFromBox(face.box);
  pass(crop, roll);
  if (o.levelEyes && o.relevelDegrees > 0 && hasEyeKeypoints(face)) {
    // BlazeFace's keypoints without re-framing are sometimes 10–20° off (a training face:
    // −9.8° for an annotated +12.3°), and a crop turned the wrong way is worse than none.
    // The network's own eye line then disagrees with the turn: run again levelled by it.
    const double byNetwork = networkEyeLineRoll(out.ibug);
    if (std::abs(std::remainder(byNetwork - roll, 2 * CV_PI)) >= o.relevelDegrees * CV_PI / 180)
      pass(crop, roll = byNetwork);
  }
  if (o.secondPass) pass(landmarkCropFromPoints(out.ibug), roll);
  return out;
}

std::optional<FeaturePoints2D> cnnFeaturePoints(const cv::Mat& bgr, const FaceCandidate& face,
                                                const CnnLandmarkOptions& o) {
  const auto lm = cnnLandmarks(bgr, face, o);
  if (!lm) return std::nullopt;
  FeaturePoints2D fp;
  fp.points = featurePointsFromIbug68(lm->ibug);
  if (const CnnPointOffsets* off = CnnPointOffsets::current(); off && o.applyOffsets) off->apply(fp.points);
  fp.landmarkNet = true;
  for (const auto& d : extendedFeaturePoints()) {
    // Without the mirror pass there is no evidence of doubt: a fixed middling confidence.
    const double dis = o.mirror ? lm->disagreement[d.ibug68 - 1] : kHalfConfidence;
    fp.confidence.push_back(float(1 / (1 + std::pow(dis / kHalfConfidence, 2))));
  }
  return fp;
}

}  // namespace fc
