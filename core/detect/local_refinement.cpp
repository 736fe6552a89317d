#include "core/detect/local_refinement.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_frame.h"

namespace fc {

namespace {

struct Search {
  double dx, dy;               // ± shift searched, face units
  std::vector<double> widths;  // template width factors tried
};

Search searchFor(const std::string& name) {
  // Ranges from the spread of the parts around the eye-aligned mean shape on dlib's training
  // faces: the mouth's height and width vary most between people and expressions.
  if (name == "mouth") return {0.12, 0.25, {0.85, 1.0, 1.15, 1.3}};
  if (name.rfind("brow", 0) == 0) return {0.08, 0.15, {1.0}};
  return {0.08, 0.08, {1.0}};
}

}  // namespace

std::vector<PartMatch> refineFeaturePointsLocally(const cv::Mat& grey, std::vector<cv::Point2f>& p,
                                                  const PartTemplates& templates,
                                                  const LocalRefinementOptions& opt) {
  // Degenerate points (an empty face box places them all at one spot, so the face frame has no
  // scale): nothing to refine, and the search windows below would come from NaN.
  if (p.empty()) return {};
  for (const auto& q : p)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return {};
  const FaceFrame f = FaceFrame::fromFeaturePoints(p);
  const cv::Point2d probe = f.toUnits(p.front());
  if (!std::isfinite(probe.x) || !std::isfinite(probe.y)) return {};
  cv::Mat crop = canonicalCrop(grey, f);
  // Small faces come out of the resampling soft while the templates are sharp; blurring both
  // compares them at the same (coarse) scale.
  cv::GaussianBlur(crop, crop, cv::Size(0, 0), 1.5);
  std::vector<PartMatch> out;
  std::vector<cv::Point2f> moved = p;
  for (const auto& part : templates.parts) {
    const bool isEye = part.name.rfind("eye", 0) == 0, isBrow = part.name.rfind("brow", 0) == 0;
    if ((isEye && !opt.eyes) || (isBrow && !opt.brows) || (part.name == "mouth" && !opt.mouth)) continue;
    PartMatch m{part.name};
    // Where the part is now: its points' centre in face units, against the template's centre.
    cv::Point2d now(0, 0);
    for (int i : part.points) now += f.toUnits(p[i]);
    now /= double(part.points.size());
    if (!std::isfinite(now.x) || !std::isfinite(now.y)) continue;
    const Search s = searchFor(part.name);
    cv::Mat tpl;
    cv::GaussianBlur(part.patch, tpl, cv::Size(0, 0), 1.5);
    double bestScore = -2, bestW = 1;
    cv::Point2d bestCentre = now;
    for (double w : s.widths) {
      cv::Mat t;
      cv::resize(tpl, t, cv::Size(), w, 1.0, cv::INTER_LINEAR);
      const cv::Point2d c = unitsToCrop(now);
      const cv::Rect win(int(c.x - t.cols / 2.0 - s.dx * kCropScale), int(c.y - t.rows / 2.0 - s.dy * kCropScale),
                         int(t.cols + 2 * s.dx * kCropScale), int(t.rows + 2 * s.dy * kCropScale));
      if ((win & cv::Rect(0, 0, crop.cols, crop.rows)) != win) continue;
      cv::Mat score;
      cv::matchTemplate(crop(win), t, score, cv::TM_CCOEFF_NORMED);
      double mx;
      cv::Point loc;
      cv::minMaxLoc(score, nullptr, &mx, nullptr, &loc);
      if (mx > bestScore) {
        bestScore = mx, bestW = w;
        bestCentre = cropToUnits({win.x + loc.x + t.cols / 2.0, win.y + loc.y + t.rows / 2.0});
      }
    }
    m.correlation = bestScore;
    if (bestScore >= opt.minCorrelation) {
      // Points keep their offsets from the part centre, stretched by the width found.
      for (int i : part.points) {
        const cv::Point2d u = f.toUnits(p[i]) - now;
        moved[i] = f.toImage(bestCentre + cv::Point2d(u.x * bestW, u.y));
      }
      m.moved = true;
    }
    out.push_back(m);
  }
  p = moved;
  return out;
}

}  // namespace fc
