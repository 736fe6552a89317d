// autorig_report: auto-placement on the population's faces and their remeshed copies, per face
// and in total (train or test split). The tool behind docs/autorig.md and the choice of
// AutoPlaceOptions (on the training faces only). Not a test: prints figures.
//   fc_autorig_report [--split train|test|all] [--remesh N] [--face-fraction F] [--image-size S]
//                     [--low C] [--points] [--calibrate [--then-score]] [--no-offsets] [--plus-z]
#include "tests/autorig/autorig_eval.h"
#include "tests/autorig/remeshed_copy.h"

#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/synthetic_head.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

using namespace fc;

int main(int argc, char** argv) {
  std::string split = "train";
  int remesh = 2;
  bool points = false, calibrate = false, thenScore = false;
  AutoPlaceOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--split") split = next();
    else if (a == "--remesh") remesh = std::stoi(next());
    else if (a == "--face-fraction") opt.faceFraction = std::stod(next());
    else if (a == "--image-size") opt.imageSize = std::stoi(next());
    else if (a == "--low") opt.lowConfidence = std::stod(next());
    else if (a == "--inlier") opt.combine.inlierIod = std::stod(next());
    else if (a == "--spread") opt.combine.maxSpreadIod = std::stod(next());
    else if (a == "--front-only") opt.views = {{0, 0, 0}};
    else if (a == "--views") {  // "yaw,pitch;yaw,pitch;..." in degrees
      opt.views.clear();
      std::stringstream ss(next());
      std::string item;
      while (std::getline(ss, item, ';')) {
        const auto c = item.find(',');
        opt.views.push_back({std::stod(item.substr(0, c)), std::stod(item.substr(c + 1)), 0});
      }
    }
    else if (a == "--points") points = true;
    else if (a == "--calibrate") calibrate = true;
    else if (a == "--then-score") thenScore = true;  // with --calibrate: score with the new offsets
    else if (a == "--no-offsets") opt.useDefaultOffsets = false;
    else if (a == "--plus-z") opt.orientation = MeshOrientation{};
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const auto faces = populationSplit(readPopulation(defaultPopulationDir()), split);
  if (calibrate) {
    // The mean move from the network's point to the true vertex's projection, per point, in
    // each view's face frame: the table of core/autorig/point_offsets.cpp.
    const size_t nf = extendedFeaturePoints().size();
    std::vector<Eigen::Vector2d> sum(nf, Eigen::Vector2d::Zero());
    std::vector<int> count(nf, 0);
    for (const auto& f : faces) {
      const AvatarMesh m = loadAvatarMesh(f.mesh);
      const auto lm = featureVertices(f.mesh.parent_path() / "landmarks.json", m.vertexCount());
      const PlacementViews views = renderPlacementViews(m, opt);
      const SyntheticHead head(m);
      for (const PlacementView& v : views.views) {
        if (!v.faceFound) continue;
        const ImagePoints proj = head.projectVertices(nullptr, v.pose, v.camera);
        for (const FeatureVertex& fv : lm) {
          const int k = *findFeaturePoint(fv.name);
          if (size_t(k) >= v.points.size()) continue;
          const cv::Point2f t(float(proj(fv.vertex, 0)), float(proj(fv.vertex, 1)));
          sum[size_t(k)] += offsetTo(v, k, t);
          ++count[size_t(k)];
        }
      }
    }
    opt.pointOffsets.clear();
    for (size_t k = 0; k < nf; ++k) {
      opt.pointOffsets.push_back(count[k] ? Eigen::Vector2d(sum[k] / count[k]) : Eigen::Vector2d::Zero());
      std::printf("      {%.4f, %.4f},  // %s (%d views)\n", count[k] ? sum[k].x() / count[k] : 0.0,
                  count[k] ? sum[k].y() / count[k] : 0.0, extendedFeaturePoints()[k].name, count[k]);
    }
    if (!thenScore) return 0;
  }
  int within = 0, total = 0, unflagged = 0, unassigned = 0, low = 0;
  double worst = 0, sum = 0;
  int n = 0;
  std::printf("%-24s %-8s %6s %6s %6s %5s %5s %6s %7s\n", "face", "mesh", "mean", "worst", "<0.05", "unas", "low",
              "facing", "ms");
  for (const auto& f : faces) {
    const AvatarMesh orig = loadAvatarMesh(f.mesh);
    const auto truth = test::truePositions(f.mesh.parent_path() / "landmarks.json", orig.positions());
    for (int copy = 0; copy < (remesh > 0 ? 2 : 1); ++copy) {
      const AvatarMesh m = copy ? test::remeshedCopy(orig, remesh, 7) : orig;
      const auto t0 = std::chrono::steady_clock::now();
      const AutoPlacement a = autoPlaceCorrespondences(m, opt);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const test::PlacementScore s = test::scorePlacement(a, m.positions(), truth);
      int lowHere = 0;
      for (const auto& e : s.points) lowHere += e.low;
      std::printf("%-24s %-8s %6.3f %6.3f %3d/%-2d %5d %5d %6s %7.0f %s\n", f.id.c_str(), copy ? "remesh" : "orig",
                  s.meanIod, s.worstIod, s.within005, s.total, s.unassigned, lowHere, a.orientation.facingName().c_str(), ms,
                  a.error.c_str());
      if (points)
        for (const auto& e : s.points)
          std::printf("    %-24s err %6.3f conf %5.2f%s\n", extendedFeaturePoints()[size_t(e.feature)].name, e.errorIod,
                      e.confidence, e.assigned ? (e.low ? " LOW" : "") : " unassigned");
      within += s.within005, total += s.total, unflagged += s.beyond015Unflagged, unassigned += s.unassigned;
      low += lowHere;
      worst = std::max(worst, s.worstIod);
      if (std::isfinite(s.meanIod)) sum += s.meanIod, ++n;
    }
  }
  std::printf("\n%s: %d/%d points within 0.05 IOD (%.1f %%), mean of face means %.3f IOD, worst %.3f IOD, "
              "%d unassigned, %d low-confidence, %d beyond 0.15 IOD unflagged\n",
              split.c_str(), within, total, 100.0 * within / std::max(total, 1), n ? sum / n : NAN, worst, unassigned, low,
              unflagged);
  return 0;
}
