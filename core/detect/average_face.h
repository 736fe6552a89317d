#pragma once
// The paper's face verifier: a PCA "average face" (mean + principal components of aligned
// training faces, OpenCV cv::PCA). A window is a face when PCA reconstructs it well: the
// distance from face space (reconstruction error) is small.

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

class AverageFace {
 public:
  static constexpr int kPatch = 24;  // faces are compared at kPatch × kPatch pixels
  static constexpr double kMinContrast = 8;  // grey-level standard deviation below which a window is flat

  // Fit from grey face crops (any size, each framed like a detector box). Keeps
  // `components` principal components.
  static AverageFace train(const std::vector<cv::Mat>& greyFaces, int components = 12);

  // Photometrically normalised patch vector (1 × kPatch², CV_32F) of a grey window:
  // resized, equalised, masked to the face ellipse, zero mean and unit norm. Empty if the
  // window is flat (grey-level deviation below kMinContrast: cannot be a face).
  static cv::Mat normalisedPatch(const cv::Mat& greyWindow);

  // Squared reconstruction error of a normalised patch, in [0, ~2]: 0 = in face space.
  double reconstructionError(const cv::Mat& patch) const;
  // Convenience: error of a grey window, or +inf if it is flat.
  double windowError(const cv::Mat& greyWindow) const;

  // Windows with an error above this are not faces (chosen at training time).
  double rejectThreshold = 0.5;

  cv::Mat mean() const { return pca_.mean; }  // 1 × kPatch², for drawing the average face
  int components() const { return pca_.eigenvectors.rows; }

  void save(const std::filesystem::path& file) const;
  static AverageFace load(const std::filesystem::path& file);  // throws DetectError

 private:
  cv::PCA pca_;
};

}  // namespace fc
