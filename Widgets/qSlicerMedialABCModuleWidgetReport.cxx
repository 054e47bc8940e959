// SPDX-License-Identifier: AGPL-3.0-or-later
// The module panel's report section (issue 17): the live bull's-eye of the results and the obstruction
// points shown, the sensitivity sweep, and Export report, which writes what `medialabc report` writes
// from the result folder it writes beside (Report/: the same code draws both).
#include "qSlicerMedialABCModuleWidget.h"
#include "ui_qSlicerMedialABCModuleWidget.h"

#include "qSlicerMedialABCBullseyeView.h"
#include "qSlicerMedialABCModule.h"
#include "qSlicerMedialABCPipelineRunner.h"
#include "qSlicerMedialABCSceneNodes.h"
#include "AhaReport.h"
#include "OutputFolder.h"
#include "ReportData.h"
#include "ReportPages.h"
#include "ReportView3D.h"
#include "SensitivityPlot.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkNew.h>
#include <vtkPoints.h>

#include <QApplication>
#include <QStringList>

using namespace medialabc;
using namespace qSlicerMedialABCSceneNodes;

namespace {

struct WaitCursor
{
  WaitCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QApplication::restoreOverrideCursor(); }
};

} // namespace

std::vector<Vec3> qSlicerMedialABCModuleWidget::sceneObstructions() const
{
  const std::string id = ObstructionsNode(this->Host->scene(), false);
  return id.empty() ? std::vector<Vec3>{} : PointsFromMarkups(*this->Host->scene()->GetMarkups(id));
}

void qSlicerMedialABCModuleWidget::updateReport(const std::vector<Vec3>& obstructions, const AhaTable* aha, const QString& why)
{
  qSlicerMedialABCReportWidget* section = this->UI->ReportSection;
  qSlicerMedialABCBullseyeView* view = section->bullseye();
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  if (aha)
    view->setTable(*aha);
  else
    view->clear(why);
  const bool ok = view->hasTable();
  QStringList lines;
  if (ok)
  {
    const AhaTable& t = view->table();
    QString line = QString("LV %1 mL").arg(t.lvVolumeMm3 / 1000, 0, 'f', 1);
    if (t.withRisk)
    {
      const double atRisk = view->atRiskMm3();
      line += QString("; at risk %1 mL (%2 % of the LV)").arg(atRisk / 1000, 0, 'f', 1).arg(100 * atRisk / t.lvVolumeMm3, 0, 'f', 1);
    }
    lines << line;
    const bool swept = !obstructions.empty() && obstructions == this->SweepPoints && !logic->GetSensitivitySweep().empty();
    for (std::size_t k = 0; swept && k < obstructions.size(); ++k)
      lines << QString("obstruction %1: %2").arg(k + 1).arg(logic->GetSensitivityRange(int(k)));
    if (!obstructions.empty() && !swept)
      lines << "sensitivity to delta_min and theta_max: not swept for these points";
  }
  section->setSummary(lines.join('\n'));
  // The sweep needs an LV and points, not the AHA frame; the report needs both.
  section->setSweepEnabled(this->Runner->hasResults() && logic->GetPipeline().HasLV() && !obstructions.empty());
  section->setExportEnabled(ok);
}

bool qSlicerMedialABCModuleWidget::runSensitivitySweep(QString* error)
{
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  const std::vector<Vec3> points = this->sceneObstructions();
  if (this->isBusy())
    *error = "a run is going on: wait for it to end";
  else if (!this->Runner->hasResults())
    *error = "no results yet";
  else if (!logic->GetPipeline().HasLV())
    *error = "the sweep measures the myocardium at risk, which needs an LV";
  else if (points.empty())
    *error = "the sweep measures the myocardium at risk behind obstruction points: place one first";
  else
    error->clear();
  if (!error->isEmpty())
    return false;
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble(); // the sweep is recorded for these very points
  for (const Vec3& q : points)
    p->InsertNextPoint(q.data());
  bool ok = false;
  {
    const WaitCursor wait;
    this->Host->showStatusMessage("MedialABC: sweeping delta_min and theta_max");
    logic->SetProgressFunction({}); // the runner sets its own again for its next run
    ok = logic->ComputeSensitivity(p) != nullptr;
  }
  this->SweepPoints = ok ? points : std::vector<Vec3>{};
  if (!ok)
    *error = QString::fromStdString(logic->GetLastErrorMessage());
  this->publishResults(); // the sweep leaves the run's own results, unqueried: shown again
  return ok;
}

QString qSlicerMedialABCModuleWidget::whyNoReport() const
{
  if (this->isBusy())
    return "a run is going on: wait for it to end before exporting the report";
  if (!this->Runner->hasResults())
    return "no results to report: Apply first";
  if (!this->Runner->logic()->GetPipeline().HasLV())
    return "the AHA report needs results with an LV";
  return {};
}

bool qSlicerMedialABCModuleWidget::writeReport(const QString& dir, const QString& shownAs, QString* error)
{
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  *error = this->whyNoReport();
  if (!error->isEmpty())
    return false;
  const std::vector<Vec3> points = this->sceneObstructions();
  if (!points.empty() && (points != this->SweepPoints || logic->GetSensitivitySweep().empty()) &&
      !this->runSensitivitySweep(error))
    return false;
  try
  {
    const WaitCursor wait;
    const std::string result = dir.toStdString() + "/result";
    if (!logic->WriteResults(result.c_str()))
      throw Error(logic->GetLastErrorMessage());
    if (!logic->GetSensitivitySweep().empty()) // its table went into the result, as run --sensitivity writes it
      WriteSensitivityPng(logic->GetSensitivitySweep(), dir.toStdString() + "/sensitivity.png");
    ReportData d = GatherReport(result, points, {});
    std::string noView;
    const QImage view = RenderReportView(d, noView, 1120, 1040); // reads d.result's arteries.vtp
    d.result = shownAs.toStdString() + "/result"; // the page names the folder where it will be
    WriteReportFiles(d, view, noView, dir.toStdString());
    if (!noView.empty())
      this->Host->showStatusMessage(QString("MedialABC: the 3D view is left out of report.pdf: %1").arg(noView.c_str()));
  }
  catch (const std::exception& e)
  {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool qSlicerMedialABCModuleWidget::exportReport(const QString& dir, QString* error)
{
  try
  {
    WriteOutputFolder(dir.toStdString(), "medialabc workbench report", [&](const std::string& tmp) {
      QString why;
      if (!this->writeReport(QString::fromStdString(tmp), dir, &why))
        throw Error(why.toStdString());
    });
  }
  catch (const std::exception& e)
  {
    *error = QString::fromStdString(e.what());
    return false;
  }
  this->Host->showStatusMessage("MedialABC: report in " + dir + "/report.pdf");
  return true;
}
