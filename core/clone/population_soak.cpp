#include "core/clone/population_soak.h"

#include "core/clone/rendered_pose_evaluation.h"
#include "core/clone/soak.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/raster_synthetic_renderer.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace fc {
namespace {

// The soak's black frames and lighting jumps, applied to what the renderer draws (before the
// scene adds the hand occluder). The k-th render is frame k: runRenderedPoseCase renders each
// frame once, in order, and the soak asks for no feature visibility (a second render).
class PerturbedRenderer final : public SyntheticRenderer {
 public:
  PerturbedRenderer(SyntheticRenderer& inner, std::function<void(int, cv::Mat&)> perturb)
      : inner_(inner), perturb_(std::move(perturb)) {}
  const SyntheticHead& head() const override { return inner_.head(); }
  cv::Mat render(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene) override {
    cv::Mat img = inner_.render(deformed, pose, scene);
    perturb_(frame_++, img);
    return img;
  }
  std::vector<bool> visibleVertices(const Positions* deformed, const HeadPose& pose, const SceneOptions& scene) override {
    return inner_.visibleVertices(deformed, pose, scene);
  }

 private:
  SyntheticRenderer& inner_;
  std::function<void(int, cv::Mat&)> perturb_;
  int frame_ = 0;
};

}  // namespace

PopulationSoakReport runPopulationSoak(const std::vector<PopulationFace>& faces, const PopulationSoakOptions& o,
                                       const std::function<void(const PopulationSoakReport&)>& progress) {
  if (faces.empty()) throw std::runtime_error("population soak: no faces");
  PopulationSoakReport r;
  r.rssStart = residentBytes();
  const auto t0 = std::chrono::steady_clock::now();
  SceneOptions scene;
  scene.camera = PinholeCamera::forImage(o.width, o.height);
  // Black frames and lighting jumps by frame number within a case; the first frames of a
  // case are left clean so the detector starts the tracker on a real face.
  const auto isBlack = [&o](int k) { return o.lossEvery > 0 && k >= o.lossEvery && k % o.lossEvery < o.lossFrames; };
  const auto lightGain = [&o](int k) {
    if (o.lightJumpEvery <= 0 || k < o.lightJumpEvery || k % o.lightJumpEvery >= o.lightJumpFrames) return 1.0;
    return (k / o.lightJumpEvery) % 2 ? 0.5 : 1.6;
  };
  PoseRunOptions po;
  po.silentErrorDeg = o.silentErrorDeg;
  po.sensorNoiseGrey = o.noiseGrey;
  po.recoveryPerTurnDeg = o.recoveryPerTurnDeg;
  po.suspectPerTurnDeg = o.suspectPerTurnDeg;
  const auto perturb = [&](int k, cv::Mat& bgr) {
    if (isBlack(k)) bgr.setTo(cv::Scalar::all(0));
    else if (const double g = lightGain(k); g != 1.0) bgr.convertTo(bgr, -1, g, 0);
  };
  long caseNo = 0;
  for (size_t fi = 0; r.frames < o.frames; fi = (fi + 1) % faces.size()) {
    const AvatarMesh mesh = loadAvatarMesh(faces[fi].mesh);
    RasterSyntheticRenderer renderer(mesh);
    for (size_t mi = 0; mi < o.motions.size() && r.frames < o.frames; ++mi, ++caseNo) {
      MotionScript script = MotionScript::fromNameOrFile(o.motions[mi]);
      const int n = int(std::min<long>(o.caseFrames, o.frames - r.frames));
      script = script.resampled(std::max(2, n));
      PerturbedRenderer perturbed(renderer, perturb);
      const ScriptedScene scripted(perturbed, script, scene, std::uint64_t(1 + caseNo));
      const PoseRunResult res = runRenderedPoseCase(scripted, po);
      PopulationSoakCase c;
      c.face = faces[fi].id;
      c.motion = o.motions[mi];
      c.frames = int(res.status.size());
      double sum = 0;
      int tracked = 0;
      for (int k = 0; k < c.frames; ++k) {
        const bool lost = res.status[size_t(k)] == "lost";
        c.lost += lost;
        if (!lost) {
          sum += res.rotationError[size_t(k)];
          ++tracked;
        }
        if (isBlack(k)) {
          ++c.blackFrames;
          c.blackFramesLost += lost;
        }
      }
      c.silentFailures = res.silentFailures;
      c.meanRotationError = tracked ? sum / tracked : 0;
      c.rssAfter = residentBytes();
      r.frames += c.frames;
      r.lost += c.lost;
      r.silentFailures += c.silentFailures;
      r.blackFrames += c.blackFrames;
      r.blackFramesLost += c.blackFramesLost;
      r.rssMax = std::max(r.rssMax, c.rssAfter);
      if (long(r.cases.size()) + 1 == o.warmupCases) r.rssAfterWarmup = c.rssAfter;
      if (long(r.cases.size()) < o.warmupCases) r.rssWarmupMax = std::max(r.rssWarmupMax, c.rssAfter);
      else r.rssMaxAfterWarmup = std::max(r.rssMaxAfterWarmup, c.rssAfter);
      r.cases.push_back(c);
      if (o.onCaseFrames) o.onCaseFrames(c, res);
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) progress(r);
    }
  }
  r.rssEnd = residentBytes();
  r.rssMax = std::max(r.rssMax, r.rssEnd);
  if (r.rssAfterWarmup == 0) r.rssAfterWarmup = r.rssEnd;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace fc
