#include "ui/studio/width_panel.h"

#include "core/features/feature_points.h"
#include "ui/studio/cluster_colours.h"
#include "ui/studio/rig_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace fc::ui {
namespace {
constexpr int kSliderSteps = 1000;
}

WidthPanel::WidthPanel(RigDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName("WidthPanel");
  auto* layout = new QVBoxLayout(this);
  auto* ruleRow = new QHBoxLayout;
  ruleLabel_ = new QLabel(this);
  rule_ = new QComboBox(this);
  rule_->setObjectName("widthRuleCombo");
  rule_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  rule_->setMinimumContentsLength(8);
  for (WidthRule r : computedWidthRules()) rule_->addItem(QString::fromUtf8(widthRuleName(r)), int(r));
  ruleRow->addWidget(ruleLabel_);
  ruleRow->addWidget(rule_, 1);
  layout->addLayout(ruleRow);

  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName("widthTable");
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  // One column takes the slack (no gap after a refresh, no scrolling in a narrow dock); the
  // others fit their contents.
  for (int c = 0; c < 3; ++c)
    table_->horizontalHeader()->setSectionResizeMode(c, c == 2 ? QHeaderView::Stretch : QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  reach_ = new QLabel(this);
  reach_->setObjectName("widthReachWarning");
  reach_->setWordWrap(true);
  reach_->setStyleSheet("QLabel { color: #b8322a; }");
  reach_->setVisible(false);
  layout->addWidget(reach_);

  manualLabel_ = new QLabel(this);
  layout->addWidget(manualLabel_);
  auto* manualRow = new QHBoxLayout;
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("widthSlider");
  slider_->setRange(0, kSliderSteps);
  sigma_ = new QDoubleSpinBox(this);
  sigma_->setObjectName("widthSpin");
  sigma_->setDecimals(3);
  sigma_->setRange(1e-4, 1e6);
  useRule_ = new QPushButton(this);
  manualRow->addWidget(slider_, 1);
  manualRow->addWidget(sigma_);
  manualRow->addWidget(useRule_);
  layout->addLayout(manualRow);

  auto* poseRow = new QHBoxLayout;
  testPose_ = new QCheckBox(this);
  testPose_->setObjectName("testPoseCheck");
  resetPose_ = new QPushButton(this);
  poseRow->addWidget(testPose_, 1);
  poseRow->addWidget(resetPose_);
  layout->addLayout(poseRow);

  connect(rule_, qOverload<int>(&QComboBox::activated), this,
          [this](int i) { doc_->setWidthRule(WidthRule(rule_->itemData(i).toInt())); });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    refresh();
    emit clusterSelected(selectedCluster());
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (selectedCluster() >= 0) doc_->setWidthOverride(selectedCluster(), sliderToSigma(v));
  });
  connect(sigma_, &QDoubleSpinBox::editingFinished, this, [this] {
    if (selectedCluster() >= 0) doc_->setWidthOverride(selectedCluster(), sigma_->value());
  });
  connect(useRule_, &QPushButton::clicked, this, [this] {
    if (selectedCluster() >= 0) doc_->clearWidthOverride(selectedCluster());
  });
  connect(testPose_, &QCheckBox::toggled, this, &WidthPanel::testPoseToggled);
  connect(resetPose_, &QPushButton::clicked, this, &WidthPanel::resetPoseRequested);
  connect(doc_, &RigDocument::rigChanged, this, &WidthPanel::refresh);
  retranslateUi();
}

int WidthPanel::selectedCluster() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

void WidthPanel::selectCluster(int k) {
  if (k == selectedCluster()) return;
  if (k < 0 || k >= table_->rowCount()) table_->clearSelection();
  else table_->selectRow(k);
}

void WidthPanel::setReachWarning(const QString& text) {
  reach_->setText(text);
  reach_->setVisible(!text.isEmpty());
}

bool WidthPanel::testPoseOn() const { return testPose_->isChecked(); }

double WidthPanel::diagonal() const {
  if (!doc_->hasAvatar()) return 1.0;
  return doc_->mesh().bounds().diagonal().norm();
}

double WidthPanel::sliderToSigma(int value) const {
  const double lo = 0.01 * diagonal(), hi = diagonal();
  return lo * std::pow(hi / lo, double(value) / kSliderSteps);
}

int WidthPanel::sigmaToSlider(double sigma) const {
  const double lo = 0.01 * diagonal(), hi = diagonal();
  if (!(sigma > 0)) return 0;
  return int(std::lround(std::clamp(std::log(sigma / lo) / std::log(hi / lo), 0.0, 1.0) * kSliderSteps));
}

void WidthPanel::refresh() {
  const Rig& rig = doc_->rig();
  {
    const QSignalBlocker b(rule_);
    rule_->setCurrentIndex(rule_->findData(int(rig.widthRule)));
  }
  const int keep = selectedCluster();
  {
    const QSignalBlocker b(table_);
    table_->setRowCount(rig.featureCount());
    for (int k = 0; k < rig.featureCount(); ++k) {
      const auto& def = extendedFeaturePoints()[size_t(rig.correspondences[size_t(k)].feature)];
      auto set = [&](int col, const QString& text) {
        auto* item = table_->item(k, col);
        if (!item) table_->setItem(k, col, item = new QTableWidgetItem);
        item->setText(text);
        return item;
      };
      set(0, QString::fromUtf8(def.mpeg4Id))->setBackground(clusterColour(rig, k));
      const bool haveWidth = k < int(rig.widths.size()) || rig.overrides.count(k);
      set(1, haveWidth ? QString::number(rig.effectiveSigma(k), 'g', 4) : QStringLiteral("—"));
      set(2, haveWidth ? QString::fromUtf8(widthRuleName(rig.effectiveRule(k))) : QString());
    }
    if (keep >= 0 && keep < rig.featureCount()) table_->selectRow(keep);
  }
  const int k = selectedCluster();
  const bool on = k >= 0 && (k < int(rig.widths.size()) || rig.overrides.count(k));
  slider_->setEnabled(on);
  sigma_->setEnabled(on);
  useRule_->setEnabled(on && rig.overrides.count(k));
  if (on) {
    const QSignalBlocker b1(slider_), b2(sigma_);
    slider_->setValue(sigmaToSlider(rig.effectiveSigma(k)));
    sigma_->setValue(rig.effectiveSigma(k));
  }
}

void WidthPanel::retranslateUi() {
  ruleLabel_->setText(tr("Width rule:"));
  rule_->setToolTip(tr("How each cluster's Gaussian width σ is computed (see docs/width-rules.md)"));
  table_->setHorizontalHeaderLabels({tr("Cluster"), tr("σ"), tr("Rule")});
  manualLabel_->setText(tr("Manual width of the selected cluster:"));
  useRule_->setText(tr("Use &Rule Value"));
  testPose_->setText(tr("&Test pose (drag a marker)"));
  testPose_->setToolTip(tr("Drag a feature marker in the view to deform the mesh through the rig"));
  resetPose_->setText(tr("Reset &Pose"));
  refresh();
}

void WidthPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(e);
}

}  // namespace fc::ui
