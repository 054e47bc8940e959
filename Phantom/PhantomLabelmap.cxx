// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PhantomLabelmap.h"

#include "PhantomGeometry.h"

#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <nlohmann/json.hpp>
#include <vtkImageStencilData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataToImageStencil.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace medialabc::phantom {

namespace {

using Axes = std::array<std::array<double, 3>, 3>;

// The grid's axes: L, P, S turned by `degrees` about (1, 1, 1) / sqrt(3). axes[a] is axis a in LPS.
Axes TurnedAxes(double degrees) {
  const double u = 1 / std::sqrt(3.0);
  Axes axes{};
  for (int a = 0; a < 3; ++a) {
    Point e{0, 0, 0};
    e[a] = 1;
    const Point t = Rotate(e, {u, u, u}, Rad(degrees));
    axes[a] = {t[0], t[1], t[2]};
  }
  return axes;
}

double Along(const Axes& axes, int a, const double p[3]) {
  return axes[a][0] * p[0] + axes[a][1] * p[1] + axes[a][2] * p[2];
}

// `mesh` with each point p replaced by its coordinates along the grid's axes.
vtkSmartPointer<vtkPolyData> InGridFrame(vtkPolyData* mesh, const Axes& axes) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(mesh);
  vtkPoints* points = out->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p) {
    double x[3];
    points->GetPoint(p, x);
    points->SetPoint(p, Along(axes, 0, x), Along(axes, 1, x), Along(axes, 2, x));
  }
  return out;
}

// Sets the voxels inside `mesh` (already in the grid's frame) to `label`.
void Paint(PhantomLabelmap& map, vtkPolyData* mesh, const double start[3], std::uint8_t label) {
  const std::array<int, 3>& n = map.dims;
  vtkNew<vtkPolyDataToImageStencil> stencil;
  stencil->SetInputData(mesh);
  stencil->SetOutputOrigin(start);
  stencil->SetOutputSpacing(map.spacing.data());
  stencil->SetOutputWholeExtent(0, n[0] - 1, 0, n[1] - 1, 0, n[2] - 1);
  stencil->Update();
  vtkImageStencilData* data = stencil->GetOutput();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      int iter = 0, r1 = 0, r2 = 0;
      while (data->GetNextExtent(r1, r2, 0, n[0] - 1, j, k, iter))
        std::fill_n(map.labels.begin() + std::ptrdiff_t((std::size_t(k) * n[1] + j) * n[0] + r1), r2 - r1 + 1, label);
    }
}

// The eight corners of the aortic root's bounding box.
std::vector<Point> AortaCorners(const AorticRoot& a) {
  std::vector<Point> corners;
  for (int c = 0; c < 8; ++c)
    corners.push_back({a.bottom[0] + (c & 1 ? a.radius : -a.radius), a.bottom[1] + (c & 2 ? a.radius : -a.radius),
                       a.bottom[2] + (c & 4 ? a.height : 0.0)});
  return corners;
}

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

} // namespace

PhantomLabelmap RasterizePhantom(const Phantom& phantom, const LabelmapGrid& grid) {
  for (double s : grid.spacing)
    if (!(s >= 0.05 && s <= 5.0)) throw std::runtime_error("labelmap voxel sizes must lie in [0.05, 5] mm");
  if (phantom.arteries.size() != 2) throw std::runtime_error("the labelmap needs the phantom's two trees");
  PhantomLabelmap map;
  map.spacing = grid.spacing;
  const Axes axes = TurnedAxes(grid.obliqueDegrees);
  for (int row = 0; row < 3; ++row)
    for (int a = 0; a < 3; ++a) map.direction[row][a] = axes[a][row];
  map.aorta = PlaceAorticRoot(phantom.arteries[0].truth.ostium, phantom.arteries[1].truth.ostium);
  std::vector<ArteryTruth> trees{phantom.arteries[0].truth, phantom.arteries[1].truth};
  const std::vector<std::string> clashes = AorticRootClashes(map.aorta, trees);
  if (!clashes.empty()) throw std::runtime_error(clashes.front());

  std::vector<vtkSmartPointer<vtkPolyData>> meshes{InGridFrame(phantom.lvSurface, axes),
                                                   InGridFrame(phantom.arteries[0].surface, axes),
                                                   InGridFrame(phantom.arteries[1].surface, axes)};
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& mesh : meshes) {
    double b[6];
    mesh->GetBounds(b);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b[2 * a]), hi[a] = std::max(hi[a], b[2 * a + 1]);
  }
  for (const Point& c : AortaCorners(map.aorta))
    for (int a = 0; a < 3; ++a) {
      const double x = Along(axes, a, c.data());
      lo[a] = std::min(lo[a], x), hi[a] = std::max(hi[a], x);
    }
  double start[3];
  std::size_t voxels = 1;
  for (int a = 0; a < 3; ++a) {
    const double s = map.spacing[a];
    start[a] = std::floor(lo[a] / s) * s - 3 * s;
    map.dims[a] = int(std::ceil((hi[a] - start[a]) / s)) + 4;
    voxels *= std::size_t(map.dims[a]);
  }
  if (voxels > (std::size_t(1) << 31)) throw std::runtime_error("the labelmap would exceed 2^31 voxels");
  for (int row = 0; row < 3; ++row)
    map.origin[row] = axes[0][row] * start[0] + axes[1][row] * start[1] + axes[2][row] * start[2];
  map.labels.assign(voxels, 0);

  const std::array<int, 3>& n = map.dims;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Point p;
        for (int row = 0; row < 3; ++row)
          p[row] = map.origin[row] + map.direction[row][0] * map.spacing[0] * i +
                   map.direction[row][1] * map.spacing[1] * j + map.direction[row][2] * map.spacing[2] * k;
        if (Inside(map.aorta, p)) map.labels[(std::size_t(k) * n[1] + j) * n[0] + i] = kAortaLabel;
      }
  Paint(map, meshes[0], start, kLvLabel);
  Paint(map, meshes[1], start, kLcaLabel);
  Paint(map, meshes[2], start, kRcaLabel);
  return map;
}

void WritePhantomLabelmap(const PhantomLabelmap& map, const std::string& path) {
  using Image = itk::Image<unsigned char, 3>;
  itk::ImageIOBase::Pointer io;
  bool compress = true;
  if (EndsWith(path, ".nii") || EndsWith(path, ".nii.gz"))
    io = itk::NiftiImageIO::New(), compress = EndsWith(path, ".gz");
  else if (EndsWith(path, ".nrrd"))
    io = itk::NrrdImageIO::New();
  else if (EndsWith(path, ".mha") || EndsWith(path, ".mhd"))
    io = itk::MetaImageIO::New();
  else
    throw std::runtime_error(path + ": the labelmap's extension must be .nii, .nii.gz, .nrrd, .seg.nrrd, .mha or .mhd");

  auto image = Image::New();
  Image::RegionType region;
  Image::SpacingType spacing;
  Image::PointType origin;
  Image::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, itk::SizeValueType(map.dims[a]));
    spacing[a] = map.spacing[a];
    origin[a] = map.origin[a];
    for (unsigned c = 0; c < 3; ++c) direction[a][c] = map.direction[a][c];
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  image->Allocate();
  std::copy(map.labels.begin(), map.labels.end(), image->GetBufferPointer());
  if (EndsWith(path, ".seg.nrrd")) { // the header 3D Slicer's Segment Editor writes, one layer
    itk::MetaDataDictionary& dict = image->GetMetaDataDictionary();
    const char* names[] = {"LCA", "RCA", "LV", "Aorta"};
    const char* colours[] = {"0.85 0.2 0.2", "0.9 0.55 0.1", "0.55 0.35 0.3", "0.8 0.1 0.4"};
    const std::string extent =
        "0 " + std::to_string(map.dims[0] - 1) + " 0 " + std::to_string(map.dims[1] - 1) + " 0 " + std::to_string(map.dims[2] - 1);
    for (int s = 0; s < 4; ++s) {
      const std::string key = "Segment" + std::to_string(s) + "_";
      itk::EncapsulateMetaData<std::string>(dict, key + "ID", std::string("Segment_") + std::to_string(s + 1));
      itk::EncapsulateMetaData<std::string>(dict, key + "Name", names[s]);
      itk::EncapsulateMetaData<std::string>(dict, key + "Color", colours[s]);
      itk::EncapsulateMetaData<std::string>(dict, key + "LabelValue", std::to_string(s + 1));
      itk::EncapsulateMetaData<std::string>(dict, key + "Layer", "0");
      itk::EncapsulateMetaData<std::string>(dict, key + "Extent", extent);
    }
    itk::EncapsulateMetaData<std::string>(dict, "Segmentation_MasterRepresentation", "Binary labelmap");
    itk::EncapsulateMetaData<std::string>(dict, "Segmentation_ContainedRepresentationNames", "Binary labelmap|");
  }
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetFileName(path);
  writer->SetImageIO(io);
  writer->SetUseCompression(compress);
  writer->SetInput(image);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.GetDescription());
  }
}

std::string LabelmapJson(const PhantomLabelmap& map, const LabelmapGrid& grid, const std::vector<std::string>& files) {
  const AorticRoot& a = map.aorta;
  const nlohmann::ordered_json j = {
      {"files", files},
      {"labels", {{"LCA", kLcaLabel}, {"RCA", kRcaLabel}, {"LV", kLvLabel}, {"Aorta", kAortaLabel}}},
      {"dims", map.dims},
      {"spacing_mm", map.spacing},
      {"oblique_degrees", grid.obliqueDegrees},
      {"origin_lps", map.origin},
      {"direction_lps", map.direction},
      {"aortic_root", {{"bottom_centre", {Round4(a.bottom[0]), Round4(a.bottom[1]), Round4(a.bottom[2])}},
                       {"radius_mm", Round4(a.radius)},
                       {"height_mm", a.height}}}};
  return j.dump(2) + "\n";
}

} // namespace medialabc::phantom
