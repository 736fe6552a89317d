#include "core/detect/face_frame.h"

#include <opencv2/imgproc.hpp>

namespace fc {

namespace {
using C = std::complex<double>;
C z(const cv::Point2f& p) { return {p.x, p.y}; }
}  // namespace

FaceFrame FaceFrame::fromFeaturePoints(const std::vector<cv::Point2f>& p) {
  CV_Assert(p.size() >= 16);
  const C r = (z(p[4]) + z(p[5]) + z(p[12]) + z(p[14])) / 4.0;
  const C l = (z(p[6]) + z(p[7]) + z(p[13]) + z(p[15])) / 4.0;
  return {l - r, (l + r) / 2.0};
}

cv::Point2f FaceFrame::toImage(const cv::Point2d& u) const {
  const C w = a * C(u.x, u.y) + mid;
  return {float(w.real()), float(w.imag())};
}

cv::Point2d FaceFrame::toUnits(const cv::Point2f& p) const {
  const C u = (z(p) - mid) / a;
  return {u.real(), u.imag()};
}

cv::Mat canonicalCrop(const cv::Mat& grey, const FaceFrame& f) {
  // crop pixel (X, Y) → units ((X − ox) + i(Y − oy)) / scale → image: one affine map.
  const C k = f.a / kCropScale;
  const C off = f.mid - k * C(kCropOriginX, kCropOriginY);
  const cv::Matx23d m(k.real(), -k.imag(), off.real(), k.imag(), k.real(), off.imag());
  cv::Mat crop;
  cv::warpAffine(grey, crop, m, canonicalCropSize(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return crop;
}

}  // namespace fc
