#pragma once
// AvatarLoader: opens meshes and rigs off the GUI thread, with a progress dialog and Cancel.
// OpenMesh's readers cannot report progress nor stop, so reading shows a busy bar; the steps
// after it that scale with the mesh (K-means of the fresh rig) report a percentage and stop
// when cancelled. Cancel returns at once: the job is abandoned (its result is dropped when it
// ends) and the window keeps the avatar it has. Each load has its own watcher, so a new load
// may start while an abandoned one is still reading.
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>

class QProgressDialog;
class QWidget;

namespace fc {
class RbfDeformer;
}

namespace fc::ui {

struct RecoverableRig;
struct PreparedAvatar;

// Result of loading a mesh off the GUI thread: a mesh or a message for people.
struct AvatarLoadResult {
  std::shared_ptr<AvatarMesh> mesh;
  QString error;
  QString path;        // the mesh file
  QString rigPath;     // set when a rig file was opened
  std::shared_ptr<Rig> rig;  // the rig file's rig, or the fresh rig of a new avatar
  QString warning;     // e.g. unusable landmarks: the avatar opened without them
  bool cancelled = false;
  double loadMs = 0;   // reading the file
  double prepareMs = 0;  // hash, landmarks, K-means
  double viewMs = 0;     // PreparedAvatar (polydata, mesh copies, the preview of a big mesh)
  double deformerMs = 0; // the RBF weights of the rig
  double jobMs = 0;      // the whole job on the worker, from its start to its return
  std::shared_ptr<RecoverableRig> recovery;  // set when this loads an autosave
  std::shared_ptr<PreparedAvatar> view;      // the view's polydata and mesh copies, made on the worker
  // Also made on the worker, so the GUI thread's share of an open is O(1) in the mesh size:
  std::shared_ptr<const Positions> rest;     // the mesh's positions (the document's rest shape)
  std::shared_ptr<const RbfDeformer> deformer;  // the rig's weights (null when it cannot deform)
};

// What a job may do besides returning: say which stage it is in (fraction < 0: unknown) and
// look at the cancel flag. Both are safe to call from the worker thread.
struct LoadControl {
  std::function<void(const QString& stage, double fraction)> report;
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && *cancel; }
};

class AvatarLoader : public QObject {
  Q_OBJECT
 public:
  using Job = std::function<AvatarLoadResult(const LoadControl&)>;
  explicit AvatarLoader(QWidget* window);
  ~AvatarLoader() override;

  // False (nothing started) while another load is running.
  bool start(const QString& what, Job job);
  bool isRunning() const { return current_ != nullptr; }
  QString pendingPath() const { return what_; }
  void cancel();
  // The dialog appears only for loads that last: quick ones never flash a window.
  void setShowDelay(int ms) { showDelayMs_ = ms; }
  QProgressDialog* progressDialog() const { return dialog_; }

 signals:
  void finished(const AvatarLoadResult& result);
  void cancelled(const QString& what);

 private:
  struct Running;
  void onStage(quint64 id, const QString& stage, double fraction);
  void onDone(quint64 id);

  QWidget* window_;
  QProgressDialog* dialog_ = nullptr;
  QTimer showTimer_;
  int showDelayMs_ = 400;
  QString what_;
  quint64 nextId_ = 1;
  std::shared_ptr<Running> current_;
};

}  // namespace fc::ui
