#pragma once
// BlazeFace (MediaPipe's short-range face detector, the "front" 128×128 model) run through
// OpenCV DNN, behind the FaceDetector interface. Besides the box it gives 6 keypoints
// (eyes, nose tip, mouth centre, ear tragions): the landmark network levels its crop on the
// eyes' line, the geometric stages align the mean shape to them (feature_point_init.h).
//
// The model sees faces that fill a good part of its 128-px input, so small faces are found
// by running it on overlapping square windows of a few sizes (a coarse pyramid) down to `minFaceFraction` of the image.
// Model file: resources/detect/blazeface_front_128.onnx (Apache-2.0, see SOURCE.md there).

#include <filesystem>
#include <optional>
#include <vector>

#include <opencv2/dnn.hpp>

#include "core/detect/blazeface_decoding.h"
#include "core/detect/face_detector.h"

namespace fc {

class BlazeFaceDetector : public FaceDetector {
 public:
  // Defaults to detectResourceDir() / "blazeface_front_128.onnx"; throws DetectError if the
  // file is missing or OpenCV cannot read it.
  explicit BlazeFaceDetector(const std::filesystem::path& onnxFile = {});
  std::vector<FaceCandidate> detect(const cv::Mat& bgr) override;
  DetectorKind kind() const override { return DetectorKind::BlazeFace; }

  // Smallest face searched for, as a fraction of the image's shorter side (as for the
  // cascade). 0.13 is what windows as large as the shorter side find (two for 4:3);
  // smaller values add levels of smaller windows (0.06: 24 windows on 500×375); from
  // 0.13 × longer / shorter side up (0.173 for 4:3; 0.18 = 86 px on 640×480) one letterboxed
  // window does (docs/detection.md, Speed).
  double minFaceFraction = 0.13;
  // Search the whole frame letterboxed into one window first, and the windows() only when
  // that finds no face. The tracker's start and its re-detection want the most prominent
  // face, and a webcam's is large: one forward pass instead of two on a 4:3 frame (3.2 ms).
  // The price: next to a face that large, faces smaller than 0.13 × the longer side are not
  // reported — `facecloner detect` (every face of a group photo) turns it off.
  bool largeFacesFirst = true;
  float minScore = 0.6f;   // sigmoid score an anchor needs
  float nmsOverlap = 0.3f; // IoU above which the weaker of two boxes is dropped
  // Re-run the model once per face found, on a window framing that face at the model's best
  // scale, for its keypoints (one more forward pass per face). Only the geometric feature
  // points need keypoints that steady (LandmarkMethod::Geometric; `facecloner detect
  // --landmarks geometric` turns it on). The landmark network (the default) takes only the
  // eye line's angle from them, to level its crop, and does no better with re-framed ones
  // (dlib training faces 4.2 / 3.5 % both ways); the head tracker's starting cylinder is
  // placed from the network's points (core/track/initial_cylinder.h).
  bool refineKeypoints = false;

  // Re-detection near a face known from the previous frames (the tracker's last box, in
  // FaceCandidate::box's convention): one pass on the window re-framing would use for that
  // box, so the face comes with re-framed keypoints at the cost of one window. Finds the
  // face if it is still there with its centre inside `previousBox` and 0.7–1.4× its width;
  // otherwise empty (the caller then runs detect()).
  std::vector<FaceCandidate> detectNear(const cv::Mat& bgr, const cv::Rect2f& previousBox);

  // The square windows (image pixels, may reach past the border) the model runs on.
  std::vector<cv::Rect> windows(cv::Size image) const;
  // The whole image letterboxed into one square (as MediaPipe runs the model).
  static cv::Rect letterboxWindow(cv::Size image);
  // One 128×128 window through the model, raw decoded anchors in window-input pixels
  // (for tests of the decoding).
  std::vector<BlazeFaceRaw> runWindow(const cv::Mat& bgr, const cv::Rect& window);

 private:
  // detect() on the given windows: every window's anchors, suppressed and blended together.
  std::vector<FaceCandidate> detectIn(const cv::Mat& bgr, const std::vector<cv::Rect>& windows);
  void reFrame(const cv::Mat& bgr, FaceCandidate& face);
  // The face in the re-framing window of `box` (its centre inside `box`, its width 0.7–1.4×),
  // from the score-weighted blend of its anchors; nullopt if none.
  std::optional<FaceCandidate> faceAt(const cv::Mat& bgr, const cv::Rect2f& box);
  std::vector<std::vector<BlazeFaceRaw>> run(const cv::Mat& bgr, const std::vector<cv::Rect>& windows);
  cv::dnn::Net net_;
  std::vector<cv::String> outNames_;
};

// BlazeFace's box is tighter than the Haar cascade's (FaceCandidate::box's convention, which
// the mean shape and the average face were calibrated in): widened and shifted to match.
cv::Rect2f blazeBoxToCascadeBox(const cv::Rect2f& blazeBox);

}  // namespace fc
