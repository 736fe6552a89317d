#pragma once
// The K-means clusters (paper Fig. 3): a legend keyed to the feature points, the colouring
// of the view, K-means parameters with progress and cancel, and the vertex brush.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace fc::ui {

class RigDocument;

class ClusterPanel : public QWidget {
  Q_OBJECT
 public:
  enum ColourBy { Texture = 0, Clusters = 1, Influence = 2 };

  explicit ClusterPanel(RigDocument* doc, QWidget* parent = nullptr);
  ColourBy colourBy() const;
  void setColourBy(ColourBy c);
  int selectedCluster() const;  // -1 when none
  void selectCluster(int k);
  bool brushOn() const;
  double brushRadius() const;

 signals:
  void colourByChanged();
  void clusterSelected(int k);
  void brushChanged();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void refresh();
  void retranslateUi();
  void runKMeans();

  RigDocument* doc_;
  QLabel* colourLabel_;
  QComboBox* colourBy_;
  QListWidget* legend_;
  QGroupBox* kmeansBox_;
  QLabel* iterationsLabel_;
  QLabel* sampleLabel_;
  QLabel* radiusLabel_;
  QLabel* seedLabel_;
  QSpinBox* iterations_;
  QSpinBox* sample_;
  QDoubleSpinBox* radius_;
  QSpinBox* seed_;
  QCheckBox* pin_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QGroupBox* brushBox_;
  QPushButton* brush_;
  QLabel* brushRadiusLabel_;
  QDoubleSpinBox* brushRadius_;
};

}  // namespace fc::ui
