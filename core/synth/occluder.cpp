#include "core/synth/occluder.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace fc {

cv::Mat occluderMask(cv::Size size, const Occluder& o) {
  cv::Mat m(size, CV_8U, cv::Scalar(0));
  if (o.visible)
    cv::ellipse(m, cv::RotatedRect(cv::Point2f(o.centre), cv::Size2f(2 * o.axes.width, 2 * o.axes.height), 0),
                cv::Scalar(255), cv::FILLED, cv::LINE_8);
  return m;
}

double occludedFraction(const cv::Mat& faceMask, const Occluder& o) {
  const int face = cv::countNonZero(faceMask);
  if (face == 0 || !o.visible) return 0.0;
  cv::Mat both;
  cv::bitwise_and(faceMask, occluderMask(faceMask.size(), o), both);
  return double(cv::countNonZero(both)) / face;
}

Occluder placeOccluder(const cv::Mat& faceMask, cv::Size2d handSizePx, double fraction) {
  Occluder o;
  if (fraction <= 0 || cv::countNonZero(faceMask) == 0) return o;
  const cv::Rect box = cv::boundingRect(faceMask);
  o.visible = true;
  o.axes = cv::Size2d(handSizePx.width / 2, handSizePx.height / 2);
  o.centre.y = box.y + box.height / 2.0;
  // The hand comes in from the right: the covered share grows monotonically as its centre
  // moves from just outside the face's right edge to the face's left edge, so bisection finds
  // the position that hides the requested fraction.
  double outside = box.x + box.width + o.axes.width;  // covers nothing
  double deepest = box.x + o.axes.width;               // the hand's left edge at the face's left edge
  o.centre.x = deepest;
  if (occludedFraction(faceMask, o) <= fraction) return o;  // the most it can hide
  for (int i = 0; i < 24; ++i) {
    o.centre.x = 0.5 * (outside + deepest);
    if (occludedFraction(faceMask, o) < fraction) outside = o.centre.x;
    else deepest = o.centre.x;
  }
  o.centre.x = deepest;  // the side that reaches at least the fraction
  return o;
}

void drawOccluder(cv::Mat& bgr, const Occluder& o) {
  if (!o.visible) return;
  const cv::Mat mask = occluderMask(bgr.size(), o);
  // Skin tone with a horizontal shading ramp (a hand is lit from one side) and finger creases,
  // so the occluder has gradients of its own, as a real hand does.
  cv::Mat hand(bgr.size(), CV_8UC3);
  const cv::Vec3d skin(120, 160, 215);  // BGR
  const double x0 = o.centre.x - o.axes.width, w = std::max(1.0, 2 * o.axes.width);
  for (int x = 0; x < hand.cols; ++x) {
    const double u = std::clamp((x - x0) / w, 0.0, 1.0);
    const cv::Vec3d c = skin * (0.75 + 0.35 * u);
    hand.col(x).setTo(cv::Scalar(c[0], c[1], c[2]));
  }
  const cv::Scalar crease(70, 95, 140);
  for (int k = -1; k <= 1; ++k) {
    const double x = o.centre.x + k * o.axes.width * 0.45;
    cv::line(hand, cv::Point2d(x, o.centre.y - o.axes.height), cv::Point2d(x, o.centre.y - 0.2 * o.axes.height),
             crease, std::max(1, int(o.axes.width / 12)), cv::LINE_AA);
  }
  cv::line(hand, cv::Point2d(o.centre.x - o.axes.width, o.centre.y + 0.1 * o.axes.height),
           cv::Point2d(o.centre.x + o.axes.width, o.centre.y + 0.25 * o.axes.height), crease,
           std::max(1, int(o.axes.width / 16)), cv::LINE_AA);
  hand.copyTo(bgr, mask);
}

}  // namespace fc
