#include "core/detect/skin_model.h"

#include <opencv2/imgproc.hpp>

#include "core/detect/face_detector.h"
#include "core/detect/image_utils.h"

namespace fc {

namespace {

// Histogram bin of a pixel's (r, g) chromaticity, or -1 if the pixel is too dark.
// Hand-written rather than cv::calcHist/calcBackProject because the dark-pixel rule and
// the per-pixel chromaticity division would need two extra full-size float images.
inline int binOf(const cv::Vec3b& p) {
  const int sum = p[0] + p[1] + p[2];
  if (sum < SkinModel::kMinIntensitySum) return -1;
  const int r = std::min(SkinModel::kBins - 1, p[2] * SkinModel::kBins / sum);
  const int g = std::min(SkinModel::kBins - 1, p[1] * SkinModel::kBins / sum);
  return r * SkinModel::kBins + g;
}

}  // namespace

void SkinModel::addSamples(const cv::Mat& image, const cv::Mat& labels) {
  const cv::Mat bgr = detail::toBgr(image);
  CV_Assert(labels.type() == CV_8U && labels.size() == bgr.size());
  if (skinCounts_.empty()) {
    skinCounts_ = cv::Mat::zeros(kBins, kBins, CV_64F);
    otherCounts_ = cv::Mat::zeros(kBins, kBins, CV_64F);
  }
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const uchar l = labels.at<uchar>(y, x);
      if (l == 0) continue;
      const int b = binOf(bgr.at<cv::Vec3b>(y, x));
      if (b < 0) continue;
      (l == 255 ? skinCounts_ : otherCounts_).at<double>(b / kBins, b % kBins) += 1;
    }
}

void SkinModel::finish(double smoothBins) {
  CV_Assert(!skinCounts_.empty());
  cv::Mat s, o;
  cv::GaussianBlur(skinCounts_, s, cv::Size(0, 0), smoothBins);
  cv::GaussianBlur(otherCounts_, o, cv::Size(0, 0), smoothBins);
  // Equal priors: each histogram normalised to a distribution, then Bayes' rule.
  s /= std::max(1.0, cv::sum(s)[0]);
  o /= std::max(1.0, cv::sum(o)[0]);
  probability_.create(kBins, kBins, CV_32F);
  for (int r = 0; r < kBins; ++r)
    for (int g = 0; g < kBins; ++g) {
      const double ps = s.at<double>(r, g), po = o.at<double>(r, g);
      // A tiny floor on the non-skin side: chromaticities seen in neither set stay ~0.
      probability_.at<float>(r, g) = float(ps / (ps + po + 1e-7));
    }
}

cv::Mat SkinModel::backProject(const cv::Mat& image) const {
  CV_Assert(!empty());
  const cv::Mat bgr = detail::toBgr(image);
  cv::Mat out(bgr.size(), CV_8U);
  const float* prob = probability_.ptr<float>();
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(y);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const int b = binOf(in[x]);
      o[x] = b < 0 ? 0 : cv::saturate_cast<uchar>(255.f * prob[b]);
    }
  }
  return out;
}

void SkinModel::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write skin model: " + file.string());
  fs << "chrominance" << "normalised rg, bins over [0,1], row = r, column = g";
  fs << "bins" << kBins << "min_intensity_sum" << kMinIntensitySum;
  fs << "skin_probability" << probability_;
}

SkinModel SkinModel::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("skin model not found: " + file.string());
  SkinModel m;
  fs["skin_probability"] >> m.probability_;
  if (m.probability_.rows != kBins || m.probability_.cols != kBins || m.probability_.type() != CV_32F)
    throw DetectError("skin model has the wrong shape: " + file.string());
  return m;
}

cv::Mat fixedYCrCbSkinMask(const cv::Mat& image) {
  cv::Mat ycrcb, mask;
  cv::cvtColor(detail::toBgr(image), ycrcb, cv::COLOR_BGR2YCrCb);
  cv::inRange(ycrcb, cv::Scalar(0, 133, 77), cv::Scalar(255, 173, 127), mask);
  return mask;
}

}  // namespace fc
