#pragma once
// LiveWorkspace: the Live dock (source view + controls) wired to a LiveSession and to the
// central view, which shows the avatar deformed and posed from the newest cloned frame. The
// rig stays editable while live: every rig change is handed to the running pipeline.
#include <QElapsedTimer>
#include <QList>
#include <QObject>
#include <QTimer>

#include <memory>

class QAction;
class QDockWidget;
class QMainWindow;

namespace fc {
struct ClonedFrame;
}

namespace fc::ui {

class LivePanel;
class LiveSession;
class TakeExportActions;
class RigDocument;
class RigView;

class LiveWorkspace : public QObject {
  Q_OBJECT
 public:
  LiveWorkspace(QMainWindow* window, RigView* view, RigDocument* doc);
  ~LiveWorkspace() override;

  LiveSession* session() const { return session_; }
  LivePanel* panel() const { return panel_; }
  QDockWidget* dock() const { return dock_; }
  // File ▸ Export Take As… and Live ▸ Stream to VMC Receiver (take_export_actions.h).
  TakeExportActions* exporter() const { return exporter_; }
  bool start();  // with the panel's source choice
  void stop();
  // Start/Stop (F5), Calibrate (F6), Record (F7): window actions, so the keys work wherever
  // the focus is and whether or not the Live dock is the visible tab.
  QList<QAction*> actions() const { return {startAct_, calibrateAct_, recordAct_}; }
  // The take file name to suggest, and the path with ".take.json" added when it has no such ending.
  static QString suggestedTakeName();
  static QString withTakeSuffix(const QString& path);

 signals:
  void message(const QString& text, int timeoutMs);
  void errorOccurred(const QString& text);
  void statsText(const QString& text);  // "30.0 fps · 12 ms latency"
  // The central view shows the live avatar (true) or the rig being authored (false): the
  // rig workspace hides markers and its colour modes while live and brings them back after.
  void liveChanged(bool live);

 private:
  void onFrame(const std::shared_ptr<const ClonedFrame>& f);
  void saveTake();
  void loadTake();
  bool eventFilter(QObject* o, QEvent* e) override;
  void retranslate();
  void backToAuthoring(const QString& note);  // the view and the panel after live or playback ended
  void updateStatusLine();                      // REC / playback / file line, ticked by statusTick_

  QMainWindow* window_;
  RigView* view_;
  RigDocument* doc_;
  LiveSession* session_;
  LivePanel* panel_;
  TakeExportActions* exporter_;
  QDockWidget* dock_;
  QAction* startAct_;
  QAction* calibrateAct_;
  QAction* recordAct_;
  QTimer statusTick_;
  QElapsedTimer recordClock_;
  int playbackTotal_ = 0, playbackShown_ = 0;
};

}  // namespace fc::ui
