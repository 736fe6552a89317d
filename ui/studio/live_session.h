#pragma once
// LiveSession: the studio's handle on the cloning pipeline (core/clone). It builds the frame
// source the user picked (synthetic demo, camera, video file, image sequence), runs the
// pipeline off the GUI thread, and hands the newest ClonedFrame to the GUI thread — only the
// newest: if the GUI is slower than the tracker, stale frames are skipped, never queued, so
// what is drawn is at most one frame old. It also records takes and plays them back.
#include "core/clone/clone_pipeline.h"
#include "ui/studio/take.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

namespace fc {
class SyntheticRenderer;
}

namespace fc::ui {

enum class LiveSourceKind { Synthetic, Camera, VideoFile, ImageSequence };

struct LiveSourceChoice {
  LiveSourceKind kind = LiveSourceKind::Synthetic;
  int cameraDevice = 0;
  QString path;         // video file or image folder/pattern
  bool loop = true;     // files and the synthetic demo start over at the end
};

class DemoProducer;
class PacedFileSource;

class LiveSession : public QObject {
  Q_OBJECT
 public:
  explicit LiveSession(QObject* parent = nullptr);
  ~LiveSession() override;

  // Starts (restarts) with this source and rig. Returns false and emits failed() with a
  // message for people when the source cannot be opened (no camera, unreadable file). On a
  // mesh above kBackgroundRigVertices whose rig is not solved yet it returns at once and the
  // pipeline starts when the worker's solve arrives (rigApplied()).
  bool start(const LiveSourceChoice& source, const Rig& rig, std::shared_ptr<const AvatarMesh> mesh);
  void stop();
  // Also while a start waits for its rig's solve (big meshes).
  bool running() const { return pipeline_ != nullptr || pendingSource_ != nullptr; }

  // Takes effect at the next frame; for a mesh above kBackgroundRigVertices the rig's RBF
  // system is solved on a worker first (seconds at millions of vertices) while the pipeline
  // keeps driving the avatar with the previous rig; rigApplied() says when it took over.
  void setRig(const Rig& rig, std::shared_ptr<const AvatarMesh> mesh);
  bool preparingRig() const { return building_; }
  // The same bound as RigWorkspace's: under it the solve takes milliseconds.
  static constexpr int kBackgroundRigVertices = 100000;
  void setSettings(const CloneSettings& s);
  CloneSettings settings() const { return settings_; }
  void calibrate();   // "hold still": the next frames become the neutral face
  void redetect();    // drop the track and search the face again

  // Recording: every delivered frame is appended to the take while on.
  void setRecording(bool on);
  bool recording() const { return recording_; }
  const Take& take() const { return take_; }
  void setTake(Take t) { take_ = std::move(t); }
  // Play the take back on the avatar (no camera): frames are re-deformed with the current rig.
  bool playTake();
  void stopPlayback();
  bool playing() const { return playback_.isActive(); }

  double fps() const { return fps_; }
  double latencyMs() const { return latencyMs_; }
  long framesShown() const { return shown_; }

  // Passes of a looping file completed so far (0 for other sources).
  int fileLoops() const;
  // What is playing, for people: "movie.avi", "Camera /dev/video0", "Synthetic demo".
  QString sourceName() const;

  static QStringList cameraNames();  // "/dev/video0", ... (empty when there is none)

 signals:
  void frameReady(std::shared_ptr<const ClonedFrame> frame);  // GUI thread
  void failed(const QString& message);
  void finished();            // a non-looping source reached its end
  void statsChanged();
  void rigApplied();          // the live avatar now follows the rig of the last setRig()

 private:
  void onFrameFromPipeline(ClonedFrame&& f);  // deformation thread
  void deliverPending();                      // GUI thread
  std::unique_ptr<FrameSource> makeSource(const LiveSourceChoice& c);
  void playbackStep();
  void prepareRig(Rig rig, std::shared_ptr<const AvatarMesh> mesh);  // on a worker
  void adoptRig(std::shared_ptr<const Retargeter> r, std::shared_ptr<const AvatarMesh> mesh);
  void launchPipeline(std::unique_ptr<FrameSource> source, FaceInitialiser init, FaceRedetector redetect);

  std::unique_ptr<ClonePipeline> pipeline_;
  DemoProducer* demo_ = nullptr;  // renders the synthetic demo on the GUI thread
  PacedFileSource* paced_ = nullptr;  // the running file source (owned by the pipeline), for its loop count
  std::shared_ptr<const Retargeter> retargeter_;
  std::shared_ptr<const AvatarMesh> mesh_;
  CloneSettings settings_;
  LiveSourceChoice choice_;
  // Rig hand-over from workers: only the newest request counts (generation), and while one
  // solve runs the latest later request waits instead of piling up solves on the pool.
  quint64 rigGeneration_ = 0;
  bool building_ = false;
  std::optional<std::pair<Rig, std::shared_ptr<const AvatarMesh>>> queuedRig_;
  std::unique_ptr<FrameSource> pendingSource_;  // a start waiting for its rig's solve
  FaceInitialiser pendingInit_;
  FaceRedetector pendingRedetect_;

  std::mutex pendingMutex_;
  std::shared_ptr<const ClonedFrame> pending_;
  std::atomic<bool> deliveryQueued_{false};

  bool recording_ = false;
  Take take_;
  QTimer playback_;
  int playbackIndex_ = 0;

  QElapsedTimer fpsClock_;
  int fpsFrames_ = 0;
  double fps_ = 0, latencyMs_ = 0;
  long shown_ = 0;
  QTimer restartTimer_;  // loops a finished file source
};

}  // namespace fc::ui
