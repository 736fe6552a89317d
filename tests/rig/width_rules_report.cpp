// width_rules_report: prints the Fig. 2 and face tables of docs/width-rules.md and draws
// docs/width-rules.png. Usage: width_rules_report [<png path>] [--trials N]
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "tests/rig/width_experiment.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstring>
#include <string>

using namespace fc;
using namespace fc::experiment;

namespace {

const std::vector<WidthRule>& rules() { return computedWidthRules(); }

void printFig2(const char* title, const Fig2Options& o) {
  std::printf("\n### %s (baseline length %g, %d trials, constant σ = %.2f × length)\n\n", title, o.length, o.trials,
              o.constantSigma);
  std::printf("| rule | RMS error between centres | median trial RMS | RMS error 4th–5th centre | RMS error all points | mean σ | ill-conditioned trials |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& s : runFig2(o, rules()))
    std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.3f | %d / %d |\n", widthRuleName(s.rule), s.rmsBetween,
                s.medianBetween, s.rmsGap45, s.rmsAll, s.meanSigma, s.illConditioned, s.trials);
}

void drawFig2(const std::string& path, const Fig2Options& o) {
  // One trial, one panel per rule, like the paper's Fig. 2: desired curve dotted, result solid.
  const Fig2Trial t = makeFig2Trial(o, o.seed);
  const int pw = 420, ph = 220, cols = 2, rows = 3;
  cv::Mat img(ph * rows, pw * cols, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<int> order(size_t(o.points));
  for (int i = 0; i < o.points; ++i) order[size_t(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return t.rest(a, 0) < t.rest(b, 0); });
  for (size_t r = 0; r < rules().size(); ++r) {
    const int ox = int(r % cols) * pw, oy = int(r / cols) * ph;
    auto P = [&](double x, double y) {
      return cv::Point(ox + 20 + int((pw - 40) * x / o.length), oy + ph / 2 - int((ph - 60) / 2 * y / (o.amplitude * o.length) * 0.8));
    };
    cv::rectangle(img, {ox + 2, oy + 2}, {ox + pw - 3, oy + ph - 3}, cv::Scalar(200, 200, 200));
    cv::line(img, P(0, 0), P(o.length, 0), cv::Scalar(210, 210, 210));
    for (int s = 0; s < 200; s += 2) {  // dotted desired curve
      const double x0 = o.length * s / 200.0, x1 = o.length * (s + 1) / 200.0;
      cv::line(img, P(x0, fig2Curve(o, x0)), P(x1, fig2Curve(o, x1)), cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    const Fig2Result res = runFig2Trial(o, t, rules()[r]);
    if (!res.illConditioned)
      for (size_t i = 1; i < order.size(); ++i)
        cv::line(img, P(res.moved(order[i - 1], 0), res.moved(order[i - 1], 1)),
                 P(res.moved(order[i], 0), res.moved(order[i], 1)), cv::Scalar(200, 60, 0), 2, cv::LINE_AA);
    for (int c : t.centres) cv::circle(img, P(t.rest(c, 0), fig2Curve(o, t.rest(c, 0))), 5, cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
    std::string label = std::string(widthRuleName(rules()[r])) + (res.illConditioned ? " (ill-conditioned)" : "");
    cv::putText(img, label, {ox + 10, oy + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::imwrite(path, img);
  std::printf("\nplot: %s (trial seed %llu)\n", path.c_str(), static_cast<unsigned long long>(o.seed));
}

void printFace(const AvatarMesh& mesh, const std::vector<Correspondence>& corr, double scale, double constantSigma,
               bool pinned, double radius = 0, FaceTarget target = FaceTarget::Smile) {
  KMeansOptions km;
  km.pinCentres = pinned;
  km.influenceRadius = radius * scale;
  std::printf("\n### Face %s, mesh scale ×%g, %s K-means, region of influence %s, constant σ = %.0f (%zu feature points)\n\n",
              target == FaceTarget::Smile ? "smile" : "brow raise", scale, pinned ? "pinned" : "free", radius > 0 ? (std::to_string(int(radius)) + " mm").c_str() : "unlimited",
              constantSigma, corr.size());
  std::printf("| rule | mean error | RMS error | max error | RMS where the target moves > 0.5 | mean σ |\n|---|---|---|---|---|---|\n");
  for (WidthRule r : rules()) {
    const FaceScore s = runFaceSmile(mesh, corr, r, scale, constantSigma, km, -1, target);
    if (s.illConditioned)
      std::printf("| %s | ill-conditioned | | | | %.2f |\n", widthRuleName(r), s.meanSigma);
    else
      std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.2f |\n", widthRuleName(r), s.meanAll, s.rmsAll, s.maxAll,
                  s.rmsRegion, s.meanSigma);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string png;
  int trials = 500;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) trials = std::atoi(argv[++i]);
    else png = argv[i];
  }
  Fig2Options o;
  o.trials = trials;
  o.constantSigma = tuneConstantFig2(o);
  std::printf("constant rule: σ tuned on separate seeds = %.2f × baseline length\n", o.constantSigma);
  printFig2("Fig. 2, unit baseline", o);
  Fig2Options big = o;
  big.length = 100.0;
  printFig2("Fig. 2, the same points with every coordinate ×100 (a 100× smaller unit)", big);
  Fig2Options pinned = o;
  pinned.pinCentres = true;
  printFig2("Fig. 2, clusters with centres pinned on the feature points", pinned);
  if (!png.empty()) drawFig2(png, o);

  const AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath("astronaut_face"));
  const auto corr = seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath("astronaut_face")));
  // Constant σ for the face: the best of a sweep on this very target (an optimistic bound).
  double bestSigma = 20, bestErr = INFINITY;
  for (double s = 4; s <= 60; s += 2) {
    const double e = runFaceSmile(mesh, corr, WidthRule::Constant, 1.0, s).rmsAll;
    if (e < bestErr) {
      bestErr = e;
      bestSigma = s;
    }
  }
  std::printf("\nface constant rule: best σ of a sweep 4..60 on the smile itself = %.0f\n", bestSigma);
  std::printf("no deformation at all (the target's own RMS over non-feature vertices): %.3f\n",
              faceSmileBaseline(mesh, corr));
  printFace(mesh, corr, 1.0, bestSigma, false);
  printFace(mesh, corr, 10.0, bestSigma, false);
  printFace(mesh, corr, 1.0, bestSigma, true);
  printFace(mesh, corr, 1.0, bestSigma, false, 18.0);  // the rig default: 0.2 × the 90 mm eye-corner distance
  printFace(mesh, corr, 10.0, bestSigma, false, 18.0);
  // The second target: is the smile-tuned constant σ still good?
  std::printf("\nbrow raise: no deformation at all: %.3f\n", faceSmileBaseline(mesh, corr, FaceTarget::BrowRaise));
  double browBest = 0, browErr = INFINITY;
  for (double s = 4; s <= 60; s += 2) {
    const double e = runFaceSmile(mesh, corr, WidthRule::Constant, 1.0, s, {}, -1, FaceTarget::BrowRaise).rmsAll;
    if (e < browErr) {
      browErr = e;
      browBest = s;
    }
  }
  std::printf("brow raise: best constant σ of the sweep = %.0f (RMS %.3f)\n", browBest, browErr);
  printFace(mesh, corr, 1.0, bestSigma, false, 18.0, FaceTarget::BrowRaise);
  return 0;
}
