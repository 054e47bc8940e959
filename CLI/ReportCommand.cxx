// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc report --result DIR [--obstruction X,Y,Z ...] --out REPORTDIR`: the AHA 17-segment
// report of a saved result: aha17.tsv + aha17.schema.tsv (Logic/AhaReport), bullseye.png (the
// polar map seen from the apex, coloured by the supplying main branch, the part at risk hatched)
// and report.pdf (one A4 page: a Fig. 20-style 3D view, the bull's-eye, the tables, inputs,
// parameters, the program's version). Drawn with Qt's QPainter on a QImage and a QPdfWriter on Qt's
// "offscreen" platform (no display needed); the 3D view with VTK, whose X11 render window needs an
// X display: without one the page says so, and stderr too.
#include "Commands.h"

#include "AhaReport.h"
#include "AhaSegments.h"
#include "Arguments.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "ResultReader.h"
#include "Tetrahedralization.h"

#include <nlohmann/json.hpp>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifdef MEDIALABC_REPORT_QT
#include "OffscreenGui.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>
#endif

#ifdef MEDIALABC_REPORT_X11
extern "C" {
struct _XDisplay;
_XDisplay* XOpenDisplay(const char*); // Xlib's, declared here: its header's macros clash with Qt's
int XCloseDisplay(_XDisplay*);
}
#endif

using namespace medialabc;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// What the report shows, gathered before anything is written.
struct ReportData
{
  std::string result;
  SavedResult saved;
  TetMesh lv;
  std::vector<double> tetVolume;
  std::vector<int> tetSegment;
  std::vector<Vec3> obstructions;
  AtRiskSummary risk;
  std::vector<int> tetAtRisk; // with obstructions
  AhaTable table;
  nlohmann::json summary; // the run's summary.json (empty if unreadable)
  AhaLandmarks landmarks;
  bool segmentsStored = false; // AHASegment read from lv_territories.vtu
};

std::string Fixed(double v, int decimals)
{
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals))
    v = 0.0; // no "-0.0"
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

std::string Point(const Vec3& p)
{
  return "(" + Fixed(p[0], 1) + ", " + Fixed(p[1], 1) + ", " + Fixed(p[2], 1) + ")";
}

/// The LV tets of the saved result as a core mesh (ReadSavedResult has checked them).
TetMesh LVMesh(vtkUnstructuredGrid* grid)
{
  TetMesh m;
  m.points.resize(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    grid->GetPoint(i, m.points[i].data());
  m.tets.resize(grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    grid->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
      m.tets[c][k] = int(ids[k]);
  }
  return m;
}

/// The arteries' names: their files' stems from summary.json ("lca"), else artery0, ...
std::vector<std::string> ArteryNames(const nlohmann::json& summary, int count)
{
  std::vector<std::string> names;
  for (int a = 0; a < count; ++a)
  {
    std::string name = "artery" + std::to_string(a);
    if (summary.contains("arteries") && summary["arteries"].is_array() && a < int(summary["arteries"].size()))
    {
      const nlohmann::json& j = summary["arteries"][a];
      if (j.contains("file") && j["file"].is_string())
        name = std::filesystem::path(j["file"].get<std::string>()).stem().string();
    }
    names.push_back(name.empty() ? "artery" + std::to_string(a) : name);
  }
  return names;
}

/// The report's line on the sensitivity of the at-risk volume: the sweep `run --sensitivity` stored in
/// summary.json, when it was made for the report's obstruction points.
[[maybe_unused]] std::string SensitivityLine(const ReportData& d)
{
  const std::string what = "Sensitivity of the at-risk volume to delta_min (x 0.5-2) and the theta_max percentile (90-99): ";
  if (d.obstructions.empty())
    return what + "no obstruction given";
  if (!d.summary.contains("sensitivity"))
    return what + "not computed (medialabc run --sensitivity with these obstruction points computes it)";
  const nlohmann::json& s = d.summary["sensitivity"];
  bool same = s.contains("obstructions_lps") && s["obstructions_lps"].is_array() &&
              s["obstructions_lps"].size() == d.obstructions.size() && s.contains("at_risk") &&
              s["at_risk"].is_array() && s["at_risk"].size() == d.obstructions.size();
  for (std::size_t k = 0; same && k < d.obstructions.size(); ++k)
    for (int c = 0; same && c < 3; ++c)
    {
      const nlohmann::json& v = s["obstructions_lps"][k];
      same = v.is_array() && v.size() == 3 && v[c].is_number() && std::abs(v[c].get<double>() - d.obstructions[k][c]) < 1e-6;
    }
  if (!same)
    return what + "the run's sweep was for other obstruction points (medialabc run --sensitivity with these computes it)";
  std::string line = what;
  for (std::size_t k = 0; k < d.obstructions.size(); ++k)
    line += (k ? "; " : "") + std::string("obstruction ") + std::to_string(k + 1) + ": " +
            (s["at_risk"][k].is_string() ? s["at_risk"][k].get<std::string>() : "?");
  if (s.contains("settings") && s["settings"].is_number())
    line += " (" + std::to_string(s["settings"].get<int>()) + " settings)";
  return line;
}

ReportData Gather(const std::string& result, const std::vector<Vec3>& obstructions, const AhaLandmarks& landmarks)
{
  namespace fs = std::filesystem;
  if (fs::is_directory(result) && fs::exists(result + "/centerline.vtp") && !fs::exists(result + "/lv_territories.vtu"))
    throw Error(result + ": the result has no LV (the run had no --lv), so it has no AHA segments to report");
  ReportData d;
  d.result = result;
  d.obstructions = obstructions;
  d.landmarks = landmarks;
  d.saved = ReadSavedResult(result);
  d.lv = LVMesh(d.saved.lvTets);
  d.tetVolume.resize(d.lv.tets.size());
  for (std::size_t t = 0; t < d.lv.tets.size(); ++t)
    d.tetVolume[t] = TetVolume(d.lv, int(t));
  try
  {
    std::ifstream in(result + "/summary.json");
    d.summary = nlohmann::json::parse(in);
  }
  catch (const std::exception&)
  {
    d.summary = nlohmann::json::object();
  }
  const AxisForest& forest = d.saved.index->Forest();
  const AhaFrame frame = FindAhaFrame(d.lv, forest, landmarks);
  const bool given = landmarks.apex || landmarks.base || landmarks.rvInsertion;
  vtkDataArray* stored = d.saved.lvTets->GetCellData()->GetArray("AHASegment");
  if (!given && stored && stored->GetNumberOfComponents() == 1 &&
      stored->GetNumberOfTuples() == vtkIdType(d.lv.tets.size()))
  {
    d.tetSegment.resize(d.lv.tets.size());
    for (std::size_t t = 0; t < d.lv.tets.size(); ++t)
    {
      const double v = stored->GetTuple1(vtkIdType(t));
      if (!(v >= 1 && v <= 17 && v == std::floor(v)))
        throw Error(result + "/lv_territories.vtu: AHASegment of cell " + std::to_string(t) + " is not 1-17");
      d.tetSegment[t] = int(v);
    }
    d.segmentsStored = true;
  }
  else
    d.tetSegment = AhaSegments(d.lv, frame);
  int arteries = 0;
  for (int a : forest.artery)
    arteries = std::max(arteries, a + 1);
  const TerritoryIndex& index = *d.saved.index;
  if (!obstructions.empty())
  {
    d.risk = index.QueryAll(obstructions);
    d.tetAtRisk = index.MarkAtRisk(d.risk.all, d.saved.tetNode);
  }
  d.table = BuildAhaTable(forest, ArteryNames(d.summary, arteries), frame, d.saved.tetNode, d.tetVolume, d.tetSegment,
                          obstructions.empty() ? nullptr : &d.tetAtRisk);
  return d;
}

#ifdef MEDIALABC_REPORT_QT

/// Distinct colours for the main branches (Tableau 10).
QColor BranchColor(int b)
{
  static const QColor kColors[] = {QColor(78, 121, 167), QColor(242, 142, 43), QColor(225, 87, 89),
                                   QColor(118, 183, 178), QColor(89, 161, 79), QColor(237, 201, 72),
                                   QColor(176, 122, 161), QColor(255, 157, 167), QColor(156, 117, 95),
                                   QColor(186, 176, 172)};
  return kColors[b % 10];
}

QColor Pastel(const QColor& c) { return QColor((c.red() + 255) / 2, (c.green() + 255) / 2, (c.blue() + 255) / 2); }

/// The annular sector of segment s in a bull's-eye of radius R about c. Angles as Qt takes them:
/// degrees counter-clockwise from 3 o'clock; seen from the apex, anterior at the top, septum left.
QPainterPath SegmentPath(int s, const QPointF& c, double R, double* midAngle, double* midRadius)
{
  const int ring = AhaRing(s);
  const double outer = R * (4 - ring) / 4.0, inner = R * (3 - ring) / 4.0;
  QPainterPath path;
  if (ring == 3)
  {
    path.addEllipse(c, outer, outer);
    *midAngle = 90, *midRadius = 0;
    return path;
  }
  // Segment 1 (7) spans 60-120 degrees, the others follow counter-clockwise; 13 spans 45-135.
  const double start = ring == 2 ? 45.0 + 90.0 * (s - 13) : 60.0 + 60.0 * ((s - 1) % 6);
  const double span = ring == 2 ? 90.0 : 60.0;
  const QRectF o(c.x() - outer, c.y() - outer, 2 * outer, 2 * outer), i(c.x() - inner, c.y() - inner, 2 * inner, 2 * inner);
  path.arcMoveTo(o, start);
  path.arcTo(o, start, span);
  path.arcTo(i, start + span, -span);
  path.closeSubpath();
  *midAngle = start + span / 2, *midRadius = (outer + inner) / 2;
  return path;
}

/// The bull's-eye in `square`, with its legend in `legend` (if not empty).
void DrawBullseye(QPainter& p, const QRectF& square, const QRectF& legend, const AhaTable& t, double fontPx)
{
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF c = square.center();
  const double R = square.width() / 2 * 0.86;
  QFont font = p.font();
  font.setPixelSize(int(fontPx));
  for (int s = 1; s <= 17 && !square.isEmpty(); ++s)
  {
    const AhaRow& row = t.rows[s - 1];
    double mid = 0, radius = 0;
    const QPainterPath path = SegmentPath(s, c, R, &mid, &radius);
    const QColor fill = row.supplying < 0 ? QColor(230, 230, 230) : BranchColor(row.supplying);
    p.setPen(QPen(Qt::white, std::max(1.0, fontPx / 8)));
    p.setBrush(fill);
    p.drawPath(path);
    const double share = row.volumeMm3 > 0 ? row.atRiskMm3 / row.volumeMm3 : 0.0;
    if (t.withRisk && share > 0)
    {
      // The part at risk: a hatched band from the inner edge, as deep as the share at risk.
      const int ring = AhaRing(s);
      const double inner = R * (3 - ring) / 4.0, outer = R * (4 - ring) / 4.0;
      const double edge = ring == 3 ? outer * std::sqrt(share) : inner + share * (outer - inner);
      QPainterPath band;
      band.addEllipse(c, edge, edge);
      if (ring < 3)
      {
        QPainterPath hole;
        hole.addEllipse(c, inner, inner);
        band = band.subtracted(hole);
      }
      p.setPen(Qt::NoPen);
      p.setBrush(QBrush(QColor(20, 20, 20), Qt::BDiagPattern));
      p.drawPath(band.intersected(path));
      p.setBrush(QBrush(QColor(20, 20, 20), Qt::FDiagPattern));
      p.drawPath(band.intersected(path));
    }
  }
  for (int s = 1; s <= 17 && !square.isEmpty(); ++s) // the numbers over every fill
  {
    const AhaRow& row = t.rows[s - 1];
    double mid = 0, radius = 0;
    SegmentPath(s, c, R, &mid, &radius);
    const double share = row.volumeMm3 > 0 ? row.atRiskMm3 / row.volumeMm3 : 0.0;
    const QPointF at(c.x() + radius * std::cos(mid * kPi / 180), c.y() - radius * std::sin(mid * kPi / 180));
    const double supplyShare = row.supplying < 0 ? 0.0 : row.branchMm3[row.supplying] / row.volumeMm3;
    // With obstructions the share at risk, else the supplying branch's share.
    const std::string lines = std::to_string(s) + "\n" +
                              Fixed(100 * (t.withRisk ? share : supplyShare), 0) + " %";
    QFont bold = font;
    bold.setBold(true);
    p.setFont(bold);
    const QRectF box(at.x() - 4 * fontPx, at.y() - 1.6 * fontPx, 8 * fontPx, 3.2 * fontPx);
    p.setPen(QColor(255, 255, 255));
    for (double dx : {-1.0, 1.0}) // a light halo keeps the numbers legible on the hatching
      for (double dy : {-1.0, 1.0})
        p.drawText(box.translated(dx * fontPx / 12, dy * fontPx / 12), Qt::AlignCenter, QString::fromStdString(lines));
    p.setPen(Qt::black);
    p.drawText(box, Qt::AlignCenter, QString::fromStdString(lines));
  }
  p.setFont(font);
  p.setPen(Qt::black);
  const double w = 8 * fontPx;
  if (!square.isEmpty())
  {
  p.drawText(QRectF(c.x() - w / 2, square.top(), w, 1.3 * fontPx), Qt::AlignCenter, "anterior");
  p.drawText(QRectF(c.x() - w / 2, square.bottom() - 1.3 * fontPx, w, 1.3 * fontPx), Qt::AlignCenter, "inferior");
  p.save();
  p.translate(square.left() + 0.7 * fontPx, c.y());
  p.rotate(-90);
  p.drawText(QRectF(-w / 2, -0.7 * fontPx, w, 1.4 * fontPx), Qt::AlignCenter, "septal");
  p.restore();
  p.save();
  p.translate(square.right() - 0.7 * fontPx, c.y());
  p.rotate(90);
  p.drawText(QRectF(-w / 2, -0.7 * fontPx, w, 1.4 * fontPx), Qt::AlignCenter, "lateral");
  p.restore();
  }

  if (!legend.isEmpty())
  {
    const double row = 1.5 * fontPx;
    int k = 0;
    const int perColumn = std::max(1, int(legend.height() / row));
    const double columnWidth = legend.width() / std::max(1, (int(t.branches.size()) + 1 + perColumn - 1) / perColumn);
    auto entry = [&](const QBrush& brush, const std::string& text) {
      const double x = legend.left() + (k / perColumn) * columnWidth, y = legend.top() + (k % perColumn) * row;
      p.setPen(Qt::NoPen);
      p.setBrush(Qt::white);
      p.drawRect(QRectF(x, y + 0.15 * fontPx, 1.1 * fontPx, 1.1 * fontPx));
      p.setBrush(brush);
      p.setPen(QPen(Qt::gray, 1));
      p.drawRect(QRectF(x, y + 0.15 * fontPx, 1.1 * fontPx, 1.1 * fontPx));
      p.setPen(Qt::black);
      p.drawText(QRectF(x + 1.5 * fontPx, y, columnWidth - 1.6 * fontPx, row), Qt::AlignLeft | Qt::AlignVCenter,
                 QString::fromStdString(text));
      ++k;
    };
    for (std::size_t b = 0; b < t.branches.size(); ++b)
      entry(BranchColor(int(b)), t.branches[b].label);
    if (t.withRisk)
      entry(QBrush(QColor(20, 20, 20), Qt::DiagCrossPattern), "at risk (band depth: share)");
  }
  p.restore();
}

/// An X display VTK's render window can open (VTK aborts the process when it cannot).
bool HaveDisplay(std::string& why)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    why = "no X display (DISPLAY is not set)";
    return false;
  }
#ifdef MEDIALABC_REPORT_X11
  _XDisplay* x = XOpenDisplay(display);
  if (!x)
  {
    why = std::string("the X display ") + display + " cannot be opened";
    return false;
  }
  XCloseDisplay(x);
  return true;
#else
  why = "built without X11";
  return false;
#endif
}

/// The Fig. 20-style view: the LV's outer surface in pastel territory colours with the myocardium at
/// risk dark green, the arteries in their branch colours (light grey where at risk), the obstructions
/// red; seen from the anterior wall (segment 1), the base up. Null when there is no display (`why`).
QImage Render3D(const ReportData& d, std::string& why, int width, int height)
{
  if (!HaveDisplay(why))
    return {};
  const AxisForest& forest = d.saved.index->Forest();
  std::vector<int> segmentBranch;
  MainBranches(forest, d.table.arteries, d.table.frame.ladPath, segmentBranch);
  auto rgb = [](vtkUnsignedCharArray* a, const QColor& c) {
    a->InsertNextTuple3(c.red(), c.green(), c.blue());
  };
  vtkNew<vtkUnstructuredGrid> grid;
  grid->ShallowCopy(d.saved.lvTets);
  vtkNew<vtkUnsignedCharArray> tetColor;
  tetColor->SetName("Colors");
  tetColor->SetNumberOfComponents(3);
  for (std::size_t t = 0; t < d.lv.tets.size(); ++t)
  {
    const int s = forest.segment[d.saved.tetNode[t]];
    if (!d.tetAtRisk.empty() && d.tetAtRisk[t])
      rgb(tetColor, QColor(0, 100, 0));
    else
      rgb(tetColor, Pastel(BranchColor(s >= 0 && s < int(segmentBranch.size()) ? segmentBranch[s] : 0)));
  }
  grid->GetCellData()->AddArray(tetColor);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  vtkNew<vtkPolyDataMapper> lvMapper;
  lvMapper->SetInputConnection(surface->GetOutputPort());
  lvMapper->SetScalarModeToUseCellFieldData();
  lvMapper->SelectColorArray("Colors");
  lvMapper->SetColorModeToDirectScalars();
  lvMapper->ScalarVisibilityOn();
  vtkNew<vtkActor> lvActor;
  lvActor->SetMapper(lvMapper);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(lvActor);

  vtkNew<vtkXMLPolyDataReader> reader;
  vtkNew<vtkPolyData> vessels;
  try
  {
    const QuietVtkWarnings quiet;
    ReadXmlFile(reader, d.result + "/arteries.vtp", "artery surfaces");
    vessels->ShallowCopy(reader->GetOutput());
  }
  catch (const Error&)
  {
  }
  if (vtkDataArray* seg = vessels->GetCellData()->GetArray("SegmentId"))
  {
    std::vector<char> atRisk(segmentBranch.size(), 0);
    for (int s : d.risk.all.downstreamSegments)
      if (s >= 0 && s < int(atRisk.size()))
        atRisk[s] = 1;
    vtkNew<vtkUnsignedCharArray> color;
    color->SetName("Colors");
    color->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < vessels->GetNumberOfCells(); ++c)
    {
      const int s = int(seg->GetTuple1(c));
      const bool valid = s >= 0 && s < int(segmentBranch.size());
      rgb(color, valid && atRisk[s] ? QColor(211, 211, 211) : BranchColor(valid ? segmentBranch[s] : 0).darker(130));
    }
    vessels->GetCellData()->AddArray(color);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(vessels);
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("Colors");
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
  for (const Vec3& o : d.obstructions)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(o.data());
    sphere->SetRadius(2.0);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.1, 0.1);
    renderer->AddActor(actor);
  }
  const AhaFrame& f = d.table.frame;
  const double a = -30 * kPi / 180; // the middle of segment 1, the anterior wall
  const Vec3 anterior = std::cos(a) * f.rvInsertion + std::sin(a) * f.septal;
  const Vec3 focal = f.apex + (0.5 * f.baseMm) * f.axis;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(focal.data());
  const Vec3 eye = focal + (4.0 * f.baseMm) * anterior;
  camera->SetPosition(eye.data());
  camera->SetViewUp(f.axis.data());
  renderer->ResetCamera();
  camera->Zoom(1.1);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  QImage out(dims[0], dims[1], QImage::Format_RGB888);
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y) // VTK's rows run bottom up
    std::copy(pixels + std::size_t(dims[1] - 1 - y) * dims[0] * 3, pixels + std::size_t(dims[1] - y) * dims[0] * 3,
              out.scanLine(y));
  return out;
}

/// One row of text cells at the given x positions.
void Row(QPainter& p, double y, double height, const std::vector<double>& x, const std::vector<std::string>& cells,
         double right)
{
  for (std::size_t k = 0; k < cells.size() && k < x.size(); ++k)
  {
    const double end = k + 1 < x.size() ? x[k + 1] : right;
    p.drawText(QRectF(x[k], y, end - x[k] - 8, height), Qt::AlignLeft | Qt::AlignVCenter,
               QString::fromStdString(cells[k]));
  }
}

std::vector<std::string> InputLines(const ReportData& d)
{
  std::vector<std::string> lines;
  const nlohmann::json& s = d.summary;
  lines.push_back("Result folder: " + d.result);
  if (s.contains("arteries") && s["arteries"].is_array())
    for (std::size_t a = 0; a < s["arteries"].size(); ++a)
    {
      const nlohmann::json& j = s["arteries"][a];
      std::string line = "Artery " + std::to_string(a) + " (" + d.table.arteries[a] + "): " + j.value("file", std::string("?"));
      if (j.contains("thresholds") && j["thresholds"].is_object())
      {
        const nlohmann::json& t = j["thresholds"];
        line += "; delta_min " + Fixed(t.value("delta_min", 0.0), 2) + (t.value("delta_min_auto", false) ? " (auto)" : "") +
                ", theta_max " + Fixed(t.value("theta_max_deg", 0.0), 1) + " deg";
        if (t.contains("theta_max_percentile") && t["theta_max_percentile"].is_number())
          line += " (percentile " + Fixed(t["theta_max_percentile"].get<double>(), 0) + ")";
      }
      line += "; assignment " + j.value("assignment", std::string("?"));
      lines.push_back(line);
    }
  if (s.contains("lv") && s["lv"].is_object())
    lines.push_back("LV: " + s["lv"].value("file", std::string("?")) + ", " +
                    std::to_string(s["lv"].value("cells", 0)) + " tets, assignment " +
                    s["lv"].value("assignment", std::string("?")));
  const AhaFrame& f = d.table.frame;
  lines.push_back("AHA frame: long axis from the " + f.axisFrom + ", apex " + Point(f.apex) + ", base centre " +
                  Point(f.BaseCentre()) + ", cavity tip " + Fixed(f.cavityTipMm, 1) + " mm above the apex");
  lines.push_back("Anterior RV insertion from the " + f.rvFrom +
                  (f.rvFrom == "LAD" ? " (the path to the most apical axis node, its course 30-80 % up the LV)" : "") +
                  "; segments " + (d.segmentsStored ? "as stored in lv_territories.vtu" : "computed for this report"));
  return lines;
}

void WritePng(const ReportData& d, const std::string& path)
{
  QImage image(1560, 1150, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  QFont font = p.font();
  font.setPixelSize(27);
  p.setFont(font);
  p.drawText(QRectF(20, 10, 1520, 40), Qt::AlignLeft,
             d.obstructions.empty() ? "AHA 17 segments seen from the apex: colour = supplying main branch, % = its share"
                                    : "AHA 17 segments seen from the apex: colour = supplying main branch, "
                                      "hatched and % = share at risk");
  DrawBullseye(p, QRectF(20, 60, 1060, 1060), QRectF(1100, 120, 450, 1000), d.table, 26);
  p.end();
  if (!image.save(QString::fromStdString(path), "PNG"))
    throw Error(path + ": could not be written");
}

void WritePdf(const ReportData& d, const QImage& view, const std::string& noView, const std::string& path)
{
  QPdfWriter pdf(QString::fromStdString(path));
  pdf.setPageSize(QPageSize(QPageSize::A4));
  pdf.setResolution(300);
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  pdf.setTitle("MedialABC report");
  pdf.setCreator("medialabc " MEDIALABC_VERSION);
  QPainter p(&pdf);
  if (!p.isActive())
    throw Error(path + ": could not be written");
  const double W = pdf.width(), margin = 110, right = W - margin;
  QFont font = p.font();
  auto setFont = [&](double px, bool bold = false) {
    font.setPixelSize(int(px));
    font.setBold(bold);
    p.setFont(font);
  };
  setFont(50, true);
  p.drawText(QRectF(margin, 80, right - margin, 80), Qt::AlignLeft | Qt::AlignVCenter,
             "MedialABC report: coronary territories on the AHA 17-segment model");
  setFont(30);
  p.drawText(QRectF(margin, 160, right - margin, 44), Qt::AlignLeft | Qt::AlignVCenter,
             QString::fromStdString("LV volume " + Fixed(d.table.lvVolumeMm3 / 1000, 1) + " mL; segments after Cerqueira et al., "
                                    "Circulation 2002 (bull's-eye seen from the apex)"));

  // The 3D view and the bull's-eye.
  const QRectF viewBox(margin, 230, 1120, 1040);
  if (!view.isNull())
    p.drawImage(viewBox, view);
  else
  {
    p.setPen(QPen(Qt::gray, 3));
    p.drawRect(viewBox);
    setFont(36);
    p.setPen(Qt::black);
    p.drawText(viewBox.adjusted(40, 40, -40, -40), Qt::AlignCenter | Qt::TextWordWrap,
               QString::fromStdString("3D view not rendered: " + noView +
                                      ". VTK's render window needs an X display: run under xvfb-run -a for it."));
  }
  setFont(28);
  p.drawText(QRectF(viewBox.left(), viewBox.bottom() + 4, viewBox.width(), 40), Qt::AlignLeft | Qt::AlignVCenter,
             d.obstructions.empty() ? "Territories by main branch, seen from the anterior wall"
                                    : "Myocardium at risk (dark green), at-risk arteries (grey), obstructions (red)");
  DrawBullseye(p, QRectF(viewBox.right() + 60, 230, 1060, 1060), QRectF(), d.table, 28);

  // The legend across the page.
  DrawBullseye(p, QRectF(), QRectF(margin, 1330, right - margin, 150), d.table, 30);

  // The segment table.
  double y = 1500;
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "AHA segments");
  y += 52;
  const std::vector<double> x = {margin, margin + 80, margin + 560, margin + 760, margin + 920, margin + 1620,
                                 margin + 1800, margin + 2030};
  setFont(28, true);
  const double line = 40;
  Row(p, y, line, x, {"#", "segment", "volume mL", "% of LV", "supplied mostly by", "share", d.table.withRisk ? "at risk mL" : "",
                     d.table.withRisk ? "at risk %" : ""}, right);
  y += line;
  setFont(28);
  for (const AhaRow& r : d.table.rows)
  {
    if (r.segment % 2 == 0)
    {
      p.fillRect(QRectF(margin - 10, y, right - margin + 20, line), QColor(242, 242, 242));
    }
    const double share = r.supplying < 0 ? 0.0 : r.branchMm3[r.supplying] / r.volumeMm3;
    Row(p, y, line, x,
        {std::to_string(r.segment), AhaSegmentName(r.segment), Fixed(r.volumeMm3 / 1000, 2),
         Fixed(100 * r.volumeMm3 / d.table.lvVolumeMm3, 1),
         r.supplying < 0 ? "none" : d.table.branches[r.supplying].label, Fixed(100 * share, 0) + " %",
         d.table.withRisk ? Fixed(r.atRiskMm3 / 1000, 2) : "",
         d.table.withRisk ? Fixed(100 * (r.volumeMm3 > 0 ? r.atRiskMm3 / r.volumeMm3 : 0.0), 0) + " %" : ""},
        right);
    y += line;
  }

  // The myocardium at risk.
  y += 24;
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "Myocardium at risk");
  y += 52;
  setFont(28);
  const double lv = d.table.lvVolumeMm3 > 0 ? d.table.lvVolumeMm3 : 1.0;
  if (d.obstructions.empty())
  {
    p.drawText(QRectF(margin, y, right - margin, line), Qt::AlignLeft | Qt::AlignVCenter,
               "no obstruction given (medialabc report --obstruction X,Y,Z)");
    y += line;
  }
  else
  {
    const std::vector<double> rx = {margin, margin + 330, margin + 900, margin + 1300, margin + 1600, margin + 1850};
    setFont(28, true);
    Row(p, y, line, rx, {"obstruction", "point (LPS mm)", "nearest segment", "wall distance", "at risk mL", "% of LV"}, right);
    y += line;
    setFont(28);
    const AxisForest& forest = d.saved.index->Forest();
    for (std::size_t k = 0; k <= d.obstructions.size(); ++k)
    {
      const bool all = k == d.obstructions.size();
      const AtRisk& a = all ? d.risk.all : d.risk.single[k];
      const int g = all || a.nodes.empty() ? -1 : a.nodes[0];
      Row(p, y, line, rx,
          {all ? "union" : "obstruction " + std::to_string(k + 1), all ? "" : Point(d.obstructions[k]),
           g < 0 ? "" : d.table.arteries[forest.artery[g]] + " S" + std::to_string(forest.segment[g]),
           all ? "" : Fixed(a.distanceMm, 1) + " mm", Fixed(a.volumeMm3 / 1000, 2), Fixed(100 * a.volumeMm3 / lv, 1)},
          right);
      y += line;
    }
  }
  {
    const QRectF box(margin, y, right - margin, 200);
    const QString text = QString::fromStdString(SensitivityLine(d));
    const QRectF used = p.boundingRect(box, Qt::AlignLeft | Qt::TextWordWrap, text);
    p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, text);
    y += used.height() + 24;
  }

  // Inputs, parameters, version.
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "Inputs and parameters");
  y += 52;
  setFont(26);
  for (const std::string& text : InputLines(d))
  {
    const QRectF box(margin, y, right - margin, 200);
    const QRectF used = p.boundingRect(box, Qt::AlignLeft | Qt::TextWordWrap, QString::fromStdString(text));
    p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, QString::fromStdString(text));
    y += used.height() + 4;
  }
  p.drawText(QRectF(margin, pdf.height() - 110, right - margin, 40), Qt::AlignLeft | Qt::AlignVCenter,
             "medialabc " MEDIALABC_VERSION " (AGPL-3.0-or-later): a research tool, not a medical device");
  p.end();
}

#endif

} // namespace

namespace medialabc::cli {

int Report(const std::vector<std::string>& args)
{
  std::string result, out;
  std::vector<Vec3> points;
  AhaLandmarks landmarks;
  bool ras = false;
  bool force = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--result")
      result = value();
    else if (a == "--obstruction")
      points.push_back(ParsePoint(value(), a));
    else if (a == "--apex")
      landmarks.apex = ParsePoint(value(), a);
    else if (a == "--base")
      landmarks.base = ParsePoint(value(), a);
    else if (a == "--rv-insertion")
      landmarks.rvInsertion = ParsePoint(value(), a);
    else if (a == "--out")
      out = value();
    else if (a == "--ras")
      ras = true;
    else if (a == "--force")
      force = true;
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (result.empty())
    throw UsageError("report needs --result DIR");
  if (out.empty())
    throw UsageError("report needs --out REPORTDIR");
  if (ras) // results are LPS
  {
    for (Vec3& p : points)
      p = FlipRasLps(p);
    for (std::optional<Vec3>* l : {&landmarks.apex, &landmarks.base, &landmarks.rvInsertion})
      if (*l)
        **l = FlipRasLps(**l);
  }
#ifndef MEDIALABC_REPORT_QT
  throw Error("report: this medialabc was built without Qt 5 (QtGui), which draws bullseye.png and report.pdf");
#else
  const OutputPolicy policy{force, {result + "/summary.json"}, {}};
  RequireOutputFolder(out, policy);
  const ReportData d = Gather(result, points, landmarks);

  EnsureOffscreenGui("medialabc report");
  std::string noView;
  const QImage view = Render3D(d, noView, 1120, 1040);
  if (view.isNull())
    std::cerr << "medialabc report: the 3D view is left out of report.pdf: " << noView
              << " (run under xvfb-run -a for it)" << std::endl;
  WriteOutputFolder(out, "medialabc report", [&](const std::string& dir) {
    WriteAhaTable(d.table, dir + "/aha17.tsv", dir + "/aha17.schema.tsv");
    WritePng(d, dir + "/bullseye.png");
    WritePdf(d, view, noView, dir + "/report.pdf");
  }, policy);
  return 0;
#endif
}

} // namespace medialabc::cli
