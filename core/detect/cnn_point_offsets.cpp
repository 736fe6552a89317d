#include "core/detect/cnn_point_offsets.h"

#include <optional>

#include <opencv2/imgcodecs.hpp>

#include "core/detect/cnn_landmarks.h"
#include "core/detect/face_frame.h"
#include "core/detect/landmark_evaluation.h"
#include "core/detect/mean_shape.h"

namespace fc {

const CnnPointOffsets* CnnPointOffsets::current() {
  static const std::optional<CnnPointOffsets> o = []() -> std::optional<CnnPointOffsets> {
    const auto file = detectResourceDir() / "cnn_point_offsets.yml";
    if (!std::filesystem::is_regular_file(file)) return std::nullopt;
    return load(file);
  }();
  return o ? &*o : nullptr;
}

void CnnPointOffsets::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write landmark offsets: " + file.string());
  fs << "units" << "face units of the network's own points: eye centres at (-0.5,0), (0.5,0), y down; "
                   "annotation minus network; order = fc::extendedFeaturePoints()";
  fs << "faces" << faces;
  fs << "offsets" << offsets;
}

CnnPointOffsets CnnPointOffsets::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("landmark offsets not found: " + file.string());
  CnnPointOffsets o;
  fs["faces"] >> o.faces;
  fs["offsets"] >> o.offsets;
  if (o.offsets.size() != extendedFeaturePoints().size())
    throw DetectError("landmark offsets have the wrong number of points: " + file.string());
  return o;
}

void CnnPointOffsets::apply(std::vector<cv::Point2f>& points) const {
  CV_Assert(points.size() == offsets.size());
  const FaceFrame frame = FaceFrame::fromFeaturePoints(points);
  for (size_t i = 0; i < points.size(); ++i) {
    // An offset is a direction in the face frame: only the frame's rotation and scale apply.
    const cv::Point2f o0 = frame.toImage({0, 0});
    points[i] += frame.toImage(cv::Point2d(offsets[i])) - o0;
  }
}

CnnPointOffsets calibrateCnnPointOffsets(const std::vector<AnnotatedImage>& images, FaceDetector& detector,
                                         const CnnLandmarkOptions& options) {
  CnnPointOffsets c;
  c.offsets.assign(extendedFeaturePoints().size(), cv::Point2f(0, 0));
  CnnLandmarkOptions o = options;
  o.applyOffsets = false;  // what the offsets correct
  forEachMatchedFace(images, detector, [&](const cv::Mat& bgr, const AnnotatedFace& f, const FaceCandidate& d) {
    const auto fp = cnnFeaturePoints(bgr, d, o);
    if (!fp) throw DetectError("calibration: the landmark network's model file is missing");
    const FaceFrame frame = FaceFrame::fromFeaturePoints(fp->points);
    const auto truth = featurePointsFromIbug68(f.ibug);
    for (size_t i = 0; i < truth.size(); ++i)
      c.offsets[i] += cv::Point2f(frame.toUnits(truth[i]) - frame.toUnits(fp->points[i]));
    ++c.faces;
  });
  if (c.faces == 0) throw DetectError("calibration: the detector found none of the annotated faces");
  for (auto& p : c.offsets) p /= float(c.faces);
  c.offsets = symmetrisedLeftRight(c.offsets, 0.f);  // in face units the mirror is x → −x
  return c;
}

}  // namespace fc
