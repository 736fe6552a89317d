#pragma once
// The feature-point correspondences: one row per MPEG-4 point (12 major + 4 eyelids) with
// its assigned vertex; unassigned points are highlighted. Select a row, then click the mesh.
#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace fc::ui {

class RigDocument;

class CorrespondencePanel : public QWidget {
  Q_OBJECT
 public:
  explicit CorrespondencePanel(RigDocument* doc, QWidget* parent = nullptr);
  int selectedFeature() const;
  void selectFeature(int feature);
  QTableWidget* table() const { return table_; }

 signals:
  void featureSelected(int feature);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void refresh();
  void retranslateUi();

  RigDocument* doc_;
  QTableWidget* table_;
  QLabel* hint_;
  QPushButton* mirror_;
  QPushButton* clear_;
};

}  // namespace fc::ui
