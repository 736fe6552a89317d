#include "core/detect/landmark_net.h"

#include <cmath>
#include <map>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_detector.h"
#include "core/detect/tfjs_weights.h"

namespace fc {

namespace {

using Weights = std::map<std::string, TfjsTensor>;

const TfjsTensor& tensor(const Weights& w, const std::string& name, size_t expectedSize) {
  const auto it = w.find(name);
  if (it == w.end()) throw DetectError("landmark network: tensor missing: " + name);
  if (it->second.size() != expectedSize)
    throw DetectError("landmark network: tensor " + name + " has " + std::to_string(it->second.size()) +
                      " values, expected " + std::to_string(expectedSize));
  return it->second;
}

// tfjs filters are [h, w, in, out]; OpenCV wants OIHW (out, in/group, h, w).
cv::Mat convFilter(const TfjsTensor& t, int k, int in, int out) {
  const int sizes[] = {out, in, k, k};
  cv::Mat m(4, sizes, CV_32F);
  float* dst = m.ptr<float>();
  for (int o = 0; o < out; ++o)
    for (int i = 0; i < in; ++i)
      for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x) dst[((o * in + i) * k + y) * k + x] = t.values[((y * k + x) * in + i) * out + o];
  return m;
}

// tfjs depthwise filters are [h, w, channels, 1]; OpenCV's grouped convolution with
// group = channels wants (channels, 1, h, w).
cv::Mat depthwiseFilter(const TfjsTensor& t, int k, int channels) {
  const int sizes[] = {channels, 1, k, k};
  cv::Mat m(4, sizes, CV_32F);
  float* dst = m.ptr<float>();
  for (int c = 0; c < channels; ++c)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x) dst[(c * k + y) * k + x] = t.values[(y * k + x) * channels + c];
  return m;
}

cv::Mat row(const TfjsTensor& t) { return cv::Mat(1, int(t.size()), CV_32F, const_cast<float*>(t.values.data())).clone(); }

class Builder {
 public:
  Builder(cv::dnn::Net& net, const Weights& w, const LandmarkNetLayout& layout)
      : net_(net), w_(w), samePadMode_(layout.samePadMode), runningSums_(layout.runningSums),
        padSmallDepthwise_(layout.padSmallDepthwise) {}

  // A convolution with TensorFlow's "same" padding. With stride 2 on an even size TF pads
  // only the bottom/right (one pixel); OpenCV's symmetric pad would shift the sampling grid
  // by a pixel and its convolution refuses asymmetric pads. Two ways to get TF's grid:
  // pad_mode "SAME" (OpenCV's own TF convention: the odd pixel at the end, computed inside
  // the convolution) or an explicit zero Padding layer (a copy of the feature map per
  // stride-2 convolution). Both give the same points (tests/detect); SAME is the default.
  // `size`: the input map's side (the network's maps are square).
  int conv(const std::string& name, int input, int size, const cv::Mat& filter, const cv::Mat* bias, int stride,
           int group) {
    const int k = filter.size[2];
    if (padSmallDepthwise_ && stride == 1 && group > 1 && k == 3 && size < kFastDepthwiseMinSize)
      return paddedDepthwise(name, input, size, filter);
    int pad = (k - 1) / 2;
    const bool tfSame = stride == 2 && k > 1;
    if (tfSame && !samePadMode_) {
      cv::dnn::LayerParams pp;
      pp.name = name + "/pad", pp.type = "Padding";
      const int pads[] = {0, 0, 0, 0, 0, k - 2, 0, k - 2};  // N, C, H (before, after), W
      pp.set("paddings", cv::dnn::DictValue::arrayInt(pads, 8));
      input = link(pp, {input});
      pad = 0;
    }
    cv::dnn::LayerParams p;
    p.name = name;
    p.type = "Convolution";
    p.set("kernel_h", k), p.set("kernel_w", k);
    p.set("stride_h", stride), p.set("stride_w", stride);
    if (tfSame && samePadMode_) p.set("pad_mode", "SAME");
    else p.set("pad_h", pad), p.set("pad_w", pad);
    p.set("num_output", filter.size[0]);
    p.set("group", group);
    p.set("bias_term", bias != nullptr);
    p.blobs.push_back(filter);
    if (bias) p.blobs.push_back(*bias);
    return link(p, {input});
  }

  // The stride-1 3×3 depthwise convolution (pad 1, no bias) of a small map as OpenCV's fast
  // path computes it (kFastDepthwiseMinSize): zero-pad the map by m on every side, convolve
  // without padding, keep the central size × size. The zeros around the map are the zeros pad 1
  // would have read, so every output is the same sum.
  int paddedDepthwise(const std::string& name, int input, int size, const cv::Mat& filter) {
    const int m = (kFastDepthwiseMinSize - size + 1) / 2;
    cv::dnn::LayerParams pp;
    pp.name = name + "/grow", pp.type = "Padding";
    const int pads[] = {0, 0, 0, 0, m, m, m, m};  // N, C, H (before, after), W
    pp.set("paddings", cv::dnn::DictValue::arrayInt(pads, 8));
    int x = link(pp, {input});
    cv::dnn::LayerParams p;
    p.name = name, p.type = "Convolution";
    p.set("kernel_h", 3), p.set("kernel_w", 3);
    p.set("pad_h", 0), p.set("pad_w", 0);
    p.set("num_output", filter.size[0]);
    p.set("group", filter.size[0]);
    p.set("bias_term", false);
    p.blobs.push_back(filter);
    x = link(p, {x});
    // Output side size + 2m − 2; output (m − 1, m − 1) is the original's (0, 0).
    cv::dnn::LayerParams sp;
    sp.name = name + "/crop", sp.type = "Slice";
    const int begin[] = {0, 0, m - 1, m - 1}, extent[] = {-1, -1, size, size};
    sp.set("begin", cv::dnn::DictValue::arrayInt(begin, 4));
    sp.set("size", cv::dnn::DictValue::arrayInt(extent, 4));
    return link(sp, {x});
  }

  int relu(const std::string& name, int input) {
    cv::dnn::LayerParams p;
    p.name = name, p.type = "ReLU";
    return link(p, {input});
  }

  int sum(const std::string& name, const std::vector<int>& inputs) {
    cv::dnn::LayerParams p;
    p.name = name, p.type = "Eltwise";
    p.set("operation", "sum");
    return link(p, inputs);
  }

  // tfjs separableConv2d: depthwise 3×3 (with the stride), then pointwise 1×1, then the bias.
  int separable(const std::string& prefix, int input, int size, int in, int out, int stride) {
    const cv::Mat dw = depthwiseFilter(tensor(w_, prefix + "/depthwise_filter", size_t(9 * in)), 3, in);
    const cv::Mat pw = convFilter(tensor(w_, prefix + "/pointwise_filter", size_t(in * out)), 1, in, out);
    const cv::Mat b = row(tensor(w_, prefix + "/bias", size_t(out)));
    const int d = conv(prefix + "/dw", input, size, dw, nullptr, stride, in);
    return conv(prefix + "/pw", d, size / stride, pw, &b, 1, 1);
  }

  // One dense block (face-api.js denseBlock4) on a size × size input: returns the layer id
  // of its output (size / 2).
  int denseBlock(const std::string& prefix, int input, int size, int in, int out, bool first) {
    const int half = size / 2;
    int c0;
    if (first) {
      const cv::Mat f = convFilter(tensor(w_, prefix + "/conv0/filters", size_t(9 * in * out)), 3, in, out);
      const cv::Mat b = row(tensor(w_, prefix + "/conv0/bias", size_t(out)));
      c0 = conv(prefix + "/conv0", input, size, f, &b, 2, 1);
    } else {
      c0 = separable(prefix + "/conv0", input, size, in, out, 2);
    }
    const int out1 = relu(prefix + "/relu0", c0);
    const int out2 = separable(prefix + "/conv1", out1, half, out, out, 1);
    if (!runningSums_) {
      const int in3 = relu(prefix + "/relu1", sum(prefix + "/sum1", {out1, out2}));
      const int out3 = separable(prefix + "/conv2", in3, half, out, out, 1);
      const int in4 = relu(prefix + "/relu2", sum(prefix + "/sum2", {out1, out2, out3}));
      const int out4 = separable(prefix + "/conv3", in4, half, out, out, 1);
      return relu(prefix + "/relu3", sum(prefix + "/sum3", {out1, out2, out3, out4}));
    }
    // The same sums kept as a running total: each adds one map to the previous sum (2
    // inputs) instead of re-reading all earlier outputs (up to 4).
    const int s1 = sum(prefix + "/sum1", {out1, out2});
    const int out3 = separable(prefix + "/conv2", relu(prefix + "/relu1", s1), half, out, out, 1);
    const int s2 = sum(prefix + "/sum2", {s1, out3});
    const int out4 = separable(prefix + "/conv3", relu(prefix + "/relu2", s2), half, out, out, 1);
    return relu(prefix + "/relu3", sum(prefix + "/sum3", {s2, out4}));
  }

  int link(cv::dnn::LayerParams& p, const std::vector<int>& inputs) {
    const int id = net_.addLayer(p.name, p.type, p);
    for (size_t i = 0; i < inputs.size(); ++i) net_.connect(inputs[i], 0, id, int(i));
    return id;
  }

 private:
  cv::dnn::Net& net_;
  const Weights& w_;
  bool samePadMode_, runningSums_, padSmallDepthwise_;
};

// Image pixels → input pixels for the square `crop` turned by `roll` about its centre
// (landmark_net.h), un-mirrored: q = k·R(−roll)·(p − centre) + input centre. With roll 0 it is
// the plain crop-and-scale. The rotation rides in the one warp the crop already needs, so
// levelling the face costs nothing.
cv::Matx23d imageToInput(const cv::Rect2f& crop, double roll) {
  const double k = LandmarkNet68::kInput / double(crop.width), half = LandmarkNet68::kInput / 2.0;
  const double c = k * std::cos(roll), s = k * std::sin(roll);
  const double cx = crop.x + crop.width / 2.0, cy = crop.y + crop.height / 2.0;
  return {c, s, half - (c * cx + s * cy), -s, c, half - (-s * cx + c * cy)};
}

// The inverse of imageToInput: an input pixel back to image pixels.
cv::Point2f inputToImage(const cv::Point2d& q, const cv::Rect2f& crop, double roll) {
  const double k = LandmarkNet68::kInput / double(crop.width), half = LandmarkNet68::kInput / 2.0;
  const double c = std::cos(roll) / k, s = std::sin(roll) / k;
  const double u = q.x - half, v = q.y - half;
  return cv::Point2f(float(crop.x + crop.width / 2.0 + c * u - s * v), float(crop.y + crop.height / 2.0 + s * u + c * v));
}

}  // namespace

const std::vector<int>& ibug68MirrorIndex() {
  static const std::vector<int> m = [] {
    std::vector<int> idx(68);
    for (int i = 0; i < 68; ++i) idx[i] = i;
    auto pair = [&](int a, int b) { idx[a] = b, idx[b] = a; };
    for (int i = 0; i < 8; ++i) pair(i, 16 - i);         // jaw
    for (int i = 0; i < 5; ++i) pair(17 + i, 26 - i);    // brows
    pair(31, 35), pair(32, 34);                          // nostrils (27–30, 33 on the midline)
    pair(36, 45), pair(37, 44), pair(38, 43), pair(39, 42), pair(40, 47), pair(41, 46);  // eyes
    pair(48, 54), pair(49, 53), pair(50, 52), pair(55, 59), pair(56, 58);                // outer lips
    pair(60, 64), pair(61, 63), pair(65, 67);                                            // inner lips
    return idx;
  }();
  return m;
}

LandmarkNet68::LandmarkNet68(const std::filesystem::path& manifestFile, const LandmarkNetLayout& layout) {
  const auto manifest =
      manifestFile.empty() ? detectResourceDir() / "face_landmark_68_model-weights_manifest.json" : manifestFile;
  if (!std::filesystem::is_regular_file(manifest))
    throw DetectError("landmark network not found: " + manifest.string());
  const Weights w = readTfjsWeights(manifest);
  Builder b(net_, w, layout);
  net_.setInputsNames({"rgb"});
  int x = 0;  // layer 0 is the network input
  x = b.denseBlock("dense0", x, kInput, 3, 32, true);
  x = b.denseBlock("dense1", x, kInput / 2, 32, 64, false);
  x = b.denseBlock("dense2", x, kInput / 4, 64, 128, false);
  x = b.denseBlock("dense3", x, kInput / 8, 128, 256, false);
  cv::dnn::LayerParams pool;
  pool.name = "pool", pool.type = "Pooling";
  pool.set("pool", "ave");
  pool.set("global_pooling", true);  // 7×7 after four halvings of 112: the tfjs 7×7 "valid" pool
  x = b.link(pool, {x});
  const TfjsTensor& fw = tensor(w, "fc/weights", size_t(256 * 2 * kPoints));
  cv::dnn::LayerParams fc;
  fc.name = "fc", fc.type = "InnerProduct";
  fc.set("num_output", 2 * kPoints);
  fc.set("bias_term", true);
  fc.set("axis", 1);
  // tfjs multiplies x·W with W [256, 136]; OpenCV computes W·x with W [136, 256].
  fc.blobs.push_back(cv::Mat(256, 2 * kPoints, CV_32F, const_cast<float*>(fw.values.data())).t());
  fc.blobs.push_back(row(tensor(w, "fc/bias", size_t(2 * kPoints))));
  b.link(fc, {x});
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

bool LandmarkNet68::available() {
  return std::filesystem::is_regular_file(detectResourceDir() / "face_landmark_68_model-weights_manifest.json");
}

std::vector<cv::Point2f> LandmarkNet68::run(const cv::Mat& bgr, const cv::Rect2f& crop, double roll) {
  return forward(bgr, crop, roll, {false}).front();
}

std::vector<cv::Point2f> LandmarkNet68::runMirrored(const cv::Mat& bgr, const cv::Rect2f& crop, double roll) {
  return forward(bgr, crop, roll, {true}).front();
}

std::pair<std::vector<cv::Point2f>, std::vector<cv::Point2f>> LandmarkNet68::runBoth(const cv::Mat& bgr,
                                                                                      const cv::Rect2f& crop,
                                                                                      double roll) {
  auto both = forward(bgr, crop, roll, {false, true});
  return {std::move(both[0]), std::move(both[1])};
}

LandmarkNet68::PatchSource LandmarkNet68::patchSource(const cv::Mat& image, const cv::Rect2f& crop, double roll) {
  CV_Assert(!image.empty() && image.depth() == CV_8U && crop.width > 0);
  PatchSource out;
  out.toInput = imageToInput(crop, roll);
  // Only the part of the image the turned crop can sample (its bounding box + 2 px for the
  // bilinear taps and the area averaging) is converted and reduced: the whole frame was, once
  // per crop — at 1920×1440 with a 310-px face 38 ms for the plain + mirrored pair against
  // 6 ms at 640×480 (fc_detect_bench BM_InitFeaturePointsCnnByFrameSize).
  const double half = 0.5 * crop.width * (std::abs(std::cos(roll)) + std::abs(std::sin(roll))) + 2;
  const double cx = crop.x + crop.width / 2.0, cy = crop.y + crop.height / 2.0;
  const cv::Rect reach(cv::Point(int(std::floor(cx - half)), int(std::floor(cy - half))),
                       cv::Point(int(std::ceil(cx + half)) + 1, int(std::ceil(cy + half)) + 1));
  const cv::Rect roi = reach & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.empty()) {  // the crop lies wholly outside: an all-black input, as face-api.js pads
    out.pixels = cv::Mat(1, 1, CV_8UC3, cv::Scalar::all(0));
    out.toInput = cv::Matx23d(0, 0, -1e6, 0, 0, -1e6);
    return out;
  }
  // ROI pixel (x, y) is image pixel (x + roi.x, y + roi.y).
  cv::Matx23d& a = out.toInput;
  a(0, 2) += a(0, 0) * roi.x + a(0, 1) * roi.y;
  a(1, 2) += a(1, 0) * roi.x + a(1, 1) * roi.y;
  const cv::Mat part = image(roi);
  if (image.channels() == 1) cv::cvtColor(part, out.pixels, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(part, out.pixels, cv::COLOR_BGRA2BGR);
  else out.pixels = part;
  // Large faces are reduced with area averaging first: bilinear sampling alone aliases
  // when a face is several times larger than the 112-px input.
  const double k = kInput / double(crop.width);
  if (k < 0.5) {
    cv::Mat small;
    const double pre = 2 * k;  // leaves a ×0.5 bilinear step, which does not alias
    cv::resize(out.pixels, small, cv::Size(), pre, pre, cv::INTER_AREA);
    out.pixels = small;
    a = cv::Matx23d(a(0, 0) / pre, a(0, 1) / pre, a(0, 2), a(1, 0) / pre, a(1, 1) / pre, a(1, 2));
  }
  return out;
}

cv::Mat LandmarkNet68::patch(const PatchSource& source, bool mirror) {
  // One warp crops, turns, scales and pads (black outside the image); mirrored, the input's
  // x runs right to left, so the mirror is that of the levelled crop.
  cv::Matx23d a = source.toInput;
  if (mirror) a(0, 0) = -a(0, 0), a(0, 1) = -a(0, 1), a(0, 2) = kInput - a(0, 2);
  cv::Mat out;
  cv::warpAffine(source.pixels, out, a, cv::Size(kInput, kInput), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar::all(0));
  return out;
}

std::vector<std::vector<cv::Point2f>> LandmarkNet68::forward(const cv::Mat& image, const cv::Rect2f& crop,
                                                             double roll, const std::vector<bool>& mirrors) {
  const PatchSource source = patchSource(image, crop, roll);  // shared by the plain and mirrored crop
  std::vector<cv::Mat> patches;
  for (bool m : mirrors) patches.push_back(patch(source, m));
  // face-api.js: RGB, minus its mean RGB, over 255. blobFromImages subtracts the mean given in
  // the swapped (R, G, B) order, then scales. Several crops go through as one batch: the
  // small late layers (7×7, 14×14) use the cores better that way.
  const cv::Mat blob =
      cv::dnn::blobFromImages(patches, 1 / 255.0, cv::Size(), cv::Scalar(122.782, 117.001, 104.298), true, false);
  net_.setInput(blob);
  const cv::Mat out = net_.forward();
  CV_Assert(out.total() == mirrors.size() * size_t(2 * kPoints));
  std::vector<std::vector<cv::Point2f>> result;
  for (size_t b = 0; b < mirrors.size(); ++b) {
    const float* v = out.ptr<float>() + b * 2 * kPoints;
    std::vector<cv::Point2f> pts(kPoints);
    for (int i = 0; i < kPoints; ++i) {
      double x = v[2 * i], y = v[2 * i + 1];
      if (mirrors[b]) x = 1 - x;
      pts[i] = inputToImage({x * kInput, y * kInput}, crop, roll);
    }
    if (mirrors[b]) {
      std::vector<cv::Point2f> renumbered(kPoints);
      for (int i = 0; i < kPoints; ++i) renumbered[ibug68MirrorIndex()[i]] = pts[i];
      pts = renumbered;
    }
    result.push_back(std::move(pts));
  }
  return result;
}

}  // namespace fc
