// `facecloner synth`: render a scripted ground-truth sequence (frames, video, true poses).
// Built only with the VTK renderer (fc_render); app/CMakeLists.txt defines FC_HAVE_RENDER.
#ifdef FC_HAVE_RENDER

#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/scripted_scene.h"
#include "core/synth/sequence_writer.h"
#include "ui/render/vtk_synthetic_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace fc::cli {
namespace {

const char* kUsage =
    "usage: facecloner synth --motion <name|file> --out <dir> [--avatar <mesh|astronaut_face|suzanne>]\n"
    "                        [--frames N] [--size WxH] [--focal PX] [--seed N] [--fps F]\n"
    "                        [--no-png] [--no-video] [--print-motion]\n\n"
    "Render a synthetic head sequence with known pose: the avatar (default: the textured\n"
    "astronaut face) over a seeded cluttered background, moved by a scripted 6-DoF motion.\n"
    "Writes <dir>/frames/frame_NNNNN.png, <dir>/video.avi (MJPG), <dir>/poses.csv (the\n"
    "`facecloner track` format: rotation relative to frame 0, translation of the head centre\n"
    "in mm, OpenCV camera frame), <dir>/scene.csv, <dir>/sequence.json and, when the avatar\n"
    "has a landmarks.json, <dir>/features.csv (true feature-point pixels).\n\n"
    "motions: translation yaw pitch roll depth combined lighting occluder drift, or a motion\n"
    "file (format in docs/synthetic.md; --print-motion writes the chosen motion in it).\n"
    "--frames N stretches the motion onto N frames. Defaults: 640x480, focal = image width,\n"
    "seed 1, 30 fps. Needs an X display (use xvfb-run -a on a headless machine).\n";

cv::Size parseSize(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
      w > 8192 || h > 8192)
    throw UsageError("--size expects WxH (e.g. 640x480), got '" + s + "'");
  return {w, h};
}

std::filesystem::path avatarPath(const std::string& a) {
  if (a == "astronaut_face" || a == "suzanne") return builtinAvatarPath(a);
  return a;
}

int runSynth(const std::vector<std::string>& argv) {
  Args args(argv, {"--avatar", "--motion", "--out", "--frames", "--size", "--focal", "--seed", "--fps"},
            {"--no-png", "--no-video", "--print-motion"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const auto motionArg = args.value("--motion");
  if (!motionArg) throw UsageError("--motion is required");
  MotionScript script = [&] {
    try {
      return MotionScript::fromNameOrFile(*motionArg);
    } catch (const MotionScriptError& e) {
      throw UsageError(e.what());
    }
  }();
  if (args.has("--frames")) {
    const double n = args.number("--frames", 0);
    if (n < 2 || n != std::floor(n)) throw UsageError("--frames expects a whole number >= 2");
    script = script.resampled(static_cast<int>(n));
  }
  if (args.has("--print-motion")) {
    script.write(std::cout);
    if (!args.has("--out")) return kExitOk;
  }
  const auto out = args.value("--out");
  if (!out) throw UsageError("--out is required");
  const cv::Size size = parseSize(args.valueOr("--size", "640x480"));
  const double focal = args.number("--focal", 0);
  if (focal < 0) throw UsageError("--focal must be positive");
  const double seedArg = args.number("--seed", 1);
  if (seedArg < 0 || seedArg != std::floor(seedArg)) throw UsageError("--seed expects a whole number >= 0");
  const auto seed = static_cast<std::uint64_t>(seedArg);
  SequenceWriterOptions wopt;
  wopt.pngFrames = !args.has("--no-png");
  wopt.video = !args.has("--no-video");
  wopt.fps = args.number("--fps", 30);
  if (wopt.fps <= 0) throw UsageError("--fps must be positive");

  const auto meshPath = avatarPath(args.valueOr("--avatar", "astronaut_face"));
  const AvatarMesh avatar = loadAvatarMesh(meshPath);
  VtkSyntheticRenderer renderer(avatar);
  SceneOptions base;
  base.camera = PinholeCamera::forImage(size.width, size.height, focal);
  ScriptedScene scene(renderer, script, base, seed);
  SequenceWriter writer(*out, base.camera, wopt);
  // True feature-point pixels when the avatar ships a landmarks.json (the astronaut does).
  scene.setFeatures(featureVertices(meshPath.parent_path() / "landmarks.json", avatar.vertexCount()));
  std::vector<std::string> names;
  for (const FeatureVertex& fv : scene.features()) names.push_back(fv.name);
  writer.setFeatureNames(names);

  double firstMs = 0, restMs = 0;  // the first frame also creates the GL context: kept apart
  for (int i = 0; i < scene.frameCount(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const SynthFrame f = scene.frame(i);
    (i == 0 ? firstMs : restMs) += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    writer.add(f);
  }
  writer.finish(renderer.head().frame(), script.name(), seed, avatar.sourcePath.string());
  std::cout << "wrote " << scene.frameCount() << " frames of '" << script.name() << "' (" << size.width << "x"
            << size.height << ", focal " << base.camera.fx << " px, seed " << seed << ") to " << *out << "\n"
            << "render: " << restMs / std::max(1, scene.frameCount() - 1)
            << " ms/frame (scene + occluder, without file writing; first frame " << firstMs << " ms)\n";
  return kExitOk;
}

RegisterCommand reg{{"synth", "render a synthetic head sequence with known pose (ground truth)", kUsage, runSynth}};

}  // namespace
}  // namespace fc::cli

#endif  // FC_HAVE_RENDER
