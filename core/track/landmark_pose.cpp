#include "core/track/landmark_pose.h"

#include "core/mesh/builtin_avatars.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>
#include <stdexcept>

namespace fc {

const std::vector<std::pair<int, int>>& landmarkPosePairs() {
  // iBUG 28–31 run down the nose ridge from the bridge (MediaPipe 168, between the eyes) to
  // the tip (MediaPipe 4, the most forward vertex); 32/34/36 are the nose base's right end,
  // middle and left end; 37/40 and 43/46 the eye corners. The nose gives the depth that lets
  // PnP tell a turn from a shift; eye corners and nose move with no expression.
  static const std::vector<std::pair<int, int>> pairs{{28, 168}, {29, 197}, {30, 5},   {31, 4},
                                                      {32, 98},  {34, 2},   {36, 327}, {37, 33},
                                                      {40, 133}, {43, 362}, {46, 263}};
  return pairs;
}

LandmarkPoseModel buildLandmarkPoseModel(const std::vector<Positions>& faces) {
  if (faces.empty()) throw std::invalid_argument("buildLandmarkPoseModel: no faces");
  const auto& pairs = landmarkPosePairs();
  LandmarkPoseModel m;
  m.head.assign(pairs.size(), Eigen::Vector3d::Zero());
  for (const auto& [ibug, vertex] : pairs) m.ibug.push_back(ibug);
  for (const Positions& p : faces) {
    if (p.rows() != 468) throw std::invalid_argument("buildLandmarkPoseModel: a face is not a 468-vertex FaceMesh");
    const double scale = 90.0 / (p.row(33) - p.row(263)).norm();
    std::vector<Eigen::Vector3d> pts;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& pr : pairs) {
      const Eigen::Vector3d v = p.row(pr.second).transpose();
      pts.emplace_back(scale * v.x(), -scale * v.y(), -scale * v.z());  // mesh → head frame axes
      mean += pts.back();
    }
    mean /= double(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) m.head[i] += pts[i] - mean;
  }
  for (auto& h : m.head) h /= double(faces.size());
  m.faces = int(faces.size());
  return m;
}

void writeLandmarkPoseModel(const std::filesystem::path& file, const LandmarkPoseModel& m) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write " + file.string());
  fs << "description"
     << "Mean 3D position (head frame: x right, y down, face toward -z; mm, outer eye corners 90 apart) of the "
        "iBUG-68 points the landmark pose uses, over the training faces of tests/data/population";
  fs << "faces" << m.faces;
  fs << "ibug" << m.ibug;
  cv::Mat pts(int(m.head.size()), 3, CV_64F);
  for (int i = 0; i < pts.rows; ++i)
    for (int k = 0; k < 3; ++k) pts.at<double>(i, k) = m.head[size_t(i)][k];
  fs << "points" << pts;
}

LandmarkPoseModel readLandmarkPoseModel(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw std::runtime_error("cannot read the landmark pose model " + file.string());
  LandmarkPoseModel m;
  cv::Mat pts;
  fs["ibug"] >> m.ibug;
  fs["points"] >> pts;
  fs["faces"] >> m.faces;
  if (m.ibug.size() < 6 || pts.rows != int(m.ibug.size()) || pts.cols != 3)
    throw std::runtime_error(file.string() + ": needs ≥ 6 iBUG indices and one 3D point per index");
  for (int i = 0; i < pts.rows; ++i) {
    if (m.ibug[size_t(i)] < 1 || m.ibug[size_t(i)] > 68) throw std::runtime_error(file.string() + ": iBUG index out of 1..68");
    m.head.emplace_back(pts.at<double>(i, 0), pts.at<double>(i, 1), pts.at<double>(i, 2));
  }
  return m;
}

const LandmarkPoseModel& defaultLandmarkPoseModel() {
  static const LandmarkPoseModel model = [] {
    try {
      return readLandmarkPoseModel(resourceDir() / "detect" / "landmark_pose_model.yml");
    } catch (const std::exception&) {
      return LandmarkPoseModel{};
    }
  }();
  return model;
}

std::optional<HeadPose> landmarkPose(const LandmarkPoseModel& model, const std::vector<cv::Point2f>& ibug68,
                                     const PinholeCamera& cam) {
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (size_t i = 0; i < model.ibug.size(); ++i) {
    const size_t k = size_t(model.ibug[i] - 1);
    if (k >= ibug68.size() || !std::isfinite(ibug68[k].x) || !std::isfinite(ibug68[k].y)) continue;
    obj.emplace_back(model.head[i].x(), model.head[i].y(), model.head[i].z());
    img.emplace_back(ibug68[k].x, ibug68[k].y);
  }
  if (obj.size() < 6) return std::nullopt;
  const cv::Matx33d K(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  // SQPnP: the global minimum without a starting guess (the check must not inherit the
  // tracker's pose), then Levenberg–Marquardt from it.
  // Points the network collapsed (a face it cannot see) make the solvers throw.
  try {
    if (!cv::solvePnP(obj, img, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP)) return std::nullopt;
    cv::solvePnP(obj, img, K, cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d re;
  cv::cv2eigen(r, re);
  HeadPose p;
  p.rotation = Eigen::Quaterniond(re).normalized();
  p.translation = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  if (!std::isfinite(p.translation.z()) || p.translation.z() <= 0) return std::nullopt;
  return p;
}

}  // namespace fc
