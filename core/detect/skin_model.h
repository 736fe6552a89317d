#pragma once
// The paper's non-parametric skin-colour model ("HT"): a 2-D histogram over a chrominance
// space, learned from labelled skin and non-skin pixels, giving P(skin | chrominance).
//
// Chrominance space: normalised rg (r = R/(R+G+B), g = G/(R+G+B)). Why not Cr/Cb: Cr−128 and
// Cb−128 scale with the light's intensity, so a fixed YCrCb box loses skin in a dim room;
// r and g do not change when every channel is scaled by the same factor (tests/detect shows
// both under darkening). Pixels too dark for a meaningful chromaticity score 0.

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

class SkinModel {
 public:
  static constexpr int kBins = 64;  // per axis, over r, g in [0, 1]

  // Accumulate labelled pixels: `labels` is CV_8U, 255 = skin, 128 = not skin, 0 = unlabelled.
  void addSamples(const cv::Mat& bgr, const cv::Mat& labels);
  // Turn the counts into P(skin | r, g) with equal priors, after smoothing both histograms
  // by `smoothBins` (a Gaussian, in bins) so unseen neighbouring chromaticities generalise.
  void finish(double smoothBins = 1.5);

  // Per-pixel P(skin) as CV_8U (0..255), same size as the image.
  cv::Mat backProject(const cv::Mat& bgr) const;

  bool empty() const { return probability_.empty(); }
  const cv::Mat& probability() const { return probability_; }  // kBins × kBins CV_32F, [r][g]

  void save(const std::filesystem::path& file) const;  // OpenCV FileStorage (.yml)
  static SkinModel load(const std::filesystem::path& file);  // throws DetectError

  // Darker pixels than this (R+G+B) are never skin: their chromaticity is noise.
  static constexpr int kMinIntensitySum = 45;

 private:
  cv::Mat skinCounts_, otherCounts_;  // CV_64F, while training
  cv::Mat probability_;
};

// The baseline the model must beat: the fixed YCrCb box of Chai & Ngan (1999),
// 133 ≤ Cr ≤ 173 and 77 ≤ Cb ≤ 127. CV_8U mask, 255 = skin.
cv::Mat fixedYCrCbSkinMask(const cv::Mat& bgr);

}  // namespace fc
