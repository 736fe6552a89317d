#include "core/synth/cluttered_background.h"

#include <opencv2/imgproc.hpp>

namespace fc {

cv::Mat clutteredBackground(cv::Size size, std::uint64_t seed) {
  // cv::RNG (not std:: distributions, whose output differs between standard libraries), so
  // a seed means the same picture everywhere.
  cv::RNG rng(seed ? seed : 1);
  cv::Mat img(size, CV_8UC3);
  // A wall: vertical gradient between two muted colours.
  const cv::Vec3d top(rng.uniform(60, 200), rng.uniform(60, 200), rng.uniform(60, 200));
  const cv::Vec3d bottom(rng.uniform(30, 160), rng.uniform(30, 160), rng.uniform(30, 160));
  for (int y = 0; y < size.height; ++y) {
    const double u = double(y) / std::max(1, size.height - 1);
    const cv::Vec3d c = top * (1 - u) + bottom * u;
    img.row(y).setTo(cv::Scalar(c[0], c[1], c[2]));
  }
  auto colour = [&] { return cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)); };
  auto point = [&] { return cv::Point(rng.uniform(0, size.width), rng.uniform(0, size.height)); };
  const int scale = std::max(size.width, size.height);
  // Furniture and posters: large rectangles, some with stripes.
  for (int i = 0; i < 14; ++i) {
    const cv::Point a = point();
    const cv::Point b = a + cv::Point(rng.uniform(scale / 20, scale / 4), rng.uniform(scale / 20, scale / 4));
    cv::rectangle(img, a, b, colour(), cv::FILLED, cv::LINE_AA);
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
      case 1:
        cv::ellipse(img, c, {r, r / 2 + 1}, rng.uniform(0, 180), 0, 360, colour(), cv::FILLED, cv::LINE_AA);
        break;
      default: {
        std::vector<cv::Point> poly;
        for (int k = 0; k < 3 + rng.uniform(0, 4); ++k) poly.push_back(c + cv::Point(rng.uniform(-r, r), rng.uniform(-r, r)));
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, colour(), cv::LINE_AA);
      }
    }
  }
  // Cables and edges: thin lines, the kind of strong gradients that attract feature trackers.
  for (int i = 0; i < 30; ++i) cv::line(img, point(), point(), colour(), rng.uniform(1, 4), cv::LINE_AA);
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
