#include "core/rig/cluster_vertices.h"
#include "tests/rig/rig_test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace fc {
namespace {

Positions seedsOf(const Positions& rest, const std::vector<Correspondence>& corr) {
  Positions s(Eigen::Index(corr.size()), 3);
  for (size_t k = 0; k < corr.size(); ++k) s.row(Eigen::Index(k)) = rest.row(corr[k].vertex);
  return s;
}

TEST(ClusterVertices, PinnedCentresGiveTheNearestFeaturePoint) {
  const Positions rest = test::defaultAvatar().positions();
  const Positions seeds = seedsOf(rest, test::defaultCorrespondences());
  KMeansOptions km;
  km.pinCentres = true;
  const ClusterResult r = clusterVertices(rest, seeds, km);
  ASSERT_EQ(r.labels.size(), size_t(rest.rows()));
  for (int i = 0; i < rest.rows(); ++i) {
    Eigen::Index best;
    (seeds.rowwise() - rest.row(i)).rowwise().squaredNorm().minCoeff(&best);
    EXPECT_EQ(r.labels[size_t(i)], int(best));
  }
  for (size_t k = 0; k < test::defaultCorrespondences().size(); ++k)
    EXPECT_EQ(r.labels[size_t(test::defaultCorrespondences()[k].vertex)], int(k));
}

TEST(ClusterVertices, FindsTheMeansOfSeparatedBlobs) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  Positions pts(600, 3);
  const Eigen::RowVector3d m[3] = {{0, 0, 0}, {20, 0, 0}, {0, 20, 5}};
  for (int i = 0; i < 600; ++i) pts.row(i) = m[i % 3] + Eigen::RowVector3d(g(rng), g(rng), g(rng));
  Positions seeds(3, 3);
  seeds << 3, 2, 0, 17, -2, 1, 1, 16, 3;  // off-centre seeds
  const ClusterResult r = clusterVertices(pts, seeds);
  EXPECT_TRUE(r.converged);
  for (int k = 0; k < 3; ++k) EXPECT_LT((r.centres.row(k) - m[k]).norm(), 0.3) << k;
  for (int i = 0; i < 600; ++i) EXPECT_EQ(r.labels[size_t(i)], i % 3);
}

TEST(ClusterVertices, ReportsProgressAndIsReproducibleWithASeed) {
  const Positions rest = test::defaultAvatar().positions();
  const Positions seeds = seedsOf(rest, test::defaultCorrespondences());
  KMeansOptions km;
  km.sampleSize = 200;  // smaller than the mesh: the seed picks the sample
  km.seed = 11;
  std::vector<double> seen;
  const ClusterResult a = clusterVertices(rest, seeds, km, [&](double f) { seen.push_back(f); });
  ASSERT_FALSE(seen.empty());
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_EQ(clusterVertices(rest, seeds, km).labels, a.labels);
}

TEST(ClusterVertices, CancelFlagStopsWithoutLabels) {
  const Positions rest = test::defaultAvatar().positions();
  const Positions seeds = seedsOf(rest, test::defaultCorrespondences());
  std::atomic<bool> cancel{false};
  int calls = 0;
  const ClusterResult r = clusterVertices(rest, seeds, {}, [&](double) {
    if (++calls == 1) cancel = true;
  }, &cancel);
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(r.labels.empty());
  EXPECT_EQ(calls, 1);
}

TEST(ClusterVertices, RegionOfInfluenceLeavesFarVerticesOut) {
  const Positions rest = test::defaultAvatar().positions();
  const Positions seeds = seedsOf(rest, test::defaultCorrespondences());
  KMeansOptions km;
  km.influenceRadius = 15;
  const ClusterResult r = clusterVertices(rest, seeds, km);
  int out = 0;
  for (int i = 0; i < rest.rows(); ++i) {
    const double d = std::sqrt((seeds.rowwise() - rest.row(i)).rowwise().squaredNorm().minCoeff());
    EXPECT_EQ(r.labels[size_t(i)] == -1, d > 15) << i;
    out += r.labels[size_t(i)] == -1;
  }
  EXPECT_GT(out, 0);
}

}  // namespace
}  // namespace fc
