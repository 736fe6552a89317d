#pragma once
// RigDocument: the rig being authored in the studio — the avatar it belongs to, the rig
// itself (core/rig), its file, and the undo history. Every edit goes through apply(): the
// new rig is validated, reclustered off the GUI thread when the correspondences changed,
// and pushed as one undoable step. Views listen to rigChanged() and never edit the rig.
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"
#include "core/rig/cluster_vertices.h"  // ProgressFn

#include <QFutureWatcher>
#include <QObject>
#include <QUndoStack>

#include <atomic>
#include <memory>

namespace fc::ui {

class RigDocument : public QObject {
  Q_OBJECT
 public:
  explicit RigDocument(QObject* parent = nullptr);
  ~RigDocument() override;

  bool hasAvatar() const { return mesh_ != nullptr; }
  const AvatarMesh& mesh() const { return *mesh_; }
  std::shared_ptr<const AvatarMesh> meshPtr() const { return mesh_; }
  const Positions& rest() const { return *rest_; }
  // Shared so background jobs (the deformer's weights) keep it while the avatar changes.
  std::shared_ptr<const Positions> restPtr() const { return rest_; }
  const Rig& rig() const { return rig_; }
  QString rigPath() const { return rigPath_; }
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }
  bool isBusy() const { return watcher_.isRunning(); }

  // A fresh rig for a newly opened avatar: correspondences from its landmarks.json when
  // there is one (none otherwise: every feature point starts unassigned). Clears the history.
  void setAvatar(std::shared_ptr<const AvatarMesh> mesh, const QString& meshPath);
  // The same with the fresh rig already made (freshRig, off the GUI thread for big meshes).
  // `rest` (the mesh's positions) may come from the worker that made the rig: an O(N) copy
  // less on the GUI thread.
  void setAvatar(std::shared_ptr<const AvatarMesh> mesh, const Rig& rig, const QString& rigPath,
                 std::shared_ptr<const Positions> rest = nullptr);
  // What setAvatar(mesh, meshPath) starts from; thread-safe (no document state). K-means on
  // a multi-million-vertex mesh takes seconds: progress and cancel are passed on (returns
  // false when cancelled). A landmarks file that cannot be used is reported in *warning.
  static bool freshRig(const AvatarMesh& mesh, const Positions& rest, const QString& meshPath, Rig* out,
                       QString* warning, const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);
  // Replace the whole rig (opened from a file). Clears the history; rigPath may be empty.
  void setRig(const Rig& rig, const QString& rigPath);
  void setRigPath(const QString& path) { rigPath_ = path; }
  void markSaved() { undo_.setClean(); }
  // A recovered rig differs from every file on disk: modified until saved (or discarded).
  void markModified() { undo_.resetClean(); }

  // Index in rig().correspondences of the feature, or -1 when it is unassigned.
  int correspondenceOf(int feature) const;

  // --- Edits (each one undo step) -------------------------------------------------------
  void assignFeature(int feature, int vertex);   // reclusters
  void clearFeature(int feature);                // reclusters
  void mirrorFeature(int feature);               // assign the mirror point from this one; reclusters
  void setWidthRule(WidthRule rule);
  void setWidthOverride(int cluster, double sigma);  // consecutive changes of one cluster merge
  void clearWidthOverride(int cluster);
  void setClustering(const KMeansOptions& options);  // re-runs K-means with progress, cancellable
  void reassignVertices(const std::vector<int>& vertices, int cluster);  // brush; widths follow
  void importRig(const Rig& rig, const QString& text);  // one undo step, no reclustering
  // Every correspondence at once (auto-placement): one undo step; the recommended widths and
  // region of influence follow the new eye distance, manual widths are dropped (they were
  // keyed by the old cluster order); reclusters.
  void setCorrespondences(std::vector<Correspondence> correspondences, const QString& text);
  void cancelWork() { cancel_ = true; }

  // Used by the undo commands: replace the rig without a new history entry.
  void restore(const Rig& rig);

 signals:
  void avatarChanged();
  void rigChanged();
  void busyChanged(bool busy);
  void progress(double fraction);   // from K-means, on the GUI thread
  void editFailed(const QString& message);

 private:
  // Push `candidate` as one step. recluster: K-means + widths first (in the background).
  void apply(Rig candidate, const QString& text, bool recluster, int mergeId = -1);
  void applyOrThrow(Rig candidate, const QString& text, bool recluster, int mergeId);
  void push(const Rig& after, const QString& text, int mergeId);

  std::shared_ptr<const AvatarMesh> mesh_;
  std::shared_ptr<const Positions> rest_ = std::make_shared<Positions>();
  Rig rig_;
  QString rigPath_;
  QUndoStack undo_;
  QFutureWatcher<void> watcher_;
  std::atomic<bool> cancel_{false};
};

}  // namespace fc::ui
