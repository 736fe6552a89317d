#include "ui/studio/rig_document.h"

#include "core/features/feature_points.h"
#include "core/rig/compute_widths.h"
#include "core/rig/mesh_hash.h"
#include "core/rig/mirror_correspondence.h"
#include "core/rig/recommended_settings.h"
#include "core/rig/rig_error.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/symmetry_plane.h"
#include "core/rig/update_rig.h"

#include <QFileInfo>
#include <QMetaObject>
#include <QUndoCommand>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <filesystem>

namespace fc::ui {
namespace {

// One undoable step: the rig before and after. Rig copies are cheap (the per-vertex labels
// are shared copy-on-write), so a snapshot command is simpler and safer than inverse edits.
class RigSnapshotCommand : public QUndoCommand {
 public:
  RigSnapshotCommand(RigDocument* doc, Rig before, Rig after, const QString& text, int mergeId)
      : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeId_(mergeId) {}
  void undo() override { doc_->restore(before_); }
  void redo() override { doc_->restore(after_); }
  int id() const override { return mergeId_; }
  bool mergeWith(const QUndoCommand* other) override {
    auto* o = static_cast<const RigSnapshotCommand*>(other);
    after_ = o->after_;  // a slider drag is one step
    return true;
  }

 private:
  RigDocument* doc_;
  Rig before_, after_;
  int mergeId_;
};

// Merge ids: width overrides of one cluster merge (1000 + cluster); -1 never merges.
constexpr int kOverrideMergeBase = 1000;

// A rig without clusters when it has no correspondence at all (nothing to cluster around).
bool clusterable(const Rig& r) { return !r.correspondences.empty(); }

}  // namespace

RigDocument::RigDocument(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] { emit busyChanged(false); });
}

RigDocument::~RigDocument() {
  cancel_ = true;
  watcher_.waitForFinished();
}

bool RigDocument::freshRig(const AvatarMesh& mesh, const Positions& rest, const QString& meshPath, Rig* out,
                           QString* warning, const ProgressFn& progress, const std::atomic<bool>* cancel) {
  std::vector<Correspondence> seeds;
  const auto landmarks = landmarksPathFor(meshPath.toStdString());
  if (std::filesystem::exists(landmarks)) {
    try {
      seeds = seedCorrespondences(mesh.vertexCount(), landmarks);
    } catch (const RigError& e) {
      if (warning) *warning = tr("The avatar's landmarks could not be used: %1").arg(QString::fromStdString(e.what()));
    }
  }
  Rig r;
  r.mesh = {QFileInfo(meshPath).absoluteFilePath().toStdString(), meshHash(mesh), mesh.vertexCount()};
  r.correspondences = seeds;
  applyRecommendedSettings(r, rest);  // the measured defaults (docs/width-rules.md), as `rig init`
  if (clusterable(r)) {
    if (!reclusterRig(r, rest, progress, cancel)) return false;
  } else {
    r.setLabels(std::vector<int>(size_t(mesh.vertexCount()), -1));
  }
  *out = std::move(r);
  return true;
}

void RigDocument::setAvatar(std::shared_ptr<const AvatarMesh> mesh, const QString& meshPath) {
  Rig r;
  QString warning;
  freshRig(*mesh, mesh->positions(), meshPath, &r, &warning);
  if (!warning.isEmpty()) emit editFailed(warning);
  setAvatar(std::move(mesh), r, QString());
}

void RigDocument::setAvatar(std::shared_ptr<const AvatarMesh> mesh, const Rig& rig, const QString& rigPath,
                            std::shared_ptr<const Positions> rest) {
  cancel_ = true;
  watcher_.waitForFinished();
  mesh_ = std::move(mesh);
  rest_ = rest && rest->rows() == mesh_->vertexCount() ? std::move(rest) : std::make_shared<Positions>(mesh_->positions());
  rig_ = rig;
  rigPath_ = rigPath;
  undo_.clear();
  emit avatarChanged();
  emit rigChanged();
}

void RigDocument::setRig(const Rig& rig, const QString& rigPath) {
  rig_ = rig;
  rigPath_ = rigPath;
  undo_.clear();
  emit rigChanged();
}

void RigDocument::restore(const Rig& rig) {
  rig_ = rig;
  emit rigChanged();
}

int RigDocument::correspondenceOf(int feature) const {
  for (size_t i = 0; i < rig_.correspondences.size(); ++i)
    if (rig_.correspondences[i].feature == feature) return int(i);
  return -1;
}

void RigDocument::push(const Rig& after, const QString& text, int mergeId) {
  undo_.push(new RigSnapshotCommand(this, rig_, after, text, mergeId));  // push() runs redo()
}

void RigDocument::apply(Rig candidate, const QString& text, bool recluster, int mergeId) {
  if (!mesh_) return;
  try {
    applyOrThrow(std::move(candidate), text, recluster, mergeId);
  } catch (const std::exception& e) {
    emit editFailed(tr("%1 failed: %2").arg(text, QString::fromStdString(e.what())));
  }
}

void RigDocument::applyOrThrow(Rig candidate, const QString& text, bool recluster, int mergeId) {
  if (watcher_.isRunning()) {
    emit editFailed(tr("Still computing clusters; try again in a moment."));
    return;
  }
  if (!recluster || !clusterable(candidate)) {
    if (!clusterable(candidate)) {
      candidate.setLabels(std::vector<int>(size_t(mesh_->vertexCount()), -1));
      candidate.widths.clear();
      candidate.overrides.clear();
    }
    push(candidate, text, mergeId);
    return;
  }
  // Small meshes recluster at once (a few ms); large ones in the background with progress.
  if (mesh_->vertexCount() <= 20000) {
    reclusterRig(candidate, *rest_);
    push(candidate, text, mergeId);
    return;
  }
  cancel_ = false;
  emit busyChanged(true);
  auto result = std::make_shared<Rig>(std::move(candidate));
  auto ok = std::make_shared<bool>(false);
  const Positions* rest = rest_.get();  // setAvatar waits for this job before replacing it
  watcher_.disconnect(this, nullptr);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this, result, ok, text, mergeId] {
    emit busyChanged(false);
    if (*ok) push(*result, text, mergeId);
    else emit editFailed(tr("Clustering cancelled; the rig is unchanged."));
  });
  watcher_.setFuture(QtConcurrent::run([this, result, ok, rest] {
    *ok = reclusterRig(*result, *rest, [this](double f) {
      QMetaObject::invokeMethod(this, [this, f] { emit progress(f); }, Qt::QueuedConnection);
    }, &cancel_);
  }));
}

void RigDocument::assignFeature(int feature, int vertex) {
  if (!mesh_ || vertex < 0 || vertex >= mesh_->vertexCount()) return;
  Rig r = rig_;
  // A vertex drives one feature only: refuse a vertex another feature already uses.
  for (const auto& c : r.correspondences)
    if (c.vertex == vertex && c.feature != feature) {
      emit editFailed(tr("Vertex %1 already drives %2.").arg(vertex).arg(QString::fromUtf8(extendedFeaturePoints()[c.feature].label)));
      return;
    }
  const int k = correspondenceOf(feature);
  if (k >= 0) {
    if (r.correspondences[k].vertex == vertex) return;
    r.correspondences[k].vertex = vertex;
  } else {
    // Keep the table order (extendedFeaturePoints order) so cluster k stays stable.
    auto it = std::find_if(r.correspondences.begin(), r.correspondences.end(),
                           [&](const Correspondence& c) { return c.feature > feature; });
    const int at = int(it - r.correspondences.begin());
    r.correspondences.insert(it, {feature, vertex});
    // Overrides are keyed by cluster index: shift those after the insertion point.
    std::map<int, double> shifted;
    for (auto [c, s] : r.overrides) shifted[c >= at ? c + 1 : c] = s;
    r.overrides = shifted;
  }
  apply(r, tr("Assign %1 to vertex %2").arg(QString::fromUtf8(extendedFeaturePoints()[feature].mpeg4Id)).arg(vertex), true);
}

void RigDocument::clearFeature(int feature) {
  const int k = correspondenceOf(feature);
  if (k < 0) return;
  Rig r = rig_;
  r.correspondences.erase(r.correspondences.begin() + k);
  std::map<int, double> shifted;
  for (auto [c, s] : r.overrides)
    if (c != k) shifted[c > k ? c - 1 : c] = s;
  r.overrides = shifted;
  apply(r, tr("Clear %1").arg(QString::fromUtf8(extendedFeaturePoints()[feature].mpeg4Id)), true);
}

void RigDocument::mirrorFeature(int feature) {
  const int k = correspondenceOf(feature);
  if (k < 0) {
    emit editFailed(tr("Assign %1 first, then mirror it.").arg(QString::fromUtf8(extendedFeaturePoints()[feature].label)));
    return;
  }
  const SymmetryPlane plane = fitSymmetryPlane(*rest_, rig_.correspondences);
  const Correspondence m = mirrorCorrespondence(rig_.correspondences[k], *rest_, plane);
  if (m.feature == feature) return;  // a midline point is its own mirror
  assignFeature(m.feature, m.vertex);
}

void RigDocument::setWidthRule(WidthRule rule) {
  if (rule == rig_.widthRule || !mesh_) return;
  Rig r = rig_;
  r.widthRule = rule;
  if (clusterable(r)) recomputeWidths(r, *rest_);
  apply(r, tr("Width rule: %1").arg(QString::fromUtf8(widthRuleName(rule))), false);
}

void RigDocument::setWidthOverride(int cluster, double sigma) {
  if (cluster < 0 || cluster >= rig_.featureCount() || !(sigma > 0)) return;
  Rig r = rig_;
  r.overrides[cluster] = sigma;
  apply(r, tr("Width of cluster %1").arg(cluster + 1), false, kOverrideMergeBase + cluster);
}

void RigDocument::clearWidthOverride(int cluster) {
  if (!rig_.overrides.count(cluster)) return;
  Rig r = rig_;
  r.overrides.erase(cluster);
  apply(r, tr("Clear manual width of cluster %1").arg(cluster + 1), false);
}

void RigDocument::setClustering(const KMeansOptions& options) {
  Rig r = rig_;
  r.clustering = options;
  apply(r, tr("Re-run K-means"), true);
}

void RigDocument::importRig(const Rig& rig, const QString& text) { apply(rig, text, false); }

void RigDocument::setCorrespondences(std::vector<Correspondence> correspondences, const QString& text) {
  if (!mesh_) return;
  std::sort(correspondences.begin(), correspondences.end(),
            [](const Correspondence& a, const Correspondence& b) { return a.feature < b.feature; });
  Rig r = rig_;
  r.correspondences = std::move(correspondences);
  r.overrides.clear();
  applyRecommendedSettings(r, *rest_);
  apply(r, text, true);
}

void RigDocument::reassignVertices(const std::vector<int>& vertices, int cluster) {
  if (!mesh_ || cluster < -1 || cluster >= rig_.featureCount() || vertices.empty()) return;
  std::vector<int> labels = rig_.labels();
  bool changed = false;
  for (int v : vertices)
    if (v >= 0 && v < int(labels.size()) && labels[size_t(v)] != cluster) {
      labels[size_t(v)] = cluster;
      changed = true;
    }
  if (!changed) return;
  Rig r = rig_;
  r.setLabels(std::move(labels));
  recomputeWidths(r, *rest_);
  apply(r, tr("Paint %n vertices", nullptr, int(vertices.size())), false);
}

}  // namespace fc::ui
