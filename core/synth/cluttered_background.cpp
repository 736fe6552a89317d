#include "core/synth/cluttered_background.h"

#include <opencv2/imgproc.hpp>

namespace fc {

cv::Mat clutteredBackground(cv::Size size, std::uint64_t seed) {
  // cv::RNG (not std:: distributions, whose output differs between standard libraries), so
  // a seed means the same picture everywhere.
  // One draw per statement: the order in which a compiler evaluates the arguments of one
  // call is unspecified (gcc and clang differ), and with two draws in one argument list the
  // same seed gave another picture under clang. The order below is the one gcc used, so
  // every image (and every measured figure on it) stays as it was.
  cv::RNG rng(seed ? seed : 1);
  cv::Mat img(size, CV_8UC3);
  auto triple = [&](int lo, int hi) {
    const double c = rng.uniform(lo, hi), b = rng.uniform(lo, hi), a = rng.uniform(lo, hi);
    return cv::Vec3d(a, b, c);
  };
  // A wall: vertical gradient between two muted colours.
  const cv::Vec3d top = triple(60, 200);
  const cv::Vec3d bottom = triple(30, 160);
  for (int y = 0; y < size.height; ++y) {
    const double u = double(y) / std::max(1, size.height - 1);
    const cv::Vec3d c = top * (1 - u) + bottom * u;
    img.row(y).setTo(cv::Scalar(c[0], c[1], c[2]));
  }
  auto colour = [&] {
    const cv::Vec3d c = triple(0, 256);
    return cv::Scalar(c[0], c[1], c[2]);
  };
  auto point = [&] {
    const int y = rng.uniform(0, size.height), x = rng.uniform(0, size.width);
    return cv::Point(x, y);
  };
  auto offset = [&](int lo1, int hi1, int lo2, int hi2) {
    const int y = rng.uniform(lo2, hi2), x = rng.uniform(lo1, hi1);
    return cv::Point(x, y);
  };
  const int scale = std::max(size.width, size.height);
  // Furniture and posters: large rectangles, some with stripes.
  for (int i = 0; i < 14; ++i) {
    const cv::Point a = point();
    const cv::Point b = a + offset(scale / 20, scale / 4, scale / 20, scale / 4);
    const cv::Scalar fill = colour();
    cv::rectangle(img, a, b, fill, cv::FILLED, cv::LINE_AA);
    if (rng.uniform(0, 3) == 0) {
      const cv::Scalar stripe = colour();
      for (int x = a.x; x < b.x; x += 6 + rng.uniform(0, 8))
        cv::line(img, {x, a.y}, {x, b.y}, stripe, 2, cv::LINE_AA);
    }
  }
  // Smaller objects: discs, ellipses, polygons.
  for (int i = 0; i < 40; ++i) {
    const cv::Point c = point();
    const int r = rng.uniform(scale / 80, scale / 16);
    switch (rng.uniform(0, 3)) {
      case 0: cv::circle(img, c, r, colour(), cv::FILLED, cv::LINE_AA); break;
      case 1: {
        const cv::Scalar fill = colour();
        const int angle = rng.uniform(0, 180);
        cv::ellipse(img, c, {r, r / 2 + 1}, angle, 0, 360, fill, cv::FILLED, cv::LINE_AA);
        break;
      }
      default: {
        std::vector<cv::Point> poly;
        for (int k = 0; k < 3 + rng.uniform(0, 4); ++k) poly.push_back(c + offset(-r, r, -r, r));
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, colour(), cv::LINE_AA);
      }
    }
  }
  // Cables and edges: thin lines, the kind of strong gradients that attract feature trackers.
  for (int i = 0; i < 30; ++i) {
    const int thickness = rng.uniform(1, 4);
    const cv::Scalar c = colour();
    const cv::Point q = point(), p = point();
    cv::line(img, p, q, c, thickness, cv::LINE_AA);
  }
  // Fine texture (sensor-like grain), then a slight blur so it is not pure noise.
  cv::Mat acc;
  img.convertTo(acc, CV_16SC3);
  cv::Mat g16(size, CV_16SC3);
  rng.fill(g16, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(8));
  acc += g16;
  acc.convertTo(img, CV_8UC3);
  cv::GaussianBlur(img, img, {3, 3}, 0.8);
  return img;
}

}  // namespace fc
