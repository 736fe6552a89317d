#include "ui/studio/recovery_dialog.h"

#include "ui/studio/autosave_store.h"

#include <QFileInfo>
#include <QLocale>
#include <QPushButton>

namespace fc::ui {

RecoveryDialog::RecoveryDialog(const RecoverableRig& r, QWidget* parent) : QMessageBox(parent) {
  setObjectName("recoveryDialog");
  setIcon(QMessageBox::Warning);
  setWindowTitle(tr("Recover Unsaved Rig"));
  setText(tr("<b>Face Cloner Studio did not close normally.</b><br>"
             "A rig with changes that were never saved was kept automatically."));
  const QString rigName = r.originalRigPath.isEmpty() ? tr("a new rig (never saved)") : QFileInfo(r.originalRigPath).fileName();
  const QString avatar = r.meshPath.isEmpty() ? tr("unknown") : QFileInfo(r.meshPath).fileName();
  setInformativeText(tr("Rig: %1\nAvatar: %2\nLast autosave: %3\n\n"
                        "Recover opens it with its changes; it stays unsaved until you save it.\n"
                        "Discard deletes the autosave. Later asks again at the next start.")
                         .arg(rigName, avatar, QLocale().toString(r.savedAt, QLocale::ShortFormat)));
  recover_ = addButton(tr("&Recover"), QMessageBox::AcceptRole);
  discard_ = addButton(tr("&Discard"), QMessageBox::DestructiveRole);
  later_ = addButton(tr("&Later"), QMessageBox::RejectRole);
  recover_->setObjectName("recoverButton");
  discard_->setObjectName("discardButton");
  later_->setObjectName("laterButton");
  setDefaultButton(static_cast<QPushButton*>(recover_));
  setEscapeButton(later_);
}

RecoveryDialog::Choice RecoveryDialog::choice() const {
  if (clickedButton() == recover_) return Recover;
  if (clickedButton() == discard_) return Discard;
  return Later;
}

}  // namespace fc::ui
