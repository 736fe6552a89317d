#include "ui/studio/cluster_panel.h"

#include "core/features/feature_points.h"
#include "ui/studio/cluster_colours.h"
#include "ui/studio/rig_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace fc::ui {

ClusterPanel::ClusterPanel(RigDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName("ClusterPanel");
  auto* layout = new QVBoxLayout(this);
  auto* colourRow = new QHBoxLayout;
  colourLabel_ = new QLabel(this);
  colourBy_ = new QComboBox(this);
  colourBy_->setObjectName("colourByCombo");
  colourBy_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  colourBy_->setMinimumContentsLength(8);
  colourBy_->addItems({QString(), QString(), QString()});
  colourRow->addWidget(colourLabel_);
  colourRow->addWidget(colourBy_, 1);
  layout->addLayout(colourRow);
  legend_ = new QListWidget(this);
  legend_->setObjectName("clusterLegend");
  layout->addWidget(legend_, 1);

  kmeansBox_ = new QGroupBox(this);
  auto* form = new QFormLayout(kmeansBox_);
  iterations_ = new QSpinBox(kmeansBox_);
  iterations_->setRange(1, 500);
  sample_ = new QSpinBox(kmeansBox_);
  sample_->setRange(0, 10'000'000);
  sample_->setSingleStep(5000);
  radius_ = new QDoubleSpinBox(kmeansBox_);
  radius_->setRange(0, 1e6);
  radius_->setDecimals(2);
  seed_ = new QSpinBox(kmeansBox_);
  seed_->setRange(0, 1'000'000);
  pin_ = new QCheckBox(kmeansBox_);
  form->addRow(iterationsLabel_ = new QLabel(kmeansBox_), iterations_);
  form->addRow(sampleLabel_ = new QLabel(kmeansBox_), sample_);
  form->addRow(radiusLabel_ = new QLabel(kmeansBox_), radius_);
  form->addRow(seedLabel_ = new QLabel(kmeansBox_), seed_);
  form->addRow(pin_);
  auto* runRow = new QHBoxLayout;
  run_ = new QPushButton(kmeansBox_);
  run_->setObjectName("runKMeansButton");
  cancel_ = new QPushButton(kmeansBox_);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(kmeansBox_);
  progress_->setRange(0, 100);
  progress_->setVisible(false);
  runRow->addWidget(run_);
  runRow->addWidget(cancel_);
  form->addRow(runRow);
  form->addRow(progress_);
  layout->addWidget(kmeansBox_);

  brushBox_ = new QGroupBox(this);
  auto* brushRow = new QHBoxLayout(brushBox_);
  brush_ = new QPushButton(brushBox_);
  brush_->setObjectName("brushButton");
  brush_->setCheckable(true);
  brushRadiusLabel_ = new QLabel(brushBox_);
  brushRadius_ = new QDoubleSpinBox(brushBox_);
  brushRadius_->setRange(0.01, 1e5);
  brushRadius_->setValue(6.0);
  brushRow->addWidget(brush_);
  brushRow->addWidget(brushRadiusLabel_);
  brushRow->addWidget(brushRadius_);
  layout->addWidget(brushBox_);

  connect(colourBy_, qOverload<int>(&QComboBox::currentIndexChanged), this, &ClusterPanel::colourByChanged);
  connect(legend_, &QListWidget::currentRowChanged, this, [this](int row) { emit clusterSelected(row); });
  connect(run_, &QPushButton::clicked, this, &ClusterPanel::runKMeans);
  connect(cancel_, &QPushButton::clicked, doc_, &RigDocument::cancelWork);
  connect(brush_, &QPushButton::toggled, this, &ClusterPanel::brushChanged);
  connect(brushRadius_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ClusterPanel::brushChanged);
  connect(doc_, &RigDocument::rigChanged, this, &ClusterPanel::refresh);
  connect(doc_, &RigDocument::busyChanged, this, [this](bool busy) {
    run_->setEnabled(!busy);
    cancel_->setEnabled(busy);
    progress_->setVisible(busy);
    progress_->setValue(0);
  });
  connect(doc_, &RigDocument::progress, this, [this](double f) { progress_->setValue(int(100 * f)); });
  retranslateUi();
}

ClusterPanel::ColourBy ClusterPanel::colourBy() const { return ColourBy(colourBy_->currentIndex()); }
void ClusterPanel::setColourBy(ColourBy c) { colourBy_->setCurrentIndex(int(c)); }
int ClusterPanel::selectedCluster() const { return legend_->currentRow(); }
void ClusterPanel::selectCluster(int k) { legend_->setCurrentRow(k); }
bool ClusterPanel::brushOn() const { return brush_->isChecked(); }
double ClusterPanel::brushRadius() const { return brushRadius_->value(); }

void ClusterPanel::runKMeans() {
  KMeansOptions o = doc_->rig().clustering;
  o.maxIterations = iterations_->value();
  o.sampleSize = sample_->value();
  o.influenceRadius = radius_->value();
  o.seed = std::uint64_t(seed_->value());
  o.pinCentres = pin_->isChecked();
  doc_->setClustering(o);
}

void ClusterPanel::refresh() {
  const Rig& rig = doc_->rig();
  const int keep = legend_->currentRow();
  std::vector<int> counts(size_t(rig.featureCount()), 0);
  int outside = 0;
  for (int l : rig.labels()) (l >= 0 && l < int(counts.size())) ? ++counts[size_t(l)] : ++outside;
  legend_->blockSignals(true);
  legend_->clear();
  for (int k = 0; k < rig.featureCount(); ++k) {
    const auto& def = extendedFeaturePoints()[size_t(rig.correspondences[size_t(k)].feature)];
    QPixmap swatch(14, 14);
    swatch.fill(clusterColour(rig, k));
    legend_->addItem(new QListWidgetItem(QIcon(swatch), tr("%1 %2 — %n vertices", nullptr, counts[size_t(k)])
                                                            .arg(QString::fromUtf8(def.mpeg4Id), QString::fromUtf8(def.label))));
  }
  if (keep >= 0 && keep < legend_->count()) legend_->setCurrentRow(keep);
  legend_->blockSignals(false);
  legend_->setToolTip(outside ? tr("%n vertices lie outside every region of influence", nullptr, outside) : QString());
  const KMeansOptions& o = rig.clustering;
  iterations_->setValue(o.maxIterations);
  sample_->setValue(o.sampleSize);
  radius_->setValue(o.influenceRadius);
  seed_->setValue(int(o.seed));
  pin_->setChecked(o.pinCentres);
}

void ClusterPanel::retranslateUi() {
  colourLabel_->setText(tr("Colour by:"));
  colourBy_->setItemText(0, tr("Texture"));
  colourBy_->setItemText(1, tr("Clusters"));
  colourBy_->setItemText(2, tr("Influence of selected cluster"));
  kmeansBox_->setTitle(tr("K-means"));
  iterationsLabel_->setText(tr("Iterations:"));
  sampleLabel_->setText(tr("Sample size (0 = all):"));
  radiusLabel_->setText(tr("Influence radius (0 = none):"));
  seedLabel_->setText(tr("Seed:"));
  pin_->setText(tr("Keep centres on the feature points"));
  run_->setText(tr("&Re-run K-means"));
  cancel_->setText(tr("Cancel"));
  brushBox_->setTitle(tr("Brush"));
  brush_->setText(tr("&Paint Selected Cluster"));
  brush_->setToolTip(tr("Drag on the mesh to move vertices into the selected cluster (Alt+drag orbits)"));
  brushRadiusLabel_->setText(tr("Radius:"));
  refresh();
}

void ClusterPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(e);
}

}  // namespace fc::ui
