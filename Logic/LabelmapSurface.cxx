// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LabelmapSurface.h"

#include "IO/FromPolyData.h"
#include "IO/QuietVtkWarnings.h"
#include "Types.h"

// OpenMesh's VectorT leaves its coordinates uninitialised by design; GCC 12 warns inside its property vectors.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModEdgeLengthT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#pragma GCC diagnostic pop

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkReverseSense.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <numeric>
#include <sstream>
#include <thread>

namespace medialabc {
namespace {

/// Signed volumes enclosed by the triangles of each region (`regions` per point, or all in region 0).
std::vector<double> RegionVolumes(vtkPolyData* mesh, vtkDataArray* regions, int count)
{
  std::vector<double> volumes(std::size_t(std::max(count, 1)), 0.0);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    if (n != 3)
      continue;
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    const double v = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                      a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    volumes[regions ? std::size_t(regions->GetTuple1(ids[0])) : 0] += v;
  }
  return volumes;
}

std::string Mm3(double v)
{
  std::ostringstream s;
  s.precision(v < 10 ? 2 : 0);
  s << std::fixed << v << " mm^3";
  return s.str();
}

struct DoubleTraits : OpenMesh::DefaultTraits
{
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using HalfedgeMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

} // namespace

vtkSmartPointer<vtkPolyData> Decimated(vtkPolyData* surface, double edgeLength)
{
  HalfedgeMesh mesh;
  std::vector<HalfedgeMesh::VertexHandle> vertices;
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    double p[3];
    surface->GetPoint(v, p);
    vertices.push_back(mesh.add_vertex({p[0], p[1], p[2]}));
  }
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3 && !mesh.add_face(vertices[ids[0]], vertices[ids[1]], vertices[ids[2]]).is_valid())
      throw Error("decimation: the surface is not a 2-manifold");
  mesh.request_face_normals();
  mesh.update_face_normals();

  namespace D = OpenMesh::Decimater;
  D::DecimaterT<HalfedgeMesh> decimater(mesh);
  D::ModQuadricT<HalfedgeMesh>::Handle quadric;  // the order of collapses
  D::ModEdgeLengthT<HalfedgeMesh>::Handle length;
  D::ModNormalDeviationT<HalfedgeMesh>::Handle normals;
  D::ModAspectRatioT<HalfedgeMesh>::Handle aspect;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  decimater.add(length);
  decimater.module(length).set_edge_length(edgeLength);
  decimater.module(length).set_binary(true);
  decimater.add(normals);
  decimater.module(normals).set_normal_deviation(20.0);
  decimater.add(aspect);
  decimater.module(aspect).set_aspect_ratio(5.0);
  decimater.module(aspect).set_binary(true);
  decimater.initialize();
  decimater.decimate();
  mesh.garbage_collection();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> triangles;
  for (const auto f : mesh.faces())
  {
    vtkIdType corner[3], k = 0;
    for (const auto v : mesh.fv_range(f))
      corner[k++] = v.idx();
    triangles->InsertNextCell(3, corner);
  }
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(triangles);
  return out;
}

LabelmapSegment ResolveLabel(const Labelmap& map, const std::string& label, const std::string& file)
{
  const auto named = map.segments.find(label);
  if (named != map.segments.end())
    return named->second;
  char* end = nullptr;
  const long value = std::strtol(label.c_str(), &end, 10);
  if (!label.empty() && *end == '\0' && value >= std::numeric_limits<std::int32_t>::min() &&
      value <= std::numeric_limits<std::int32_t>::max())
  {
    LabelmapSegment segment{int(value), 0};
    if (map.layers > 1)
    {
      int found = 0;
      for (const auto& [name, s] : map.segments)
        if (s.label == segment.label)
          segment = s, ++found;
      if (found != 1)
        throw Error(file + ": label " + label + " is in " + std::to_string(found) + " of its " +
                    std::to_string(map.layers) + " layers: give the segment's name");
    }
    return segment;
  }
  if (!label.empty() && *end == '\0') // a whole number, but not one a 32-bit label can hold
    throw Error(file + ": label " + label + " is out of range (labels are 32-bit integers)");
  std::string names;
  for (const auto& [name, s] : map.segments)
    names += (names.empty() ? "" : ", ") + ("'" + name + "'");
  throw Error(file + ": no segment named '" + label + "'" +
              (names.empty() ? std::string(" (the file names no segments; give a label number)")
                             : " (its segments: " + names + ")"));
}

namespace {

/// Where a label's voxels are: the index box holding them all and their count.
struct LabelBox
{
  std::array<int, 3> lo{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  std::array<int, 3> hi{-1, -1, -1};
  std::int64_t voxels = 0;

  void Add(const LabelBox& other)
  {
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], other.lo[a]), hi[a] = std::max(hi[a], other.hi[a]);
    voxels += other.voxels;
  }
};

/// The boxes of `segments` in one pass over `labels` (the map's voxels, either storage), its slabs of
/// slices on the machine's cores. Each image row is counted per segment (a loop the compiler
/// vectorizes); only rows holding the label are searched for their first and last voxel.
template <typename T>
std::vector<LabelBox> Boxes(const T* labels, const Labelmap& map, const std::vector<LabelmapSegment>& segments)
{
  const std::array<int, 3>& n = map.dims;
  const int layers = map.layers;
  const int threads = std::max(1, std::min<int>(int(std::thread::hardware_concurrency()), n[2]));
  std::vector<std::vector<LabelBox>> partial(std::size_t(threads), std::vector<LabelBox>(segments.size()));
  auto scan = [&](int t) {
    std::vector<LabelBox>& boxes = partial[std::size_t(t)];
    for (int k = int(std::int64_t(n[2]) * t / threads); k < int(std::int64_t(n[2]) * (t + 1) / threads); ++k)
      for (int j = 0; j < n[1]; ++j)
      {
        const T* row = labels + (std::size_t(k) * n[1] + j) * n[0] * layers;
        for (std::size_t s = 0; s < segments.size(); ++s)
        {
          const T* values = row + segments[s].layer;
          const T label = T(segments[s].label);
          if (std::int64_t(label) != segments[s].label)
            continue; // a label this storage cannot hold
          std::int64_t count = 0;
          if (layers == 1)
            for (int i = 0; i < n[0]; ++i)
              count += values[i] == label;
          else
            for (int i = 0; i < n[0]; ++i)
              count += values[std::size_t(i) * layers] == label;
          if (count == 0)
            continue;
          int first = 0, last = n[0] - 1;
          while (values[std::size_t(first) * layers] != label)
            ++first;
          while (values[std::size_t(last) * layers] != label)
            --last;
          LabelBox& b = boxes[s];
          b.Add({{first, j, k}, {last, j, k}, count});
        }
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(scan, t);
  scan(0);
  for (auto& thread : pool)
    thread.join();
  std::vector<LabelBox> boxes(segments.size());
  for (const auto& p : partial)
    for (std::size_t s = 0; s < segments.size(); ++s)
      boxes[s].Add(p[s]);
  return boxes;
}

std::vector<LabelBox> Boxes(const Labelmap& map, const std::vector<LabelmapSegment>& segments)
{
  return map.smallLabels.empty() ? Boxes(map.labels.data(), map, segments)
                                 : Boxes(map.smallLabels.data(), map, segments);
}

/// A binary mask of `box` and a ring of background (inside the image: the box does not touch its border).
template <typename T>
void FillMask(const T* labels, const Labelmap& map, const LabelmapSegment& segment, const LabelBox& box,
              unsigned char* mask)
{
  const T label = T(segment.label);
  const int layers = map.layers;
  for (int k = box.lo[2] - 1; k <= box.hi[2] + 1; ++k)
    for (int j = box.lo[1] - 1; j <= box.hi[1] + 1; ++j)
    {
      const T* values = labels + ((std::size_t(k) * map.dims[1] + j) * map.dims[0] + box.lo[0] - 1) * layers + segment.layer;
      const int width = box.hi[0] - box.lo[0] + 3;
      for (int i = 0; i < width; ++i)
        mask[i] = values[std::size_t(i) * layers] == label ? 1 : 0;
      mask += width;
    }
}

/// ExtractLabelSurface once the label's box is known; VTK's warnings are the caller's to silence.
LabelSurface SurfaceInBox(const Labelmap& map, const LabelmapSegment& segment, const std::string& name,
                          const LabelBox& box, const LabelSurfaceOptions& options)
{
  const std::string what = "label " + name;
  const std::array<int, 3> &lo = box.lo, &hi = box.hi;
  LabelSurface result;
  result.voxels = box.voxels;
  if (result.voxels == 0)
    throw Error(what + ": no voxel has this label (absent or empty)");
  // A voxel on the image border would leave the surface open there.
  for (int a = 0; a < 3; ++a)
    if (lo[a] == 0 || hi[a] == map.dims[a] - 1)
      throw Error(what + " touches the image border (index " + std::to_string(lo[a] == 0 ? 0 : hi[a]) + " of axis " +
                  "IJK"[a] + "): its surface would be open there");

  // A binary mask of the box and a ring of background, in index coordinates.
  vtkNew<vtkImageData> mask;
  mask->SetOrigin(lo[0] - 1, lo[1] - 1, lo[2] - 1);
  mask->SetDimensions(hi[0] - lo[0] + 3, hi[1] - lo[1] + 3, hi[2] - lo[2] + 3);
  vtkNew<vtkUnsignedCharArray> inside;
  inside->SetNumberOfTuples(vtkIdType(hi[0] - lo[0] + 3) * (hi[1] - lo[1] + 3) * (hi[2] - lo[2] + 3));
  if (map.smallLabels.empty())
    FillMask(map.labels.data(), map, segment, box, inside->GetPointer(0));
  else
    FillMask(map.smallLabels.data(), map, segment, box, inside->GetPointer(0));
  mask->GetPointData()->SetScalars(inside);

  vtkNew<vtkDiscreteFlyingEdges3D> contour;
  contour->SetInputData(mask);
  contour->SetValue(0, 1);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();

  // The largest component; the others (specks, a detached piece) are named with their volumes.
  vtkNew<vtkPolyDataConnectivityFilter> components;
  components->SetInputConnection(contour->GetOutputPort());
  components->SetExtractionModeToAllRegions();
  components->ColorRegionsOn();
  components->Update();
  const int regions = components->GetNumberOfExtractedRegions();
  vtkSmartPointer<vtkPolyData> largestPiece;
  if (regions <= 1) // the usual case: all of it, without the region ids
  {
    largestPiece = vtkSmartPointer<vtkPolyData>::New();
    largestPiece->ShallowCopy(components->GetOutput());
    largestPiece->GetPointData()->Initialize();
    largestPiece->GetCellData()->Initialize();
  }
  else
  {
    const std::vector<double> volumes = RegionVolumes(
      components->GetOutput(), components->GetOutput()->GetPointData()->GetArray("RegionId"), regions);
    const double voxelVolume = std::abs(vtkMatrix4x4::Determinant(map.indexToLPS.data()));
    int largest = 0;
    for (int r = 1; r < regions; ++r)
      if (std::abs(volumes[r]) > std::abs(volumes[largest]))
        largest = r;
    std::vector<double> others;
    for (int r = 0; r < regions; ++r)
      if (r != largest)
        others.push_back(std::abs(volumes[r]) * voxelVolume);
    std::sort(others.rbegin(), others.rend());
    std::string list;
    for (std::size_t o = 0; o < others.size() && o < 5; ++o)
      list += (o ? ", " : "") + Mm3(others[o]);
    if (others.size() > 5)
      list += ", ...";
    result.warnings.push_back(what + ": kept the largest of " + std::to_string(regions) + " connected pieces (" +
                              Mm3(std::abs(volumes[largest]) * voxelVolume) + "), dropped " +
                              std::to_string(others.size()) + ": " + list);
    components->SetExtractionModeToSpecifiedRegions();
    components->InitializeSpecifiedRegionList();
    components->AddSpecifiedRegion(largest);
    components->ColorRegionsOff();
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(components->GetOutputPort());
    clean->PointMergingOff();
    clean->Update();
    largestPiece = clean->GetOutput();
  }

  // Smoothing in index space (the staircase is a voxel's size in every index direction).
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputData(largestPiece);
  smooth->SetNumberOfIterations(options.smoothingIterations);
  smooth->SetPassBand(options.passBand);
  smooth->NormalizeCoordinatesOn();
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();

  vtkNew<vtkTransform> toLPS;
  toLPS->SetMatrix(map.indexToLPS.data());
  vtkNew<vtkTransformPolyDataFilter> transform;
  transform->SetTransform(toLPS);
  if (options.smoothingIterations > 0)
    transform->SetInputConnection(smooth->GetOutputPort());
  else
    transform->SetInputData(largestPiece);
  transform->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  transform->Update();
  vtkSmartPointer<vtkPolyData> surface = transform->GetOutput();
  if (options.targetEdgeLength > 0)
    surface = Decimated(surface, options.targetEdgeLength);

  // A mirroring matrix (negative determinant) turns outward triangles inward: orient by the volume.
  if (RegionVolumes(surface, nullptr, 1)[0] < 0)
  {
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(surface);
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOff();
    reverse->Update();
    surface = reverse->GetOutput();
  }
  result.surface = surface;
  result.volume = RegionVolumes(surface, nullptr, 1)[0];

  MeshDiagnostics diag;
  const SurfaceMesh mesh = CleanMesh(FromPolyData(surface, what), diag);
  result.diagnostics = Diagnose(mesh, diag);
  const std::string problem = Problem(result.diagnostics);
  if (!result.diagnostics.IsClosedManifold() || result.diagnostics.components != 1 || !problem.empty())
    throw Error(what + ": the surface is not a closed 2-manifold (" +
                (problem.empty() ? std::string("several components") : problem) + ")");
  return result;
}

} // namespace

LabelSurface ExtractLabelSurface(const Labelmap& map, const LabelmapSegment& segment, const std::string& name,
                                 const LabelSurfaceOptions& options)
{
  QuietVtkWarnings quiet;
  return SurfaceInBox(map, segment, name, Boxes(map, {segment})[0], options);
}

std::vector<LabelSurface> ExtractLabelSurfaces(const Labelmap& map,
                                               const std::vector<std::pair<LabelmapSegment, std::string>>& labels,
                                               const LabelSurfaceOptions& options)
{
  std::vector<LabelmapSegment> segments;
  for (const auto& label : labels)
    segments.push_back(label.first);
  const std::vector<LabelBox> boxes = Boxes(map, segments);

  // The largest first, so that the small ones fill in beside it.
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return boxes[a].voxels > boxes[b].voxels; });
  std::vector<LabelSurface> surfaces(labels.size());
  std::vector<std::exception_ptr> errors(labels.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t t; (t = next++) < order.size();)
    {
      const std::size_t l = order[t];
      try
      {
        surfaces[l] = SurfaceInBox(map, labels[l].first, labels[l].second, boxes[l], options);
      }
      catch (...)
      {
        errors[l] = std::current_exception();
      }
    }
  };
  QuietVtkWarnings quiet; // once for all threads: it sets and restores a global flag
  const int threads = std::max(1, std::min<int>(int(std::thread::hardware_concurrency()), int(labels.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (auto& thread : pool)
    thread.join();
  for (const std::exception_ptr& error : errors)
    if (error)
      std::rethrow_exception(error);
  return surfaces;
}

} // namespace medialabc
