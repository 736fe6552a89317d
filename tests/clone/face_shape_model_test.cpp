// The face prior fitted to this user (issue 17, face_shape_model.h): the shipped model, made
// from the population's training faces, fitted to a TEST face's neutral feature points, must
// give that face's depth better than the built-in face does; and its file is read back or
// refused with a reason.
#include "core/clone/face_shape_model.h"
#include "core/features/feature_points.h"
#include "core/rig/seed_correspondences.h"
#include "core/synth/face_population.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

namespace fc {
namespace {

// The face's frontal image: x right, y down, 400 px per mesh unit (the fit is scale-free).
std::vector<cv::Point2f> frontalPoints(const FaceShapePrior& face) {
  std::vector<cv::Point2f> p(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
  for (size_t f = 0; f < p.size(); ++f)
    if (face.featureVertex[f] >= 0) {
      const auto v = face.vertices.row(face.featureVertex[f]);
      p[f] = cv::Point2f(float(320 + 400 * v.x()), float(240 - 400 * v.y()));
    }
  return p;
}

// RMS depth difference over all vertices, in the face's eye distances, after the estimate is
// placed as placePrior places a prior: scale and translation fitted on the feature vertices'
// x, y, depth matched at their mean (no rotation).
double depthErrorIod(const FaceShapePrior& estimate, const FaceShapePrior& face) {
  std::vector<int> ids;
  for (int v : face.featureVertex)
    if (v >= 0) ids.push_back(v);
  Eigen::RowVector3d ce = Eigen::RowVector3d::Zero(), cf = Eigen::RowVector3d::Zero();
  for (int i : ids) { ce += estimate.vertices.row(i); cf += face.vertices.row(i); }
  ce /= double(ids.size()); cf /= double(ids.size());
  double xy = 0, xx = 0;
  for (int i : ids) {
    const Eigen::RowVector3d a = estimate.vertices.row(i) - ce, b = face.vertices.row(i) - cf;
    xy += a.x() * b.x() + a.y() * b.y();
    xx += a.x() * a.x() + a.y() * a.y();
  }
  const double s = xy / xx;
  const int r = face.featureVertex[size_t(kRightEyeOuter)], l = face.featureVertex[size_t(kLeftEyeOuter)];
  const double iod = (face.vertices.row(r) - face.vertices.row(l)).norm();
  double sum = 0;
  for (int i = 0; i < face.vertices.rows(); ++i) {
    const double dz = s * (estimate.vertices(i, 2) - ce.z()) - (face.vertices(i, 2) - cf.z());
    sum += dz * dz;
  }
  return std::sqrt(sum / double(face.vertices.rows())) / iod;
}

TEST(FaceShapeModel, FittedToATestFaceGivesItsDepthBetterThanTheBuiltInFace) {
  const auto model = defaultFaceShapeModel();
  ASSERT_TRUE(model) << "resources/clone/face_shape_model.yml is missing or unreadable";
  EXPECT_EQ(model->faces, 16);
  EXPECT_EQ(model->modes.size(), 8u);
  const auto dir = defaultPopulationDir();
  if (dir.empty()) GTEST_SKIP() << "no tests/data/population in the source tree";
  const FaceShapePrior builtIn = defaultFaceShapePrior();
  double fitted = 0, mean = 0, astronaut = 0, worstFitted = 0;
  int n = 0;
  for (const auto& f : populationSplit(readPopulation(dir), "test")) {
    const FaceShapePrior face = loadFaceShapePrior(f.mesh, landmarksPathFor(f.mesh));
    ASSERT_EQ(face.vertices.rows(), model->mean.rows());
    const double e = depthErrorIod(fitFaceShape(*model, frontalPoints(face)), face);
    FaceShapePrior meanOnly = face;
    meanOnly.vertices = model->mean;
    fitted += e;
    worstFitted = std::max(worstFitted, e);
    mean += depthErrorIod(meanOnly, face);
    astronaut += depthErrorIod(builtIn, face);
    ++n;
  }
  ASSERT_EQ(n, 8);
  fitted /= n; mean /= n; astronaut /= n;
  std::cout << "depth error (IOD), test faces: fitted " << fitted << " (worst " << worstFitted << "), mean shape " << mean
            << ", built-in face " << astronaut << "\n";
  EXPECT_LT(fitted, 0.6 * astronaut);
  EXPECT_LT(fitted, mean);
  EXPECT_LT(worstFitted, astronaut);
}

TEST(FaceShapeModel, TooFewPointsGiveTheMeanShape) {
  const auto model = defaultFaceShapeModel();
  ASSERT_TRUE(model);
  std::vector<cv::Point2f> pts(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
  pts[0] = {100, 100};
  pts[1] = {140, 100};
  pts[2] = {120, 140};
  EXPECT_TRUE(fitFaceShape(*model, pts).vertices.isApprox(model->mean));
}

TEST(FaceShapeModel, FileRoundTripsAndMalformedFilesAreRefusedWithAReason) {
  const auto model = defaultFaceShapeModel();
  ASSERT_TRUE(model);
  const auto dir = std::filesystem::temp_directory_path() / ("fc-shape-model-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  writeFaceShapeModel(dir / "m.yml", *model);
  const FaceShapeModel back = readFaceShapeModel(dir / "m.yml");
  EXPECT_TRUE(back.mean.isApprox(model->mean));
  ASSERT_EQ(back.modes.size(), model->modes.size());
  EXPECT_TRUE(back.modes.back().isApprox(model->modes.back()));
  EXPECT_EQ(back.featureVertex, model->featureVertex);

  EXPECT_THROW(readFaceShapeModel(dir / "missing.yml"), std::runtime_error);
  std::ofstream(dir / "garbage.yml") << "%YAML:1.0\nmean: [1, 2\n";
  EXPECT_THROW(readFaceShapeModel(dir / "garbage.yml"), std::runtime_error);
  FaceShapeModel bad = *model;
  bad.sigma.pop_back();  // one mode without its sigma
  writeFaceShapeModel(dir / "bad.yml", bad);
  try {
    readFaceShapeModel(dir / "bad.yml");
    ADD_FAILURE() << "a model whose modes and sigmas disagree was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("modes"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fc
