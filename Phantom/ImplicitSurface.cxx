// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ImplicitSurface.h"

#include "MeshChecks.h"
#include "PhantomGeometry.h"

#include <vtkCleanPolyData.h>
#include <vtkDecimatePro.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace medialabc::phantom {

VoxelBox BoxAround(const Point& lo, const Point& hi, const GridGeometry& g) {
  VoxelBox b{};
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::max(0, static_cast<int>(std::floor((lo[k] - g.origin[k]) / g.h)));
    b.hi[k] = std::min(g.dims[k] - 1, static_cast<int>(std::ceil((hi[k] - g.origin[k]) / g.h)));
  }
  return b;
}

// Image of the given geometry with a float scalar array initialised to kFar.
vtkSmartPointer<vtkImageData> MakeImage(const GridGeometry& geo, float** values) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(geo.dims.data());
  image->SetOrigin(geo.origin.data());
  image->SetSpacing(geo.h, geo.h, geo.h);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfValues(static_cast<vtkIdType>(geo.dims[0]) * geo.dims[1] * geo.dims[2]);
  scalars->Fill(kFar);
  image->GetPointData()->SetScalars(scalars);
  *values = scalars->GetPointer(0);
  return image;
}

// Zero level set of the field as a closed, positively oriented triangle mesh of about `targetFaces`
// faces: marching cubes, largest component, light windowed-sinc smoothing, quadric decimation.
Mesh IsoSurface(vtkImageData* field, int targetFaces) {
  vtkNew<vtkFlyingEdges3D> mc;
  mc->SetInputData(field);
  mc->SetValue(0, 0.0);
  mc->ComputeNormalsOff();
  mc->ComputeGradientsOff();
  mc->ComputeScalarsOff();
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(mc->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(largest->GetOutputPort());
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(clean->GetOutputPort());
  smooth->SetNumberOfIterations(10);
  smooth->SetPassBand(0.1);
  smooth->NormalizeCoordinatesOn();
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOff();
  smooth->Update();
  const double faces = static_cast<double>(smooth->GetOutput()->GetNumberOfPolys());
  // Quadric decimation can collapse an edge into a non-manifold one and leave a hole (varied seed 7's
  // RCA at 24000 faces did, at every target near it, with or without volume preservation): then the
  // topology-preserving decimation, checked too.
  const double reduction = std::clamp(1.0 - targetFaces / faces, 0.0, 0.99);
  for (int attempt = 0; attempt < 2; ++attempt) {
    vtkSmartPointer<vtkPolyDataAlgorithm> decimate;
    if (attempt == 0) {
      auto quadric = vtkSmartPointer<vtkQuadricDecimation>::New();
      quadric->SetTargetReduction(reduction);
      quadric->VolumePreservationOn();
      decimate = quadric;
    } else {
      auto pro = vtkSmartPointer<vtkDecimatePro>::New();
      pro->SetTargetReduction(reduction);
      pro->PreserveTopologyOn();
      pro->SplittingOff();
      pro->BoundaryVertexDeletionOff();
      decimate = pro;
    }
    decimate->SetInputConnection(smooth->GetOutputPort());
    vtkNew<vtkCleanPolyData> cleanAgain;
    cleanAgain->SetInputConnection(decimate->GetOutputPort());
    cleanAgain->Update();
    Mesh m = FromPolyData(cleanAgain->GetOutput());
    const Topology t = Analyse(m);
    if (t.components != 1 || t.boundaryEdges || t.nonManifoldEdges || t.nonManifoldVertices || t.misorientedEdges)
      continue;
    if (SignedVolume(m) < 0.0)
      for (std::size_t f = 0; f < m.tri.size(); f += 3) std::swap(m.tri[f + 1], m.tri[f + 2]);
    return m;
  }
  throw std::runtime_error("phantom: the decimated surface is not closed and manifold at " +
                           std::to_string(targetFaces) + " faces");
}

} // namespace medialabc::phantom
