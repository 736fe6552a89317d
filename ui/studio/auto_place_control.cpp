#include "ui/studio/auto_place_control.h"

#include "core/features/feature_points.h"
#include "ui/studio/rig_document.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QTableWidget>
#include <QtConcurrent/QtConcurrentRun>

namespace fc::ui {

AutoPlaceControl::AutoPlaceControl(RigDocument* doc, QTableWidget* table, int statusColumn, QWidget* parent)
    : QWidget(parent), doc_(doc), table_(table), statusColumn_(statusColumn) {
  setObjectName("AutoPlaceControl");
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  button_ = new QPushButton(this);
  button_->setObjectName("autoPlaceButton");
  summary_ = new QLabel(this);
  summary_->setObjectName("autoPlaceSummary");
  summary_->setWordWrap(true);
  row->addWidget(button_);
  row->addWidget(summary_, 1);
  connect(button_, &QPushButton::clicked, this, &AutoPlaceControl::start);
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &AutoPlaceControl::onFinished);
  // After the panel's own refresh (connected first), so the annotations win.
  connect(doc_, &RigDocument::rigChanged, this, &AutoPlaceControl::decorate);
  connect(doc_, &RigDocument::avatarChanged, this, [this] {
    placed_.clear();
    summary_->clear();
  });
  retranslateUi();
}

AutoPlaceControl::~AutoPlaceControl() {
  if (cancel_) *cancel_ = true;
  watcher_.waitForFinished();
}

const PlacedPoint* AutoPlaceControl::placed(int feature) const {
  const auto it = placed_.find(feature);
  return it == placed_.end() ? nullptr : &it->second;
}

void AutoPlaceControl::start() {
  if (!doc_->hasAvatar() || watcher_.isRunning()) return;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  dialog_ = new QProgressDialog(tr("Placing the feature points…"), tr("Cancel"), 0, 1000, this);
  dialog_->setObjectName("autoPlaceProgress");
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(300);
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  connect(dialog_, &QProgressDialog::canceled, this, &AutoPlaceControl::cancel);
  button_->setEnabled(false);
  // The worker keeps the mesh alive (the document may open another avatar meanwhile) and
  // reports progress through queued calls; it never touches a widget.
  const std::shared_ptr<const AvatarMesh> mesh = doc_->meshPtr();
  const std::shared_ptr<std::atomic<bool>> cancel = cancel_;
  QPointer<QProgressDialog> dialog = dialog_;
  watcher_.setFuture(QtConcurrent::run([mesh, cancel, dialog]() {
    Outcome o;
    try {
      o.placement = autoPlaceCorrespondences(*mesh, {}, [cancel, dialog](double f, const std::string&) {
        QMetaObject::invokeMethod(dialog, [dialog, f] {
          if (dialog) dialog->setValue(int(f * 1000));
        }, Qt::QueuedConnection);
        return !*cancel;
      });
    } catch (const AutoPlaceCancelled&) {
      o.cancelled = true;
    } catch (const std::exception& e) {
      o.error = QString::fromStdString(e.what());
    }
    return o;
  }));
}

void AutoPlaceControl::cancel() {
  if (cancel_) *cancel_ = true;
}

void AutoPlaceControl::onFinished() {
  const Outcome o = watcher_.result();
  if (dialog_) dialog_->deleteLater();
  dialog_ = nullptr;
  button_->setEnabled(true);
  if (o.cancelled) {
    summary_->setText(tr("Auto-placement cancelled."));
    emit finished(false, summary_->text());
    return;
  }
  if (!o.error.isEmpty() || !o.placement.error.empty()) {
    summary_->setText(tr("Auto-placement failed: %1")
                          .arg(o.error.isEmpty() ? QString::fromStdString(o.placement.error) : o.error));
    emit finished(false, summary_->text());
    return;
  }
  placed_.clear();
  int low = 0;
  for (const PlacedPoint& p : o.placement.points) {
    placed_[p.feature] = p;
    low += p.lowConfidence;
  }
  const int n = o.placement.assignedCount();
  summary_->setText(tr("Placed %1 of %2 points (facing %3); %4 to check.")
                        .arg(n)
                        .arg(int(o.placement.points.size()))
                        .arg(QString::fromStdString(o.placement.orientation.facingName()))
                        .arg(low + int(o.placement.points.size()) - n));
  if (n > 0) doc_->setCorrespondences(o.placement.correspondences(), tr("Auto-place feature points"));
  decorate();
  emit finished(n > 0, summary_->text());
}

void AutoPlaceControl::decorate() {
  if (placed_.empty()) return;
  for (const auto& [f, p] : placed_) {
    if (f >= table_->rowCount()) continue;
    QTableWidgetItem* item = table_->item(f, statusColumn_);
    if (!item) continue;
    const int k = doc_->correspondenceOf(f);
    const int vertex = k >= 0 ? doc_->rig().correspondences[size_t(k)].vertex : -1;
    if (p.vertex >= 0 && vertex == p.vertex) {
      item->setText(tr("auto %1").arg(p.confidence, 0, 'f', 2));
      item->setToolTip(p.lowConfidence ? tr("Low confidence: check this point") : tr("Placed automatically"));
      item->setBackground(p.lowConfidence ? QBrush(QColor(250, 200, 90)) : QBrush());
    } else if (p.vertex < 0 && vertex < 0) {
      item->setToolTip(tr("Auto-placement could not place it: %1").arg(QString::fromStdString(p.reason)));
      item->setBackground(QBrush(QColor(250, 200, 90)));
    } else {
      item->setToolTip(QString());
      item->setBackground(QBrush());
    }
  }
}

void AutoPlaceControl::retranslateUi() {
  button_->setText(tr("&Auto-place"));
  button_->setToolTip(tr("Render the avatar from several views, find the face and its landmarks, and assign every "
                         "feature point it is sure of (one undo step)"));
}

void AutoPlaceControl::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(e);
}

}  // namespace fc::ui
