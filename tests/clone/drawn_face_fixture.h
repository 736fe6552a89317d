#pragma once
// Ground truth without an X display, for the analysis and pipeline tests: the default
// avatar drawn with core/track's OpenCV-only projected-face renderer, deformed by its rig
// with a known expression. (The VTK renderer is exercised in clone_accuracy_test.)
#include "core/clone/face_analyser.h"
#include "core/clone/known_expressions.h"
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/track/synthetic_face_sequence.h"

#include <opencv2/imgproc.hpp>

namespace fc::test {

constexpr double kRotationCentreDepthMm = 60;

struct DrawnFace {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  Positions rest = mesh.positions();
  RbfDeformer deformer{rest, rigBasis(rig, rest), rig.rbf};
  ProjectedFace restFace = makeProjectedFace(mesh, kRotationCentreDepthMm);
  PinholeCamera cam = PinholeCamera::forImage(640, 480);
  cv::Mat background = trackingTestBackground(cv::Size(640, 480));
  HeadPose start = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));

  int vertexOf(int feature) const {
    for (const auto& c : rig.correspondences)
      if (c.feature == feature) return c.vertex;
    return -1;
  }
  // The face with the rig deformed by a mesh-frame feature displacement table.
  ProjectedFace faceWith(const FeatureTable& meshDisp) const {
    const Positions p = deformer.deform(rigDisplacements(rig, meshDisp));
    ProjectedFace f = restFace;
    for (int i = 0; i < p.rows(); ++i) f.vertices[size_t(i)] = {p(i, 0), -p(i, 1), -p(i, 2) + kRotationCentreDepthMm};
    return f;
  }
  // The face mesh is a mask with a hole between the lips. A real open mouth shows a dark
  // interior, not the background through the head, so the inner-lip loop (MediaPipe
  // topology: landmarks.json groups lipsLowerInner, then lipsUpperInner reversed) is filled
  // dark first; the face's triangles then cover it everywhere except in the hole.
  cv::Mat draw(const ProjectedFace& f, const HeadPose& pose) const {
    static const int kInnerLips[] = {78, 95, 88, 178, 87, 14, 317, 402, 318, 324, 308,
                                     415, 310, 311, 312, 13, 82, 81, 80, 191};
    cv::Mat frame = background.clone();
    std::vector<cv::Point> mouth;
    for (int v : kInnerLips) {
      const Eigen::Vector2d u = cam.project(pose.apply(f.vertices[size_t(v)]));
      mouth.emplace_back(cvRound(u.x()), cvRound(u.y()));
    }
    cv::fillPoly(frame, std::vector<std::vector<cv::Point>>{mouth}, cv::Scalar(35, 25, 45), cv::LINE_AA);
    drawProjectedFace(f, pose, cam, frame);
    return frame;
  }
  FaceInitialiser initialiser() const {
    FaceInit init;
    init.box = faceBoxAt(restFace, start, cam);
    init.points.assign(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
    for (const auto& c : rig.correspondences) {
      const Eigen::Vector2d p = cam.project(start.apply(restFace.vertices[size_t(c.vertex)]));
      init.points[size_t(c.feature)] = cv::Point2f(float(p.x()), float(p.y()));
    }
    return [init](const cv::Mat&) { return std::optional<FaceInit>(init); };
  }
  CylinderModel cylinder() const {
    double front = 0;
    for (const auto& v : restFace.vertices) front = std::min(front, v.z());
    CylinderModel c;
    c.radius = -front;
    c.halfHeight = 130;
    return c;
  }
  AnalyserOptions truthPoseOptions() const {
    AnalyserOptions o;
    o.poseFromTruth = true;
    o.truthCylinder = cylinder();
    return o;
  }
  double iod() const {
    return (restFace.vertices[size_t(vertexOf(kRightEyeOuter))] - restFace.vertices[size_t(vertexOf(kLeftEyeOuter))]).norm();
  }
  // True δv (x, y; head frame, IODs) of a feature on a deformed face.
  Eigen::Vector2d truthDv(int feature, const ProjectedFace& f) const {
    const int v = vertexOf(feature);
    return ((f.vertices[size_t(v)] - restFace.vertices[size_t(v)]) / iod()).head<2>();
  }
};

}  // namespace fc::test
