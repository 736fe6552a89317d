#pragma once
// Decoding BlazeFace's raw outputs (the "front" 128×128 model, MediaPipe's short-range face
// detector): 896 anchors on two grids of the 128-px input, each with a logit and 16
// regressed numbers (box centre offset, box size, then 6 keypoints), all in input pixels
// relative to the anchor's centre.
//
// Hand-written because the anchors are part of the model's training recipe, not of the
// ONNX file: OpenCV DNN returns the raw tensors and nothing in OpenCV 4.6 knows this layout
// (cv::dnn::NMSBoxes does the suppression afterwards).

#include <array>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

// The 6 keypoints in the order the model regresses them. Right/left are the subject's
// (MPEG-4 convention), so kRightEye is on the image's left in a frontal face.
enum BlazeFaceKeypoint { kBfRightEye, kBfLeftEye, kBfNoseTip, kBfMouthCentre, kBfRightEar, kBfLeftEar, kBfKeypointCount };

struct BlazeFaceRaw {
  cv::Point2f centre;  // input pixels (0..128)
  cv::Size2f size;
  std::array<cv::Point2f, kBfKeypointCount> keypoints;
  float score = 0;     // sigmoid of the logit
};

// One output layer: a grid of `cells`×`cells` anchors with `perCell` anchors each (stride 8:
// 16×16×2; stride 16: 8×8×6). `scores` holds cells²·perCell logits and `regressors` 16 numbers
// each, in row-major cell order then anchor; anchors with a score below `minScore` are skipped.
void decodeBlazeFaceLayer(const float* scores, const float* regressors, int cells, int perCell, float inputSize,
                          float minScore, std::vector<BlazeFaceRaw>& out);

}  // namespace fc
