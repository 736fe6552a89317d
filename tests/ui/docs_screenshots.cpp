// fc_docs_screenshots OUT_DIR: drives the real studio window through its rig-authoring panels
// and saves what a user sees (QWidget::grab, which includes the VTK view) for docs/ and the
// README. Run under Xvfb: xvfb-run -a -s "-screen 0 1600x1000x24" fc_docs_screenshots docs/images
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "ui/studio/cluster_panel.h"
#include "ui/studio/main_window.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"
#include "ui/studio/width_panel.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QUndoStack>
#include <QSignalSpy>
#include <QTest>

using namespace fc;
using namespace fc::ui;

int main(int argc, char** argv) {
  VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FaceClonerScreenshots");
  const QDir out(argc > 1 ? argv[1] : ".");
  MainWindow w;
  w.setProperty("fcNeverAsk", true);
  w.resize(1500, 900);
  w.show();
  QTest::qWaitForWindowExposed(&w);
  QSignalSpy loaded(&w, &MainWindow::avatarLoaded);
  w.openAvatar(QString::fromStdString(builtinAvatarPath().string()));
  if (!loaded.wait(30000)) return 1;
  RigWorkspace* ws = w.rigWorkspace();
  auto shot = [&](const char* name) {
    QTest::qWait(300);
    const bool ok = w.grab().save(out.filePath(name));
    qInfo("%s %s", name, ok ? "written" : "FAILED");
  };
  shot("studio-rig-correspondences.png");

  for (QDockWidget* d : ws->docks())
    if (d->objectName() == "clusterDock") d->raise();
  ws->clusterPanel()->setColourBy(ClusterPanel::Clusters);
  ws->selectFeature(findFeaturePoint("8.4").value());
  shot("studio-rig-clusters.png");

  for (QDockWidget* d : ws->docks())
    if (d->objectName() == "widthDock") d->raise();
  ws->clusterPanel()->setColourBy(ClusterPanel::Influence);
  shot("studio-rig-widths-influence.png");

  ws->clusterPanel()->setColourBy(ClusterPanel::Texture);
  ws->setTestDisplacement(findFeaturePoint("8.4").value(), Eigen::Vector3d(-10, 9, 2));
  ws->setTestDisplacement(findFeaturePoint("8.3").value(), Eigen::Vector3d(10, 9, 2));
  shot("studio-rig-test-pose.png");
  ws->resetPose();

  // A width that makes the brow pull the chin: the heat map, its legend, the warning.
  ws->clusterPanel()->setColourBy(ClusterPanel::Influence);
  const int brow = findFeaturePoint("4.6").value();
  ws->selectFeature(brow);
  ws->document()->setWidthOverride(ws->document()->correspondenceOf(brow), ws->document()->mesh().bounds().diagonal().norm() * 0.6);
  shot("studio-rig-width-warning.png");
  ws->document()->undoStack()->undo();
  ws->clusterPanel()->setColourBy(ClusterPanel::Texture);

  // A small window: the docks give way, the view keeps half the width.
  w.resize(1024, 700);
  QTest::qWait(500);
  shot("studio-small-window.png");
  w.resize(1500, 900);

  // An avatar without landmarks: what to do, in the view.
  w.openAvatar(QString::fromStdString(builtinAvatarPath("suzanne").string()));
  if (!loaded.wait(30000)) return 1;
  shot("studio-no-landmarks.png");
  return 0;
}
