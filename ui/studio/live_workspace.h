#pragma once
// LiveWorkspace: the Live dock (source view + controls) wired to a LiveSession and to the
// central view, which shows the avatar deformed and posed from the newest cloned frame. The
// rig stays editable while live: every rig change is handed to the running pipeline.
#include <QObject>

#include <memory>

class QDockWidget;
class QMainWindow;

namespace fc {
struct ClonedFrame;
}

namespace fc::ui {

class LivePanel;
class LiveSession;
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
  bool start();  // with the panel's source choice
  void stop();

 signals:
  void message(const QString& text, int timeoutMs);
  void errorOccurred(const QString& text);
  void statsText(const QString& text);  // "30.0 fps · 12 ms latency"

 private:
  void onFrame(const std::shared_ptr<const ClonedFrame>& f);
  void saveTake();
  void loadTake();
  bool eventFilter(QObject* o, QEvent* e) override;

  QMainWindow* window_;
  RigView* view_;
  RigDocument* doc_;
  LiveSession* session_;
  LivePanel* panel_;
  QDockWidget* dock_;
};

}  // namespace fc::ui
