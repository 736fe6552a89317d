#pragma once
// The face-api.js 68-point landmark network (FaceLandmark68Net, MIT; files in resources/detect,
// provenance in SOURCE.md there) run through OpenCV DNN. The tfjs weights are read as shipped
// (tfjs_weights.h) and the network is assembled layer by layer with cv::dnn LayerParams,
// because there is no ONNX/TF file of it that OpenCV could import.
//
// Architecture (face-api.js src/faceFeatureExtractor, re-expressed here): 112×112 RGB input,
// (x − mean RGB) / 255; four dense blocks (32, 64, 128, 256 channels), each halving the size:
// conv0 (a 3×3 stride-2 convolution in the first block, a depthwise-separable one after),
// then three depthwise-separable 3×3 convolutions whose inputs are ReLU of the running sum
// of all earlier outputs of the block; global average pool (7×7); fully connected to 136 =
// 68 (x, y) pairs, relative to the input square.

#include <filesystem>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace fc {

// How the network is assembled in OpenCV: the same arithmetic either way (up to float
// rounding); the defaults are the faster layout, the old one stays for comparison
// (tests/detect, bench/detect_bench.cpp).
struct LandmarkNetLayout {
  bool samePadMode = true;  // TF "same" stride-2 padding by pad_mode SAME, not a Padding layer
  bool runningSums = true;  // dense-block sums as a running 2-input total, not 2–4-input sums
  // Stride-1 depthwise convolutions on maps smaller than kFastDepthwiseMinSize (dense2's 14×14,
  // dense3's 7×7) run on the map zero-padded to that size, then cropped back: the same sums.
  bool padSmallDepthwise = true;
};

// OpenCV 4.6 (Debian 12) runs a 3×3 depthwise convolution on an input under 18 px wide on a
// slow path: measured one thread, 128 channels at 14×14 0.23–0.35 ms, at 18×18 0.05 ms;
// 17 px still slow. Padded to this size first, dense2's and dense3's take 0.06 / 0.10 ms.
inline constexpr int kFastDepthwiseMinSize = 18;

class LandmarkNet68 {
 public:
  static constexpr int kInput = 112;
  static constexpr int kPoints = 68;

  // Defaults to detectResourceDir() / "face_landmark_68_model-weights_manifest.json".
  // Throws DetectError if the files are missing or do not hold this architecture's tensors.
  explicit LandmarkNet68(const std::filesystem::path& manifest = {}, const LandmarkNetLayout& layout = {});

  // The 68 iBUG points (index 0 = iBUG 1) in image pixels for the face framed by the square
  // `crop` (image pixels; may reach past the border, which the network sees as black, as
  // face-api.js pads). 8-bit BGR or grey image. `roll` (radians, image y down) turns the
  // square about its centre first: the input's x axis runs along the image direction
  // (cos roll, sin roll), so a face whose eye line has that angle comes in level.
  std::vector<cv::Point2f> run(const cv::Mat& bgr, const cv::Rect2f& crop, double roll = 0);
  // The same on the mirrored crop, mapped back and renumbered so index i is again iBUG i+1
  // (a second opinion for confidences, see cnn_landmarks.h).
  std::vector<cv::Point2f> runMirrored(const cv::Mat& bgr, const cv::Rect2f& crop, double roll = 0);

  // Both at once, as one batch of two (cheaper than two calls): {plain, mirrored}.
  std::pair<std::vector<cv::Point2f>, std::vector<cv::Point2f>> runBoth(const cv::Mat& bgr, const cv::Rect2f& crop,
                                                                        double roll = 0);

  // Whether the default model file is present (no load).
  static bool available();

 private:
  // The pixels a crop is warped from (the part of the image it reaches, as BGR, reduced for a
  // large face) and the affine map from them to input pixels (un-mirrored).
  struct PatchSource {
    cv::Mat pixels;
    cv::Matx23d toInput;
  };
  static PatchSource patchSource(const cv::Mat& bgr, const cv::Rect2f& crop, double roll);
  static cv::Mat patch(const PatchSource& source, bool mirror);
  std::vector<std::vector<cv::Point2f>> forward(const cv::Mat& bgr, const cv::Rect2f& crop, double roll,
                                                const std::vector<bool>& mirrors);
  cv::dnn::Net net_;
};

// iBUG-68 index of each point's mirror partner (jaw 0↔16, brows 17↔26, …; points on the
// midline map to themselves).
const std::vector<int>& ibug68MirrorIndex();

}  // namespace fc
