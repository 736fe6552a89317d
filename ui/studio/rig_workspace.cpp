#include "ui/studio/rig_workspace.h"

#include "core/features/feature_points.h"
#include "core/rig/rig_error.h"
#include "ui/studio/cluster_colours.h"
#include "ui/studio/cluster_panel.h"
#include "ui/studio/correspondence_panel.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/width_panel.h"
#include "ui/studio/width_reach.h"

#include <QDockWidget>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <QElapsedTimer>
#include <QEvent>
#include <QMainWindow>

namespace fc::ui {

RigWorkspace::RigWorkspace(QMainWindow* window, RigView* view) : QObject(window), view_(view) {
  doc_ = new RigDocument(this);
  correspondences_ = new CorrespondencePanel(doc_);
  clusters_ = new ClusterPanel(doc_);
  widths_ = new WidthPanel(doc_);
  auto dock = [&](QWidget* w, const char* name, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(window);
    d->setObjectName(name);
    d->setWidget(w);
    window->addDockWidget(area, d);
    docks_ << d;
    return d;
  };
  dock(correspondences_, "correspondenceDock", Qt::LeftDockWidgetArea);
  QDockWidget* c = dock(clusters_, "clusterDock", Qt::RightDockWidgetArea);
  QDockWidget* w = dock(widths_, "widthDock", Qt::RightDockWidgetArea);
  window->tabifyDockWidget(c, w);
  c->raise();
  retranslateDocks();
  window->installEventFilter(this);

  connect(doc_, &RigDocument::rigChanged, this, &RigWorkspace::onRigChanged);
  connect(doc_, &RigDocument::editFailed, this, &RigWorkspace::message);
  connect(correspondences_, &CorrespondencePanel::featureSelected, this, &RigWorkspace::selectFeature);
  connect(clusters_, &ClusterPanel::clusterSelected, this, &RigWorkspace::onClusterSelected);
  connect(widths_, &WidthPanel::clusterSelected, this, &RigWorkspace::onClusterSelected);
  connect(clusters_, &ClusterPanel::colourByChanged, this, &RigWorkspace::updateColours);
  connect(clusters_, &ClusterPanel::brushChanged, this, [this] {
    view_->setGesture(clusters_->brushOn() ? RigView::Gesture::Brush
                      : widths_->testPoseOn() ? RigView::Gesture::TestPose : RigView::Gesture::Navigate);
    view_->setBrushRadius(clusters_->brushRadius());
  });
  connect(widths_, &WidthPanel::testPoseToggled, this, [this](bool on) {
    view_->setGesture(on ? RigView::Gesture::TestPose : RigView::Gesture::Navigate);
    if (!on) resetPose();
  });
  connect(widths_, &WidthPanel::resetPoseRequested, this, &RigWorkspace::resetPose);
  connect(view_, &RigView::vertexClicked, this, [this](int v, Qt::KeyboardModifiers) { onVertexClicked(v); });
  connect(view_, &RigView::featureMoved, this, [this](int feature, int vertex) {
    selectFeature(feature);
    doc_->assignFeature(feature, vertex);
  });
  connect(view_, &RigView::brushStroke, this, [this](const std::vector<int>& vs) {
    const int k = clusters_->selectedCluster();
    if (k < 0) {
      emit message(tr("Select a cluster to paint with first."));
      return;
    }
    doc_->reassignVertices(vs, k);
  });
  connect(view_, &RigView::featureDragged, this, [this](int feature, const Eigen::Vector3d& d) {
    const int k = doc_->correspondenceOf(feature);
    if (k < 0 || !deformer_) return;
    if (dragBase_.rows() != displacements_.rows()) dragBase_ = displacements_;
    displacements_.row(k) = dragBase_.row(k) + d.cast<float>().transpose();
    applyPose();
  });
  connect(view_, &RigView::featureDragFinished, this, [this](int) { dragBase_ = displacements_; });
}

RigWorkspace::~RigWorkspace() = default;

bool RigWorkspace::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateDocks();
  return QObject::eventFilter(o, e);
}

void RigWorkspace::retranslateDocks() {
  docks_[0]->setWindowTitle(tr("Correspondences"));
  docks_[1]->setWindowTitle(tr("Clusters"));
  docks_[2]->setWindowTitle(tr("Widths"));
}

void RigWorkspace::onRigChanged() {
  if (!doc_->hasAvatar()) return;
  rebuildDeformer();
  displacements_ = FeatureDisplacementsF::Zero(doc_->rig().featureCount(), 3);
  dragBase_ = displacements_;
  view_->showRest();  // the view's own rest copy: in a preview only the drawn points are touched
  updateMarkers();
  updateColours();
}

std::shared_ptr<const RbfDeformer> RigWorkspace::makeDeformer(const Positions& rest, const Rig& rig, QString* error) {
  if (rig.featureCount() == 0 || int(rig.widths.size()) != rig.featureCount()) return nullptr;
  try {
    return std::make_shared<const RbfDeformer>(rest, rigBasis(rig, rest), rig.rbf);
  } catch (const RbfConditionError& e) {
    if (error)
      *error = tr("The RBF system is ill-conditioned (condition number %1): widen the clusters or move "
                  "feature points apart.").arg(e.conditionNumber(), 0, 'g', 3);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
  }
  return nullptr;
}

void RigWorkspace::adoptDeformer(std::shared_ptr<const RbfDeformer> deformer, const Rig& rig) {
  adopted_ = std::move(deformer);
  adoptedFor_ = rig;
}

void RigWorkspace::rebuildDeformer() {
  deformer_.reset();
  const quint64 generation = ++deformerGeneration_;
  preparing_ = false;
  const Rig& rig = doc_->rig();
  auto adopted = std::move(adopted_);
  adopted_.reset();
  if (adopted && adopted->vertexCount() == doc_->mesh().vertexCount() && adoptedFor_ == rig) {
    deformer_ = std::move(adopted);  // made by the loader's worker: nothing to do here
    adoptedFor_ = Rig();
    updateReachWarning();
    return;
  }
  adoptedFor_ = Rig();
  if (rig.featureCount() == 0 || int(rig.widths.size()) != rig.featureCount()) {
    updateReachWarning();
    return;
  }
  QString error;
  if (doc_->mesh().vertexCount() <= kBackgroundDeformerVertices) {
    deformer_ = makeDeformer(doc_->rest(), rig, &error);
    if (!error.isEmpty()) emit message(error);
    updateReachWarning();
    return;
  }
  // N × K Gaussian weights take seconds at millions of vertices: on a worker, with the rest
  // positions shared (the document may move on to another avatar meanwhile).
  preparing_ = true;
  emit message(tr("Preparing the deformation of %n vertices…", nullptr, doc_->mesh().vertexCount()));
  struct Result {
    std::shared_ptr<const RbfDeformer> deformer;
    QString error;
  };
  auto* watcher = new QFutureWatcher<Result>(this);
  connect(watcher, &QFutureWatcher<Result>::finished, this, [this, watcher, generation] {
    const Result r = watcher->result();
    watcher->deleteLater();
    if (generation != deformerGeneration_) return;  // the rig changed again meanwhile
    preparing_ = false;
    deformer_ = r.deformer;
    if (!r.error.isEmpty()) emit message(r.error);
    updateReachWarning();
    updateColours();  // the influence heat map reads the weights
    emit deformerReady();
  });
  watcher->setFuture(QtConcurrent::run([rest = doc_->restPtr(), rig]() {
    Result r;
    r.deformer = makeDeformer(*rest, rig, &r.error);
    return r;
  }));
}

void RigWorkspace::selectFeature(int feature) {
  selectedFeature_ = feature;
  correspondences_->selectFeature(feature);
  const int k = feature >= 0 ? doc_->correspondenceOf(feature) : -1;
  if (k >= 0) {
    clusters_->selectCluster(k);
    widths_->selectCluster(k);
  }
  updateMarkers();
  updateColours();
  if (feature >= 0)
    emit message(tr("%1 %2: click a vertex on the mesh to assign it.")
                     .arg(QString::fromUtf8(extendedFeaturePoints()[size_t(feature)].mpeg4Id),
                          QString::fromUtf8(extendedFeaturePoints()[size_t(feature)].label)));
}

void RigWorkspace::onClusterSelected(int k) {
  if (k < 0 || k >= doc_->rig().featureCount()) return;
  const int feature = doc_->rig().correspondences[size_t(k)].feature;
  if (feature != selectedFeature_) selectFeature(feature);
  clusters_->selectCluster(k);
  widths_->selectCluster(k);
  updateColours();
}

void RigWorkspace::onVertexClicked(int vertex) {
  // A click on a vertex that already drives a feature selects that feature.
  for (const auto& c : doc_->rig().correspondences)
    if (c.vertex == vertex) {
      selectFeature(c.feature);
      return;
    }
  if (selectedFeature_ < 0) {
    emit message(tr("Vertex %1 — select a feature point in the list to assign it.").arg(vertex));
    return;
  }
  doc_->assignFeature(selectedFeature_, vertex);
}

void RigWorkspace::updateMarkers() {
  std::vector<FeatureMarker> markers;
  const Rig& rig = doc_->rig();
  for (int k = 0; k < rig.featureCount(); ++k) {
    const auto& c = rig.correspondences[size_t(k)];
    FeatureMarker m;
    m.feature = c.feature;
    m.vertex = c.vertex;
    m.colour = featureColour(c.feature);
    m.label = QString::fromUtf8(extendedFeaturePoints()[size_t(c.feature)].mpeg4Id);
    m.selected = c.feature == selectedFeature_;
    markers.push_back(m);
  }
  view_->setFeatureMarkers(markers);
  view_->setMarkersVisible(!live_);
  updateNote();
}

void RigWorkspace::setLive(bool live) {
  if (live == live_) return;
  live_ = live;
  updateMarkers();
  updateColours();
}

void RigWorkspace::updateNote() {
  if (live_ || !doc_->hasAvatar()) {
    view_->setNote(QString());
    return;
  }
  const Rig& rig = doc_->rig();
  if (rig.featureCount() == 0) {
    view_->setNote(tr("This avatar has no feature points yet.\n"
                      "Select a point in the Correspondences list, then click where it sits on the face.\n"
                      "Place the 12 major points (Mirror to Other Side places the partner); then Live can drive it."),
                   QColor(255, 214, 90));
    return;
  }
  QStringList missing;
  for (int f = 0; f < kMajorFeatureCount; ++f)
    if (doc_->correspondenceOf(f) < 0) missing << QString::fromUtf8(extendedFeaturePoints()[size_t(f)].mpeg4Id);
  QString text = missing.isEmpty() ? QString() : tr("Not placed yet: %1").arg(missing.join(QStringLiteral("  ")));
  if (clusters_->colourBy() == ClusterPanel::Influence) {
    const int k = selectedFeature_ >= 0 ? doc_->correspondenceOf(selectedFeature_) : -1;
    text += (text.isEmpty() ? QString() : QStringLiteral("\n")) +
            (k < 0 ? tr("Select a feature point or cluster to see its influence.")
                   : tr("Influence of %1: how far each vertex moves with it (scale: 0 = still, 1 = as far as the point).")
                         .arg(QString::fromUtf8(extendedFeaturePoints()[size_t(selectedFeature_)].mpeg4Id)));
  }
  view_->setNote(text, missing.isEmpty() ? QColor(255, 255, 255) : QColor(255, 120, 105));
}

void RigWorkspace::updateReachWarning() {
  if (!deformer_ || deformer_->vertexCount() != doc_->mesh().vertexCount()) {
    widths_->setReachWarning(QString());
    return;
  }
  const Rig& rig = doc_->rig();
  auto textFor = [this](const std::vector<ClusterReach>& reach, const Rig& rig) {
    QStringList far;
    for (const ClusterReach& r : reach)
      if (r.reach > kReachWarning && r.cluster < rig.featureCount()) {
        const auto& def = extendedFeaturePoints()[size_t(rig.correspondences[size_t(r.cluster)].feature)];
        far << tr("%1 (%2) moves vertices %3 % of the face away")
                   .arg(QString::fromUtf8(def.mpeg4Id), QString::fromUtf8(def.label))
                   .arg(int(std::lround(100 * r.reach)));
      }
    return far.isEmpty() ? QString()
                         : tr("Too wide: %1. Narrow these widths (or choose another rule) so each point "
                              "moves only its own region.").arg(far.join("; "));
  };
  if (doc_->mesh().vertexCount() <= kBackgroundDeformerVertices) {
    widths_->setReachWarning(textFor(clusterReach(*deformer_, rig), rig));  // ≈ 1 ms per 10k vertices
    return;
  }
  // One pass over N × K weights: on a worker for big meshes, like the weights themselves.
  const quint64 generation = deformerGeneration_;
  auto* watcher = new QFutureWatcher<std::vector<ClusterReach>>(this);
  connect(watcher, &QFutureWatcher<std::vector<ClusterReach>>::finished, this, [this, watcher, generation, rig, textFor] {
    const auto reach = watcher->result();
    watcher->deleteLater();
    if (generation == deformerGeneration_) widths_->setReachWarning(textFor(reach, rig));
  });
  watcher->setFuture(QtConcurrent::run([d = deformer_, rig] { return clusterReach(*d, rig); }));
}

void RigWorkspace::updateColours() {
  if (!doc_->hasAvatar()) return;
  const Rig& rig = doc_->rig();
  const int k = selectedFeature_ >= 0 ? doc_->correspondenceOf(selectedFeature_) : -1;
  updateNote();
  const bool heat = !live_ && clusters_->colourBy() == ClusterPanel::Influence && k >= 0;
  // The scale's title is the point's id only (VTK text: Latin script); the words are in the note.
  view_->setHeatLegendVisible(heat, heat ? QString::fromUtf8(extendedFeaturePoints()[size_t(rig.correspondences[size_t(k)].feature)].mpeg4Id)
                                         : QString());
  if (live_) {
    view_->setVertexColours({});
    return;
  }
  switch (clusters_->colourBy()) {
    case ClusterPanel::Texture:
      view_->setVertexColours({});
      break;
    case ClusterPanel::Clusters:
      // Only the drawn points' colours: a preview draws far fewer points than the mesh has.
      view_->setVertexColours(labelColours(rig.labels(), clusterPalette(rig), k >= 0 ? k : -2, view_->displayedVertices()));
      break;
    case ClusterPanel::Influence: {
      // Column k of W: how far each vertex moves per unit displacement of feature k. With
      // nothing selected there is no column to show: the texture, and a note saying so.
      if (k < 0) {
        view_->setVertexColours({});
        break;
      }
      const std::vector<int>& drawn = view_->displayedVertices();
      const size_t n = drawn.empty() ? size_t(doc_->mesh().vertexCount()) : drawn.size();
      std::vector<QRgb> c(n, heatColour(0));
      if (deformer_ && k >= 0 && deformer_->vertexCount() == doc_->mesh().vertexCount())
        for (size_t i = 0; i < n; ++i) c[i] = heatColour(deformer_->weights()(drawn.empty() ? int(i) : drawn[i], k));
      view_->setVertexColours(c);
      break;
    }
  }
}

void RigWorkspace::setTestDisplacement(int feature, const Eigen::Vector3d& world) {
  const int k = doc_->correspondenceOf(feature);
  if (k < 0 || !deformer_) return;
  displacements_.row(k) = world.cast<float>().transpose();
  dragBase_ = displacements_;
  applyPose();
}

void RigWorkspace::applyPose() {
  if (!deformer_) return;
  QElapsedTimer t;
  t.start();
  deformer_->deform(displacements_, posedF_);  // one (N×K)·(K×3) product
  view_->showDeformed(posedF_);
  view_->moveFeatureMarkers();
  lastDeformMs_ = t.nsecsElapsed() / 1e6;
}

void RigWorkspace::resetPose() {
  if (!doc_->hasAvatar()) return;
  displacements_.setZero();
  dragBase_ = displacements_;
  view_->showRest();
  view_->moveFeatureMarkers();
}

}  // namespace fc::ui
