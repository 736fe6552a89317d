#include "core/clone/clone_pipeline.h"

#include <sstream>

namespace fc {
namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

QueuePolicy policyFor(const FrameSource& s, const std::optional<QueuePolicy>& p) {
  return p ? *p : (s.live() ? QueuePolicy::DropOldest : QueuePolicy::Block);
}

}  // namespace

void retargetAnalysis(const Retargeter& r, const Analysis& a, const RetargetSettings& s, ClonedFrame& out) {
  out.status = a.status;
  out.trackStatus = a.trackStatus;
  out.quality = a.quality;
  out.pose = a.pose;
  out.dv = a.dv;
  out.confidence = a.confidence;
  out.imagePoints = a.imagePoints;
  out.avatarDisplacements = r.centreDisplacements(a.dv, s);
  r.deform(out.avatarDisplacements, out.positions);
  out.avatarTransform = a.status == CloneStatus::Searching
                            ? Eigen::Affine3d::Identity()
                            : r.avatarTransform(a.pose, a.neutralPose, a.faceIodMm, s.mirror);
}

ClonePipeline::ClonePipeline(std::unique_ptr<FrameSource> source, std::shared_ptr<const Retargeter> retargeter,
                             TrackerFactory trackers, FaceInitialiser initialiser, PipelineOptions options,
                             std::shared_ptr<const FaceShapePrior> prior)
    : source_(std::move(source)), opt_(options),
      analyser_(std::move(trackers), std::move(initialiser), options.analyser, std::move(prior)),
      q1_(options.queueCapacity, policyFor(*source_, options.policy)),
      q2_(options.queueCapacity, policyFor(*source_, options.policy)),
      out_(std::max<size_t>(options.queueCapacity, 4), policyFor(*source_, options.policy)),
      retargeter_(std::move(retargeter)) {
  if (!retargeter_) throw std::invalid_argument("ClonePipeline: no retargeter (rig)");
}

ClonePipeline::~ClonePipeline() { stop(); }

void ClonePipeline::setCallback(std::function<void(ClonedFrame&&)> callback) { callback_ = std::move(callback); }

void ClonePipeline::start() {
  if (running_ || capture_.joinable()) return;
  running_ = true;
  capture_ = std::thread([this] { captureLoop(); });
  analysis_ = std::thread([this] { analysisLoop(); });
  deform_ = std::thread([this] { deformLoop(); });
}

void ClonePipeline::stop() {
  stopRequested_ = true;
  source_->interrupt();  // a capture thread blocked inside next() must come back to be joined
  // Closing every queue wakes any stage blocked on a full or empty queue.
  q1_.close();
  q2_.close();
  out_.close();
  for (auto* t : {&capture_, &analysis_, &deform_})
    if (t->joinable()) t->join();
  running_ = false;
}

void ClonePipeline::fail(const std::string& what) {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (!error_) error_ = what;
  }
  stopRequested_ = true;
  q1_.close();
}

void ClonePipeline::captureLoop() {
  try {
    cv::Size size;  // of the first frame: the tracker and the warp are built for it
    while (!stopRequested_) {
      const auto t0 = Clock::now();
      auto f = source_->next();
      if (!f) break;
      const auto t1 = Clock::now();
      if (f->image.empty()) {
        // A camera may hand over a zero-size frame on a hiccup; nothing to analyse in it,
        // and the next good frame continues the run.
        ++emptyFrames_;
        continue;
      }
      if (size.empty()) size = f->image.size();
      if (f->image.size() != size) {
        std::ostringstream m;
        m << "frame " << f->index << " is " << f->image.cols << "x" << f->image.rows << ", the run started at "
          << size.width << "x" << size.height << " (the source changed resolution)";
        throw FrameSourceError(m.str());
      }
      ++captured_;
      if (!q1_.push(Captured{std::move(*f), t1, msBetween(t0, t1)})) break;
    }
  } catch (const std::exception& e) {
    fail(std::string("capture: ") + e.what());
  }
  q1_.close();
}

void ClonePipeline::analysisLoop() {
  try {
    while (auto c = q1_.pop()) {
      if (recalibrate_.exchange(false)) analyser_.recalibrate();
      const CloneSettings s = settings();
      Analysis analysis = analyser_.analyse(c->frame, s.smoothing, s.filter);  // before *c is moved from
      Analysed a{std::move(*c), std::move(analysis)};
      ++analysed_;
      if (!q2_.push(std::move(a))) break;
    }
  } catch (const std::exception& e) {
    fail(std::string("analysis: ") + e.what());
  }
  q2_.close();
}

void ClonePipeline::deformLoop() {
  try {
    while (auto a = q2_.pop()) {
      std::shared_ptr<const Retargeter> r;
      CloneSettings s;
      {
        std::lock_guard<std::mutex> lock(m_);
        r = retargeter_;
        s = settings_;
      }
      ClonedFrame out;
      out.index = a->c.frame.index;
      out.timeSec = a->c.frame.timeSec;
      out.image = a->c.frame.image;
      out.retargeter = r;
      const auto t0 = Clock::now();
      retargetAnalysis(*r, a->a, s.retarget, out);
      const auto t1 = Clock::now();
      out.timing.captureMs = a->c.captureMs;
      out.timing.poseMs = a->a.poseMs;
      out.timing.featuresMs = a->a.featuresMs;
      out.timing.parametersMs = a->a.parametersMs;
      out.timing.deformMs = msBetween(t0, t1);
      out.timing.latencyMs = msBetween(a->c.t, Clock::now());
      ++delivered_;
      if (callback_)
        callback_(std::move(out));
      else if (!out_.push(std::move(out)))
        break;
    }
  } catch (const std::exception& e) {
    fail(std::string("deformation: ") + e.what());
  }
  deformDone_ = true;
  out_.close();
}

std::optional<ClonedFrame> ClonePipeline::next(std::chrono::milliseconds timeout) { return out_.popFor(timeout); }

bool ClonePipeline::finished() const { return deformDone_ && out_.closedAndEmpty(); }

std::optional<std::string> ClonePipeline::error() const {
  std::lock_guard<std::mutex> lock(m_);
  return error_;
}

void ClonePipeline::setSettings(const CloneSettings& s) {
  std::lock_guard<std::mutex> lock(m_);
  settings_ = s;
}

CloneSettings ClonePipeline::settings() const {
  std::lock_guard<std::mutex> lock(m_);
  return settings_;
}

void ClonePipeline::setRetargeter(std::shared_ptr<const Retargeter> r) {
  if (!r) throw std::invalid_argument("setRetargeter: null");
  std::lock_guard<std::mutex> lock(m_);
  retargeter_ = std::move(r);
}

void ClonePipeline::recalibrate() { recalibrate_ = true; }

PipelineStats ClonePipeline::stats() const {
  PipelineStats s;
  s.captured = captured_;
  s.analysed = analysed_;
  s.delivered = delivered_;
  s.droppedBeforeAnalysis = q1_.dropped();
  s.droppedBeforeDeformation = q2_.dropped();
  s.droppedAtOutput = out_.dropped();
  s.emptyFrames = emptyFrames_;
  return s;
}

}  // namespace fc
