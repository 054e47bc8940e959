// SPDX-License-Identifier: AGPL-3.0-or-later
// File > Open segmentation's dialog: the labels of a labelmap (value, .seg.nrrd segment name, voxels,
// volume) and what each one is for the run: an artery, the LV, the aorta, or nothing. The panel reads the
// labelmap, fills the dialog and makes the meshes of the choice through the logic.
#pragma once

#include <QDialog>

#include <cstdint>
#include <string>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
namespace medialabc {
struct Labelmap;
}

/// One label of a labelmap: its value in its layer, the .seg.nrrd segment names of that value (empty
/// for other formats), how many voxels have it and their volume.
struct qSlicerMedialABCLabel
{
  int value = 0;
  int layer = 0;
  std::string name;
  std::int64_t voxels = 0;
  double volumeMl = 0.0;
  /// How the logic is told this label: the segment name where there is one, else the value.
  std::string Argument() const;
};

/// The labels of `map` other than 0 (the background), by layer and value. O(voxels).
std::vector<qSlicerMedialABCLabel> ListLabels(const medialabc::Labelmap& map);

/// The labels chosen for each input, as the logic's labelmap methods take them (qSlicerMedialABCLabel::Argument).
struct qSlicerMedialABCSegmentationChoice
{
  std::vector<std::string> arteries;
  std::string lv, aorta; // empty: none
};

class qSlicerMedialABCSegmentationDialog : public QDialog
{
  Q_OBJECT
public:
  enum class Role
  {
    Ignored,
    Artery,
    LV,
    Aorta,
  };
  /// The role a segment's name suggests (LCA, RCA, LAD, coronary, artery; LV, myocardium, ventricle; aorta).
  static Role RoleForName(const std::string& name);

  /// `file` is shown in the title line. Rows in the order of `labels`, each preselected by its name;
  /// without `aorta` the Aorta role is not offered.
  qSlicerMedialABCSegmentationDialog(const QString& file, std::vector<qSlicerMedialABCLabel> labels, bool aorta,
                                     QWidget* parent = nullptr);

  int rowCount() const { return int(this->Labels.size()); }
  const qSlicerMedialABCLabel& label(int row) const { return this->Labels[std::size_t(row)]; }
  Role role(int row) const;
  /// The LV and the aorta are one label each: giving the role to a row takes it from the row that had it.
  void setRole(int row, Role role);
  /// What OK loads; OK is enabled when it names at least one artery.
  qSlicerMedialABCSegmentationChoice choice() const;

private:
  void onRoleChanged(int row);
  void updateSummary();

  std::vector<qSlicerMedialABCLabel> Labels;
  bool AortaOffered;
  QTableWidget* Table;
  QLabel* Summary;
  QPushButton* OkButton;
};
