#include "core/track/landmark_check.h"

#include "core/detect/cnn_landmarks.h"
#include "core/track/landmark_pose.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace fc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
  c.measurePose = [&model, cam](const cv::Mat& frame, const FaceCandidate& f) -> std::optional<HeadPose> {
    const auto lm = cnnLandmarks(frame, f);
    if (!lm) return std::nullopt;
    return landmarkPose(model, lm->ibug, cam);
  };
  return c;
}

LandmarkCheckState startLandmarkCheck(const LandmarkCheck& check, const cv::Mat& firstFrame,
                                      const CylinderModel& surface, const HeadPose& firstPose, const PinholeCamera& cam) {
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
  s.firstMeasured = check.measurePose(firstFrame, check.start);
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

std::optional<HeadPose> measuredTrackerPose(const LandmarkCheck& check, const LandmarkCheckState& state,
                                            const cv::Mat& frame, const FaceCandidate& around, const HeadPose& fallback) {
  if (!state.active()) return std::nullopt;
  const auto m = check.measurePose(frame, around);
  if (!m) return std::nullopt;
  // Rotations relative to each one's first frame are comparable (both are camera-frame
  // rotations of the same head); each method's own constant bias cancels.
  HeadPose p = fallback;
  p.rotation = (m->rotation * state.firstMeasured->rotation.conjugate() * state.firstTracked.rotation).normalized();
  return p;
}

double landmarkDisagreementDeg(const LandmarkCheck& check, const LandmarkCheckState& state, const HeadPose& pose,
                               const PinholeCamera& cam, const cv::Mat& frame) {
  if (!state.active()) return kNaN;
  const FaceCandidate face = movedFace(check, state, pose, cam);
  const cv::Rect2f image(0, 0, float(frame.cols), float(frame.rows));
  if ((face.box & image).area() < 0.5f * face.box.area()) return kNaN;  // mostly outside: nothing to measure
  const auto measured = measuredTrackerPose(check, state, frame, face, pose);
  if (!measured) return kNaN;
  return rotationErrorDeg(*measured, pose);
}

}  // namespace fc
