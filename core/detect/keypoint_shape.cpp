#include "core/detect/keypoint_shape.h"

#include "core/detect/face_detector.h"
#include "core/features/feature_points.h"

#include <optional>

namespace fc {

namespace {
using C = std::complex<double>;
C z(const cv::Point2f& p) { return {p.x, p.y}; }
}  // namespace

Similarity Similarity::fit(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to) {
  CV_Assert(from.size() == to.size() && from.size() >= 2);
  C zm(0, 0), wm(0, 0);
  for (size_t i = 0; i < from.size(); ++i) zm += z(from[i]), wm += z(to[i]);
  zm /= double(from.size()), wm /= double(from.size());
  C num(0, 0);
  double den = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const C dz = z(from[i]) - zm, dw = z(to[i]) - wm;
    num += dw * std::conj(dz);
    den += std::norm(dz);
  }
  Similarity s;
  if (den > 0) s.a = num / den;
  s.b = wm - s.a * zm;
  return s;
}

cv::Point2f Similarity::operator()(const cv::Point2f& p) const {
  const C w = a * z(p) + b;
  return {float(w.real()), float(w.imag())};
}

std::vector<cv::Point2f> placeKeypointShape(const KeypointShape& shape, const std::vector<cv::Point2f>& detected) {
  CV_Assert(detected.size() >= shape.keypoints.size());
  const std::vector<cv::Point2f> from(shape.keypoints.begin(), shape.keypoints.end());
  const std::vector<cv::Point2f> to(detected.begin(), detected.begin() + long(from.size()));
  const Similarity s = Similarity::fit(from, to);
  std::vector<cv::Point2f> out;
  for (const auto& p : shape.points) out.push_back(s(p));
  // Half way towards the least-squares affine fit of the same 4 keypoints: the affine also
  // follows a turned head's horizontal foreshortening and a long or short face, but with 6
  // unknowns for 8 equations it also follows the keypoints' noise; half way is the shrinkage
  // that measured best on dlib's training faces (mean 9.5 → 9.2 %, frontal 7.7 → 7.1 %; the
  // full affine 9.2 / 7.3 % with a worse worst point).
  cv::Mat A(8, 6, CV_64F, cv::Scalar(0)), b(8, 1, CV_64F);
  for (int i = 0; i < 4; ++i) {
    A.at<double>(2 * i, 0) = from[i].x, A.at<double>(2 * i, 1) = from[i].y, A.at<double>(2 * i, 2) = 1;
    A.at<double>(2 * i + 1, 3) = from[i].x, A.at<double>(2 * i + 1, 4) = from[i].y, A.at<double>(2 * i + 1, 5) = 1;
    b.at<double>(2 * i) = to[i].x, b.at<double>(2 * i + 1) = to[i].y;
  }
  cv::Mat m;
  if (cv::solve(A, b, m, cv::DECOMP_SVD)) {
    const double* x = m.ptr<double>();
    for (size_t i = 0; i < out.size(); ++i) {
      const cv::Point2f& q = shape.points[i];
      const cv::Point2f affine(float(x[0] * q.x + x[1] * q.y + x[2]), float(x[3] * q.x + x[4] * q.y + x[5]));
      out[i] = (out[i] + affine) * 0.5f;
    }
  }
  // The mouth points hang off the mouth keypoint rather than off the fit: the eye–mouth
  // distance varies between people more than the fit's one scale can follow, and the mouth
  // keypoint is the direct evidence (on dlib's training faces: 13.1 → 12.5 % mean error).
  for (int i : {8, 9, 10, 11}) {
    const std::complex<double> w = z(detected[3]) + s.a * (z(shape.points[i]) - z(shape.keypoints[3]));
    out[i] = cv::Point2f(float(w.real()), float(w.imag()));
  }
  return out;
}

const KeypointShape* KeypointShape::current() {
  static const std::optional<KeypointShape> shape = []() -> std::optional<KeypointShape> {
    const auto file = detectResourceDir() / "keypoint_shape.yml";
    if (!std::filesystem::is_regular_file(file)) return std::nullopt;
    return load(file);
  }();
  return shape ? &*shape : nullptr;
}

void KeypointShape::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write keypoint shape: " + file.string());
  fs << "units" << "keypoint units: detector's right eye at (-0.5,0), left eye at (0.5,0), y down; "
                   "order = fc::extendedFeaturePoints()";
  fs << "faces" << faces;
  fs << "points" << points;
  fs << "keypoints" << std::vector<cv::Point2f>(keypoints.begin(), keypoints.end());
}

KeypointShape KeypointShape::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("keypoint shape not found: " + file.string());
  KeypointShape s;
  fs["faces"] >> s.faces;
  fs["points"] >> s.points;
  std::vector<cv::Point2f> k;
  fs["keypoints"] >> k;
  if (s.points.size() != extendedFeaturePoints().size() || k.size() != s.keypoints.size())
    throw DetectError("keypoint shape has the wrong number of points: " + file.string());
  std::copy(k.begin(), k.end(), s.keypoints.begin());
  return s;
}

}  // namespace fc
