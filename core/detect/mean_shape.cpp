#include "core/detect/mean_shape.h"

#include "core/detect/face_detector.h"
#include "core/features/feature_points.h"

namespace fc {

MeanShape MeanShape::standardProportions() {
  MeanShape m;
  // extendedFeaturePoints() order. Image left is the subject's right.
  m.points = {
      {0.16f, 0.30f}, {0.42f, 0.30f}, {0.58f, 0.30f}, {0.84f, 0.30f},  // brows 4.6 4.2 4.1 4.5
      {0.22f, 0.40f}, {0.40f, 0.40f}, {0.60f, 0.40f}, {0.78f, 0.40f},  // eye corners 3.12 3.8 3.11 3.7
      {0.35f, 0.78f}, {0.50f, 0.74f}, {0.65f, 0.78f}, {0.50f, 0.84f},  // mouth 8.4 8.1 8.3 8.2
      {0.31f, 0.38f}, {0.69f, 0.38f}, {0.31f, 0.42f}, {0.69f, 0.42f},  // lids 3.2 3.1 3.4 3.3
  };
  return m;
}

const MeanShape& MeanShape::current() {
  static const MeanShape shape = [] {
    const auto file = detectResourceDir() / "mean_shape.yml";
    return std::filesystem::is_regular_file(file) ? load(file) : standardProportions();
  }();
  return shape;
}

void MeanShape::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write mean shape: " + file.string());
  fs << "units" << "face-box units: (x-left)/width, (y-top)/height; order = fc::extendedFeaturePoints()";
  fs << "faces" << faces;
  fs << "points" << points << "eye_right" << eyeRight << "eye_left" << eyeLeft;
}

MeanShape MeanShape::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("mean shape not found: " + file.string());
  MeanShape m;
  fs["faces"] >> m.faces;
  fs["points"] >> m.points;
  fs["eye_right"] >> m.eyeRight;
  fs["eye_left"] >> m.eyeLeft;
  if (m.points.size() != extendedFeaturePoints().size())
    throw DetectError("mean shape has the wrong number of points: " + file.string());
  return m;
}

std::vector<cv::Point2f> symmetrisedLeftRight(const std::vector<cv::Point2f>& points, float mirrorX) {
  const auto& defs = extendedFeaturePoints();
  std::vector<cv::Point2f> sym(points.size());
  for (size_t i = 0; i < points.size() && i < defs.size(); ++i) {
    const cv::Point2f& q = points[size_t(defs[i].mirror)];
    sym[i] = (points[i] + cv::Point2f(mirrorX - q.x, q.y)) * 0.5f;
  }
  return sym;
}

}  // namespace fc
