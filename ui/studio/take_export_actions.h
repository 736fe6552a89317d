#pragma once
// Where the studio's takes leave it (issue 18): File ▸ Export Take As… (glTF .glb, PC2 + OBJ,
// BVH, ARKit CSV; core/export writes them, atomically, on a worker with a progress dialog
// whose Cancel keeps any file from appearing) and Live ▸ Stream to VMC Receiver (every shown
// frame's head rotation and ARKit weights over OSC/UDP, core/export's VmcSender, which never
// blocks; host and port in the settings, Live ▸ VMC Receiver… to change them; a status-bar
// indicator while streaming). The ARKit weights use the calibration saved beside the rig
// (facecloner export calibrate) when there is one.
#include <QObject>
#include <QString>

#include <memory>

class QAction;
class QLabel;
class QMainWindow;

namespace fc {
struct ClonedFrame;
class VmcSender;
struct ArkitCalibration;
}  // namespace fc

namespace fc::ui {

class LiveSession;
class RigDocument;

class TakeExportActions : public QObject {
  Q_OBJECT
 public:
  TakeExportActions(QMainWindow* window, LiveSession* session, RigDocument* doc);
  ~TakeExportActions() override;

  QAction* exportAction() const { return exportAct_; }
  QAction* streamAction() const { return streamAct_; }
  QAction* receiverAction() const { return receiverAct_; }
  bool streaming() const { return bool(sender_); }
  // The host:port streamed to (from the settings, default 127.0.0.1:39539).
  static QString vmcTarget();
  static void setVmcTarget(const QString& target);

  void onFrame(const ClonedFrame& f);  // streams it when streaming is on
  void retranslate();
  // Writes the session's take in the format the file name's extension names (.glb, .pc2,
  // .bvh, .csv); the dialog-free half of Export Take As…, for tests. Throws with the reason.
  void exportTo(const QString& path);

 signals:
  void message(const QString& text, int timeoutMs);
  void errorOccurred(const QString& text);

 private:
  void exportTake();
  void setStreaming(bool on);
  void chooseReceiver();
  ArkitCalibration calibration() const;

  QMainWindow* window_;
  LiveSession* session_;
  RigDocument* doc_;
  QAction* exportAct_;
  QAction* streamAct_;
  QAction* receiverAct_;
  QLabel* indicator_;
  std::unique_ptr<VmcSender> sender_;
  std::unique_ptr<ArkitCalibration> calibration_;
};

}  // namespace fc::ui
