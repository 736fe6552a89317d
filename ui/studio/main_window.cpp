#include "ui/studio/main_window.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "ui/studio/avatar_view.h"
#include "ui/studio/language.h"
#include "ui/studio/recent_files.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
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

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setAcceptDrops(true);
  view_ = new AvatarView(this);
  view_->setObjectName("AvatarView");
  setCentralWidget(view_);

  meshLabel_ = new QLabel(this);
  busy_ = new QProgressBar(this);
  busy_->setRange(0, 0);
  busy_->setMaximumWidth(120);
  busy_->setVisible(false);
  statusBar()->addPermanentWidget(busy_);
  statusBar()->addPermanentWidget(meshLabel_);

  createActions();
  createMenus();
  retranslateUi();
  connect(&watcher_, &QFutureWatcher<AvatarLoadResult>::finished, this, &MainWindow::onLoadFinished);

  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) resize(1280, 800);
  restoreState(s.value("window/state").toByteArray());
}

MainWindow::~MainWindow() { watcher_.waitForFinished(); }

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
  fileMenu_->addAction(quitAct_);

  viewMenu_ = menuBar()->addMenu(QString());
  viewMenu_->addAction(resetCameraAct_);
  viewMenu_->addAction(wireframeAct_);

  settingsMenu_ = menuBar()->addMenu(QString());
  languageMenu_ = settingsMenu_->addMenu(QString());
  connect(languageMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildLanguageMenu);

  helpMenu_ = menuBar()->addMenu(QString());
  helpMenu_->addAction(aboutAct_);
  rebuildRecentMenu();
  rebuildLanguageMenu();
}

void MainWindow::retranslateUi() {
  setWindowTitle(avatar_ ? tr("%1 — Face Cloner Studio").arg(QFileInfo(pendingPath_).fileName())
                         : tr("Face Cloner Studio"));
  fileMenu_->setTitle(tr("&File"));
  openAct_->setText(tr("&Open Avatar…"));
  openAct_->setStatusTip(tr("Open a mesh: OBJ (with MTL texture), PLY, OFF, STL or OM"));
  builtinMenu_->setTitle(tr("Open &Built-in Avatar"));
  astronautAct_->setText(tr("&Astronaut Face (default)"));
  suzanneAct_->setText(tr("&Suzanne (monkey head)"));
  recentMenu_->setTitle(tr("Open &Recent"));
  quitAct_->setText(tr("&Quit"));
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
    connect(a, &QAction::triggered, this, [this, f] { openAvatar(f); });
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
  const std::string ext = "." + QFileInfo(path).suffix().toLower().toStdString();
  for (const auto& e : supportedMeshExtensions())
    if (e == ext) return true;
  return false;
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

void MainWindow::openAvatar(const QString& path) {
  if (watcher_.isRunning()) {
    statusBar()->showMessage(tr("Still loading %1…").arg(QFileInfo(pendingPath_).fileName()), 3000);
    return;
  }
  pendingPath_ = path;
  busy_->setVisible(true);
  statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  watcher_.setFuture(QtConcurrent::run(loadInBackground, path));
}

void MainWindow::onLoadFinished() {
  busy_->setVisible(false);
  const AvatarLoadResult r = watcher_.result();
  if (!r.mesh) {
    statusBar()->showMessage(r.error, 8000);
    emit avatarLoadFailed(r.path, r.error);
    if (isVisible()) {
      // Window-modal and non-blocking: the event loop (and any live preview) keeps running.
      auto* box = new QMessageBox(QMessageBox::Warning, tr("Open Avatar"),
                                  r.error + "\n\n" + tr("The current avatar is kept."), QMessageBox::Ok, this);
      box->setObjectName("avatarLoadErrorBox");
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    }
    return;
  }
  avatar_ = r.mesh;
  view_->setAvatar(*avatar_);
  RecentFiles().add(r.path);
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(r.path).fileName()), 4000);
  retranslateUi();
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
  if (!urls.isEmpty() && urls.first().isLocalFile() && isMeshFile(urls.first().toLocalFile()))
    e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  openAvatar(urls.first().toLocalFile());
  e->acceptProposedAction();
}

}  // namespace fc::ui
