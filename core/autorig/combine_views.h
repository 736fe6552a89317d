#pragma once
// One feature point seen in several renders, each cast onto the mesh: where is it, and how
// sure is that? The views' surface points are combined robustly (their geometric median,
// then the mean of the points near it), and the confidence falls with the views that missed
// the point or disagree with the rest and with the spread of the ones that agree. A point the
// views do not agree on is left unassigned rather than guessed.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fc {

struct PointObservation {
  Eigen::Vector3d mesh;    // surface point under the network's pixel, mesh frame
  double confidence = 0;   // the landmark network's own (mirror agreement), (0, 1]
  int view = 0;
};

struct CombineOptions {
  double inlierIod = 0.08;     // an observation further than this from the median is an outlier
  double maxSpreadIod = 0.06;  // RMS distance of the inliers to their mean above this: unassigned
  int minInliers = 2;          // fewer agreeing views: unassigned
  double spreadScaleIod = 0.025;  // confidence halves at this inlier spread
};

struct CombinedPoint {
  bool assigned = false;
  Eigen::Vector3d mesh = Eigen::Vector3d::Zero();
  int inliers = 0, observations = 0;
  double spreadIod = 0;        // RMS distance of the inliers to the combined point, in IODs
  double confidence = 0;       // (0, 1]; 0 when unassigned
  std::string reason;          // why unassigned (empty when assigned)
};

// iod: the face's inter-ocular distance in mesh units (the scale of every tolerance);
// views: how many views were rendered (a view that did not see the point counts against it).
CombinedPoint combineViews(const std::vector<PointObservation>& obs, double iod, int views,
                           const CombineOptions& options = {});

}  // namespace fc
