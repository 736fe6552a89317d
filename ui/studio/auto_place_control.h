#pragma once
// "Auto-place" in the Correspondences dock (issue 19): core/autorig places every feature point
// on a worker thread (progress dialog, Cancel), the result is one undo step, and the table's
// status column shows each placed point's confidence, the low ones highlighted for the artist
// to check and the ones it could not place with the reason. A point the artist moves afterwards
// is theirs again (plain "assigned").
#include "core/autorig/auto_place.h"

#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <map>
#include <memory>

class QLabel;
class QProgressDialog;
class QPushButton;
class QTableWidget;

namespace fc::ui {

class RigDocument;

class AutoPlaceControl : public QWidget {
  Q_OBJECT
 public:
  // statusColumn: the column of `table` (one row per extended feature point) it annotates.
  AutoPlaceControl(RigDocument* doc, QTableWidget* table, int statusColumn, QWidget* parent = nullptr);
  ~AutoPlaceControl() override;

  QPushButton* button() const { return button_; }
  bool isRunning() const { return watcher_.isRunning(); }
  void start();    // what the button does
  void cancel();   // what the progress dialog's Cancel does
  // The last placement's point for a feature, if it placed or tried it.
  const PlacedPoint* placed(int feature) const;

 signals:
  void finished(bool applied, const QString& message);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Outcome {
    AutoPlacement placement;
    bool cancelled = false;
    QString error;
  };
  void onFinished();
  void decorate();
  void retranslateUi();

  RigDocument* doc_;
  QTableWidget* table_;
  int statusColumn_;
  QPushButton* button_;
  QLabel* summary_;
  QProgressDialog* dialog_ = nullptr;
  QFutureWatcher<Outcome> watcher_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::map<int, PlacedPoint> placed_;  // feature → the last placement's point
};

}  // namespace fc::ui
