#pragma once
// Help ▸ Keyboard Shortcuts: every key the window answers to, read from its actions (so the
// list cannot drift from what the keys do), and the mouse gestures of the 3D view.
#include <QDialog>

class QTableWidget;

namespace fc::ui {

class ShortcutsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ShortcutsDialog(QWidget* window);
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace fc::ui
