#pragma once
// Per-cluster Gaussian widths σ_k (paper eq. 10–12): the rule that computes them, a table of
// the values, a manual override slider for the selected cluster, and the test-pose switch.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;

namespace fc::ui {

class RigDocument;

class WidthPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WidthPanel(RigDocument* doc, QWidget* parent = nullptr);
  int selectedCluster() const;
  void selectCluster(int k);
  bool testPoseOn() const;
  QSlider* slider() const { return slider_; }
  // A warning under the table (width_reach.h); empty hides it.
  void setReachWarning(const QString& text);
  QLabel* reachWarning() const { return reach_; }

  // Slider ↔ σ mapping: logarithmic between 1% and 100% of the mesh's bounding-box diagonal.
  double sliderToSigma(int value) const;
  int sigmaToSlider(double sigma) const;

 signals:
  void clusterSelected(int k);
  void testPoseToggled(bool on);
  void resetPoseRequested();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void refresh();
  void retranslateUi();
  double diagonal() const;

  RigDocument* doc_;
  QLabel* ruleLabel_;
  QComboBox* rule_;
  QTableWidget* table_;
  QLabel* reach_;
  QLabel* manualLabel_;
  QSlider* slider_;
  QDoubleSpinBox* sigma_;
  QPushButton* useRule_;
  QCheckBox* testPose_;
  QPushButton* resetPose_;
};

}  // namespace fc::ui
