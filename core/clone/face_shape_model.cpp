#include "core/clone/face_shape_model.h"

#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"

#include <Eigen/Dense>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fc {
namespace {

std::vector<int> usedFeatureVertices(const std::vector<int>& featureVertex) {
  std::vector<int> v;
  for (int i : featureVertex)
    if (i >= 0) v.push_back(i);
  return v;
}

// Centred on the feature vertices' mean, in units of the outer eye corners' distance.
Positions normalised(const Positions& V, const std::vector<int>& featureVertex) {
  const std::vector<int> ids = usedFeatureVertices(featureVertex);
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  for (int i : ids) c += V.row(i);
  c /= double(ids.size());
  const int r = featureVertex[size_t(kRightEyeOuter)], l = featureVertex[size_t(kLeftEyeOuter)];
  const double iod = (r >= 0 && l >= 0) ? (V.row(r) - V.row(l)).norm() : 1.0;
  if (!(iod > 0)) throw std::invalid_argument("a face's outer eye corners coincide");
  return (V.rowwise() - c) / iod;
}

// Scale about the feature centroid so that the feature vertices' x, y best match ref's (both
// centred on that centroid): what placePrior can do with a prior, and no more.
Positions alignedTo(const Positions& X, const Positions& ref, const std::vector<int>& ids) {
  double xy = 0, xx = 0;
  for (int i : ids) {
    xy += X(i, 0) * ref(i, 0) + X(i, 1) * ref(i, 1);
    xx += X(i, 0) * X(i, 0) + X(i, 1) * X(i, 1);
  }
  return X * (xx > 0 ? xy / xx : 1.0);
}

cv::Mat toMat(const Positions& p) {
  cv::Mat m(int(p.rows()), 3, CV_64F);
  for (int i = 0; i < p.rows(); ++i)
    for (int c = 0; c < 3; ++c) m.at<double>(i, c) = p(i, c);
  return m;
}

Positions fromMat(const cv::Mat& m) {
  Positions p(m.rows, 3);
  for (int i = 0; i < m.rows; ++i)
    for (int c = 0; c < 3; ++c) p(i, c) = m.at<double>(i, c);
  return p;
}

}  // namespace

FaceShapeModel buildFaceShapeModel(const std::vector<FaceShapePrior>& faces, int modes) {
  if (faces.size() < 2) throw std::invalid_argument("a face shape model needs at least 2 faces");
  const FaceShapePrior& first = faces.front();
  const std::vector<int> ids = usedFeatureVertices(first.featureVertex);
  if (ids.size() < 4) throw std::invalid_argument("a face shape model needs at least 4 feature vertices");
  for (const auto& f : faces)
    if (f.vertices.rows() != first.vertices.rows() || f.featureVertex != first.featureVertex)
      throw std::invalid_argument("the faces of a shape model must share one topology and feature vertices");

  std::vector<Positions> shapes;
  for (const auto& f : faces) shapes.push_back(normalised(f.vertices, f.featureVertex));
  // Generalised Procrustes with scale only: align to the mean, re-take the mean, a few times.
  Positions mean = shapes.front();
  for (int it = 0; it < 5; ++it) {
    Positions sum = Positions::Zero(mean.rows(), 3);
    for (auto& s : shapes) {
      s = alignedTo(s, mean, ids);
      sum += s;
    }
    mean = normalised(sum / double(shapes.size()), first.featureVertex);
  }
  const int n = int(shapes.size()), dim = int(mean.rows()) * 3;
  cv::Mat data(n, dim, CV_64F);
  for (int r = 0; r < n; ++r)
    for (int i = 0; i < mean.rows(); ++i)
      for (int c = 0; c < 3; ++c) data.at<double>(r, 3 * i + c) = shapes[size_t(r)](i, c) - mean(i, c);
  FaceShapeModel m;
  m.mean = mean;
  m.triangles = first.triangles;
  m.featureVertex = first.featureVertex;
  m.faces = n;
  const int k = std::clamp(modes, 0, n - 1);
  if (k > 0) {
    // The data are already centred on the Procrustes mean.
    const cv::PCA pca(data, cv::Mat::zeros(1, dim, CV_64F), cv::PCA::DATA_AS_ROW, k);
    for (int q = 0; q < pca.eigenvectors.rows; ++q) {
      const double var = pca.eigenvalues.at<double>(q);
      if (!(var > 1e-12)) break;
      Positions mode(mean.rows(), 3);
      for (int i = 0; i < mean.rows(); ++i)
        for (int c = 0; c < 3; ++c) mode(i, c) = pca.eigenvectors.at<double>(q, 3 * i + c);
      m.modes.push_back(mode);
      m.sigma.push_back(std::sqrt(var));
    }
  }
  return m;
}

void writeFaceShapeModel(const std::filesystem::path& file, const FaceShapeModel& m) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write " + file.string());
  fs << "faces" << m.faces;
  fs << "mean" << toMat(m.mean);
  cv::Mat t(int(m.triangles.rows()), 3, CV_32S);
  for (int i = 0; i < t.rows; ++i)
    for (int c = 0; c < 3; ++c) t.at<int>(i, c) = m.triangles(i, c);
  fs << "triangles" << t;
  fs << "feature_vertex" << m.featureVertex;
  fs << "sigma" << m.sigma;
  fs << "modes" << "[";
  for (const auto& mode : m.modes) fs << toMat(mode);
  fs << "]";
}

FaceShapeModel readFaceShapeModel(const std::filesystem::path& file) {
  cv::FileStorage fs;
  try {
    if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
      throw std::runtime_error("cannot read the face shape model " + file.string());
  } catch (const cv::Exception&) {
    throw std::runtime_error(file.string() + ": not a face shape model (unreadable YAML)");
  }
  const std::string name = file.string();
  FaceShapeModel m;
  try {
    cv::Mat mean, tris;
    fs["faces"] >> m.faces;
    fs["mean"] >> mean;
    fs["triangles"] >> tris;
    fs["feature_vertex"] >> m.featureVertex;
    fs["sigma"] >> m.sigma;
    if (mean.type() != CV_64F || mean.cols != 3 || mean.rows < 4)
      throw std::runtime_error(name + ": needs an N×3 double 'mean'");
    if (tris.type() != CV_32S || tris.cols != 3 || tris.rows < 1)
      throw std::runtime_error(name + ": needs an M×3 int 'triangles'");
    if (!cv::checkRange(mean)) throw std::runtime_error(name + ": the mean shape is not finite");
    m.mean = fromMat(mean);
    m.triangles.resize(tris.rows, 3);
    for (int i = 0; i < tris.rows; ++i)
      for (int c = 0; c < 3; ++c) {
        const int v = tris.at<int>(i, c);
        if (v < 0 || v >= mean.rows) throw std::runtime_error(name + ": triangle " + std::to_string(i) + " names a vertex out of range");
        m.triangles(i, c) = v;
      }
    if (m.featureVertex.size() != extendedFeaturePoints().size())
      throw std::runtime_error(name + ": 'feature_vertex' needs one entry per feature point");
    for (int v : m.featureVertex)
      if (v < -1 || v >= mean.rows) throw std::runtime_error(name + ": a feature vertex is out of range");
    if (usedFeatureVertices(m.featureVertex).size() < 4) throw std::runtime_error(name + ": fewer than 4 feature vertices");
    const cv::FileNode modes = fs["modes"];
    if (!modes.isSeq() || modes.size() != m.sigma.size())
      throw std::runtime_error(name + ": 'modes' must be a list with one entry per 'sigma'");
    for (const auto& node : modes) {
      cv::Mat mode;
      node >> mode;
      if (mode.type() != CV_64F || mode.rows != mean.rows || mode.cols != 3 || !cv::checkRange(mode))
        throw std::runtime_error(name + ": a mode is not a finite N×3 double matrix like 'mean'");
      m.modes.push_back(fromMat(mode));
    }
    for (double s : m.sigma)
      if (!(s > 0) || !std::isfinite(s)) throw std::runtime_error(name + ": a mode's sigma is not positive");
  } catch (const cv::Exception& e) {
    throw std::runtime_error(name + ": not a face shape model (" + e.msg + ")");
  }
  return m;
}

std::shared_ptr<const FaceShapeModel> defaultFaceShapeModel() {
  static const std::shared_ptr<const FaceShapeModel> model = []() -> std::shared_ptr<const FaceShapeModel> {
    try {
      return std::make_shared<const FaceShapeModel>(readFaceShapeModel(resourceDir() / "clone" / "face_shape_model.yml"));
    } catch (const std::exception&) {
      return nullptr;
    }
  }();
  return model;
}

FaceShapePrior fitFaceShape(const FaceShapeModel& m, const std::vector<cv::Point2f>& pts, double noiseIod) {
  FaceShapePrior out;
  out.vertices = m.mean;
  out.triangles = m.triangles;
  out.featureVertex = m.featureVertex;
  std::vector<std::pair<int, cv::Point2f>> used;  // (vertex, image point with y up)
  for (size_t f = 0; f < pts.size() && f < m.featureVertex.size(); ++f)
    if (m.featureVertex[f] >= 0 && std::isfinite(pts[f].x) && std::isfinite(pts[f].y))
      used.push_back({m.featureVertex[f], cv::Point2f(pts[f].x, -pts[f].y)});
  const int k = int(m.modes.size());
  if (used.size() < 4 || k == 0) return out;

  // Unknowns: s, c_1..c_k (= s·b_k), t_x, t_y. Rows: two per point, then one prior row per mode,
  // (noise / σ_k)·c_k = 0, which is the Gaussian prior on b_k with the data's noise s·noise px.
  const int n = int(used.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n + k, k + 3);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * n + k);
  for (int j = 0; j < n; ++j) {
    const int v = used[size_t(j)].first;
    for (int c = 0; c < 2; ++c) {
      const int r = 2 * j + c;
      A(r, 0) = m.mean(v, c);
      for (int q = 0; q < k; ++q) A(r, 1 + q) = m.modes[size_t(q)](v, c);
      A(r, k + 1 + c) = 1;
      y(r) = c == 0 ? used[size_t(j)].second.x : used[size_t(j)].second.y;
    }
  }
  for (int q = 0; q < k; ++q) A(2 * n + q, 1 + q) = noiseIod / m.sigma[size_t(q)];
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(y);
  const double s = x(0);
  if (!(s > 0) || !x.allFinite()) return out;
  for (int q = 0; q < k; ++q) {
    const double b = std::clamp(x(1 + q) / s, -3 * m.sigma[size_t(q)], 3 * m.sigma[size_t(q)]);
    out.vertices += b * m.modes[size_t(q)];
  }
  return out;
}

}  // namespace fc
