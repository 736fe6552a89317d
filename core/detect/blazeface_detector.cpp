#include "core/detect/blazeface_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/detect/image_utils.h"

namespace fc {

namespace {

constexpr int kInput = 128;
// The smallest face (cascade-box width) the model finds reliably, as a fraction of its
// window: measured on the astronaut scaled down, the best score is 0.93 at 0.16, 0.73 at
// 0.13 and 0.48 at 0.115 (below minScore), and nothing at 0.08.
constexpr double kSmallestFaceInWindow = 0.13;

// The 128×128 RGB input in [-1, 1] for one window: the part inside the image resized into
// place, the rest left at 0 (mid-grey), as MediaPipe letterboxes.
void fillInput(const cv::Mat& bgr, const cv::Rect& window, cv::Mat& rgb32) {
  rgb32.create(kInput, kInput, CV_32FC3);
  rgb32.setTo(cv::Scalar::all(0));
  const cv::Rect inside = window & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (inside.empty()) return;
  const double k = double(kInput) / window.width;
  const cv::Rect dst(int(std::lround((inside.x - window.x) * k)), int(std::lround((inside.y - window.y) * k)),
                     std::max(1, int(std::lround(inside.width * k))), std::max(1, int(std::lround(inside.height * k))));
  const cv::Rect dstClamped = dst & cv::Rect(0, 0, kInput, kInput);
  cv::Mat part;
  cv::resize(bgr(inside), part, dstClamped.size(), 0, 0, k < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const int code = part.channels() == 1 ? cv::COLOR_GRAY2RGB : part.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB;
  cv::cvtColor(part, part, code);
  part.convertTo(rgb32(dstClamped), CV_32F, 1 / 127.5, -1);
}

}  // namespace

BlazeFaceDetector::BlazeFaceDetector(const std::filesystem::path& onnxFile) {
  const auto path = onnxFile.empty() ? detectResourceDir() / "blazeface_front_128.onnx" : onnxFile;
  if (!std::filesystem::is_regular_file(path)) throw DetectError("BlazeFace model not found: " + path.string());
  try {
    net_ = cv::dnn::readNetFromONNX(path.string());
  } catch (const cv::Exception& e) {
    throw DetectError("BlazeFace model does not load: " + path.string() + ": " + e.what());
  }
  if (net_.empty()) throw DetectError("BlazeFace model does not load: " + path.string());
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  outNames_ = net_.getUnconnectedOutLayersNames();
  if (outNames_.size() != 4) throw DetectError("BlazeFace model has unexpected outputs: " + path.string());
}

std::vector<cv::Rect> BlazeFaceDetector::windows(cv::Size image) const {
  // Level 0: windows as large as the image's shorter side, overlapping by half along the
  // longer one (a 4:3 frame takes two). The model finds faces from kSmallestFaceInWindow up
  // to ~90 % of its window, so no whole-image letterbox is needed on top. Each further level
  // halves the window until a face of minFaceFraction fills kSmallestFaceInWindow of it,
  // again with half-window overlaps so every face of a level's size lies wholly in a window.
  std::vector<cv::Rect> out;
  const int shortSide = std::min(image.width, image.height), longSide = std::max(image.width, image.height);
  const double minFace = minFaceFraction * shortSide;
  // When the smallest face searched fills kSmallestFaceInWindow of the whole frame letterboxed
  // into one square (as MediaPipe runs it), that one window finds every face the level-0
  // windows would: one forward pass instead of two for a 4:3 frame.
  if (minFace >= kSmallestFaceInWindow * longSide) return {letterboxWindow(image)};
  const int smallest = std::max(kInput / 2, int(std::ceil(minFace / kSmallestFaceInWindow)));
  auto starts = [](int length, int side) {
    std::vector<int> s;
    for (int x = 0; x + side < length; x += side / 2) s.push_back(x);
    s.push_back(length - side);
    return s;
  };
  for (int side = shortSide;; side /= 2) {
    side = std::max(side, std::min(smallest, shortSide));
    for (int y : starts(image.height, side))
      for (int x : starts(image.width, side)) out.emplace_back(x, y, side, side);
    if (side <= smallest) break;
  }
  return out;
}

std::vector<std::vector<BlazeFaceRaw>> BlazeFaceDetector::run(const cv::Mat& bgr, const std::vector<cv::Rect>& wins) {
  // One window per forward pass: this conversion pads channels by concatenating a constant
  // of batch size 1, so OpenCV DNN cannot run a batch of windows at once.
  const int dims[] = {1, kInput, kInput, 3};
  std::vector<std::vector<BlazeFaceRaw>> per(wins.size());
  cv::Mat rgb;
  std::vector<cv::Mat> outs;
  for (size_t i = 0; i < wins.size(); ++i) {
    fillInput(bgr, wins[i], rgb);
    // Channels-last [1, 128, 128, 3] is exactly the continuous 128×128 CV_32FC3 image.
    net_.setInput(cv::Mat(4, dims, CV_32F, rgb.ptr<float>()));
    net_.forward(outs, outNames_);
    // The four outputs are the scores and regressors of the stride-8 (16×16×2 = 512 anchors)
    // and stride-16 (8×8×6 = 384) layers; told apart by size, since OpenCV renames them.
    const float* part[4] = {nullptr, nullptr, nullptr, nullptr};
    for (const auto& o : outs) {
      const size_t n = o.total();
      const int slot = n == 512 ? 0 : n == 384 ? 1 : n == 512 * 16 ? 2 : n == 384 * 16 ? 3 : -1;
      if (slot >= 0) part[slot] = o.ptr<float>();
    }
    if (!part[0] || !part[1] || !part[2] || !part[3]) throw DetectError("BlazeFace model has unexpected outputs");
    decodeBlazeFaceLayer(part[0], part[2], 16, 2, kInput, minScore, per[i]);
    decodeBlazeFaceLayer(part[1], part[3], 8, 6, kInput, minScore, per[i]);
  }
  return per;
}

std::vector<BlazeFaceRaw> BlazeFaceDetector::runWindow(const cv::Mat& bgr, const cv::Rect& window) {
  return run(bgr, {window}).front();
}

cv::Rect BlazeFaceDetector::letterboxWindow(cv::Size image) {
  const int longSide = std::max(image.width, image.height);
  return {(image.width - longSide) / 2, (image.height - longSide) / 2, longSide, longSide};
}

std::vector<FaceCandidate> BlazeFaceDetector::detect(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) throw std::invalid_argument("BlazeFace needs an 8-bit image");
  const auto wins = windows(image.size());
  if (largeFacesFirst && wins.size() > 1)
    if (auto large = detectIn(image, {letterboxWindow(image.size())}); !large.empty()) return large;
  return detectIn(image, wins);
}

std::vector<FaceCandidate> BlazeFaceDetector::detectIn(const cv::Mat& image, const std::vector<cv::Rect>& wins) {
  const auto per = run(image, wins);
  std::vector<FaceCandidate> all;
  std::vector<cv::Rect> boxes;
  std::vector<float> scores;
  for (size_t w = 0; w < wins.size(); ++w) {
    const float k = float(wins[w].width) / kInput;
    const cv::Point2f origin(float(wins[w].x), float(wins[w].y));
    for (const auto& d : per[w]) {
      FaceCandidate c;
      const cv::Point2f centre = origin + d.centre * k;
      const cv::Size2f size = d.size * k;
      c.box = blazeBoxToCascadeBox(cv::Rect2f(centre.x - size.width / 2, centre.y - size.height / 2, size.width, size.height));
      c.score = d.score;
      for (const auto& p : d.keypoints) c.keypoints.push_back(origin + p * k);
      all.push_back(c);
      boxes.emplace_back(c.box);
      scores.push_back(c.score);
    }
  }
  std::vector<int> keep;
  cv::dnn::NMSBoxes(boxes, scores, minScore, nmsOverlap, keep);
  // MediaPipe's "weighted" suppression: each kept face becomes the score-weighted mean of all
  // detections overlapping it (other anchors, other windows and scales). One anchor's
  // keypoints are noisy on small faces; the mean of a dozen is steadier. NMSBoxes picks the
  // faces, the blending is these few lines.
  std::vector<FaceCandidate> out;
  for (int i : keep) {
    FaceCandidate blended = all[i];
    cv::Rect2f box(0, 0, 0, 0);
    std::vector<cv::Point2f> kp(all[i].keypoints.size(), cv::Point2f(0, 0));
    float wsum = 0;
    for (size_t j = 0; j < all.size(); ++j) {
      if (detail::intersectionOverUnion(all[i].box, all[j].box) <= nmsOverlap) continue;
      const float w = all[j].score;
      box.x += w * all[j].box.x, box.y += w * all[j].box.y;
      box.width += w * all[j].box.width, box.height += w * all[j].box.height;
      for (size_t k = 0; k < kp.size(); ++k) kp[k] += w * all[j].keypoints[k];
      wsum += w;
    }
    blended.box = cv::Rect2f(box.x / wsum, box.y / wsum, box.width / wsum, box.height / wsum);
    for (size_t k = 0; k < kp.size(); ++k) blended.keypoints[k] = kp[k] / wsum;
    out.push_back(blended);
  }
  if (refineKeypoints)
    for (auto& face : out) reFrame(image, face);
  std::sort(out.begin(), out.end(), [](const FaceCandidate& a, const FaceCandidate& b) { return a.score > b.score; });
  return out;
}

namespace {

// One more pass on a window centred on a face and sized so the face fills kReFrame of it:
// the keypoints of a face found small in a large window are a few input pixels off, which
// is a tenth of its eye distance.
// 0.4: on dlib's training faces 0.25 / 0.35 / 0.4 / 0.45 / 0.5 gave 13.6 / 11.1 / 10.0 /
// 10.7 / 10.7 % mean error (12.5 % without re-framing).
constexpr double kReFrame = 0.4;

cv::Rect reFrameWindow(const cv::Rect2f& box) {
  const cv::Point2f c(box.x + box.width / 2, box.y + box.height / 2);
  const int side = int(std::lround(box.width / kReFrame));
  return {int(std::lround(c.x - side / 2.0)), int(std::lround(c.y - side / 2.0)), side, side};
}

}  // namespace

std::optional<FaceCandidate> BlazeFaceDetector::faceAt(const cv::Mat& image, const cv::Rect2f& box) {
  const cv::Rect win = reFrameWindow(box);
  const auto raw = run(image, {win}).front();
  const float k = float(win.width) / kInput;
  const cv::Point2f origin(float(win.x), float(win.y));
  const BlazeFaceRaw* best = nullptr;
  for (const auto& d : raw) {
    if (!box.contains(origin + d.centre * k)) continue;
    // The same face at the same size, not a neighbour or a part of it.
    const float ratio = blazeBoxToCascadeBox({0, 0, d.size.width * k, d.size.height * k}).width / box.width;
    if (ratio < 0.7f || ratio > 1.4f) continue;
    if (!best || d.score > best->score) best = &d;
  }
  if (!best) return std::nullopt;
  // Blend the anchors the same way as in detect(): score-weighted mean of those overlapping
  // the best one.
  std::vector<cv::Point2f> kp(kBfKeypointCount, cv::Point2f(0, 0));
  cv::Point2f centre(0, 0);
  cv::Size2f size(0, 0);
  float wsum = 0;
  const cv::Rect2f bestBox(best->centre.x - best->size.width / 2, best->centre.y - best->size.height / 2,
                           best->size.width, best->size.height);
  for (const auto& d : raw) {
    const cv::Rect2f b(d.centre.x - d.size.width / 2, d.centre.y - d.size.height / 2, d.size.width, d.size.height);
    if (detail::intersectionOverUnion(b, bestBox) <= nmsOverlap) continue;
    for (int i = 0; i < kBfKeypointCount; ++i) kp[i] += d.score * d.keypoints[i];
    centre += d.score * d.centre;
    size += d.size * d.score;
    wsum += d.score;
  }
  FaceCandidate face;
  centre = origin + centre / wsum * k;
  size = size * (k / wsum);
  face.box = blazeBoxToCascadeBox({centre.x - size.width / 2, centre.y - size.height / 2, size.width, size.height});
  face.score = best->score;
  for (int i = 0; i < kBfKeypointCount; ++i) face.keypoints.push_back(origin + kp[i] / wsum * k);
  return face;
}

void BlazeFaceDetector::reFrame(const cv::Mat& image, FaceCandidate& face) {
  if (const auto f = faceAt(image, face.box)) face.keypoints = f->keypoints;
}

std::vector<FaceCandidate> BlazeFaceDetector::detectNear(const cv::Mat& image, const cv::Rect2f& previousBox) {
  if (image.empty() || image.depth() != CV_8U) throw std::invalid_argument("BlazeFace needs an 8-bit image");
  if (!(previousBox.width >= 1 && previousBox.height >= 1)) return {};
  const auto f = faceAt(image, previousBox);
  return f ? std::vector<FaceCandidate>{*f} : std::vector<FaceCandidate>{};
}

cv::Rect2f blazeBoxToCascadeBox(const cv::Rect2f& b) {
  // Measured on the 11 faces of dlib's *training* photos both detectors find: the cascade's
  // box is 1.14× as wide (0.99–1.29) with its centre 0.11 widths higher (0.05–0.19); the
  // horizontal offset follows the head's turn and averages ~0, so it is left alone.
  constexpr float kWidth = 1.14f, kUp = 0.11f;
  const cv::Point2f c(b.x + b.width / 2, b.y + b.height / 2 - kUp * b.width);
  const float side = kWidth * b.width;
  return {c.x - side / 2, c.y - side / 2, side, side};
}

}  // namespace fc
