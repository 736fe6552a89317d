// The take file reader (ui/studio/take.cpp) on what the studio may be asked to load: every
// file of fuzz_take's corpus (seeds must load; regression-* inputs, which the fuzzer once
// saw accepted with a broken contract, must be refused), and hand-written cases for what a
// take must not carry into playback (infinite numbers, a zero quaternion; a quaternion of the
// wrong length is a rotation once normalised). Qt Core only, no window.
#include "ui/studio/take.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTest>

#include <filesystem>

using namespace fc::ui;

namespace {

QString writeText(const QString& name, const QByteArray& text) {
  const QString path = QDir::temp().filePath(name);
  QFile f(path);
  f.open(QIODevice::WriteOnly | QIODevice::Truncate);
  f.write(text);
  return path;
}

QByteArray takeWithQuaternion(const char* q, const char* t = "0.0") {
  return QByteArray(R"({"format":"facecloner-take","version":1,"mesh_hash":"h","features":1,"frames":[{"t":)") + t +
         R"(,"status":"tracked","pose":{"q":)" + q +
         R"(,"t":[0,0,600]},"avatar_transform":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1],"displacements":[[0,0,0]],"dv":[]}]})";
}

}  // namespace

class TakeFileTest : public QObject {
  Q_OBJECT
 private slots:
  void corpusSeedsLoadAndRegressionsAreRefused() {
    int seeds = 0, regressions = 0;
    for (const auto& e : std::filesystem::directory_iterator(FC_TAKE_CORPUS_DIR)) {
      const QString path = QString::fromStdString(e.path().string());
      const std::string name = e.path().filename().string();
      const bool regression = name.rfind("regression-", 0) == 0;
      // Inputs scripts/fuzz-campaign.sh merged in (named by SHA-1): may load or be refused.
      const bool explored = name.size() == 40 && name.find_first_not_of("0123456789abcdef") == std::string::npos;
      try {
        const Take t = readTake(path);
        QVERIFY2(!regression, qPrintable(path + " must be refused"));
        for (const auto& f : t.frames) QVERIFY(std::abs(f.pose.rotation.norm() - 1) < 1e-9);
        seeds += !explored;
      } catch (const std::runtime_error& ex) {
        if (explored) continue;
        QVERIFY2(regression, qPrintable(path + " refused: " + ex.what()));
        ++regressions;
      }
    }
    QVERIFY(seeds >= 1);
    QVERIFY(regressions >= 1);
  }

  void aQuaternionOfTheWrongLengthIsNormalised() {
    const Take t = readTake(writeText("fc_take_q2.take.json", takeWithQuaternion("[2,0,0,0]")));
    QCOMPARE(t.frames.size(), size_t(1));
    QVERIFY(std::abs(t.frames[0].pose.rotation.w() - 1) < 1e-12);
  }

  void aZeroQuaternionOrAnInfiniteNumberIsRefused() {
    for (const auto& [name, text] : {std::pair{"zero_q", takeWithQuaternion("[0,0,0,0]")},
                                     std::pair{"huge_q", takeWithQuaternion("[1e300,1e300,0,0]")},
                                     std::pair{"inf_time", takeWithQuaternion("[1,0,0,0]", "1e400")}}) {
      const QString path = writeText(QString("fc_take_%1.take.json").arg(name), text);
      try {
        readTake(path);
        QFAIL(qPrintable(QString(name) + " loaded"));
      } catch (const std::runtime_error& e) {
        QVERIFY2(QString(e.what()).contains("fc_take_"), e.what());  // names the file
      }
    }
  }
};

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  TakeFileTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "take_file_test.moc"
