#pragma once
// The studio's main window: menus, the central AvatarView, status bar, drag-and-drop of
// mesh files, remembered geometry and recent files. Later workspaces (rig authoring, live
// preview) dock into it.
#include "core/mesh/avatar_mesh.h"
#include "core/rig/rig.h"
#include "ui/studio/avatar_loader.h"

#include <QMainWindow>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QMenu;

namespace fc::ui {

class AvatarView;
class RigView;
class RigWorkspace;
class LiveWorkspace;
class RigAutosave;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  AvatarView* avatarView() const;
  RigView* rigView() const { return view_; }
  RigWorkspace* rigWorkspace() const { return workspace_; }
  LiveWorkspace* liveWorkspace() const { return live_; }
  const AvatarMesh* avatar() const { return avatar_.get(); }
  bool isLoading() const { return loader_->isRunning(); }
  AvatarLoader* loader() const { return loader_; }
  RigAutosave* autosave() const { return autosave_; }
  // GUI-thread cost of the last open, after the worker: the view's copy of the mesh (VTK
  // polydata) and the document (rig, deformer weights, colours, panels). Figures for docs/reliability.md.
  struct InstallTimes {
    double viewMs = 0, documentMs = 0;
  };
  InstallTimes lastInstallTimes() const { return installTimes_; }

  // At launch: if an earlier studio left an autosave (it crashed), ask whether to recover it
  // (RecoveryDialog, window-modal, non-blocking). `otherwise` runs when there is nothing to
  // recover or the user declines, e.g. to open the default avatar; also when the recovery's
  // load is cancelled or fails, so the studio never sits there without an avatar.
  void offerRecovery(std::function<void()> otherwise);

 public slots:
  // Load in the background; the current avatar stays until the new one is ready.
  void openAvatar(const QString& path);
  void openAvatarDialog();
  // Rig files (core/rig JSON). Errors are shown and the open document is kept.
  void openRig(const QString& path);
  bool saveRig(const QString& path);   // atomic; returns false (and says why) on failure
  bool saveRigDialog();                // Save As
  bool exportConfiguration(const QString& path);
  bool importConfiguration(const QString& path);
  void newRig();                       // re-seed from the avatar's landmarks

 signals:
  void avatarLoaded(const QString& path);
  void avatarLoadFailed(const QString& path, const QString& message);
  void rigLoaded(const QString& path);
  void rigFileFailed(const QString& path, const QString& message);
  void loadCancelled(const QString& path);
  void rigRecovered(const QString& autosaveFile);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void changeEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createActions();
  void createMenus();
  void retranslateUi();
  void rebuildRecentMenu();
  void rebuildLanguageMenu();
  void onLoadFinished(const AvatarLoadResult& r);
  void rebuildAutosaveMenu();
  void updateStatus();
  void keepViewWide();
  static bool isMeshFile(const QString& path);
  bool maybeSave();                    // ask before losing rig edits; false = cancelled
  void showError(const QString& title, const QString& text, const char* objectName);
  void startLoad(const QString& what, AvatarLoader::Job job);

  RigView* view_ = nullptr;
  RigWorkspace* workspace_ = nullptr;
  LiveWorkspace* live_ = nullptr;
  QLabel* liveStats_ = nullptr;
  std::shared_ptr<AvatarMesh> avatar_;
  AvatarLoader* loader_ = nullptr;
  InstallTimes installTimes_;
  RigAutosave* autosave_ = nullptr;
  QString pendingPath_;
  std::function<void()> recoveryFallback_;  // offerRecovery's `otherwise` while its Recover load runs
  void runRecoveryFallback();

  QMenu* fileMenu_ = nullptr;
  QMenu* builtinMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QMenu* settingsMenu_ = nullptr;
  QMenu* languageMenu_ = nullptr;
  QMenu* autosaveMenu_ = nullptr;
  QMenu* helpMenu_ = nullptr;
  QAction* openAct_ = nullptr;
  QAction* astronautAct_ = nullptr;
  QAction* suzanneAct_ = nullptr;
  QAction* quitAct_ = nullptr;
  QAction* newRigAct_ = nullptr;
  QAction* openRigAct_ = nullptr;
  QAction* saveRigAct_ = nullptr;
  QAction* saveRigAsAct_ = nullptr;
  QAction* exportAct_ = nullptr;
  QAction* importAct_ = nullptr;
  QAction* undoAct_ = nullptr;
  QAction* redoAct_ = nullptr;
  QAction* resetCameraAct_ = nullptr;
  QAction* wireframeAct_ = nullptr;
  QAction* aboutAct_ = nullptr;
  QAction* shortcutsAct_ = nullptr;
  QMenu* liveMenu_ = nullptr;
  QLabel* meshLabel_ = nullptr;
};

}  // namespace fc::ui
