#pragma once
// The head pose the face's own landmarks give in one frame (issue 16, "it knows when it is
// wrong"): the 68-point landmark network's rigid points (nose ridge and base, eye corners)
// against a mean 3D model of the same points, by cv::solvePnP. It is independent of the
// cylinder tracker — no template, no history — so where the two disagree by many degrees the
// tracker has locked onto a wrong pose (the cylinder's rotation/translation ambiguity lets it
// turn the wrong way while its projected points still sit on the face's).
//
// The model is the mean of the training faces of the population (tests/data/population,
// split = train), written to resources/detect/landmark_pose_model.yml by
// `facecloner evaluate-pose --split train --write-landmark-model FILE`.

#include "core/mesh/avatar_mesh.h"
#include "core/pose/head_pose.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <vector>

namespace fc {

struct LandmarkPoseModel {
  std::vector<int> ibug;                 // 1-based iBUG-68 indices
  std::vector<Eigen::Vector3d> head;     // their mean position, head frame (x right, y down, face toward −z), mm
  int faces = 0;                         // how many faces were averaged
  bool empty() const { return ibug.empty(); }
};

// The (iBUG-68 1-based, MediaPipe FaceMesh vertex) pairs the pose uses: points that move
// least with expressions (no brows, lids, lips or jaw).
const std::vector<std::pair<int, int>>& landmarkPosePairs();

// The mean over faces in MediaPipe topology (mesh frame: +Y up, face toward +Z; each face
// scaled so its outer eye corners are 90 mm apart, centred on the points' mean).
// Throws std::invalid_argument when a face is not a 468-vertex mesh or there is none.
LandmarkPoseModel buildLandmarkPoseModel(const std::vector<Positions>& faces);
void writeLandmarkPoseModel(const std::filesystem::path& file, const LandmarkPoseModel& model);
// Throws std::runtime_error when the file is missing or malformed.
LandmarkPoseModel readLandmarkPoseModel(const std::filesystem::path& file);
// resources/detect/landmark_pose_model.yml, read once; empty when it is not there.
const LandmarkPoseModel& defaultLandmarkPoseModel();

// Head → camera pose of the model that best explains the 68 points (iBUG order, index 0 =
// iBUG 1). nullopt when too few points are finite or the solver fails.
std::optional<HeadPose> landmarkPose(const LandmarkPoseModel& model, const std::vector<cv::Point2f>& ibug68,
                                     const PinholeCamera& cam);

}  // namespace fc
