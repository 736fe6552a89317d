#pragma once
// A face prior fitted to this user (issue 17). The pose-stabilised frame takes each pixel's
// depth from a face mesh placed on the neutral feature points (face_shape_prior.h); when that
// mesh is another person's face, every millimetre of its depth error moves a point by
// sin(turn) in the image under a head turn, and it is read as expression. Measured on the
// population's training faces with true poses (moving head): the built-in face as prior
// 1.69 % IOD false δv, the rendered face's own mesh 0.54 %. So, as a morphable model does, the
// prior is the training faces' mean shape plus their main modes of variation (cv::PCA), and at
// calibration the modes' weights are fitted to the neutral feature points in the image: the
// face's 2D proportions (eye spacing, brow height, mouth width and height) predict, through
// the modes, the depth no camera frame shows. Leave-one-out on the training faces, the depth
// error over the face (IOD, placed as placePrior places it): built-in face 0.050, mean shape
// 0.023, fitted 0.013 (worst face 0.023).
//
// Shapes are in the mesh frame (+y up, face toward +z), in units of the face's own eye
// distance (outer eye corners), centred on the feature vertices' mean; all faces share one
// topology (the population's: MediaPipe FaceMesh, 468 vertices).

#include "core/clone/face_shape_prior.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace fc {

struct FaceShapeModel {
  Positions mean;                      // N×3
  std::vector<Positions> modes;        // K of N×3, orthonormal as one 3N vector each
  std::vector<double> sigma;           // per mode: its standard deviation over the training faces
  Triangles triangles;                 // M×3, the shared topology
  std::vector<int> featureVertex;      // per extendedFeaturePoints() entry: vertex, or -1
  int faces = 0;                       // how many training faces it was built from
};

// The mean and the first `modes` principal components of `faces` (same vertex count and
// feature vertices; throws std::invalid_argument otherwise, or with fewer than 2 faces).
// Each face is first brought to the common frame by scale and translation only, fitted on
// its feature vertices' x, y, as placePrior places a prior on image points (no rotation:
// the population's faces are frontal in their frame, and a rotation would hide a face's own
// pitch in the mean).
FaceShapeModel buildFaceShapeModel(const std::vector<FaceShapePrior>& faces, int modes = 8);

void writeFaceShapeModel(const std::filesystem::path& file, const FaceShapeModel& model);
// Throws std::runtime_error naming the file and what is wrong (missing, malformed, sizes that
// disagree, non-finite numbers, vertex indices out of range).
FaceShapeModel readFaceShapeModel(const std::filesystem::path& file);
// resources/clone/face_shape_model.yml (made by `facecloner evaluate-pose --split train
// --write-face-shape-model FILE`); null when it is missing or unreadable.
std::shared_ptr<const FaceShapeModel> defaultFaceShapeModel();

// The model's shape for a face whose neutral feature points (extendedFeaturePoints() order,
// image pixels, NaN = absent; the face about frontal) are `imagePoints`: weak perspective,
// x = s·(mean + Σ b_k·mode_k)_xy + t with y flipped, solved linearly in (s, s·b, t) with a
// Gaussian prior on b (a point's noise `noiseIod` eye distances against each mode's σ), each
// b_k kept within ±3σ_k. Fewer than 4 usable points: the mean shape.
FaceShapePrior fitFaceShape(const FaceShapeModel& model, const std::vector<cv::Point2f>& imagePoints,
                            double noiseIod = 0.02);

}  // namespace fc
