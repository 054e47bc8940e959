// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ReportView3D.h"

#include "Bullseye.h"
#include "MedialABCIO.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#ifdef MEDIALABC_REPORT_X11
extern "C" {
struct _XDisplay;
_XDisplay* XOpenDisplay(const char*); // Xlib's, declared here: its header's macros clash with Qt's
int XCloseDisplay(_XDisplay*);
}
#endif

namespace medialabc {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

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

QImage RenderReportView(const ReportData& d, std::string& why, int width, int height)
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

} // namespace medialabc
