// The Correspondences dock's Auto-place (ui/studio/auto_place_control.h) on a document without
// a main window: the placement runs on a worker, lands as one undo step (undo gives back the
// empty rig), the status column shows the confidences, and Cancel leaves the rig untouched.
#include "ui/studio/auto_place_control.h"

#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "ui/studio/correspondence_panel.h"
#include "ui/studio/rig_document.h"

#include <QApplication>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <memory>

using namespace fc;
using namespace fc::ui;

class AutoPlaceControlTest : public QObject {
  Q_OBJECT

  // The astronaut copied without its landmarks.json: a new avatar, every point unassigned.
  std::shared_ptr<const AvatarMesh> mesh_ = std::make_shared<const AvatarMesh>(loadAvatarMesh(builtinAvatarPath()));

 private slots:
  void placesEveryPointAsOneUndoStep() {
    RigDocument doc;
    doc.setAvatar(mesh_, Rig{}, QString());
    CorrespondencePanel panel(&doc);
    auto* control = panel.findChild<AutoPlaceControl*>();
    QVERIFY(control);
    QCOMPARE(doc.rig().featureCount(), 0);
    const int steps = doc.undoStack()->count();
    QSignalSpy done(control, &AutoPlaceControl::finished);
    control->button()->click();
    QVERIFY(control->isRunning() || done.count() == 1);
    QVERIFY(done.count() == 1 || done.wait(60000));
    QCOMPARE(done.first().at(0).toBool(), true);
    QCOMPARE(doc.rig().featureCount(), 16);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QVERIFY(!doc.rig().labels().empty());
    // The status column carries the confidence of each placed point; low ones are highlighted.
    int autoRows = 0, highlighted = 0;
    for (int f = 0; f < 16; ++f) {
      const QTableWidgetItem* s = panel.table()->item(f, 3);
      QVERIFY(s);
      if (s->text().startsWith("auto ")) ++autoRows;
      const PlacedPoint* p = control->placed(f);
      QVERIFY(p);
      if (p->lowConfidence) {
        QVERIFY(s->background().style() != Qt::NoBrush);
        ++highlighted;
      }
    }
    QCOMPARE(autoRows, 16);
    QVERIFY(highlighted < 16);
    // A point the artist moves is no longer shown as auto-placed.
    int unused = 0;
    for (bool taken = true; taken; ++unused) {
      taken = false;
      for (const auto& c : doc.rig().correspondences) taken = taken || c.vertex == unused;
      if (!taken) break;
    }
    doc.assignFeature(doc.rig().correspondences[0].feature, unused);
    QCOMPARE(doc.rig().correspondences[0].vertex, unused);
    QVERIFY(!panel.table()->item(doc.rig().correspondences[0].feature, 3)->text().startsWith("auto "));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.rig().featureCount(), 0);
  }

  void cancelLeavesTheRigAlone() {
    RigDocument doc;
    doc.setAvatar(mesh_, Rig{}, QString());
    CorrespondencePanel panel(&doc);
    auto* control = panel.findChild<AutoPlaceControl*>();
    QVERIFY(control);
    const int steps = doc.undoStack()->count();
    QSignalSpy done(control, &AutoPlaceControl::finished);
    control->start();
    control->cancel();
    QVERIFY(done.count() == 1 || done.wait(60000));
    QCOMPARE(done.first().at(0).toBool(), false);
    QCOMPARE(doc.rig().featureCount(), 0);
    QCOMPARE(doc.undoStack()->count(), steps);
    QVERIFY(control->button()->isEnabled());
  }
};

QTEST_MAIN(AutoPlaceControlTest)
#include "auto_place_control_test.moc"
