#include "ui/studio/main_window.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/check_rig.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "ui/studio/avatar_view.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"
#include "ui/studio/language.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/recent_files.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <filesystem>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

namespace fc::ui {
namespace {

AvatarLoadResult loadInBackground(const QString& path) {
  AvatarLoadResult r;
  r.path = path;
  try {
    r.mesh = std::make_shared<AvatarMesh>(loadAvatarMesh(path.toStdString()));
  } catch (const MeshError& e) {
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open %1: %2.")
                  .arg(QFileInfo(path).fileName(), QString::fromUtf8(toString(e.code())));
  } catch (const std::exception& e) {
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open %1: %2")
                  .arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what()));
  }
  return r;
}

AvatarLoadResult loadRigInBackground(const QString& rigPath) {
  AvatarLoadResult r;
  r.rigPath = rigPath;
  try {
    auto rig = std::make_shared<Rig>(readRig(rigPath.toStdString()));
    const auto meshPath = resolveRigMeshPath(*rig, rigPath.toStdString());
    r.mesh = std::make_shared<AvatarMesh>(loadRigMesh(*rig, rigPath.toStdString()));
    rig->mesh.path = std::filesystem::absolute(meshPath).string();  // the document keeps absolute paths
    r.path = QString::fromStdString(rig->mesh.path);
    r.rig = rig;
  } catch (const std::exception& e) {
    r.mesh.reset();
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open the rig %1: %2")
                  .arg(QFileInfo(rigPath).fileName(), QString::fromUtf8(e.what()));
  }
  return r;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setAcceptDrops(true);
  view_ = new RigView(this);
  view_->setObjectName("AvatarView");
  setCentralWidget(view_);
  workspace_ = new RigWorkspace(this, view_);
  connect(workspace_, &RigWorkspace::message, this, [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(workspace_->document()->undoStack(), &QUndoStack::cleanChanged, this,
          [this](bool clean) { setWindowModified(!clean); });
  live_ = new LiveWorkspace(this, view_, workspace_->document());
  for (QDockWidget* d : workspace_->docks())
    if (d->objectName() == "widthDock") tabifyDockWidget(d, live_->dock());
  connect(live_, &LiveWorkspace::message, this, [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); });
  connect(live_, &LiveWorkspace::errorOccurred, this, [this](const QString& m) { showError(tr("Live"), m, "liveErrorBox"); });

  meshLabel_ = new QLabel(this);
  busy_ = new QProgressBar(this);
  busy_->setRange(0, 0);
  busy_->setMaximumWidth(120);
  busy_->setVisible(false);
  statusBar()->addPermanentWidget(busy_);
  liveStats_ = new QLabel(this);
  liveStats_->setObjectName("liveStatsLabel");
  statusBar()->addPermanentWidget(liveStats_);
  statusBar()->addPermanentWidget(meshLabel_);

  createActions();
  createMenus();
  connect(live_, &LiveWorkspace::statsText, liveStats_, &QLabel::setText);
  retranslateUi();
  connect(&watcher_, &QFutureWatcher<AvatarLoadResult>::finished, this, &MainWindow::onLoadFinished);

  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) {
    resize(1400, 860);
    resizeDocks(workspace_->docks(), {360, 420, 420}, Qt::Horizontal);
  }
  restoreState(s.value("window/state").toByteArray());
}

MainWindow::~MainWindow() { watcher_.waitForFinished(); }

AvatarView* MainWindow::avatarView() const { return view_; }

void MainWindow::createActions() {
  openAct_ = new QAction(this);
  openAct_->setShortcut(QKeySequence::Open);
  connect(openAct_, &QAction::triggered, this, &MainWindow::openAvatarDialog);
  astronautAct_ = new QAction(this);
  connect(astronautAct_, &QAction::triggered, this,
          [this] { openAvatar(QString::fromStdString(builtinAvatarPath("astronaut_face").string())); });
  suzanneAct_ = new QAction(this);
  connect(suzanneAct_, &QAction::triggered, this,
          [this] { openAvatar(QString::fromStdString(builtinAvatarPath("suzanne").string())); });
  quitAct_ = new QAction(this);
  quitAct_->setShortcut(QKeySequence::Quit);
  quitAct_->setMenuRole(QAction::QuitRole);
  connect(quitAct_, &QAction::triggered, this, &QWidget::close);

  newRigAct_ = new QAction(this);
  newRigAct_->setShortcut(QKeySequence::New);
  connect(newRigAct_, &QAction::triggered, this, &MainWindow::newRig);
  openRigAct_ = new QAction(this);
  openRigAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(openRigAct_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Rig"), QSettings().value("files/lastRigDir").toString(),
                                                      tr("Rigs (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    QSettings().setValue("files/lastRigDir", QFileInfo(path).absolutePath());
    openRig(path);
  });
  saveRigAct_ = new QAction(this);
  saveRigAct_->setShortcut(QKeySequence::Save);
  connect(saveRigAct_, &QAction::triggered, this, [this] {
    const QString p = workspace_->document()->rigPath();
    p.isEmpty() ? saveRigDialog() : saveRig(p);
  });
  saveRigAsAct_ = new QAction(this);
  saveRigAsAct_->setShortcut(QKeySequence::SaveAs);
  connect(saveRigAsAct_, &QAction::triggered, this, &MainWindow::saveRigDialog);
  exportAct_ = new QAction(this);
  exportAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(exportAct_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Configuration"), QString(), tr("Rig configuration (*.json)"));
    if (!path.isEmpty()) exportConfiguration(path);
  });
  importAct_ = new QAction(this);
  importAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  connect(importAct_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Configuration"), QString(), tr("Rig configuration (*.json)"));
    if (!path.isEmpty()) importConfiguration(path);
  });
  undoAct_ = workspace_->document()->undoStack()->createUndoAction(this);
  undoAct_->setObjectName("undoAction");
  undoAct_->setShortcut(QKeySequence::Undo);
  redoAct_ = workspace_->document()->undoStack()->createRedoAction(this);
  redoAct_->setObjectName("redoAction");
  redoAct_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});

  resetCameraAct_ = new QAction(this);
  resetCameraAct_->setObjectName("resetCameraAction");
  resetCameraAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(resetCameraAct_, &QAction::triggered, view_, &AvatarView::resetCamera);
  wireframeAct_ = new QAction(this);
  wireframeAct_->setCheckable(true);
  wireframeAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
  connect(wireframeAct_, &QAction::toggled, view_, &AvatarView::setWireframe);

  aboutAct_ = new QAction(this);
  connect(aboutAct_, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About Face Cloner Studio"),
                       tr("<b>Face Cloner Studio</b> %1<br>Rig 3D avatars and drive them with your own face.<br>"
                          "BSD-3-Clause. Default avatar: public-domain photo (NASA), MediaPipe topology.")
                           .arg(QStringLiteral(FC_VERSION)));
  });
}

void MainWindow::createMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(openAct_);
  builtinMenu_ = fileMenu_->addMenu(QString());
  builtinMenu_->addAction(astronautAct_);
  builtinMenu_->addAction(suzanneAct_);
  recentMenu_ = fileMenu_->addMenu(QString());
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  fileMenu_->addSeparator();
  fileMenu_->addAction(newRigAct_);
  fileMenu_->addAction(openRigAct_);
  fileMenu_->addAction(saveRigAct_);
  fileMenu_->addAction(saveRigAsAct_);
  fileMenu_->addSeparator();
  fileMenu_->addAction(exportAct_);
  fileMenu_->addAction(importAct_);
  fileMenu_->addSeparator();
  fileMenu_->addAction(quitAct_);

  editMenu_ = menuBar()->addMenu(QString());
  editMenu_->addAction(undoAct_);
  editMenu_->addAction(redoAct_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->addAction(resetCameraAct_);
  viewMenu_->addAction(wireframeAct_);
  viewMenu_->addSeparator();
  for (QDockWidget* d : workspace_->docks()) viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addAction(live_->dock()->toggleViewAction());

  settingsMenu_ = menuBar()->addMenu(QString());
  languageMenu_ = settingsMenu_->addMenu(QString());
  connect(languageMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildLanguageMenu);

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(aboutAct_);
  rebuildRecentMenu();
  rebuildLanguageMenu();
}

void MainWindow::retranslateUi() {
  const QString rigName = QFileInfo(workspace_->document()->rigPath()).fileName();
  const QString docName = !rigName.isEmpty() ? rigName : QFileInfo(pendingPath_).fileName();
  setWindowTitle(avatar_ ? tr("%1[*] — Face Cloner Studio").arg(docName) : tr("Face Cloner Studio"));
  fileMenu_->setTitle(tr("&File"));
  openAct_->setText(tr("&Open Avatar…"));
  openAct_->setStatusTip(tr("Open a mesh: OBJ (with MTL texture), PLY, OFF, STL or OM"));
  builtinMenu_->setTitle(tr("Open &Built-in Avatar"));
  astronautAct_->setText(tr("&Astronaut Face (default)"));
  suzanneAct_->setText(tr("&Suzanne (monkey head)"));
  recentMenu_->setTitle(tr("Open &Recent"));
  quitAct_->setText(tr("&Quit"));
  newRigAct_->setText(tr("&New Rig from Avatar"));
  newRigAct_->setStatusTip(tr("Start a rig again from the avatar's landmarks"));
  openRigAct_->setText(tr("Open R&ig…"));
  saveRigAct_->setText(tr("&Save Rig"));
  saveRigAsAct_->setText(tr("Save Rig &As…"));
  exportAct_->setText(tr("&Export Configuration…"));
  exportAct_->setStatusTip(tr("Write the correspondences, clusters and widths to a file"));
  importAct_->setText(tr("&Import Configuration…"));
  editMenu_->setTitle(tr("&Edit"));
  undoAct_->setText(tr("&Undo"));
  redoAct_->setText(tr("&Redo"));
  viewMenu_->setTitle(tr("&View"));
  resetCameraAct_->setText(tr("&Reset Camera"));
  wireframeAct_->setText(tr("&Wireframe"));
  settingsMenu_->setTitle(tr("&Settings"));
  languageMenu_->setTitle(tr("&Language"));
  helpMenu_->setTitle(tr("&Help"));
  aboutAct_->setText(tr("&About Face Cloner Studio"));
  busy_->setToolTip(tr("Loading…"));
  rebuildLanguageMenu();
  updateStatus();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = RecentFiles().list();
  for (const QString& f : files) {
    QAction* a = recentMenu_->addAction(QFileInfo(f).fileName());
    a->setToolTip(f);
    a->setStatusTip(f);
    connect(a, &QAction::triggered, this, [this, f] { f.endsWith(".json", Qt::CaseInsensitive) ? openRig(f) : openAvatar(f); });
  }
  if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  QAction* clear = recentMenu_->addAction(tr("&Clear Recent Files"));
  clear->setEnabled(!files.isEmpty());
  connect(clear, &QAction::triggered, this, [] { RecentFiles().clear(); });
}

void MainWindow::rebuildLanguageMenu() {
  languageMenu_->clear();
  auto* group = new QActionGroup(languageMenu_);
  const QString current = savedLanguage();
  for (const LanguageChoice& l : availableLanguages()) {
    QAction* a = languageMenu_->addAction(l.code.isEmpty() ? tr("System default") : l.name);
    a->setCheckable(true);
    a->setChecked(l.code == current);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [code = l.code] {
      saveLanguage(code);
      applyLanguage(code);  // LanguageChange events retranslate every window
    });
  }
}

bool MainWindow::isMeshFile(const QString& path) {
  return !supportedMeshExtension(path.toStdString()).empty();
}

void MainWindow::openAvatarDialog() {
  QSettings s;
  const QString dir = s.value("files/lastDir").toString();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Avatar"), dir, tr("Meshes (*.obj *.ply *.off *.stl *.om);;All files (*)"));
  if (path.isEmpty()) return;
  s.setValue("files/lastDir", QFileInfo(path).absolutePath());
  openAvatar(path);
}

void MainWindow::startLoad(const QString& what, std::function<AvatarLoadResult()> job) {
  if (watcher_.isRunning()) {
    statusBar()->showMessage(tr("Still loading %1…").arg(QFileInfo(pendingPath_).fileName()), 3000);
    return;
  }
  pendingPath_ = what;
  busy_->setVisible(true);
  statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(what).fileName()));
  watcher_.setFuture(QtConcurrent::run(std::move(job)));
}

void MainWindow::openAvatar(const QString& path) {
  if (!maybeSave()) return;
  startLoad(path, [path] { return loadInBackground(path); });
}

void MainWindow::openRig(const QString& path) {
  if (!maybeSave()) return;
  startLoad(path, [path] { return loadRigInBackground(path); });
}

void MainWindow::showError(const QString& title, const QString& text, const char* objectName) {
  statusBar()->showMessage(text, 8000);
  if (!isVisible()) return;
  // Window-modal and non-blocking: the event loop (and any live preview) keeps running.
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setObjectName(objectName);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

bool MainWindow::maybeSave() {
  RigDocument* doc = workspace_->document();
  if (!doc->isModified() || property("fcNeverAsk").toBool()) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved Rig"), tr("The rig has unsaved changes. Save them first?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  return doc->rigPath().isEmpty() ? saveRigDialog() : saveRig(doc->rigPath());
}

void MainWindow::newRig() {
  if (!avatar_ || !maybeSave()) return;
  workspace_->document()->setAvatar(avatar_, QString::fromStdString(avatar_->sourcePath.string()));
  retranslateUi();
}

bool MainWindow::saveRig(const QString& path) {
  RigDocument* doc = workspace_->document();
  if (!doc->hasAvatar()) return false;
  Rig r = doc->rig();
  r.mesh.path = rigMeshPathFor(doc->mesh().sourcePath, path.toStdString());  // relative when possible
  try {
    writeRig(r, path.toStdString());
  } catch (const std::exception& e) {
    showError(tr("Save Rig"), tr("Could not save %1: %2").arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what())),
              "rigSaveErrorBox");
    return false;
  }
  doc->setRigPath(QFileInfo(path).absoluteFilePath());
  doc->markSaved();
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
  retranslateUi();
  return true;
}

bool MainWindow::saveRigDialog() {
  QString suggestion = workspace_->document()->rigPath();
  if (suggestion.isEmpty() && avatar_)
    suggestion = QString::fromStdString(avatar_->sourcePath.parent_path().string() + "/" +
                                        avatar_->sourcePath.stem().string() + ".rig.json");
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Rig"), suggestion, tr("Rigs (*.json)"));
  return !path.isEmpty() && saveRig(path);
}

bool MainWindow::exportConfiguration(const QString& path) {
  RigDocument* doc = workspace_->document();
  if (!doc->hasAvatar()) return false;
  try {
    writeRig(doc->rig(), path.toStdString());  // absolute mesh path: the file stands on its own
  } catch (const std::exception& e) {
    showError(tr("Export Configuration"), QString::fromUtf8(e.what()), "rigSaveErrorBox");
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
  return true;
}

bool MainWindow::importConfiguration(const QString& path) {
  RigDocument* doc = workspace_->document();
  if (!doc->hasAvatar()) return false;
  try {
    Rig r = readRig(path.toStdString());
    checkRigMatchesMesh(r, doc->mesh());
    r.mesh = doc->rig().mesh;
    doc->importRig(r, tr("Import %1").arg(QFileInfo(path).fileName()));
  } catch (const std::exception& e) {
    const QString msg = tr("Could not import %1: %2").arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what()));
    emit rigFileFailed(path, msg);
    showError(tr("Import Configuration"), msg + "\n\n" + tr("The current rig is kept."), "rigLoadErrorBox");
    return false;
  }
  return true;
}

void MainWindow::onLoadFinished() {
  busy_->setVisible(false);
  const AvatarLoadResult r = watcher_.result();
  const bool isRig = !r.rigPath.isEmpty();
  if (!r.mesh) {
    if (isRig) {
      emit rigFileFailed(r.rigPath, r.error);
      showError(tr("Open Rig"), r.error + "\n\n" + tr("The open document is kept."), "rigLoadErrorBox");
    } else {
      emit avatarLoadFailed(r.path, r.error);
      showError(tr("Open Avatar"), r.error + "\n\n" + tr("The current avatar is kept."), "avatarLoadErrorBox");
    }
    return;
  }
  avatar_ = r.mesh;
  view_->setAvatar(*avatar_);
  workspace_->document()->setAvatar(avatar_, r.path);
  if (isRig) workspace_->document()->setRig(*r.rig, QFileInfo(r.rigPath).absoluteFilePath());
  RecentFiles().add(isRig ? r.rigPath : r.path);
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(isRig ? r.rigPath : r.path).fileName()), 4000);
  retranslateUi();
  if (isRig) emit rigLoaded(r.rigPath);
  emit avatarLoaded(r.path);
}

void MainWindow::updateStatus() {
  if (!avatar_) {
    meshLabel_->setText(tr("No avatar"));
    return;
  }
  meshLabel_->setText(tr("%1 vertices · %2 faces%3")
                          .arg(avatar_->vertexCount())
                          .arg(avatar_->faceCount())
                          .arg(avatar_->texturePath.empty() ? tr(" · untextured") : tr(" · textured")));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  e->accept();
}

void MainWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QMainWindow::changeEvent(e);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile() &&
      (isMeshFile(urls.first().toLocalFile()) || urls.first().toLocalFile().endsWith(".json", Qt::CaseInsensitive)))
    e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  const QString f = urls.first().toLocalFile();
  f.endsWith(".json", Qt::CaseInsensitive) ? openRig(f) : openAvatar(f);
  e->acceptProposedAction();
}

}  // namespace fc::ui
