#include "ui/studio/take_export_actions.h"

#include "core/export/take_export.h"
#include "core/export/vmc_stream.h"
#include "ui/studio/live_session.h"
#include "ui/studio/rig_document.h"
#include "ui/studio/studio_files.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QtConcurrent>

#include <atomic>
#include <filesystem>

namespace fc::ui {
namespace {

namespace fs = std::filesystem;

std::optional<ExportFormat> formatOf(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "glb") return ExportFormat::Glb;
  if (ext == "pc2") return ExportFormat::Pc2;
  if (ext == "bvh") return ExportFormat::Bvh;
  if (ext == "csv") return ExportFormat::ArkitCsv;
  return std::nullopt;
}

// Written into a scratch folder beside the target, then renamed into place (each rename is
// atomic): a cancelled or failed export leaves nothing under the chosen names.
std::vector<fs::path> exportInScratch(ExportFormat format, const fc::Take& take, const Rig& rig, const AvatarMesh& mesh,
                                      const fs::path& target, const ArkitCalibration& cal,
                                      const std::shared_ptr<std::atomic<bool>>& cancelled) {
  const fs::path scratch = target.parent_path() / (".export-" + target.filename().string());
  std::error_code ec;
  fs::remove_all(scratch, ec);
  if (!fs::create_directory(scratch, ec)) throw std::runtime_error(target.parent_path().string() + ": cannot write there");
  try {
    const ExportResult r = exportTake(format, take, rig, mesh, scratch / target.filename(), cal);
    if (*cancelled) throw std::runtime_error("cancelled");
    std::vector<fs::path> done;
    for (const fs::path& p : r.written) {
      fs::rename(p, target.parent_path() / p.filename());
      done.push_back(target.parent_path() / p.filename());
    }
    fs::remove_all(scratch, ec);
    return done;
  } catch (...) {
    fs::remove_all(scratch, ec);
    throw;
  }
}

}  // namespace

TakeExportActions::TakeExportActions(QMainWindow* window, LiveSession* session, RigDocument* doc)
    : QObject(window), window_(window), session_(session), doc_(doc), calibration_(std::make_unique<ArkitCalibration>()) {
  exportAct_ = new QAction(window);
  exportAct_->setObjectName("exportTakeAction");
  connect(exportAct_, &QAction::triggered, this, &TakeExportActions::exportTake);
  streamAct_ = new QAction(window);
  streamAct_->setObjectName("vmcStreamAction");
  streamAct_->setCheckable(true);
  connect(streamAct_, &QAction::toggled, this, &TakeExportActions::setStreaming);
  receiverAct_ = new QAction(window);
  receiverAct_->setObjectName("vmcReceiverAction");
  connect(receiverAct_, &QAction::triggered, this, &TakeExportActions::chooseReceiver);
  indicator_ = new QLabel(window);
  indicator_->setObjectName("vmcIndicator");
  indicator_->hide();
  window->statusBar()->addPermanentWidget(indicator_);
  retranslate();
}

TakeExportActions::~TakeExportActions() = default;

QString TakeExportActions::vmcTarget() {
  return QSettings().value("live/vmcTarget", QStringLiteral("127.0.0.1:39539")).toString();
}

void TakeExportActions::setVmcTarget(const QString& target) { QSettings().setValue("live/vmcTarget", target); }

void TakeExportActions::retranslate() {
  exportAct_->setText(tr("Export Take As…"));
  exportAct_->setStatusTip(tr("Write the take for Blender, Unity, Unreal: glTF (.glb), PC2 point cache, BVH or ARKit CSV"));
  streamAct_->setText(tr("Stream to VMC Receiver"));
  streamAct_->setStatusTip(tr("Send the head and ARKit blendshapes of every frame over the VMC protocol (OSC/UDP)"));
  receiverAct_->setText(tr("VMC Receiver…"));
  if (sender_) indicator_->setText(tr("VMC → %1").arg(vmcTarget()));
}

ArkitCalibration TakeExportActions::calibration() const {
  const QString rigPath = doc_->rigPath();
  if (!rigPath.isEmpty()) {
    const fs::path p = arkitCalibrationPathFor(rigPath.toStdString());
    if (fs::exists(p)) return readArkitCalibration(p);
  }
  return {};
}

void TakeExportActions::exportTo(const QString& path) {
  const auto format = formatOf(path);
  if (!format) throw std::runtime_error(tr("%1: the name must end in .glb, .pc2, .bvh or .csv").arg(path).toStdString());
  if (!doc_->meshPtr()) throw std::runtime_error(tr("No avatar is open.").toStdString());
  exportInScratch(*format, session_->take(), doc_->rig(), *doc_->meshPtr(), path.toStdString(), calibration(),
                  std::make_shared<std::atomic<bool>>(false));
}

void TakeExportActions::exportTake() {
  if (session_->take().empty()) {
    emit message(tr("Nothing recorded yet: record a take (F7) or load one first."), 4000);
    return;
  }
  if (!doc_->meshPtr()) return;
  const QString glb = tr("glTF 2.0 binary, morph targets + animation (*.glb)");
  const QString pc2 = tr("PC2 point cache + rest OBJ (*.pc2)");
  const QString bvh = tr("BVH head motion (*.bvh)");
  const QString csv = tr("ARKit blendshapes, Live Link Face CSV (*.csv)");
  QString filter = glb;
  const QString base = studioFileFolder("exports") + "/take";
  QString path = QFileDialog::getSaveFileName(window_, tr("Export Take As"), base + ".glb",
                                              QStringList{glb, pc2, bvh, csv}.join(";;"), &filter);
  if (path.isEmpty()) return;
  if (!formatOf(path)) path += filter == pc2 ? ".pc2" : filter == bvh ? ".bvh" : filter == csv ? ".csv" : ".glb";
  rememberStudioFileFolder("exports", path);
  const ExportFormat format = *formatOf(path);
  ArkitCalibration cal;
  try {
    cal = calibration();
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
    return;
  }
  // A big avatar's morph targets take a while: a worker, a busy dialog, Cancel abandons it.
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  auto* progress = new QProgressDialog(tr("Exporting %1…").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 0, window_);
  progress->setWindowModality(Qt::WindowModal);
  progress->setMinimumDuration(300);
  auto* watcher = new QFutureWatcher<std::vector<fs::path>>(this);
  connect(progress, &QProgressDialog::canceled, this, [cancelled] { *cancelled = true; });
  connect(watcher, &QFutureWatcher<std::vector<fs::path>>::finished, this, [this, watcher, progress, cancelled, path] {
    progress->deleteLater();
    watcher->deleteLater();
    try {
      const auto written = watcher->result();
      emit message(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    } catch (const std::exception& e) {
      if (*cancelled) emit message(tr("Export cancelled: nothing written."), 4000);
      else emit errorOccurred(tr("Export failed: %1").arg(QString::fromStdString(e.what())));
    }
  });
  watcher->setFuture(QtConcurrent::run([format, take = session_->take(), rig = doc_->rig(),
                                        mesh = doc_->meshPtr(), target = fs::path(path.toStdString()), cal, cancelled] {
    return exportInScratch(format, take, rig, *mesh, target, cal, cancelled);
  }));
}

void TakeExportActions::setStreaming(bool on) {
  if (!on) {
    if (sender_) {
      const VmcStats st = sender_->stats();
      emit message(tr("VMC streaming stopped (%1 frames sent, %2 dropped)").arg(st.sent).arg(st.dropped), 4000);
    }
    sender_.reset();
    indicator_->hide();
    return;
  }
  try {
    *calibration_ = calibration();
    sender_ = std::make_unique<VmcSender>(parseVmcTarget(vmcTarget().toStdString()));
  } catch (const std::exception& e) {
    QSignalBlocker block(streamAct_);
    streamAct_->setChecked(false);
    emit errorOccurred(tr("Cannot stream to %1: %2").arg(vmcTarget(), QString::fromStdString(e.what())));
    return;
  }
  indicator_->setText(tr("VMC → %1").arg(vmcTarget()));
  indicator_->show();
  emit message(tr("Streaming to the VMC receiver at %1").arg(vmcTarget()), 4000);
}

void TakeExportActions::chooseReceiver() {
  bool ok = false;
  const QString t = QInputDialog::getText(window_, tr("VMC Receiver"),
                                          tr("Host and port of the receiver (VSeeFace, Warudo, VNyan…; default port 39539):"),
                                          QLineEdit::Normal, vmcTarget(), &ok);
  if (!ok || t.trimmed().isEmpty()) return;
  try {
    parseVmcTarget(t.trimmed().toStdString());
  } catch (const std::exception& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
    return;
  }
  setVmcTarget(t.trimmed());
  if (sender_) {  // restart on the new target
    setStreaming(false);
    setStreaming(true);
  }
}

void TakeExportActions::onFrame(const ClonedFrame& f) {
  if (sender_) sender_->post(vmcFrameFrom(f, *calibration_));
}

}  // namespace fc::ui
