#include "ui/studio/main_window.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/check_rig.h"
#include "core/rig/rig_error.h"
#include "core/rig/rig_io.h"
#include "ui/studio/autosave_store.h"
#include "ui/studio/avatar_view.h"
#include "ui/studio/file_backup.h"
#include "ui/studio/recovery_dialog.h"
#include "ui/studio/rig_autosave.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/rig_view.h"
#include "ui/studio/rig_workspace.h"
#include "ui/studio/language.h"
#include "ui/studio/live_workspace.h"
#include "ui/studio/take_export_actions.h"
#include "ui/studio/recent_files.h"
#include "ui/studio/shortcuts_dialog.h"
#include "ui/studio/studio_files.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <filesystem>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QLocale>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QScrollArea>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

namespace fc::ui {
namespace {

double msSince(const QElapsedTimer& t) { return t.nsecsElapsed() / 1e6; }

// The last step of both loads: the rig's RBF weights, N × K Gaussians (seconds at millions of
// vertices), so that the GUI thread only installs them. An error is not the load's: the
// document opens and the workspace says why the test pose is off when the rig changes.
void prepareDeformer(AvatarLoadResult& r, const LoadControl& control, const QString& file) {
  QElapsedTimer t;
  t.start();
  control.report(QCoreApplication::translate("fc::ui::MainWindow", "Preparing the deformation of %1…").arg(file), -1);
  r.deformer = RigWorkspace::makeDeformer(*r.rest, *r.rig, nullptr);
  r.deformerMs = msSince(t);
}

// Read the mesh, then make its fresh rig (hash, landmarks, K-means) on the same worker: for a
// multi-million-vertex mesh the K-means alone takes seconds and must not run on the GUI thread.
AvatarLoadResult loadInBackground(const QString& path, const LoadControl& control) {
  AvatarLoadResult r;
  r.path = path;
  QElapsedTimer t;
  t.start();
  try {
    r.mesh = std::make_shared<AvatarMesh>(loadAvatarMesh(path.toStdString()));
  } catch (const MeshError& e) {
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open %1: %2.")
                  .arg(QFileInfo(path).fileName(), QString::fromUtf8(toString(e.code())));
    return r;
  } catch (const std::exception& e) {
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open %1: %2")
                  .arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what()));
    return r;
  }
  r.loadMs = msSince(t);
  if (control.cancelled()) {
    r.cancelled = true;
    return r;
  }
  t.restart();
  const QString file = QFileInfo(path).fileName();
  control.report(QCoreApplication::translate("fc::ui::MainWindow", "Preparing the view of %1…").arg(file), -1);
  r.view = PreparedAvatar::make(*r.mesh);
  r.viewMs = msSince(t);
  if (control.cancelled()) {
    r.cancelled = true;
    return r;
  }
  t.restart();
  const QString stage = QCoreApplication::translate("fc::ui::MainWindow", "Clustering %1…").arg(file);
  control.report(stage, 0);
  auto rig = std::make_shared<Rig>();
  r.rest = std::make_shared<const Positions>(r.mesh->positions());
  const bool done = RigDocument::freshRig(*r.mesh, *r.rest, path, rig.get(), &r.warning,
                                          [&](double f) { control.report(stage, f); }, control.cancel);
  r.prepareMs = msSince(t);
  if (!done) {
    r.cancelled = true;
    return r;
  }
  r.rig = rig;
  prepareDeformer(r, control, file);
  return r;
}

AvatarLoadResult loadRigInBackground(const QString& rigPath, const LoadControl& control) {
  AvatarLoadResult r;
  r.rigPath = rigPath;
  QElapsedTimer t;
  t.start();
  try {
    auto rig = std::make_shared<Rig>(readRig(rigPath.toStdString()));
    const auto meshPath = resolveRigMeshPath(*rig, rigPath.toStdString());
    control.report(QCoreApplication::translate("fc::ui::MainWindow", "Reading %1…")
                       .arg(QString::fromStdString(meshPath.filename().string())), -1);
    r.mesh = std::make_shared<AvatarMesh>(loadRigMesh(*rig, rigPath.toStdString()));
    rig->mesh.path = std::filesystem::absolute(meshPath).string();  // the document keeps absolute paths
    rig->mesh.absolutePath.clear();
    r.path = QString::fromStdString(rig->mesh.path);
    r.rig = rig;
    QElapsedTimer v;
    v.start();
    r.view = PreparedAvatar::make(*r.mesh);
    r.viewMs = msSince(v);
    r.rest = std::make_shared<const Positions>(r.mesh->positions());
    prepareDeformer(r, control, QString::fromStdString(meshPath.filename().string()));
  } catch (const std::exception& e) {
    r.mesh.reset();
    r.error = QCoreApplication::translate("fc::ui::MainWindow", "Could not open the rig %1: %2")
                  .arg(QFileInfo(rigPath).fileName(), QString::fromUtf8(e.what()));
  }
  r.loadMs = msSince(t);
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
  connect(live_, &LiveWorkspace::liveChanged, workspace_, &RigWorkspace::setLive);
  for (QDockWidget* d : workspace_->docks())
    if (d->objectName() == "widthDock") tabifyDockWidget(d, live_->dock());
  connect(live_, &LiveWorkspace::message, this, [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); });
  connect(live_, &LiveWorkspace::errorOccurred, this, [this](const QString& m) { showError(tr("Live"), m, "liveErrorBox"); });

  meshLabel_ = new QLabel(this);
  meshLabel_->setObjectName("meshLabel");
  liveStats_ = new QLabel(this);
  liveStats_->setObjectName("liveStatsLabel");
  statusBar()->addPermanentWidget(liveStats_);
  statusBar()->addPermanentWidget(meshLabel_);

  loader_ = new AvatarLoader(this);
  connect(loader_, &AvatarLoader::finished, this, &MainWindow::onLoadFinished);
  connect(loader_, &AvatarLoader::cancelled, this, [this](const QString& what) {
    statusBar()->showMessage(tr("Opening %1 cancelled; the current avatar is kept.").arg(QFileInfo(what).fileName()), 6000);
    emit loadCancelled(what);
    runRecoveryFallback();  // a cancelled recovery goes on with the usual start
  });
  autosave_ = new RigAutosave(workspace_->document(), this);
  connect(autosave_, &RigAutosave::failed, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(autosave_, &RigAutosave::written, this, [this](const QString&, double ms) {
    statusBar()->showMessage(tr("Autosaved (%1 ms)").arg(ms, 0, 'f', 0), 2000);
  });

  // Every dock scrolls its panel instead of insisting on its width, so the docks can give
  // way to the 3D view in a small window (keepViewWide).
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    auto* scroll = new QScrollArea(d);
    scroll->setObjectName(d->objectName() + "Scroll");
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(d->widget());
    d->setWidget(scroll);
  }

  createActions();
  createMenus();
  connect(live_, &LiveWorkspace::statsText, liveStats_, &QLabel::setText);
  retranslateUi();
  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) {
    resize(1400, 860);
    resizeDocks(workspace_->docks(), {360, 420, 420}, Qt::Horizontal);
  }
  restoreState(s.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
  // The rig document (inside the workspace) is destroyed before this window's other children,
  // and its undo stack announces its clearing on the way out: the autosave must not hear that
  // (it would ask a half-destroyed document whether it is modified).
  delete autosave_;
  autosave_ = nullptr;
}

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
  saveRigAsAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));  // QKeySequence::SaveAs is empty on plain X11
  connect(saveRigAsAct_, &QAction::triggered, this, &MainWindow::saveRigDialog);
  exportAct_ = new QAction(this);
  exportAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(exportAct_, &QAction::triggered, this, [this] {
    const QString suggestion =
        avatar_ ? suggestedFileFor(QString::fromStdString(avatar_->sourcePath.string()), "configurations", ".config.json") : QString();
    QString path = QFileDialog::getSaveFileName(this, tr("Export Configuration (a copy; the open rig stays as it is)"),
                                                suggestion, tr("Rig configuration (*.config.json *.json)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".config.json";
    rememberStudioFileFolder("configurations", path);
    exportConfiguration(path);
  });
  importAct_ = new QAction(this);
  importAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  connect(importAct_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Configuration"), studioFileFolder("configurations"),
                                                      tr("Rig configuration (*.config.json *.json)"));
    if (!path.isEmpty()) importConfiguration(path);
  });
  undoAct_ = workspace_->document()->undoStack()->createUndoAction(this);
  undoAct_->setObjectName("undoAction");
  undoAct_->setShortcut(QKeySequence::Undo);
  redoAct_ = workspace_->document()->undoStack()->createRedoAction(this);
  redoAct_->setObjectName("redoAction");
  // The platform's Redo keys plus Ctrl+Y, each once: the same key twice on one action is an
  // "ambiguous shortcut" and does nothing.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& k : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
    if (!redoKeys.contains(k)) redoKeys << k;
  redoAct_->setShortcuts(redoKeys);

  resetCameraAct_ = new QAction(this);
  resetCameraAct_->setObjectName("resetCameraAction");
  resetCameraAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(resetCameraAct_, &QAction::triggered, view_, &AvatarView::resetCamera);
  wireframeAct_ = new QAction(this);
  wireframeAct_->setCheckable(true);
  wireframeAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
  connect(wireframeAct_, &QAction::toggled, view_, &AvatarView::setWireframe);

  shortcutsAct_ = new QAction(this);
  shortcutsAct_->setObjectName("shortcutsAction");
  shortcutsAct_->setShortcut(QKeySequence::HelpContents);
  connect(shortcutsAct_, &QAction::triggered, this, [this] {
    auto* d = new ShortcutsDialog(this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->open();
  });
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
  fileMenu_->addAction(live_->exporter()->exportAction());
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
  autosaveMenu_ = settingsMenu_->addMenu(QString());
  autosaveMenu_->setObjectName("autosaveMenu");
  connect(autosaveMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildAutosaveMenu);

  liveMenu_ = menuBar()->addMenu(QString());
  liveMenu_->addActions(live_->actions());
  liveMenu_->addSeparator();
  liveMenu_->addAction(live_->exporter()->streamAction());
  liveMenu_->addAction(live_->exporter()->receiverAction());

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(shortcutsAct_);
  helpMenu_->addAction(aboutAct_);
  rebuildRecentMenu();
  rebuildLanguageMenu();
  rebuildAutosaveMenu();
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
  saveRigAct_->setStatusTip(tr("Save the rig you are editing (its file becomes this window's document; reopen it with Open Rig)"));
  saveRigAsAct_->setText(tr("Save Rig &As…"));
  saveRigAsAct_->setStatusTip(saveRigAct_->statusTip());
  exportAct_->setText(tr("&Export Configuration…"));
  exportAct_->setStatusTip(tr("Write a copy of the correspondences, clusters and widths, to import onto another copy of this "
                              "avatar; the open rig and its file name stay as they are"));
  importAct_->setText(tr("&Import Configuration…"));
  importAct_->setStatusTip(tr("Apply an exported configuration to this avatar (one undo step); the avatar stays"));
  editMenu_->setTitle(tr("&Edit"));
  undoAct_->setText(tr("&Undo"));
  redoAct_->setText(tr("&Redo"));
  viewMenu_->setTitle(tr("&View"));
  resetCameraAct_->setText(tr("&Reset Camera"));
  wireframeAct_->setText(tr("&Wireframe"));
  settingsMenu_->setTitle(tr("&Settings"));
  languageMenu_->setTitle(tr("&Language"));
  autosaveMenu_->setTitle(tr("&Autosave"));
  autosaveMenu_->setToolTipsVisible(true);
  helpMenu_->setTitle(tr("&Help"));
  aboutAct_->setText(tr("&About Face Cloner Studio"));
  shortcutsAct_->setText(tr("&Keyboard Shortcuts"));
  liveMenu_->setTitle(tr("&Live"));
  rebuildLanguageMenu();
  rebuildAutosaveMenu();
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

void MainWindow::rebuildAutosaveMenu() {
  autosaveMenu_->clear();
  auto* group = new QActionGroup(autosaveMenu_);
  const int current = autosave_->intervalSeconds();
  for (int seconds : {10, 30, 60, 300, 0}) {
    const QString text = seconds == 0 ? tr("&Off") : seconds < 60 ? tr("Every %n second(s)", nullptr, seconds)
                                                                   : tr("Every %n minute(s)", nullptr, seconds / 60);
    QAction* a = autosaveMenu_->addAction(text);
    a->setObjectName(QStringLiteral("autosave%1Action").arg(seconds));
    a->setCheckable(true);
    a->setChecked(seconds == current);
    a->setToolTip(tr("How long after a change the open rig is copied to %1 for recovery after a crash")
                      .arg(QDir::toNativeSeparators(autosaveFolder())));
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, seconds] {
      RigAutosave::saveIntervalSeconds(seconds);
      autosave_->setIntervalSeconds(seconds);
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

void MainWindow::startLoad(const QString& what, AvatarLoader::Job job) {
  if (!loader_->start(what, std::move(job))) {
    statusBar()->showMessage(tr("Still loading %1…").arg(QFileInfo(loader_->pendingPath()).fileName()), 3000);
    return;
  }
  // No animated bar in the status bar: with a QOpenGLWidget in the window every frame of it
  // recomposes the whole window (≈100 ms each on a software GL); AvatarLoader's dialog is its own window.
  statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(what).fileName()));
}

void MainWindow::openAvatar(const QString& path) {
  if (!maybeSave()) return;
  startLoad(path, [path](const LoadControl& c) { return loadInBackground(path, c); });
}

void MainWindow::openRig(const QString& path) {
  if (!maybeSave()) return;
  startLoad(path, [path](const LoadControl& c) { return loadRigInBackground(path, c); });
}

void MainWindow::offerRecovery(std::function<void()> otherwise) {
  const QList<RecoverableRig> found = findRecoverableRigs();
  if (found.isEmpty()) {
    if (otherwise) otherwise();
    return;
  }
  // The newest; older ones (several crashed studios) are offered at later launches.
  auto r = std::make_shared<RecoverableRig>(found.first());
  auto* box = new RecoveryDialog(*r, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  connect(box, &QMessageBox::finished, this, [this, box, r, otherwise] {
    switch (box->choice()) {
      case RecoveryDialog::Recover: {
        const QString file = r->rigFile;
        recoveryFallback_ = otherwise;
        startLoad(file, [file, r](const LoadControl& c) {
          AvatarLoadResult res = loadRigInBackground(file, c);
          res.recovery = r;  // holds the claim until the document has it
          return res;
        });
        return;
      }
      case RecoveryDialog::Discard:
        discardRecoverable(*r);
        break;
      case RecoveryDialog::Later:
        break;
    }
    r->claim.reset();  // release the lock: Later offers it again at the next launch
    if (otherwise) otherwise();
  });
  box->open();
}

void MainWindow::runRecoveryFallback() {
  if (!recoveryFallback_) return;
  auto fallback = std::move(recoveryFallback_);
  recoveryFallback_ = nullptr;
  fallback();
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
  const int placed = workspace_->document()->rig().featureCount();
  statusBar()->showMessage(placed > 0 ? tr("New rig: %n feature point(s) placed from the avatar's landmarks.", nullptr, placed)
                                      : tr("New rig: this avatar has no landmarks, so no point is placed yet — "
                                           "select a point in Correspondences and click the face."),
                           10000);
}

bool MainWindow::saveRig(const QString& path) {
  RigDocument* doc = workspace_->document();
  if (!doc->hasAvatar()) return false;
  Rig r = doc->rig();
  // Both: relative (rig and mesh moved together) and absolute (the rig alone moved).
  r.mesh.path = rigMeshPathFor(doc->mesh().sourcePath, path.toStdString());
  r.mesh.absolutePath = std::filesystem::absolute(doc->mesh().sourcePath).lexically_normal().string();
  QString backupError;
  if (!backupExistingFile(path, &backupError)) {
    showError(tr("Save Rig"), tr("Could not save %1: %2. The file was not changed.").arg(QFileInfo(path).fileName(), backupError),
              "rigSaveErrorBox");
    return false;
  }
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
    suggestion = suggestedFileFor(QString::fromStdString(avatar_->sourcePath.string()), "rigs", ".rig.json");
  QString path = QFileDialog::getSaveFileName(this, tr("Save Rig"), suggestion, tr("Rigs (*.rig.json *.json)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".rig.json";
  rememberStudioFileFolder("rigs", path);
  return saveRig(path);
}

bool MainWindow::exportConfiguration(const QString& path) {
  RigDocument* doc = workspace_->document();
  if (!doc->hasAvatar()) return false;
  QString backupError;
  if (!backupExistingFile(path, &backupError)) {
    showError(tr("Export Configuration"), tr("Could not export to %1: %2. The file was not changed.")
                  .arg(QFileInfo(path).fileName(), backupError), "rigSaveErrorBox");
    return false;
  }
  try {
    Rig r = doc->rig();
    r.mesh.absolutePath = std::filesystem::absolute(doc->mesh().sourcePath).lexically_normal().string();
    writeRig(r, path.toStdString());  // absolute mesh path: the file stands on its own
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

void MainWindow::onLoadFinished(const AvatarLoadResult& r) {
  const bool isRig = !r.rigPath.isEmpty();
  if (r.cancelled) return;  // the loader was cancelled after the job looked at the flag
  if (!r.mesh) {
    if (isRig) {
      emit rigFileFailed(r.rigPath, r.error);
      showError(r.recovery ? tr("Recover Unsaved Rig") : tr("Open Rig"), r.error + "\n\n" + tr("The open document is kept."),
                "rigLoadErrorBox");
    } else {
      emit avatarLoadFailed(r.path, r.error);
      showError(tr("Open Avatar"), r.error + "\n\n" + tr("The current avatar is kept."), "avatarLoadErrorBox");
    }
    // A failed recovery keeps its autosave (the claim ends with r): offered again next time;
    // meanwhile the usual start goes on.
    if (r.recovery) runRecoveryFallback();
    return;
  }
  recoveryFallback_ = nullptr;  // recovered: the usual start is not wanted
  avatar_ = r.mesh;
  pendingPath_ = r.path;
  QElapsedTimer install;
  install.start();
  if (r.view) view_->setAvatar(*avatar_, std::move(*r.view));
  else view_->setAvatar(*avatar_);
  installTimes_.viewMs = msSince(install);
  install.restart();
  RigDocument* doc = workspace_->document();
  if (r.deformer) workspace_->adoptDeformer(r.deformer, *r.rig);
  if (r.recovery) {
    // The autosave's rig, under the name of the file it was edited from (if any), unsaved.
    doc->setAvatar(avatar_, *r.rig, r.recovery->originalRigPath, r.rest);
    doc->markModified();
    autosave_->adopt(*r.recovery);
  } else {
    doc->setAvatar(avatar_, *r.rig, isRig ? QFileInfo(r.rigPath).absoluteFilePath() : QString(), r.rest);
    RecentFiles().add(isRig ? r.rigPath : r.path);
  }
  installTimes_.documentMs = msSince(install);
  if (!r.warning.isEmpty()) statusBar()->showMessage(r.warning, 8000);
  else if (r.recovery)
    statusBar()->showMessage(tr("Recovered the rig autosaved at %1; save it to keep it.")
                                 .arg(QLocale().toString(r.recovery->savedAt, QLocale::ShortFormat)), 8000);
  else statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(isRig ? r.rigPath : r.path).fileName()), 4000);
  retranslateUi();
  if (r.recovery) emit rigRecovered(r.rigPath);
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
  // A big mesh is drawn through a decimated preview (display_proxy.h): say so, and that
  // editing and deformation still use every vertex.
  if (view_->isPreview())
    meshLabel_->setText(meshLabel_->text() + tr(" · showing a %1-triangle preview of %2 triangles")
                                                 .arg(QLocale().toString(view_->drawnTriangles()),
                                                      QLocale().toString(view_->fullTriangles())));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  autosave_->finish();  // a clean close: nothing left to recover
  e->accept();
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  QTimer::singleShot(0, this, &MainWindow::keepViewWide);  // once the new layout has settled
}

void MainWindow::keepViewWide() {
  // The view keeps at least half the width: when the docks take more, each side gets its
  // share of the other half (left ≈ 40 %, right ≈ 60 %: the right holds the Live preview).
  if (view_->width() * 2 >= width()) return;
  QList<QDockWidget*> left, right;
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    if (!d->isVisible() || d->isFloating()) continue;
    const Qt::DockWidgetArea a = dockWidgetArea(d);
    if (a == Qt::LeftDockWidgetArea) left << d;
    else if (a == Qt::RightDockWidgetArea) right << d;
  }
  const int budget = width() / 2 - 12;
  QList<QDockWidget*> docks;
  QList<int> sizes;
  for (QDockWidget* d : left) docks << d, sizes << (right.isEmpty() ? budget : budget * 40 / 100);
  for (QDockWidget* d : right) docks << d, sizes << (left.isEmpty() ? budget : budget * 60 / 100);
  if (!docks.isEmpty()) resizeDocks(docks, sizes, Qt::Horizontal);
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
