#include "core/clone/soak.h"

#include "core/clone/clone_pipeline.h"
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/track/synthetic_face_sequence.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace fc {

long residentBytes() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * long(::sysconf(_SC_PAGESIZE));
}

int SoakReport::recoveries() const {
  int n = 0;
  for (const auto& l : losses) n += l.recoveredAfter >= 0;
  return n;
}

LossInjectingSource::LossInjectingSource(std::vector<cv::Mat> frames, long total, std::function<bool(long)> isLoss,
                                         double fps)
    : frames_(std::move(frames)), total_(total), isLoss_(std::move(isLoss)), fps_(fps) {
  if (frames_.empty()) throw FrameSourceError("LossInjectingSource: no frames");
  black_ = cv::Mat::zeros(frames_.front().size(), frames_.front().type());
}

std::optional<SourceFrame> LossInjectingSource::next() {
  if (next_ >= total_) return std::nullopt;
  SourceFrame f;
  f.index = int(next_);
  f.timeSec = double(next_) / fps_;
  // Shared, not copied: the pipeline only reads its frames, and 100k copies would be the
  // memory churn this run is meant to measure in the pipeline, not in its source.
  f.image = isLoss_ && isLoss_(next_) ? black_ : frames_[size_t(next_ % long(frames_.size()))];
  ++next_;
  return f;
}

std::string LossInjectingSource::describe() const {
  std::ostringstream s;
  s << "soak: " << frames_.size() << " drawn frames cycled to " << total_ << ", with induced losses";
  return s.str();
}

namespace {

struct Scene {
  AvatarMesh mesh = loadAvatarMesh(builtinAvatarPath());
  Rig rig = makeRig(mesh, builtinAvatarPath().string(),
                    seedCorrespondences(mesh.vertexCount(), landmarksPathFor(builtinAvatarPath())), WidthRule::Constant);
  ProjectedFace face = makeProjectedFace(mesh);
};

// A seamless head motion (whole sine periods): yaw ±12°, pitch ±6°, a little sideways sway.
HeadPose poseAt(int i, int cycle) {
  const double t = 2 * M_PI * i / cycle;
  return HeadPose::fromEuler({12 * std::sin(t), 6 * std::sin(2 * t), 0}, Eigen::Vector3d(15 * std::sin(t), 0, 500));
}

// The "detector" of this scene: the face's box at the start pose whenever the frame shows
// something there (not the black frames of a loss), with the feature points the rig's
// vertices project to. It stands in for core/detect, whose detectors are tuned on photos.
FaceInitialiser sceneInitialiser(const Scene& s, const PinholeCamera& cam, const HeadPose& start) {
  FaceInit init;
  init.box = faceBoxAt(s.face, start, cam);
  init.points.assign(extendedFeaturePoints().size(), cv::Point2f(NAN, NAN));
  for (const auto& c : s.rig.correspondences) {
    const Eigen::Vector2d p = cam.project(start.apply(s.face.vertices[size_t(c.vertex)]));
    init.points[size_t(c.feature)] = cv::Point2f(float(p.x()), float(p.y()));
  }
  return [init](const cv::Mat& bgr) -> std::optional<FaceInit> {
    const cv::Rect box = init.box & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (box.area() <= 0) return std::nullopt;
    cv::Scalar mean, dev;
    cv::meanStdDev(bgr(box), mean, dev);
    if (dev[0] + dev[1] + dev[2] < 10) return std::nullopt;  // nothing but a flat frame there
    return init;
  };
}

}  // namespace

SoakReport runSoak(const SoakOptions& o, const std::function<void(const SoakReport&)>& progress) {
  SoakReport r;
  r.rssStart = residentBytes();
  const Scene scene;
  const PinholeCamera cam = PinholeCamera::forImage(o.width, o.height);
  const cv::Mat background = trackingTestBackground(cv::Size(o.width, o.height));
  std::vector<cv::Mat> frames;
  for (int i = 0; i < o.cycleFrames; ++i) {
    cv::Mat f = background.clone();
    drawProjectedFace(scene.face, poseAt(i, o.cycleFrames), cam, f);
    frames.push_back(f);
  }
  // During a loss the motion goes on unseen, so the face comes back at another pose (1 s of
  // motion later: ≈ 11° of yaw) and the tracker has to search for it, not just carry on.
  auto isLoss = [&o](long i) {
    if (o.lossEvery <= 0 || i < o.lossEvery) return false;
    return i % o.lossEvery < o.lossFrames;
  };
  for (long s = o.lossEvery; o.lossEvery > 0 && s < o.frames; s += o.lossEvery) r.losses.push_back({s, false, -1});

  PipelineOptions po;
  auto retargeter = std::make_shared<Retargeter>(scene.rig, scene.mesh);
  ClonePipeline p(std::make_unique<LossInjectingSource>(frames, o.frames, isLoss), retargeter, namedTracker(o.tracker),
                  sceneInitialiser(scene, cam, poseAt(0, o.cycleFrames)), po,
                  std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
  size_t loss = 0;  // the loss the next frames belong to
  const auto t0 = std::chrono::steady_clock::now();
  p.setCallback([&](ClonedFrame&& f) {
    const long i = f.index;
    ++r.frames;
    const bool tracking = f.status == CloneStatus::Tracking || f.status == CloneStatus::Calibrating;
    r.tracking += tracking;
    r.lost += f.status == CloneStatus::Lost;
    while (loss < r.losses.size() && i >= r.losses[loss].start + o.lossFrames + o.recoverWithin) ++loss;
    if (loss < r.losses.size() && i >= r.losses[loss].start) {
      SoakLoss& l = r.losses[loss];
      const long end = l.start + o.lossFrames;
      if (i < end && f.status == CloneStatus::Lost) l.detected = true;
      if (i >= end && tracking && l.recoveredAfter < 0) l.recoveredAfter = i - end;
    }
    if (i == o.warmupFrames) r.rssAfterWarmup = residentBytes();
    if (r.frames % 1000 == 0) {
      r.rssMax = std::max(r.rssMax, residentBytes());
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) progress(r);
    }
  });
  p.start();
  // The callback runs on the pipeline's thread; wait for the run to drain.
  while (!p.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  p.stop();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.rssEnd = residentBytes();
  r.rssMax = std::max({r.rssMax, r.rssEnd, r.rssAfterWarmup});
  if (r.rssAfterWarmup == 0) r.rssAfterWarmup = r.rssEnd;
  if (auto e = p.error()) r.error = *e;
  return r;
}

}  // namespace fc
