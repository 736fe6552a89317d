// autorig_report: auto-placement on the population's faces and their remeshed copies, per face
// and in total (train or test split). The tool behind docs/autorig.md and the choice of
// AutoPlaceOptions (on the training faces only). Not a test: prints figures.
//   fc_autorig_report [--split train|test|all] [--remesh N] [--face-fraction F] [--image-size S]
//                     [--low C] [--points] [--views "yaw,pitch;..."] [--no-offsets] [--plus-z]
//                     [--offsets shipped|none|insample|cv] [--offset-model mean|linear|linear-sym]
//                     [--calibrate] [--no-reproject | --reproject-all] [--reproject-radius R]
//                     [--reproject-scale S] [--face ID] [--dump FILE]
// Every face (and copy) is rendered once; the offsets are then applied to the cached views:
//   shipped   the table in core/autorig/point_offsets.cpp (made from the training faces);
//   insample  calibrated on the split's own faces and scored on them (optimistic);
//   cv        leave one person out: each person's faces scored with offsets calibrated on the
//             split's other people — the honest figure for choosing on the training faces.
// --calibrate prints the table of point_offsets.cpp calibrated on the split's faces.
#include "tests/autorig/autorig_eval.h"
#include "tests/autorig/remeshed_copy.h"

#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/synthetic_head.h"

#include <Eigen/Dense>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>

using namespace fc;

namespace {

struct OffsetSample {
  EulerDeg turn;
  Eigen::Vector2d offset;
};

struct FaceData {
  PopulationFace face;
  std::vector<AvatarMesh> meshes;        // original, remeshed copy
  std::vector<PlacementViews> views;     // per mesh
  std::vector<double> renderMs;          // per mesh
  std::vector<Eigen::Vector3d> truth;
  std::vector<std::vector<OffsetSample>> samples;  // per feature, from the original's views
};
// Per feature, the move from the network's point to the true vertex's projection in each view
// of the original mesh (the remeshed copy's renders are the same face).
std::vector<std::vector<OffsetSample>> offsetSamples(const AvatarMesh& m, const PlacementViews& views,
                                                     const std::filesystem::path& landmarks) {
  std::vector<std::vector<OffsetSample>> s(extendedFeaturePoints().size());
  const SyntheticHead head(m);
  for (const FeatureVertex& fv : featureVertices(landmarks, m.vertexCount())) {
    const int k = *findFeaturePoint(fv.name);
    for (const PlacementView& v : views.views) {
      if (!v.faceFound || size_t(k) >= v.points.size()) continue;
      const ImagePoints proj = head.projectVertices(nullptr, v.pose, v.camera);
      const cv::Point2f t(float(proj(fv.vertex, 0)), float(proj(fv.vertex, 1)));
      s[size_t(k)].push_back({v.turn, offsetTo(v, k, t)});
    }
  }
  return s;
}

// The offset table from the samples of a set of faces.
//   mean        one move per point, the mean over every view;
//   linear      base + slopes in the view's yaw and pitch (least squares);
//   linear-sym  the same, each point pooled with its mirror point's samples mirrored
//               (x → −x, yaw → −yaw): a face's left and right differ by no rule.
std::vector<PointOffset> calibrateOffsets(const std::vector<const FaceData*>& faces, const std::string& model) {
  const auto& defs = extendedFeaturePoints();
  std::vector<PointOffset> out(defs.size());
  for (size_t k = 0; k < defs.size(); ++k) {
    std::vector<OffsetSample> s;
    for (const FaceData* f : faces) {
      s.insert(s.end(), f->samples[k].begin(), f->samples[k].end());
      if (model == "linear-sym")
        for (const OffsetSample& m : f->samples[size_t(defs[k].mirror)])
          s.push_back({{-m.turn.yaw, m.turn.pitch, 0}, {-m.offset.x(), m.offset.y()}});
    }
    if (s.empty()) continue;
    if (model == "mean") {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const auto& e : s) sum += e.offset;
      out[k].base = sum / double(s.size());
      continue;
    }
    Eigen::MatrixXd a(s.size(), 3);
    Eigen::MatrixXd b(s.size(), 2);
    for (size_t i = 0; i < s.size(); ++i) {
      a.row(Eigen::Index(i)) << 1.0, s[i].turn.yaw / 10.0, s[i].turn.pitch / 10.0;
      b.row(Eigen::Index(i)) = s[i].offset.transpose();
    }
    // A small ridge keeps a view set without yaw (or pitch) variation solvable (slope 0).
    Eigen::Matrix3d n = a.transpose() * a;
    n.diagonal() += Eigen::Vector3d(0, 1e-6, 1e-6) * double(s.size());
    const Eigen::MatrixXd x = n.ldlt().solve(a.transpose() * b);
    out[k].base = x.row(0).transpose();
    out[k].perYaw10 = x.row(1).transpose();
    out[k].perPitch10 = x.row(2).transpose();
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string split = "train", offsetsMode = "shipped", model = "mean", dump, onlyFace;
  int remesh = 2;
  bool points = false, calibrate = false;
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
    else if (a == "--offsets") offsetsMode = next();
    else if (a == "--offset-model") model = next();
    else if (a == "--no-offsets") offsetsMode = "none";
    else if (a == "--dump") dump = next();
    else if (a == "--face") onlyFace = next();
    else if (a == "--reproject-all") opt.reprojection.onlyOutvoted = false;
    else if (a == "--no-reproject") opt.reprojection.enabled = false;
    else if (a == "--reproject-radius") opt.reprojection.radiusIod = std::stod(next());
    else if (a == "--reproject-scale") opt.reprojection.scaleEye = std::stod(next());
    else if (a == "--plus-z") opt.orientation = MeshOrientation{};
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (offsetsMode != "shipped" && offsetsMode != "none" && offsetsMode != "insample" && offsetsMode != "cv") {
    std::fprintf(stderr, "--offsets: shipped, none, insample or cv\n");
    return 2;
  }
  if (model != "mean" && model != "linear" && model != "linear-sym") {
    std::fprintf(stderr, "--offset-model: mean, linear or linear-sym\n");
    return 2;
  }

  // Render every face (and its copy) once.
  std::vector<FaceData> data;
  for (const auto& f : populationSplit(readPopulation(defaultPopulationDir()), split)) {
    if (!onlyFace.empty() && f.id != onlyFace) continue;
    FaceData d;
    d.face = f;
    const AvatarMesh orig = loadAvatarMesh(f.mesh);
    d.truth = test::truePositions(f.mesh.parent_path() / "landmarks.json", orig.positions());
    d.meshes.push_back(orig);
    if (remesh > 0) d.meshes.push_back(test::remeshedCopy(orig, remesh, 7));
    for (const AvatarMesh& m : d.meshes) {
      const auto t0 = std::chrono::steady_clock::now();
      d.views.push_back(renderPlacementViews(m, opt));
      d.renderMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    d.samples = offsetSamples(orig, d.views.front(), f.mesh.parent_path() / "landmarks.json");
    data.push_back(std::move(d));
  }

  if (!dump.empty()) {
    // One row per face, view and point: the network's point and the true vertex's projection
    // in the view's face frame (origin between the network's outer eye corners, eye distance units).
    FILE* out = std::fopen(dump.c_str(), "w");
    std::fprintf(out, "face,person,yaw,pitch,feature,net_x,net_y,true_x,true_y,confidence\n");
    for (const FaceData& d : data) {
      const SyntheticHead head(d.meshes.front());
      for (const PlacementView& v : d.views.front().views) {
        if (!v.faceFound) continue;
        const ImagePoints proj = head.projectVertices(nullptr, v.pose, v.camera);
        const cv::Point2f o = 0.5f * (v.points[kRightEyeOuter] + v.points[kLeftEyeOuter]);
        const cv::Point2f ex = v.points[kLeftEyeOuter] - v.points[kRightEyeOuter], ey(-ex.y, ex.x);
        const double l2 = double(ex.dot(ex));
        auto frame = [&](const cv::Point2f& p) {
          return Eigen::Vector2d(double((p - o).dot(ex)) / l2, double((p - o).dot(ey)) / l2);
        };
        for (const FeatureVertex& fv : featureVertices(d.face.mesh.parent_path() / "landmarks.json", d.meshes.front().vertexCount())) {
          const int k = *findFeaturePoint(fv.name);
          const Eigen::Vector2d a = frame(v.points[size_t(k)]);
          const Eigen::Vector2d t = frame(cv::Point2f(float(proj(fv.vertex, 0)), float(proj(fv.vertex, 1))));
          std::fprintf(out, "%s,%s,%g,%g,%s,%.5f,%.5f,%.5f,%.5f,%.3f\n", d.face.id.c_str(), d.face.person.c_str(), v.turn.yaw,
                       v.turn.pitch, fv.name.c_str(), a.x(), a.y(), t.x(), t.y(), double(v.confidence[size_t(k)]));
        }
      }
    }
    std::fclose(out);
  }

  if (calibrate) {
    std::vector<const FaceData*> all;
    for (const auto& d : data) all.push_back(&d);
    const auto table = calibrateOffsets(all, model);
    for (size_t k = 0; k < table.size(); ++k)
      std::printf("      {{%.4f, %.4f}, {%.4f, %.4f}, {%.4f, %.4f}},  // %s (%zu faces)\n", table[k].base.x(),
                  table[k].base.y(), table[k].perYaw10.x(), table[k].perYaw10.y(), table[k].perPitch10.x(),
                  table[k].perPitch10.y(), extendedFeaturePoints()[k].name, all.size());
    return 0;
  }

  int within = 0, total = 0, unflagged = 0, unassigned = 0, low = 0;
  double worst = 0, sum = 0;
  int n = 0;
  std::map<std::string, int> missesByPoint;
  std::printf("%-24s %-8s %6s %6s %6s %5s %5s %6s %7s\n", "face", "mesh", "mean", "worst", "<0.05", "unas", "low",
              "facing", "ms");
  for (const FaceData& d : data) {
    AutoPlaceOptions o = opt;
    if (offsetsMode == "none") {
      o.useDefaultOffsets = false;
      o.pointOffsets.clear();
    } else if (offsetsMode != "shipped") {
      std::vector<const FaceData*> cal;
      for (const auto& e : data)
        if (offsetsMode == "insample" || e.face.person != d.face.person) cal.push_back(&e);
      o.pointOffsets = calibrateOffsets(cal, model);
    }
    for (size_t copy = 0; copy < d.meshes.size(); ++copy) {
      const AvatarMesh& m = d.meshes[copy];
      const auto t0 = std::chrono::steady_clock::now();
      const AutoPlacement a = placeFromViews(m, d.views[copy], o);
      const double ms = d.renderMs[copy] +
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const test::PlacementScore s = test::scorePlacement(a, m.positions(), d.truth);
      int lowHere = 0;
      for (const auto& e : s.points) {
        lowHere += e.low;
        if (!(e.errorIod <= 0.05)) ++missesByPoint[extendedFeaturePoints()[size_t(e.feature)].name];
      }
      std::printf("%-24s %-8s %6.3f %6.3f %3d/%-2d %5d %5d %6s %7.0f %s\n", d.face.id.c_str(), copy ? "remesh" : "orig",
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
  std::printf("\nmisses by point:");
  for (const auto& [name, count] : missesByPoint) std::printf(" %s %d", name.c_str(), count);
  std::printf("\n%s (offsets %s%s): %d/%d points within 0.05 IOD (%.1f %%), mean of face means %.3f IOD, worst %.3f IOD, "
              "%d unassigned, %d low-confidence, %d beyond 0.15 IOD unflagged\n",
              split.c_str(), offsetsMode.c_str(), offsetsMode == "insample" || offsetsMode == "cv" ? (", " + model).c_str() : "",
              within, total, 100.0 * within / std::max(total, 1), n ? sum / n : NAN, worst, unassigned, low, unflagged);
  return 0;
}
