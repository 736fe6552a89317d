#include "core/track/landmark_check.h"

#include "core/detect/cnn_landmarks.h"
#include "core/detect/face_detector.h"
#include "core/track/landmark_pose.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <memory>

namespace fc {
namespace {

cv::Point2f apply(const Eigen::Matrix3d& s, const cv::Point2f& p) {
  const Eigen::Vector3d q = s * Eigen::Vector3d(p.x, p.y, 1);
  return {float(q.x()), float(q.y())};
}

}  // namespace

LandmarkCheck landmarkNetworkCheck(const FaceCandidate& face, const PinholeCamera& cam) {
  LandmarkCheck c;
  c.start = face;
  const LandmarkPoseModel& model = defaultLandmarkPoseModel();
  if (model.empty()) return c;
  std::shared_ptr<FaceDetector> detector;
  try {
    detector = makeFaceDetector();
  } catch (const std::exception&) {
    return c;
  }
  c.measurePose = [&model, cam, detector](const cv::Mat& frame, const FaceCandidate& expected) {
    LandmarkMeasurement m;
    const cv::Point2f want = (expected.box.tl() + expected.box.br()) * 0.5f;
    const FaceCandidate* best = nullptr;
    double bestDist = 0.5 * expected.box.width;
    const std::vector<FaceCandidate> faces = detector->detect(frame);
    for (const FaceCandidate& f : faces) {
      const double d = cv::norm((f.box.tl() + f.box.br()) * 0.5f - want);
      if (d < bestDist) bestDist = d, best = &f;
    }
    if (!best) return m;
    m.faceFound = true;
    CnnLandmarkOptions o;
    o.mirror = false;  // one pass: the check needs the turn, not the last half pixel
    if (const auto lm = cnnLandmarks(frame, *best, o)) m.pose = landmarkPose(model, lm->ibug, cam);
    return m;
  };
  return c;
}

LandmarkCheckState startLandmarkCheck(const LandmarkCheck& check, const cv::Mat& firstFrame,
                                      const CylinderModel& surface, const HeadPose& firstPose, const PinholeCamera& cam,
                                      const std::optional<LandmarkMeasurement>& firstMeasured) {
  LandmarkCheckState s;
  s.firstTracked = firstPose;
  if (!check.measurePose) return s;
  // Anchors: a 3×3 grid over the middle of the face box, on the surface.
  const cv::Rect2f& b = check.start.box;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      const cv::Point2f p(b.x + b.width * (0.5f + 0.25f * float(i)), b.y + b.height * (0.5f + 0.25f * float(j)));
      if (const auto hit = surface.rayHit(firstPose, cam, p.x, p.y)) {
        s.anchors.push_back(*hit);
        s.anchorPixels.push_back(p);
      }
    }
  s.firstMeasured = firstMeasured ? firstMeasured->pose : check.measurePose(firstFrame, check.start).pose;
  return s;
}

FaceCandidate movedFace(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                        const PinholeCamera& cam) {
  const int n = int(state.anchors.size());
  Eigen::Matrix2Xd from(2, n), to(2, n);
  for (int k = 0; k < n; ++k) {
    from.col(k) = Eigen::Vector2d(state.anchorPixels[size_t(k)].x, state.anchorPixels[size_t(k)].y);
    const Eigen::Vector3d c = pose.apply(state.anchors[size_t(k)]);
    to.col(k) = c.z() > 1e-6 ? cam.project(c) : Eigen::Vector2d(from.col(k));
  }
  const Eigen::Matrix3d sim = Eigen::umeyama(from, to, true);
  FaceCandidate face = check.start;
  const double scale = std::sqrt(std::abs(sim.topLeftCorner<2, 2>().determinant()));
  const cv::Point2f centre = apply(sim, (face.box.tl() + face.box.br()) * 0.5f);
  const cv::Size2f size(float(face.box.width * scale), float(face.box.height * scale));
  face.box = cv::Rect2f(centre - cv::Point2f(size.width / 2, size.height / 2), size);
  for (auto& k : face.keypoints) k = apply(sim, k);
  return face;
}

HeadPose rebasedPose(const LandmarkCheckState& state, const HeadPose& measured, const HeadPose& fallback) {
  // Rotations relative to each one's first frame are comparable (both are camera-frame
  // rotations of the same head); each method's own constant bias cancels.
  HeadPose p = fallback;
  p.rotation = (measured.rotation * state.firstMeasured->rotation.conjugate() * state.firstTracked.rotation).normalized();
  return p;
}

LandmarkVerdict checkLandmarks(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                               const PinholeCamera& cam, const cv::Mat& frame) {
  LandmarkVerdict v;
  if (!state.active()) return v;
  const FaceCandidate face = movedFace(check, state, pose, cam);
  const cv::Rect2f image(0, 0, float(frame.cols), float(frame.rows));
  if ((face.box & image).area() < 0.5f * face.box.area()) return v;  // mostly outside: nothing to measure
  const LandmarkMeasurement m = check.measurePose(frame, face);
  v.checked = true;
  v.faceFound = m.faceFound;
  if (!m.pose) return v;
  v.measured = rebasedPose(state, *m.pose, pose);
  v.measuredAngleDeg = rotationErrorDeg(*v.measured, state.firstTracked);
  v.trackedAngleDeg = rotationErrorDeg(pose, state.firstTracked);
  v.disagreementDeg = rotationErrorDeg(*v.measured, pose);
  return v;
}

}  // namespace fc
