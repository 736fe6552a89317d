#include "core/detect/average_face.h"

#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_detector.h"

namespace fc {

namespace {

// The face ellipse inside the box: the corners are background or hair, which vary more
// between photos than faces do, so they are left out of the comparison.
const cv::Mat& faceMask() {
  static const cv::Mat mask = [] {
    cv::Mat m = cv::Mat::zeros(AverageFace::kPatch, AverageFace::kPatch, CV_32F);
    const float c = (AverageFace::kPatch - 1) / 2.f;
    cv::ellipse(m, cv::Point(int(c + 0.5f), int(c + 0.5f)),
                cv::Size(AverageFace::kPatch / 2, AverageFace::kPatch * 6 / 10), 0, 0, 360, cv::Scalar(1), -1);
    return m;
  }();
  return mask;
}

}  // namespace

cv::Mat AverageFace::normalisedPatch(const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_8U && !grey.empty());
  cv::Mat small, f;
  cv::resize(grey, small, cv::Size(kPatch, kPatch), 0, 0, cv::INTER_AREA);
  // A window with almost no contrast (sky, wall) is not a face; equalising it would only
  // blow its noise up into a pattern PCA might half-explain.
  cv::Scalar mean, sd;
  cv::meanStdDev(small, mean, sd);
  if (sd[0] < kMinContrast) return {};
  // Equalising the small patch removes the global contrast curve (lighting), as in the
  // classic eigenface detectors.
  cv::equalizeHist(small, small);
  small.convertTo(f, CV_32F);
  const cv::Mat& mask = faceMask();
  const double n = cv::sum(mask)[0];
  const double mu = cv::sum(f.mul(mask))[0] / n;
  f = (f - mu).mul(mask);
  const double norm = cv::norm(f);
  if (norm < 1e-6) return {};
  f /= norm;
  return f.reshape(1, 1);
}

AverageFace AverageFace::train(const std::vector<cv::Mat>& faces, int components) {
  cv::Mat data;
  for (const auto& g : faces) {
    cv::Mat p = normalisedPatch(g);
    if (!p.empty()) data.push_back(p);
  }
  CV_Assert(data.rows > components);
  AverageFace a;
  a.pca_ = cv::PCA(data, cv::noArray(), cv::PCA::DATA_AS_ROW, components);
  return a;
}

double AverageFace::reconstructionError(const cv::Mat& patch) const {
  const cv::Mat coeffs = pca_.project(patch);
  const cv::Mat back = pca_.backProject(coeffs);
  const double e = cv::norm(patch, back);
  return e * e;
}

double AverageFace::windowError(const cv::Mat& grey) const {
  const cv::Mat p = normalisedPatch(grey);
  return p.empty() ? std::numeric_limits<double>::infinity() : reconstructionError(p);
}

void AverageFace::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write average face: " + file.string());
  fs << "patch" << kPatch << "reject_threshold" << rejectThreshold;
  fs << "mean" << pca_.mean << "eigenvectors" << pca_.eigenvectors << "eigenvalues" << pca_.eigenvalues;
}

AverageFace AverageFace::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("average face not found: " + file.string());
  AverageFace a;
  int patch = 0;
  fs["patch"] >> patch;
  fs["reject_threshold"] >> a.rejectThreshold;
  fs["mean"] >> a.pca_.mean;
  fs["eigenvectors"] >> a.pca_.eigenvectors;
  fs["eigenvalues"] >> a.pca_.eigenvalues;
  if (patch != kPatch || a.pca_.mean.cols != kPatch * kPatch || a.pca_.eigenvectors.cols != kPatch * kPatch)
    throw DetectError("average face has the wrong shape: " + file.string());
  return a;
}

}  // namespace fc
