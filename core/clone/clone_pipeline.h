#pragma once
// The concurrent cloning pipeline (paper: "two parallel phases"): three threads joined by
// bounded queues,
//     capture ──q1──▶ analysis (pose + features + δv) ──q2──▶ retarget + deformation ──▶ output
// so a slow stage makes frames drop (live sources) or the source wait (files), never a
// growing backlog: the capture-to-output latency stays bounded by the queue capacities.
// The studio's live view and the CLI both drive this class: start/stop, a callback or a pull
// method delivering ClonedFrame, and settings that may change while it runs.

#include "core/clone/bounded_queue.h"
#include "core/clone/face_analyser.h"
#include "core/clone/frame_source.h"
#include "core/clone/retargeter.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace fc {

// Milliseconds spent per stage on one frame, and the capture-to-output latency (from the
// moment the source returned the frame to the moment the ClonedFrame was handed over).
struct StageTimings {
  double captureMs = 0, poseMs = 0, featuresMs = 0, parametersMs = 0, deformMs = 0, latencyMs = 0;
};

struct ClonedFrame {
  int index = 0;
  double timeSec = 0;
  cv::Mat image;                       // the source frame (BGR)
  CloneStatus status = CloneStatus::Searching;
  TrackStatus trackStatus = TrackStatus::Lost;
  double quality = 0;
  HeadPose pose;                       // head → camera (core/pose conventions)
  FeatureTable dv = zeroFeatureTable();  // δv per extended feature, head frame, IODs
  std::vector<float> confidence;
  std::vector<cv::Point2f> imagePoints;
  FeatureDisplacementsF avatarDisplacements;  // the rig's K×3 centre displacements, mesh units
  PositionsF positions;                // deformed avatar vertices, mesh frame (not posed)
  Eigen::Affine3d avatarTransform = Eigen::Affine3d::Identity();  // rigid pose of the avatar, mesh frame
  std::shared_ptr<const Retargeter> retargeter;  // the rig these positions belong to
  StageTimings timing;
};

// What a user may change while the pipeline runs (thread-safe: setSettings).
struct CloneSettings {
  bool smoothing = true;
  OneEuroSettings filter;
  RetargetSettings retarget;  // gain, mirror, depth
};

struct PipelineOptions {
  size_t queueCapacity = 2;
  std::optional<QueuePolicy> policy;  // default: DropOldest for live sources, Block for files
  AnalyserOptions analyser;
};

struct PipelineStats {
  long captured = 0, analysed = 0, delivered = 0;
  long droppedBeforeAnalysis = 0, droppedBeforeDeformation = 0, droppedAtOutput = 0;
  long emptyFrames = 0;  // zero-size images from the source: skipped, never analysed
};

class ClonePipeline {
 public:
  ClonePipeline(std::unique_ptr<FrameSource> source, std::shared_ptr<const Retargeter> retargeter,
                TrackerFactory trackers, FaceInitialiser initialiser, PipelineOptions options = {},
                std::shared_ptr<const FaceShapePrior> prior = nullptr);
  ~ClonePipeline();  // stops
  ClonePipeline(const ClonePipeline&) = delete;
  ClonePipeline& operator=(const ClonePipeline&) = delete;

  // Set before start(): every frame is handed to it (on the deformation thread) instead of
  // the pull queue.
  void setCallback(std::function<void(ClonedFrame&&)> callback);
  void start();
  // Stops capturing, lets the frames in flight finish (or drop) and joins the threads.
  void stop();
  bool running() const { return running_; }
  // Pull: the next frame, or nothing after `timeout` or once finished.
  std::optional<ClonedFrame> next(std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));
  // The source is exhausted and every frame has been delivered (pull queue drained too).
  bool finished() const;
  // An error raised by a stage (the source, the tracker); the pipeline stops at the first one.
  // Every frame captured before it is still analysed and delivered, so what a consumer wrote
  // up to the error is a complete prefix of the run.
  std::optional<std::string> error() const;

  void setSettings(const CloneSettings& s);
  CloneSettings settings() const;
  void setRetargeter(std::shared_ptr<const Retargeter> r);  // a new rig, from the next frame on
  void recalibrate();                                       // the next frames are the new neutral
  PipelineStats stats() const;
  const FrameSource& source() const { return *source_; }

 private:
  struct Captured {
    SourceFrame frame;
    std::chrono::steady_clock::time_point t;
    double captureMs = 0;
  };
  struct Analysed {
    Captured c;
    Analysis a;
  };
  void captureLoop();
  void analysisLoop();
  void deformLoop();
  void fail(const std::string& what);

  std::unique_ptr<FrameSource> source_;
  PipelineOptions opt_;
  FaceAnalyser analyser_;
  std::function<void(ClonedFrame&&)> callback_;
  BoundedQueue<Captured> q1_;
  BoundedQueue<Analysed> q2_;
  BoundedQueue<ClonedFrame> out_;
  std::thread capture_, analysis_, deform_;
  std::atomic<bool> running_{false}, stopRequested_{false}, recalibrate_{false}, deformDone_{false};
  std::atomic<long> captured_{0}, analysed_{0}, delivered_{0}, emptyFrames_{0};
  mutable std::mutex m_;
  CloneSettings settings_;
  std::shared_ptr<const Retargeter> retargeter_;
  std::optional<std::string> error_;
};

// The deformation stage on its own (used by the pipeline, tests and the benchmark):
// δv → rig displacements → deformed vertices, pose → avatar transform.
void retargetAnalysis(const Retargeter& r, const Analysis& a, const RetargetSettings& s, ClonedFrame& out);

}  // namespace fc
