#include "ui/studio/avatar_loader.h"

#include "ui/studio/autosave_store.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMetaObject>
#include <QMutex>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>

#include <climits>

namespace fc::ui {
namespace {

// The worker's way back to the loader. An abandoned job may outlive the loader (the window
// closed mid-read), so reports go through this and stop once the loader is gone.
struct Channel {
  QMutex mutex;
  AvatarLoader* target = nullptr;
};

}  // namespace

struct AvatarLoader::Running {
  quint64 id = 0;
  std::shared_ptr<std::atomic<bool>> cancel;
  QFutureWatcher<AvatarLoadResult>* watcher = nullptr;
  std::shared_ptr<Channel> channel;
};

AvatarLoader::AvatarLoader(QWidget* window) : QObject(window), window_(window) {
  dialog_ = new QProgressDialog(window);
  dialog_->setObjectName("loadProgressDialog");
  dialog_->setWindowModality(Qt::WindowModal);  // no second load or edit meanwhile; the view still paints
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  dialog_->setMinimumDuration(INT_MAX);  // shown by showTimer_, never by QProgressDialog itself
  dialog_->reset();
  dialog_->hide();
  connect(dialog_, &QProgressDialog::canceled, this, &AvatarLoader::cancel);
  showTimer_.setSingleShot(true);
  connect(&showTimer_, &QTimer::timeout, this, [this] {
    if (current_) dialog_->show();
  });
}

AvatarLoader::~AvatarLoader() {
  if (current_) {
    current_->cancel->store(true);
    QMutexLocker lock(&current_->channel->mutex);
    current_->channel->target = nullptr;
  }
}

bool AvatarLoader::start(const QString& what, Job job) {
  if (current_) return false;
  auto run = std::make_shared<Running>();
  run->id = nextId_++;
  run->cancel = std::make_shared<std::atomic<bool>>(false);
  run->channel = std::make_shared<Channel>();
  run->channel->target = this;
  run->watcher = new QFutureWatcher<AvatarLoadResult>(this);
  const quint64 id = run->id;
  auto* watcher = run->watcher;
  connect(watcher, &QFutureWatcher<AvatarLoadResult>::finished, this, [this, id, watcher] {
    onDone(id);
    watcher->deleteLater();
  });
  current_ = run;
  what_ = what;

  LoadControl control;
  control.cancel = run->cancel.get();
  control.report = [channel = run->channel, id](const QString& stage, double fraction) {
    QMutexLocker lock(&channel->mutex);
    if (AvatarLoader* l = channel->target)
      QMetaObject::invokeMethod(l, [l, id, stage, fraction] { l->onStage(id, stage, fraction); }, Qt::QueuedConnection);
  };
  onStage(id, tr("Reading %1…").arg(QFileInfo(what).fileName()), -1);
  dialog_->setWindowTitle(tr("Opening"));
  dialog_->setCancelButtonText(tr("Cancel"));
  if (showDelayMs_ <= 0) dialog_->show();
  else showTimer_.start(showDelayMs_);
  // The flag and channel are captured so they live as long as the job, however it ends.
  watcher->setFuture(QtConcurrent::run([job = std::move(job), control, keep = run->cancel, ch = run->channel] {
    QElapsedTimer t;
    t.start();
    AvatarLoadResult r = job(control);
    r.jobMs = t.nsecsElapsed() / 1e6;
    return r;
  }));
  return true;
}

void AvatarLoader::onStage(quint64 id, const QString& stage, double fraction) {
  if (!current_ || current_->id != id) return;  // a report from an abandoned load
  dialog_->setLabelText(stage);
  if (fraction < 0) {
    dialog_->setRange(0, 0);  // busy
  } else {
    dialog_->setRange(0, 100);
    dialog_->setValue(int(100 * fraction));
  }
}

void AvatarLoader::onDone(quint64 id) {
  if (!current_ || current_->id != id) return;  // cancelled: the result is dropped with the watcher
  const AvatarLoadResult r = current_->watcher->result();
  {
    QMutexLocker lock(&current_->channel->mutex);
    current_->channel->target = nullptr;
  }
  current_.reset();
  showTimer_.stop();
  dialog_->hide();
  emit finished(r);
}

void AvatarLoader::cancel() {
  if (!current_) return;
  current_->cancel->store(true);
  {
    QMutexLocker lock(&current_->channel->mutex);
    current_->channel->target = nullptr;
  }
  current_.reset();
  showTimer_.stop();
  dialog_->hide();
  emit cancelled(what_);
}

}  // namespace fc::ui
