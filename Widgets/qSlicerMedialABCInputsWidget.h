// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's Inputs section: the artery and LV models, a root point per artery, Apply / Cancel with
// the run's progress, and the time and size of each stage of the last run.
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include "Types.h"

#include <QString>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace Ui {
class qSlicerMedialABCInputsWidget;
}

class qSlicerMedialABCInputsWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCInputsWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCInputsWidget() override;

  struct Model
  {
    std::string id, name;
  };
  /// All input models are offered as the LV; those but the LV as arteries, ticked when in `arteries`.
  void setModels(const std::vector<Model>& inputs, const std::set<std::string>& arteries, const std::string& lv);
  /// The ticked arteries' model IDs in list order.
  std::vector<std::string> checkedArteries() const;
  std::string lvModel() const;

  /// The arteries whose root can be edited; the current one stays current when it is still there.
  void setRootArteries(const std::vector<Model>& arteries);
  std::string currentRootArtery() const;
  /// The current artery's first root (zero when it has none); the controls are off with no artery.
  void setRoot(const std::vector<medialabc::Vec3>& roots);
  medialabc::Vec3 root() const;
  void setPlaceRootChecked(bool checked);

  void setRunControls(bool canApply, bool canCancel);
  void setProgress(int step, int steps, const QString& what);
  void setMessage(const QString& text);
  /// No message, and no line kept for it (an empty text would keep one).
  void clearMessage();

  /// What a stage did in the last run, as the logic's GetStage* report it.
  struct Stage
  {
    QString name;
    bool ran = false; // recomputed, not taken from the cache
    double milliseconds = 0;
    long long size = 0;
  };
  void clearStages();
  /// One group of stage rows (an artery, the LV) with their total time; `greyCached` greys the times
  /// of the stages the last run took from the cache.
  void addStages(const QString& group, const std::vector<Stage>& stages, bool greyCached);

signals:
  /// The ticked arteries or the LV changed.
  void inputsChanged();
  void rootArteryChanged();
  void rootEdited();
  void placeRootToggled(bool on);
  void applyClicked();
  void cancelClicked();

private:
  std::unique_ptr<Ui::qSlicerMedialABCInputsWidget> UI;
};
