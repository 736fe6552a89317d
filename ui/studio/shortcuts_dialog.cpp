#include "ui/studio/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace fc::ui {

ShortcutsDialog::ShortcutsDialog(QWidget* window) : QDialog(window) {
  setObjectName("shortcutsDialog");
  setWindowTitle(tr("Keyboard Shortcuts"));
  struct Row {
    QString what, keys;
  };
  std::vector<Row> rows;
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->shortcuts().isEmpty() || a->text().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    QString what = a->text();
    what.remove(QRegularExpression(QStringLiteral("&(?!&)")));  // the mnemonic marks
    what.remove(QStringLiteral("…"));
    rows.push_back({what, keys.join(tr(" or "))});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.what.localeAwareCompare(b.what) < 0; });
  const std::vector<Row> mouse = {
      {tr("Orbit the camera"), tr("Left drag")},
      {tr("Pan"), tr("Middle drag, or Shift+left drag")},
      {tr("Zoom"), tr("Wheel, or right drag")},
      {tr("Assign the selected feature point"), tr("Click a vertex")},
      {tr("Move a feature point"), tr("Drag its marker onto another vertex")},
      {tr("Paint the selected cluster (brush on)"), tr("Left drag; Alt+drag orbits")},
      {tr("Test pose (Widths dock)"), tr("Drag a marker")},
  };
  table_ = new QTableWidget(int(rows.size() + mouse.size()), 2, this);
  table_->setObjectName("shortcutsTable");
  table_->setHorizontalHeaderLabels({tr("Action"), tr("Keys / mouse")});
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  int r = 0;
  const std::vector<Row>* lists[] = {&rows, &mouse};
  for (const std::vector<Row>* list : lists)
    for (const Row& row : *list) {
      table_->setItem(r, 0, new QTableWidgetItem(row.what));
      table_->setItem(r, 1, new QTableWidgetItem(row.keys));
      ++r;
    }
  table_->resizeColumnsToContents();
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(520, 560);
}

}  // namespace fc::ui
