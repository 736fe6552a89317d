#pragma once
// The studio's main window: menus, the central AvatarView, status bar, drag-and-drop of
// mesh files, remembered geometry and recent files. Later workspaces (rig authoring, live
// preview) dock into it.
#include "core/mesh/avatar_mesh.h"

#include <QFutureWatcher>
#include <QMainWindow>

#include <memory>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;

namespace fc::ui {

class AvatarView;

// Result of loading a mesh off the GUI thread: a mesh or a message for people.
struct AvatarLoadResult {
  std::shared_ptr<AvatarMesh> mesh;
  QString error;
  QString path;
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  AvatarView* avatarView() const { return view_; }
  const AvatarMesh* avatar() const { return avatar_.get(); }
  bool isLoading() const { return watcher_.isRunning(); }

 public slots:
  // Load in the background; the current avatar stays until the new one is ready.
  void openAvatar(const QString& path);
  void openAvatarDialog();

 signals:
  void avatarLoaded(const QString& path);
  void avatarLoadFailed(const QString& path, const QString& message);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void changeEvent(QEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createActions();
  void createMenus();
  void retranslateUi();
  void rebuildRecentMenu();
  void rebuildLanguageMenu();
  void onLoadFinished();
  void updateStatus();
  static bool isMeshFile(const QString& path);

  AvatarView* view_ = nullptr;
  std::shared_ptr<AvatarMesh> avatar_;
  QFutureWatcher<AvatarLoadResult> watcher_;
  QString pendingPath_;

  QMenu* fileMenu_ = nullptr;
  QMenu* builtinMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* settingsMenu_ = nullptr;
  QMenu* languageMenu_ = nullptr;
  QMenu* helpMenu_ = nullptr;
  QAction* openAct_ = nullptr;
  QAction* astronautAct_ = nullptr;
  QAction* suzanneAct_ = nullptr;
  QAction* quitAct_ = nullptr;
  QAction* resetCameraAct_ = nullptr;
  QAction* wireframeAct_ = nullptr;
  QAction* aboutAct_ = nullptr;
  QLabel* meshLabel_ = nullptr;
  QProgressBar* busy_ = nullptr;
};

}  // namespace fc::ui
