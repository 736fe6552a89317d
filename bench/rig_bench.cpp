// fc_rig_bench: the rig core on a 100k-vertex face (the default avatar after 4 rounds of Loop
// subdivision, ≈113k vertices). Goals from issue 3: one deformation frame ≤ 0.5 ms on one
// core, near the memory-bandwidth limit (compare with BM_StreamReference, which reads and
// writes the same number of bytes with no arithmetic); K-means + widths ≤ 100 ms.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/cluster_vertices.h"
#include "core/rig/compute_widths.h"
#include "core/rig/rbf_deformer.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/subdivide_mesh.h"
#include "core/rig/update_rig.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <random>

namespace {

using namespace fc;

struct BigFace {
  AvatarMesh mesh;
  Positions rest;
  std::vector<Correspondence> corr;  // the avatar's 16 points: vertex indices survive subdivision
  Positions seeds;
};

const BigFace& bigFace() {
  static const BigFace f = [] {
    BigFace b;
    const auto path = std::filesystem::path(FC_SOURCE_RESOURCE_DIR) / "avatars/astronaut_face/astronaut_face.obj";
    const AvatarMesh base = loadAvatarMesh(path);
    b.mesh = loopSubdivide(base, 4);
    b.rest = b.mesh.positions();
    b.corr = seedCorrespondences(base.vertexCount(), landmarksPathFor(path));
    b.seeds.resize(Eigen::Index(b.corr.size()), 3);
    for (size_t k = 0; k < b.corr.size(); ++k) b.seeds.row(Eigen::Index(k)) = b.rest.row(b.corr[k].vertex);
    return b;
  }();
  return f;
}

const RbfDeformer& bigDeformer() {
  static const RbfDeformer d = [] {
    const BigFace& f = bigFace();
    RbfBasis b;
    b.centres = f.seeds;
    b.sigma.assign(f.corr.size(), 8.0);
    return RbfDeformer(f.rest, b);
  }();
  return d;
}

FeatureDisplacementsF someDisplacements(int k) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-3, 3);
  FeatureDisplacementsF d(k, 3);
  for (int i = 0; i < k; ++i)
    for (int c = 0; c < 3; ++c) d(i, c) = u(rng);
  return d;
}

// Bytes one frame must move: read W (N×K floats) and the rest mesh, write the output.
int64_t frameBytes(const RbfDeformer& def) {
  return int64_t(def.vertexCount()) * (def.featureCount() + 3 + 3) * int64_t(sizeof(float));
}

void BM_DeformFrame(benchmark::State& state) {
  const RbfDeformer& def = bigDeformer();
  const FeatureDisplacementsF d = someDisplacements(def.featureCount());
  PositionsF out(def.vertexCount(), 3);
  for (auto _ : state) {
    def.deform(d, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = def.vertexCount();
  state.counters["features"] = def.featureCount();
  state.SetBytesProcessed(state.iterations() * frameBytes(def));
}
BENCHMARK(BM_DeformFrame)->Unit(benchmark::kMicrosecond);

// The same frame as Eigen products on the row-major N×K matrix: the first implementation,
// kept as the reference the hand-written kernel must beat.
void BM_DeformFrameEigen(benchmark::State& state) {
  const RbfDeformer& def = bigDeformer();
  const RbfWeightsF w = def.weights();
  const FeatureDisplacementsF d = someDisplacements(def.featureCount());
  PositionsF out(def.vertexCount(), 3);
  for (auto _ : state) {
    out = def.restF();
    out.noalias() += w * d;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * frameBytes(def));
}
BENCHMARK(BM_DeformFrameEigen)->Unit(benchmark::kMicrosecond);

void BM_DeformFrameEigenLazy(benchmark::State& state) {
  const RbfDeformer& def = bigDeformer();
  const RbfWeightsF w = def.weights();
  const FeatureDisplacementsF d = someDisplacements(def.featureCount());
  PositionsF out(def.vertexCount(), 3);
  for (auto _ : state) {
    out = def.restF() + w.lazyProduct(d);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * frameBytes(def));
}
BENCHMARK(BM_DeformFrameEigenLazy)->Unit(benchmark::kMicrosecond);

// Memory-bandwidth reference: stream the same bytes (read W and rest, write out) with memcpy.
void BM_StreamReference(benchmark::State& state) {
  const RbfDeformer& def = bigDeformer();
  const size_t readBytes = size_t(def.vertexCount()) * size_t(def.featureCount() + 3) * sizeof(float);
  const size_t writeBytes = size_t(def.vertexCount()) * 3 * sizeof(float);
  std::vector<char> src(readBytes, 1), dst(readBytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), readBytes - writeBytes);  // a read-only pass cannot be expressed with memcpy
    std::memcpy(dst.data() + readBytes - writeBytes, src.data(), writeBytes);
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * int64_t(readBytes + writeBytes));
}
BENCHMARK(BM_StreamReference)->Unit(benchmark::kMicrosecond);

void BM_PrecomputeWeights(benchmark::State& state) {
  const BigFace& f = bigFace();
  RbfBasis b;
  b.centres = f.seeds;
  b.sigma.assign(f.corr.size(), 8.0);
  for (auto _ : state) benchmark::DoNotOptimize(RbfDeformer(f.rest, b).weights().data());
  state.counters["vertices"] = double(f.rest.rows());
}
BENCHMARK(BM_PrecomputeWeights)->Unit(benchmark::kMillisecond);

// K-means + widths on ≈113k vertices; arg = sampleSize (0 = fit the centres on every vertex).
void BM_KMeansAndWidths(benchmark::State& state) {
  const BigFace& f = bigFace();
  KMeansOptions km;
  km.sampleSize = int(state.range(0));
  km.influenceRadius = 18;
  std::vector<int> fv;
  for (const auto& c : f.corr) fv.push_back(c.vertex);
  int iterations = 0;
  for (auto _ : state) {
    const ClusterResult r = clusterVertices(f.rest, f.seeds, km);
    iterations = r.iterations;
    benchmark::DoNotOptimize(computeWidths(WidthRule::MahalanobisLength, f.rest, fv, r.labels).data());
  }
  state.counters["vertices"] = double(f.rest.rows());
  state.counters["kmeans_iterations"] = iterations;
}
BENCHMARK(BM_KMeansAndWidths)->Arg(20000)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
