// Synthetic ground-truth rendering speed (figures, not tests). Needs an X display:
//   xvfb-run -a ./bench/fc_render_bench
#include <benchmark/benchmark.h>

#ifdef FC_HAVE_RENDER
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/cluttered_background.h"
#include "core/synth/scripted_scene.h"
#include "ui/render/vtk_synthetic_renderer.h"

namespace {

// One renderer per avatar for the whole run, as the harness uses it (the window is reused).
fc::VtkSyntheticRenderer& renderer(const std::string& avatar) {
  static fc::VtkSyntheticRenderer astronaut(fc::loadAvatarMesh(fc::builtinAvatarPath("astronaut_face")));
  static fc::VtkSyntheticRenderer suzanne(fc::loadAvatarMesh(fc::builtinAvatarPath("suzanne")));
  return avatar == "suzanne" ? suzanne : astronaut;
}

// render() alone at 640×480 over the cluttered background, the pose changing every frame.
void renderFrame(benchmark::State& state, const std::string& avatar) {
  fc::VtkSyntheticRenderer& r = renderer(avatar);
  fc::SceneOptions scene;
  scene.background = fc::clutteredBackground({640, 480}, 1);
  const fc::MotionScript script = fc::MotionScript::builtin("combined");
  const fc::HeadPose start = r.head().frontalPose(scene.camera);
  r.render(nullptr, start, scene);  // first frame creates the GL context: not part of the figure
  int frame = 0;
  for (auto _ : state) {
    cv::Mat img = r.render(nullptr, script.pose(frame, start), scene);
    benchmark::DoNotOptimize(img.data);
    frame = (frame + 1) % script.frameCount();
  }
}
void BM_RenderAstronaut640x480(benchmark::State& s) { renderFrame(s, "astronaut_face"); }
void BM_RenderSuzanne640x480(benchmark::State& s) { renderFrame(s, "suzanne"); }
// Wall time: llvmpipe rasterises on its own threads, so the calling thread's CPU time undercounts.
BENCHMARK(BM_RenderAstronaut640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderSuzanne640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole scripted frame: render + occluder placement (silhouette, bisection) + drawing.
void BM_ScriptedOccluderFrame640x480(benchmark::State& state) {
  const fc::ScriptedScene scene(renderer("astronaut_face"), fc::MotionScript::builtin("occluder"), fc::SceneOptions{}, 1);
  scene.frame(0);
  int frame = 35;  // frames 35..50 carry the 30% occluder
  for (auto _ : state) {
    fc::SynthFrame f = scene.frame(frame);
    benchmark::DoNotOptimize(f.image.data);
    frame = frame < 50 ? frame + 1 : 35;
  }
}
BENCHMARK(BM_ScriptedOccluderFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// The truth side: projecting every vertex (what a tracker test compares against).
void BM_ProjectVertices(benchmark::State& state) {
  const fc::SyntheticHead& head = renderer("astronaut_face").head();
  const fc::PinholeCamera cam = fc::PinholeCamera::forImage(640, 480);
  const fc::HeadPose pose = fc::HeadPose::fromEuler({20, 10, 5}, Eigen::Vector3d(0, 0, 480));
  for (auto _ : state) benchmark::DoNotOptimize(head.projectVertices(nullptr, pose, cam).data());
}
BENCHMARK(BM_ProjectVertices)->Unit(benchmark::kMicrosecond);

}  // namespace
#endif  // FC_HAVE_RENDER

BENCHMARK_MAIN();
