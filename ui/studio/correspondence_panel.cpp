#include "ui/studio/correspondence_panel.h"

#include "core/features/feature_points.h"
#include "ui/studio/auto_place_control.h"
#include "ui/studio/cluster_colours.h"
#include "ui/studio/rig_document.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace fc::ui {

CorrespondencePanel::CorrespondencePanel(RigDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName("CorrespondencePanel");
  auto* layout = new QVBoxLayout(this);
  hint_ = new QLabel(this);
  hint_->setWordWrap(true);
  layout->addWidget(hint_);
  table_ = new QTableWidget(int(extendedFeaturePoints().size()), 4, this);
  table_->setObjectName("correspondenceTable");
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->setWordWrap(false);  // a narrow dock elides the name (its tooltip has it whole)
  // One column takes the slack (no gap after a refresh, no scrolling in a narrow dock); the
  // others fit their contents.
  for (int c = 0; c < 4; ++c)
    table_->horizontalHeader()->setSectionResizeMode(c, c == 1 ? QHeaderView::Stretch : QHeaderView::ResizeToContents);
  layout->addWidget(table_);
  auto* buttons = new QHBoxLayout;
  mirror_ = new QPushButton(this);
  mirror_->setObjectName("mirrorButton");
  clear_ = new QPushButton(this);
  clear_->setObjectName("clearButton");
  buttons->addWidget(mirror_);
  buttons->addWidget(clear_);
  layout->addLayout(buttons);

  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] { emit featureSelected(selectedFeature()); });
  connect(mirror_, &QPushButton::clicked, this, [this] {
    if (selectedFeature() >= 0) doc_->mirrorFeature(selectedFeature());
  });
  connect(clear_, &QPushButton::clicked, this, [this] {
    if (selectedFeature() >= 0) doc_->clearFeature(selectedFeature());
  });
  connect(doc_, &RigDocument::rigChanged, this, &CorrespondencePanel::refresh);
  // Auto-placement (issue 19) annotates the status column: made after refresh's connection.
  layout->addWidget(new AutoPlaceControl(doc_, table_, 3, this));
  retranslateUi();
}

int CorrespondencePanel::selectedFeature() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

void CorrespondencePanel::selectFeature(int feature) {
  if (feature < 0) table_->clearSelection();
  else table_->selectRow(feature);
}

void CorrespondencePanel::refresh() {
  const auto& defs = extendedFeaturePoints();
  for (int f = 0; f < int(defs.size()); ++f) {
    const int k = doc_->correspondenceOf(f);
    auto set = [&](int col, const QString& text) {
      auto* item = table_->item(f, col);
      if (!item) table_->setItem(f, col, item = new QTableWidgetItem);
      item->setText(text);
      return item;
    };
    QTableWidgetItem* id = set(0, QString::fromUtf8(defs[size_t(f)].mpeg4Id));
    set(1, QString::fromUtf8(defs[size_t(f)].label))->setToolTip(QString::fromUtf8(defs[size_t(f)].label));
    set(2, k >= 0 ? QString::number(doc_->rig().correspondences[size_t(k)].vertex) : QStringLiteral("—"));
    const bool major = f < kMajorFeatureCount;
    QTableWidgetItem* status = set(3, k >= 0 ? tr("assigned") : (major ? tr("unassigned") : tr("optional")));
    const QBrush warn = (k < 0 && major) ? QBrush(QColor(200, 60, 50)) : QBrush();
    status->setForeground(warn);
    id->setBackground(k >= 0 ? QBrush(featureColour(f)) : QBrush());
  }
}

void CorrespondencePanel::retranslateUi() {
  hint_->setText(tr("Select a feature point, then click a vertex on the mesh to assign it."));
  table_->setHorizontalHeaderLabels({tr("MPEG-4"), tr("Feature"), tr("Vertex"), tr("Status")});
  mirror_->setText(tr("&Mirror to Other Side"));
  mirror_->setToolTip(tr("Assign the left/right partner of the selected point by reflecting its vertex across the face's symmetry plane"));
  clear_->setText(tr("C&lear"));
  refresh();
}

void CorrespondencePanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(e);
}

}  // namespace fc::ui
