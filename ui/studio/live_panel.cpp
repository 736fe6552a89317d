#include "ui/studio/live_panel.h"

#include "ui/studio/live_source_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

namespace fc::ui {
namespace {
// Item data of the source combo: kind, and the camera device for cameras.
constexpr int kKindRole = Qt::UserRole;
constexpr int kDeviceRole = Qt::UserRole + 1;
}  // namespace

LivePanel::LivePanel(QWidget* parent) : QWidget(parent) {
  setObjectName("LivePanel");
  auto* layout = new QVBoxLayout(this);
  view_ = new LiveSourceView(this);
  layout->addWidget(view_, 1);

  auto* sourceRow = new QHBoxLayout;
  sourceLabel_ = new QLabel(this);
  source_ = new QComboBox(this);
  source_->setObjectName("liveSourceCombo");
  source_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  source_->setMinimumContentsLength(10);
  sourceRow->addWidget(sourceLabel_);
  sourceRow->addWidget(source_, 1);
  loop_ = new QCheckBox(this);
  loop_->setObjectName("liveLoopCheck");
  loop_->setChecked(true);
  sourceRow->addWidget(loop_);
  layout->addLayout(sourceRow);

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(this);
  start_->setObjectName("liveStartButton");
  calibrate_ = new QPushButton(this);
  calibrate_->setObjectName("liveCalibrateButton");
  redetect_ = new QPushButton(this);
  buttons->addWidget(start_);
  buttons->addWidget(calibrate_);
  buttons->addWidget(redetect_);
  layout->addLayout(buttons);

  auto* form = new QGridLayout;
  smoothing_ = new QCheckBox(this);
  smoothing_->setChecked(true);
  cutoffLabel_ = new QLabel(this);
  cutoff_ = new QDoubleSpinBox(this);
  cutoff_->setRange(0.05, 30);
  cutoff_->setSingleStep(0.1);
  cutoff_->setValue(OneEuroSettings{}.minCutoffHz);
  betaLabel_ = new QLabel(this);
  beta_ = new QDoubleSpinBox(this);
  beta_->setRange(0, 50);
  beta_->setSingleStep(0.1);
  beta_->setValue(OneEuroSettings{}.beta);
  gainLabel_ = new QLabel(this);
  gain_ = new QSlider(Qt::Horizontal, this);
  gain_->setObjectName("liveGainSlider");
  gain_->setRange(0, 300);
  gain_->setValue(100);
  mirror_ = new QCheckBox(this);
  form->addWidget(smoothing_, 0, 0, 1, 2);
  form->addWidget(cutoffLabel_, 1, 0);
  form->addWidget(cutoff_, 1, 1);
  form->addWidget(betaLabel_, 2, 0);
  form->addWidget(beta_, 2, 1);
  form->addWidget(gainLabel_, 3, 0);
  form->addWidget(gain_, 3, 1);
  form->addWidget(mirror_, 4, 0, 1, 2);
  layout->addLayout(form);

  auto* takes = new QGridLayout;  // two by two: the dock stays narrow enough for a small window
  record_ = new QPushButton(this);
  record_->setObjectName("liveRecordButton");
  record_->setCheckable(true);
  play_ = new QPushButton(this);
  play_->setObjectName("livePlayButton");
  saveTake_ = new QPushButton(this);
  loadTake_ = new QPushButton(this);
  takes->addWidget(record_, 0, 0);
  takes->addWidget(play_, 0, 1);
  takes->addWidget(saveTake_, 1, 0);
  takes->addWidget(loadTake_, 1, 1);
  layout->addLayout(takes);

  readout_ = new QLabel(this);
  readout_->setObjectName("liveReadout");
  // Two fixed lines (LiveWorkspace breaks them), never wrapped mid-figure, and never the
  // reason the dock is wide: the label takes the width it is given.
  readout_->setWordWrap(false);
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  readout_->setMinimumHeight(2 * readout_->fontMetrics().lineSpacing());
  layout->addWidget(readout_);
  status_ = new QLabel(this);
  status_->setObjectName("liveStatusLabel");
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  status_->setVisible(false);
  layout->addWidget(status_);

  connect(start_, &QPushButton::clicked, this, [this] { running_ ? emit stopRequested() : emit startRequested(); });
  connect(calibrate_, &QPushButton::clicked, this, &LivePanel::calibrateRequested);
  connect(redetect_, &QPushButton::clicked, this, &LivePanel::redetectRequested);
  for (QDoubleSpinBox* s : {cutoff_, beta_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &LivePanel::settingsChanged);
  connect(smoothing_, &QCheckBox::toggled, this, &LivePanel::settingsChanged);
  connect(gain_, &QSlider::valueChanged, this, &LivePanel::settingsChanged);
  connect(mirror_, &QCheckBox::toggled, this, [this](bool on) {
    view_->setMirrored(on);
    emit settingsChanged();
  });
  connect(record_, &QPushButton::toggled, this, &LivePanel::recordToggled);
  connect(play_, &QPushButton::clicked, this, &LivePanel::playTakeRequested);
  connect(saveTake_, &QPushButton::clicked, this, &LivePanel::saveTakeRequested);
  connect(loadTake_, &QPushButton::clicked, this, &LivePanel::loadTakeRequested);
  connect(source_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    const auto kind = LiveSourceKind(source_->itemData(i, kKindRole).toInt());
    if (kind == LiveSourceKind::VideoFile) {
      const QString f = QFileDialog::getOpenFileName(this, tr("Open Video"), QSettings().value("live/lastDir").toString(),
                                                     tr("Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)"));
      if (!f.isEmpty()) filePath_ = f, QSettings().setValue("live/lastDir", QFileInfo(f).absolutePath());
      showChosenFile();
    } else if (kind == LiveSourceKind::ImageSequence) {
      const QString d = QFileDialog::getExistingDirectory(this, tr("Image Folder"), QSettings().value("live/lastDir").toString());
      if (!d.isEmpty()) filePath_ = d, QSettings().setValue("live/lastDir", d);
      showChosenFile();
    }
  });
  retranslateUi();
  setRunning(false);
}

void LivePanel::rebuildSources() {
  const int keep = source_->currentIndex();
  const QSignalBlocker b(source_);
  source_->clear();
  source_->addItem(tr("Synthetic demo (built-in)"));
  source_->setItemData(0, int(LiveSourceKind::Synthetic), kKindRole);
  const QStringList cams = LiveSession::cameraNames();
  for (const QString& c : cams) {
    source_->addItem(tr("Camera %1").arg(c));
    source_->setItemData(source_->count() - 1, int(LiveSourceKind::Camera), kKindRole);
    source_->setItemData(source_->count() - 1, c.mid(QStringLiteral("/dev/video").size()).toInt(), kDeviceRole);
  }
  if (cams.isEmpty()) {
    source_->addItem(tr("Camera (none found)"));
    source_->setItemData(source_->count() - 1, int(LiveSourceKind::Camera), kKindRole);
    source_->setItemData(source_->count() - 1, 0, kDeviceRole);
  }
  source_->addItem(tr("Video file…"));
  source_->setItemData(source_->count() - 1, int(LiveSourceKind::VideoFile), kKindRole);
  source_->addItem(tr("Image sequence (folder)…"));
  source_->setItemData(source_->count() - 1, int(LiveSourceKind::ImageSequence), kKindRole);
  source_->setCurrentIndex(keep >= 0 && keep < source_->count() ? keep : 0);
  showChosenFile();
}

void LivePanel::showChosenFile() {
  const auto kind = LiveSourceKind(source_->currentData(kKindRole).toInt());
  const bool file = kind == LiveSourceKind::VideoFile || kind == LiveSourceKind::ImageSequence;
  for (int i = 0; i < source_->count(); ++i) {
    const auto k = LiveSourceKind(source_->itemData(i, kKindRole).toInt());
    if (k == LiveSourceKind::VideoFile)
      source_->setItemText(i, file && k == kind && !filePath_.isEmpty() ? tr("Video: %1").arg(QFileInfo(filePath_).fileName())
                                                                        : tr("Video file…"));
    else if (k == LiveSourceKind::ImageSequence)
      source_->setItemText(i, file && k == kind && !filePath_.isEmpty() ? tr("Images: %1").arg(QFileInfo(filePath_).fileName())
                                                                        : tr("Image sequence (folder)…"));
  }
  source_->setToolTip(file ? QDir::toNativeSeparators(filePath_) : QString());
}

LiveSourceChoice LivePanel::sourceChoice() const {
  LiveSourceChoice c;
  c.kind = LiveSourceKind(source_->currentData(kKindRole).toInt());
  c.cameraDevice = source_->currentData(kDeviceRole).toInt();
  c.path = filePath_;
  c.loop = loop_->isChecked();
  return c;
}

void LivePanel::setSourceChoice(const LiveSourceChoice& c) {
  for (int i = 0; i < source_->count(); ++i)
    if (LiveSourceKind(source_->itemData(i, kKindRole).toInt()) == c.kind) {
      source_->setCurrentIndex(i);
      break;
    }
  filePath_ = c.path;
  loop_->setChecked(c.loop);
  showChosenFile();
}

CloneSettings LivePanel::settings() const {
  CloneSettings s;
  s.smoothing = smoothing_->isChecked();
  s.filter.minCutoffHz = cutoff_->value();
  s.filter.beta = beta_->value();
  s.retarget.gain = gain_->value() / 100.0;
  s.retarget.mirror = mirror_->isChecked();
  return s;
}

void LivePanel::setRunning(bool running) {
  running_ = running;
  start_->setText(running ? tr("Stop (F5)") : tr("Start (F5)"));
  calibrate_->setEnabled(running);
  redetect_->setEnabled(running);
  source_->setEnabled(!running);
  loop_->setEnabled(!running);
}

void LivePanel::setRecording(bool on) {
  const QSignalBlocker b(record_);
  record_->setChecked(on);
}

void LivePanel::setReadout(const QString& text) { readout_->setText(text); }

void LivePanel::setStatus(const QString& text, const QColor& colour) {
  status_->setText(text);
  status_->setStyleSheet(colour.isValid() ? QStringLiteral("QLabel { color: %1; font-weight: bold; }").arg(colour.name())
                                          : QString());
  status_->setVisible(!text.isEmpty());
}

void LivePanel::retranslateUi() {
  sourceLabel_->setText(tr("Source:"));
  loop_->setText(tr("Loop"));
  loop_->setToolTip(tr("Start a video file or image folder over at its end (without re-calibrating)"));
  rebuildSources();
  setRunning(running_);
  calibrate_->setText(tr("Calibrate (F6)"));
  calibrate_->setToolTip(tr("Hold still with a neutral face, then press: the next frames become the rest face"));
  redetect_->setText(tr("Re-detect"));
  smoothing_->setText(tr("Smoothing (One-Euro filter)"));
  cutoffLabel_->setText(tr("Minimum cut-off (Hz):"));
  cutoff_->setToolTip(tr("Lower: steadier when still, more lag"));
  betaLabel_->setText(tr("Speed coefficient β:"));
  beta_->setToolTip(tr("Higher: less lag on fast motion"));
  gainLabel_->setText(tr("Expression gain:"));
  mirror_->setText(tr("Mirror (avatar as in a mirror)"));
  record_->setText(tr("Record (F7)"));
  play_->setText(tr("Play Take"));
  saveTake_->setText(tr("Save Take…"));
  loadTake_->setText(tr("Load Take…"));
}

void LivePanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(e);
}

}  // namespace fc::ui
