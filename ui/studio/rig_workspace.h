#pragma once
// RigWorkspace: rig authoring (issue 7) — wires the RigDocument to the RigView and the three
// panels (correspondences, clusters, widths), keeps their selections in step, colours the
// mesh, and runs the live test pose: dragging a feature marker deforms the mesh through the
// rig's Gaussian RBF (precomputed weights: one frame is a K-column matrix product).
#include "core/rig/rbf_deformer.h"

#include <QObject>
#include <QString>

#include <memory>

class QMainWindow;
class QDockWidget;

namespace fc::ui {

class ClusterPanel;
class CorrespondencePanel;
class RigDocument;
class RigView;
class WidthPanel;

class RigWorkspace : public QObject {
  Q_OBJECT
 public:
  RigWorkspace(QMainWindow* window, RigView* view);
  ~RigWorkspace() override;

  RigDocument* document() const { return doc_; }
  CorrespondencePanel* correspondencePanel() const { return correspondences_; }
  ClusterPanel* clusterPanel() const { return clusters_; }
  WidthPanel* widthPanel() const { return widths_; }
  QList<QDockWidget*> docks() const { return docks_; }
  const RbfDeformer* deformer() const { return deformer_.get(); }
  // The weights of a rig on its rest positions (thread-safe, seconds at millions of
  // vertices); nullptr with *error set when the rig cannot deform (no widths, ill-conditioned).
  static std::shared_ptr<const RbfDeformer> makeDeformer(const Positions& rest, const Rig& rig, QString* error);
  // A deformer made off the GUI thread for `rig` (the loader's worker): the next rigChanged
  // uses it instead of building one if the document's rig is that rig.
  void adoptDeformer(std::shared_ptr<const RbfDeformer> deformer, const Rig& rig);
  // Above this many vertices a rig change rebuilds the weights on a worker (test pose and
  // influence colours wait for it); below, at once (≈ 1 ms per 10k vertices).
  static constexpr int kBackgroundDeformerVertices = 100000;
  bool isPreparingDeformer() const { return preparing_; }
  double lastDeformMs() const { return lastDeformMs_; }  // deformation + normals + upload of the last drag step

  // While the view shows the live avatar: no markers, no notes, the texture (a cluster or
  // heat-map colouring is for authoring and must not tint the driven avatar). Off again:
  // all of it back as it was.
  void setLive(bool live);
  bool isLive() const { return live_; }

  void selectFeature(int feature);
  int selectedFeature() const { return selectedFeature_; }
  // Test pose: feature displaced by `world` from its rest position (what a marker drag does).
  void setTestDisplacement(int feature, const Eigen::Vector3d& world);
  void resetPose();

 signals:
  void message(const QString& text);  // for the status bar
  void deformerReady();               // a background rebuild finished (deformer() may be null on error)

 private:
  void onRigChanged();
  void onVertexClicked(int vertex);
  void onClusterSelected(int k);
  void updateColours();
  void updateMarkers();
  void updateNote();
  void updateReachWarning();
  void rebuildDeformer();
  void applyPose();
  void retranslateDocks();

  RigDocument* doc_;
  RigView* view_;
  CorrespondencePanel* correspondences_;
  ClusterPanel* clusters_;
  WidthPanel* widths_;
  QList<QDockWidget*> docks_;
  int selectedFeature_ = -1;
  bool live_ = false;
  std::shared_ptr<const RbfDeformer> deformer_;
  std::shared_ptr<const RbfDeformer> adopted_;
  Rig adoptedFor_;
  quint64 deformerGeneration_ = 0;  // a background result for an older rig is dropped
  bool preparing_ = false;
  FeatureDisplacementsF displacements_;  // K×3, test pose
  FeatureDisplacementsF dragBase_;
  PositionsF posedF_;
  double lastDeformMs_ = 0;
  bool eventFilterInstalled_ = false;

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;
};

}  // namespace fc::ui
