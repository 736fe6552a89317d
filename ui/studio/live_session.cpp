#include "ui/studio/live_session.h"

#include "core/clone/image_sequence_source.h"
#include "core/clone/known_expressions.h"
#include "core/clone/synthetic_frame_source.h"
#include "core/clone/video_frame_source.h"
#include "core/detect/face_detector.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/recommended_settings.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "ui/render/vtk_synthetic_renderer.h"
#include "ui/studio/paced_file_source.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <condition_variable>
#include <deque>

namespace fc::ui {
namespace {

// The built-in demo: the astronaut face turning gently and pulling expressions, so the
// studio shows itself on first launch without a camera. Gentle on purpose (±20° yaw) —
// the accuracy cases live in core/synth's scripts.
MotionScript demoMotion() {
  std::vector<MotionKey> keys;
  auto key = [&](double f, double yaw, double pitch, double roll, double tx, double ty, double tz) {
    MotionKey k;
    k.frame = f;
    k.yaw = yaw, k.pitch = pitch, k.roll = roll, k.tx = tx, k.ty = ty, k.tz = tz;
    keys.push_back(k);
  };
  key(0, 0, 0, 0, 0, 0, 0);
  key(60, 0, 0, 0, 0, 0, 0);  // two seconds still: detection and neutral calibration
  key(120, 20, 0, 0, 10, 0, 0);
  key(180, -20, 8, 5, -10, 5, 0);
  key(240, 0, -8, -8, 0, -5, 40);
  key(300, 0, 0, 0, 0, 0, 0);
  return MotionScript("studio-demo", keys, 301);
}

std::vector<ExpressionSegment> demoExpressions() {
  return {{"smile", 70, 50, 1.0}, {"brow_raise", 130, 40, 1.0}, {"mouth_open", 185, 50, 1.0}, {"blink", 250, 16, 1.0}};
}

// The synthetic demo. VTK's offscreen renderer (Mesa/GLX) proved unreliable on a second
// thread inside the Qt process (empty frames), so frames are rendered on the GUI thread by a
// timer (≈6 ms each at 640×480) into a small buffer the pipeline's capture thread drains.
// The capture thread never blocks the GUI thread: it waits on the buffer with a timeout, and
// close() releases it before the pipeline is stopped.
struct DemoBuffer {
  std::mutex m;
  std::condition_variable cv;
  std::deque<SourceFrame> frames;
  bool ended = false, closed = false;
};

class DemoSource final : public FrameSource {
 public:
  explicit DemoSource(std::shared_ptr<DemoBuffer> b) : b_(std::move(b)) {}
  std::optional<SourceFrame> next() override {
    std::unique_lock<std::mutex> lock(b_->m);
    while (b_->frames.empty() && !b_->ended && !b_->closed) b_->cv.wait_for(lock, std::chrono::milliseconds(100));
    if (b_->closed || b_->frames.empty()) return std::nullopt;
    SourceFrame f = std::move(b_->frames.front());
    b_->frames.pop_front();
    b_->cv.notify_all();
    return f;
  }
  bool live() const override { return false; }
  double fps() const override { return 30; }
  int frameCount() const override { return demoMotion().frameCount(); }
  std::string describe() const override { return "synthetic demo (built-in face, scripted motion and expressions)"; }

 private:
  std::shared_ptr<DemoBuffer> b_;
};

}  // namespace

// GUI-thread side of the demo: owns the renderer and the scripted scene.
class DemoProducer : public QObject {
 public:
  explicit DemoProducer(std::shared_ptr<DemoBuffer> b, QObject* parent) : QObject(parent), b_(std::move(b)) {
    performer_ = std::make_unique<AvatarMesh>(loadAvatarMesh(builtinAvatarPath()));
    const Positions rest = performer_->positions();
    rig_.correspondences = seedCorrespondences(performer_->vertexCount(), landmarksPathFor(builtinAvatarPath()));
    applyRecommendedSettings(rig_, rest);
    reclusterRig(rig_, rest);
    renderer_ = std::make_unique<VtkSyntheticRenderer>(*performer_);
    auto deformer = std::make_shared<RbfDeformer>(rest, rigBasis(rig_, rest), rig_.rbf);
    auto timeline = std::make_shared<ExpressionTimeline>(rig_, rest, demoExpressions());
    const Rig* rig = &rig_;
    ExpressionAt expression = [deformer, timeline, rig](int frame) -> std::optional<Positions> {
      const FeatureTable t = timeline->at(frame);
      if (t.cwiseAbs().maxCoeff() < 1e-9) return std::nullopt;
      return deformer->deform(rigDisplacements(*rig, t));
    };
    scene_ = std::make_unique<SyntheticFrameSource>(*renderer_, demoMotion(), SceneOptions{}, expression, 7, 30);
    connect(&timer_, &QTimer::timeout, this, &DemoProducer::produce);
    timer_.start(1000 / 30);
  }
  ~DemoProducer() override { close(); }
  void close() {
    std::lock_guard<std::mutex> lock(b_->m);
    b_->closed = true;
    b_->cv.notify_all();
  }

 private:
  void produce() {
    {
      std::lock_guard<std::mutex> lock(b_->m);
      if (b_->closed || b_->ended || b_->frames.size() >= 3) return;
    }
    std::optional<SourceFrame> f = scene_->next();  // renders on this (GUI) thread
    std::lock_guard<std::mutex> lock(b_->m);
    if (f) b_->frames.push_back(std::move(*f));
    else b_->ended = true, timer_.stop();
    b_->cv.notify_all();
  }

  std::shared_ptr<DemoBuffer> b_;
  std::unique_ptr<AvatarMesh> performer_;
  Rig rig_;
  std::unique_ptr<VtkSyntheticRenderer> renderer_;
  std::unique_ptr<SyntheticFrameSource> scene_;
  QTimer timer_;
};

namespace {
}  // namespace

LiveSession::LiveSession(QObject* parent) : QObject(parent) {
  connect(&playback_, &QTimer::timeout, this, &LiveSession::playbackStep);
  restartTimer_.setInterval(200);
  connect(&restartTimer_, &QTimer::timeout, this, [this] {
    if (!pipeline_) return;
    if (auto err = pipeline_->error()) {
      const QString msg = tr("Live input stopped: %1").arg(QString::fromStdString(*err));
      stop();
      emit failed(msg);
      return;
    }
    if (!pipeline_->finished()) return;
    // Files loop inside their PacedFileSource; only the scripted demo starts over here.
    if (choice_.loop && choice_.kind == LiveSourceKind::Synthetic && mesh_) {
      const Rig rig = retargeter_->rig();
      start(choice_, rig, mesh_);  // start over (files, demo)
    } else {
      stop();
      emit finished();
    }
  });
}

LiveSession::~LiveSession() { stop(); }

int LiveSession::fileLoops() const { return paced_ ? paced_->loops() : 0; }

QString LiveSession::sourceName() const {
  switch (choice_.kind) {
    case LiveSourceKind::Camera:
      return tr("Camera /dev/video%1").arg(choice_.cameraDevice);
    case LiveSourceKind::VideoFile:
    case LiveSourceKind::ImageSequence:
      return QFileInfo(choice_.path).fileName();
    case LiveSourceKind::Synthetic:
      break;
  }
  return tr("Synthetic demo");
}

QStringList LiveSession::cameraNames() {
  QStringList out;
  for (int d : listV4l2Devices()) out << QStringLiteral("/dev/video%1").arg(d);
  return out;
}

std::unique_ptr<FrameSource> LiveSession::makeSource(const LiveSourceChoice& c) {
  switch (c.kind) {
    case LiveSourceKind::Camera:
      return std::make_unique<CameraSource>(c.cameraDevice);
    case LiveSourceKind::VideoFile:
    case LiveSourceKind::ImageSequence: {
      if (c.path.isEmpty())
        throw FrameSourceError(c.kind == LiveSourceKind::VideoFile ? tr("No video file chosen: pick \"Video file…\" in Source.").toStdString()
                                                                   : tr("No image folder chosen: pick \"Image sequence (folder)…\" in Source.").toStdString());
      // Played at the file's own rate; a loop re-opens the file inside the source, so the
      // pipeline (and the neutral calibration) keeps running.
      const std::string path = c.path.toStdString();
      const bool video = c.kind == LiveSourceKind::VideoFile;
      PacedFileSource::Opener open = [path, video]() -> std::unique_ptr<FrameSource> {
        if (video) return std::make_unique<VideoFileSource>(path);
        return std::make_unique<ImageSequenceSource>(path);
      };
      auto paced = std::make_unique<PacedFileSource>(std::move(open), c.loop, QFileInfo(c.path).fileName().toStdString());
      paced_ = paced.get();
      return paced;
    }
    case LiveSourceKind::Synthetic:
      break;
  }
  auto buffer = std::make_shared<DemoBuffer>();
  demo_ = new DemoProducer(buffer, this);
  return std::make_unique<DemoSource>(buffer);
}

bool LiveSession::start(const LiveSourceChoice& choice, const Rig& rig, std::shared_ptr<const AvatarMesh> mesh) {
  stop();
  stopPlayback();
  choice_ = choice;
  // The source first: a missing camera or an unreadable file is said at once, not after
  // the rig's solve.
  std::unique_ptr<FrameSource> source;
  FaceInitialiser init;
  FaceRedetector redetect;
  try {
    source = makeSource(choice);
    init = detectorInitialiser();
    redetect = detectorRedetector();
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return false;
  }
  // A restart with the rig already solved (Re-detect, a new source) reuses it: the solve is
  // the slow part of a start on a big mesh.
  const bool solved = retargeter_ && mesh_ == mesh && retargeter_->rig() == rig;
  if (!solved && mesh && mesh->vertexCount() > kBackgroundRigVertices) {
    // Solved on a worker; adoptRig() starts the pipeline with it.
    pendingSource_ = std::move(source);
    pendingInit_ = std::move(init);
    pendingRedetect_ = std::move(redetect);
    if (building_)
      queuedRig_.emplace(rig, std::move(mesh));  // after the solve still running (now stale)
    else
      prepareRig(rig, std::move(mesh));
    return true;
  }
  mesh_ = std::move(mesh);
  if (!solved) {
    try {
      retargeter_ = std::make_shared<Retargeter>(rig, *mesh_);
    } catch (const std::exception& e) {
      stop();
      emit failed(tr("This rig cannot drive the avatar: %1").arg(QString::fromStdString(e.what())));
      return false;
    }
  }
  launchPipeline(std::move(source), std::move(init), std::move(redetect));
  return true;
}

void LiveSession::launchPipeline(std::unique_ptr<FrameSource> source, FaceInitialiser init, FaceRedetector redetect) {
  PipelineOptions po;
  po.analyser.redetector = std::move(redetect);
  pipeline_ = std::make_unique<ClonePipeline>(std::move(source), retargeter_, namedTracker("chm"), std::move(init), po);
  pipeline_->setCallback([this](ClonedFrame&& f) { onFrameFromPipeline(std::move(f)); });
  pipeline_->setSettings(settings_);
  fpsClock_.start();
  fpsFrames_ = 0;
  pipeline_->start();
  restartTimer_.start();
}

void LiveSession::stop() {
  restartTimer_.stop();
  // A start waiting for its rig's solve is called off; so is any solve still running.
  ++rigGeneration_;
  queuedRig_.reset();
  pendingSource_.reset();
  pendingInit_ = nullptr;
  pendingRedetect_ = nullptr;
  if (demo_) demo_->close();  // releases the capture thread if it waits for a frame
  if (pipeline_) {
    pipeline_->stop();
    pipeline_.reset();
  }
  delete demo_;
  demo_ = nullptr;
  paced_ = nullptr;  // owned by the pipeline, gone with it
  std::lock_guard<std::mutex> lock(pendingMutex_);
  pending_.reset();
}

void LiveSession::setRig(const Rig& rig, std::shared_ptr<const AvatarMesh> mesh) {
  ++rigGeneration_;
  if (!mesh) return;
  if (mesh->vertexCount() > kBackgroundRigVertices) {
    if (building_)
      queuedRig_.emplace(rig, std::move(mesh));  // replaces an older waiting request
    else
      prepareRig(rig, std::move(mesh));
    return;
  }
  queuedRig_.reset();
  try {
    auto r = std::make_shared<Retargeter>(rig, *mesh);  // before `mesh` is moved from
    adoptRig(std::move(r), std::move(mesh));
  } catch (const std::exception& e) {
    emit failed(tr("The edited rig cannot drive the avatar: %1").arg(QString::fromStdString(e.what())));
  }
}

void LiveSession::adoptRig(std::shared_ptr<const Retargeter> r, std::shared_ptr<const AvatarMesh> mesh) {
  mesh_ = std::move(mesh);
  retargeter_ = r;
  if (pipeline_) pipeline_->setRetargeter(std::move(r));
  if (pendingSource_) launchPipeline(std::move(pendingSource_), std::move(pendingInit_), std::move(pendingRedetect_));
  emit rigApplied();
}

void LiveSession::prepareRig(Rig rig, std::shared_ptr<const AvatarMesh> mesh) {
  struct Built {
    std::shared_ptr<const Retargeter> retargeter;
    QString error;
  };
  building_ = true;
  const quint64 generation = rigGeneration_;
  auto* watcher = new QFutureWatcher<Built>(this);
  connect(watcher, &QFutureWatcher<Built>::finished, this, [this, watcher, generation, mesh] {
    const Built b = watcher->result();
    watcher->deleteLater();
    building_ = false;
    if (queuedRig_) {
      auto [rig, m] = std::move(*queuedRig_);
      queuedRig_.reset();
      prepareRig(std::move(rig), std::move(m));
    }
    if (generation != rigGeneration_) return;  // superseded (a later edit, a restart)
    if (b.error.isEmpty()) {
      adoptRig(b.retargeter, mesh);
    } else if (pendingSource_) {
      stop();
      emit failed(tr("This rig cannot drive the avatar: %1").arg(b.error));
    } else {
      emit failed(tr("The edited rig cannot drive the avatar: %1").arg(b.error));
    }
  });
  watcher->setFuture(QtConcurrent::run([rig = std::move(rig), mesh]() {
    Built b;
    try {
      b.retargeter = std::make_shared<Retargeter>(rig, *mesh);
    } catch (const std::exception& e) {
      b.error = QString::fromStdString(e.what());
    }
    return b;
  }));
}

void LiveSession::setSettings(const CloneSettings& s) {
  settings_ = s;
  if (pipeline_) pipeline_->setSettings(s);
}

void LiveSession::calibrate() {
  if (pipeline_) pipeline_->recalibrate();
}

void LiveSession::redetect() {
  if (pipeline_ && mesh_ && retargeter_) start(choice_, retargeter_->rig(), mesh_);
}

void LiveSession::onFrameFromPipeline(ClonedFrame&& f) {
  auto shared = std::make_shared<const ClonedFrame>(std::move(f));
  {
    std::lock_guard<std::mutex> lock(pendingMutex_);
    pending_ = std::move(shared);  // an older undrawn frame is simply replaced
  }
  if (!deliveryQueued_.exchange(true))
    QMetaObject::invokeMethod(this, &LiveSession::deliverPending, Qt::QueuedConnection);
}

void LiveSession::deliverPending() {
  deliveryQueued_ = false;
  std::shared_ptr<const ClonedFrame> f;
  {
    std::lock_guard<std::mutex> lock(pendingMutex_);
    f = std::move(pending_);
  }
  if (!f) return;
  ++shown_;
  ++fpsFrames_;
  latencyMs_ = f->timing.latencyMs;
  if (fpsClock_.elapsed() > 1000) {
    fps_ = fpsFrames_ * 1000.0 / double(fpsClock_.restart());
    fpsFrames_ = 0;
    emit statsChanged();
  }
  if (recording_ && retargeter_) {
    if (take_.frames.empty()) {
      take_.meshHash = retargeter_->rig().mesh.hash;
      take_.featureCount = retargeter_->rig().featureCount();
    }
    if (f->avatarDisplacements.rows() == take_.featureCount) take_.frames.push_back(takeFrameFrom(*f));
  }
  emit frameReady(f);
}

void LiveSession::setRecording(bool on) {
  if (on && !recording_) take_ = Take{};
  recording_ = on;
}

bool LiveSession::playTake() {
  if (take_.empty() || !retargeter_) return false;
  if (take_.featureCount != retargeter_->rig().featureCount()) {
    emit failed(tr("The take was recorded with %1 feature points; this rig has %2.")
                    .arg(take_.featureCount)
                    .arg(retargeter_->rig().featureCount()));
    return false;
  }
  stop();
  playbackIndex_ = 0;
  const double span = take_.frames.back().timeSec - take_.frames.front().timeSec;
  const double fps = take_.frames.size() > 1 && span > 0 ? (take_.frames.size() - 1) / span : 30.0;
  playback_.start(int(1000.0 / std::clamp(fps, 1.0, 120.0)));
  return true;
}

void LiveSession::stopPlayback() { playback_.stop(); }

void LiveSession::playbackStep() {
  if (playbackIndex_ >= int(take_.frames.size())) {
    playback_.stop();
    emit finished();
    return;
  }
  const TakeFrame& t = take_.frames[size_t(playbackIndex_)];
  auto f = std::make_shared<ClonedFrame>();
  f->index = playbackIndex_++;
  f->timeSec = t.timeSec;
  f->pose = t.pose;
  f->status = CloneStatus::Tracking;
  f->trackStatus = t.status == "lost" ? TrackStatus::Lost : t.status == "recovered" ? TrackStatus::Recovered : TrackStatus::Tracked;
  f->avatarDisplacements = t.displacements;
  f->avatarTransform = t.avatarTransform;
  f->dv = t.dv;
  retargeter_->deform(t.displacements, f->positions);
  f->retargeter = retargeter_;
  ++shown_;
  emit frameReady(f);
}

}  // namespace fc::ui
