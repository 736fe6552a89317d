#pragma once
// The Live workspace's controls (issue 8): source picker, start/stop, neutral calibration,
// re-detect, smoothing (One-Euro) and gain, mirror, recording and playback of takes, and the
// source view with the tracker overlay. The avatar itself is drawn in the central view.
#include "ui/studio/live_session.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace fc::ui {

class LiveSourceView;

class LivePanel : public QWidget {
  Q_OBJECT
 public:
  explicit LivePanel(QWidget* parent = nullptr);
  LiveSourceView* sourceView() const { return view_; }
  // The source chosen in the picker (file sources ask for a file when picked).
  LiveSourceChoice sourceChoice() const;
  void setSourceChoice(const LiveSourceChoice& c);  // for tests and remembered settings
  CloneSettings settings() const;
  void setRunning(bool running);
  void setRecording(bool on);
  void setReadout(const QString& text);
  // The line under the take buttons: "● REC 0:03.2 · 97 frames" (red), playback progress, the
  // file playing. Empty hides it.
  void setStatus(const QString& text, const QColor& colour = QColor());
  QLabel* statusLabel() const { return status_; }
  QLabel* readoutLabel() const { return readout_; }
  QPushButton* calibrateButton() const { return calibrate_; }
  QPushButton* playButton() const { return play_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* recordButton() const { return record_; }

 signals:
  void startRequested();
  void stopRequested();
  void calibrateRequested();
  void redetectRequested();
  void settingsChanged();
  void recordToggled(bool on);
  void playTakeRequested();
  void saveTakeRequested();
  void loadTakeRequested();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslateUi();
  void rebuildSources();
  void showChosenFile();  // the picked file's name in the source picker

  LiveSourceView* view_;
  QLabel* sourceLabel_;
  QComboBox* source_;
  QCheckBox* loop_;
  QString filePath_;
  QPushButton* start_;
  QPushButton* calibrate_;
  QPushButton* redetect_;
  QCheckBox* smoothing_;
  QLabel* cutoffLabel_;
  QDoubleSpinBox* cutoff_;
  QLabel* betaLabel_;
  QDoubleSpinBox* beta_;
  QLabel* gainLabel_;
  QSlider* gain_;
  QCheckBox* mirror_;
  QPushButton* record_;
  QPushButton* play_;
  QPushButton* saveTake_;
  QPushButton* loadTake_;
  QLabel* readout_;
  QLabel* status_;
  bool running_ = false;
};

}  // namespace fc::ui
