#pragma once
// The question asked at launch when an earlier studio ended without saving: recover the
// autosaved rig, discard it, or decide later (it is offered again at the next launch).
#include <QMessageBox>

namespace fc::ui {

struct RecoverableRig;

class RecoveryDialog : public QMessageBox {
  Q_OBJECT
 public:
  enum Choice { Recover, Discard, Later };
  RecoveryDialog(const RecoverableRig& r, QWidget* parent);
  Choice choice() const;  // after finished(); closing the dialog counts as Later

 private:
  QAbstractButton* recover_;
  QAbstractButton* discard_;
  QAbstractButton* later_;
};

}  // namespace fc::ui
