#pragma once
// Reader for dlib's imglab annotation files (e.g. examples/faces/testing_with_face_landmarks.xml):
// images, face boxes and 68 iBUG landmarks per box. Real-data ground truth for detection and
// feature-point errors.

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct AnnotatedFace {
  cv::Rect box;                   // dlib's face box
  std::vector<cv::Point2f> ibug;  // 68 points, iBUG order (index 0 = iBUG 1); empty if not annotated
  bool ignore = false;            // dlib's ignore='1'
};

struct AnnotatedImage {
  std::filesystem::path file;  // absolute (resolved next to the XML)
  std::vector<AnnotatedFace> faces;
};

// Throws DetectError if the file cannot be read. Only the subset of the format imglab
// writes for landmarks is understood: <image file=…>, <box top left width height [ignore]>,
// <part name x y/>.
std::vector<AnnotatedImage> readDlibLandmarksXml(const std::filesystem::path& xml);

// The 16 feature points (fc::extendedFeaturePoints() order) from 68 iBUG points, using each
// point's ibug68 index.
std::vector<cv::Point2f> featurePointsFromIbug68(const std::vector<cv::Point2f>& ibug);

}  // namespace fc
