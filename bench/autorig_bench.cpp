// Auto-placement of the feature points (core/autorig) on a ≈113k-vertex avatar: the built-in
// astronaut Loop-subdivided 4 times, vertices shuffled, texture kept (tests/autorig/remeshed_copy.h).
// The goal is ≤ 2 s on this machine; figures go to docs/autorig.md, never asserted.
#include "core/autorig/auto_place.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "tests/autorig/remeshed_copy.h"

#include <benchmark/benchmark.h>

namespace {

const fc::AvatarMesh& bigAvatar() {
  static const fc::AvatarMesh m = fc::test::remeshedCopy(fc::loadAvatarMesh(fc::builtinAvatarPath()), 4, 1);
  return m;
}

void BM_AutoPlace(benchmark::State& state) {
  const fc::AvatarMesh& m = state.range(0) ? bigAvatar() : fc::loadAvatarMesh(fc::builtinAvatarPath());
  fc::AutoPlaceOptions o;
  o.findFacing = state.range(1) != 0;
  // refine_all: the reprojection refinement on every point, not only the outvoted ones (its worst case).
  o.reprojection.onlyOutvoted = state.range(2) == 0;
  int placed = 0;
  for (auto _ : state) placed = fc::autoPlaceCorrespondences(m, o).assignedCount();
  state.counters["vertices"] = m.vertexCount();
  state.counters["placed"] = placed;
}
BENCHMARK(BM_AutoPlace)->ArgNames({"big", "facing", "refine_all"})->Args({0, 1, 0})->Args({1, 1, 0})->Args({1, 0, 0})
    ->Args({1, 1, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
