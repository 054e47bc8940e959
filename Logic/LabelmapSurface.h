// SPDX-License-Identifier: AGPL-3.0-or-later
// The surface of one label of a labelmap, as the pipeline's input meshes are: closed, 2-manifold,
// outward, one component, in LPS mm. Discrete flying edges in index space, windowed-sinc smoothing
// (volume-preserving), then the voxel -> LPS matrix, then, if asked, OpenMesh's decimater (quadric error,
// no edge longer than the target, normal deviation and aspect ratio bounded).
#pragma once

#include "IO/LabelmapReader.h"
#include "MeshCheck.h"

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace medialabc {

struct LabelSurfaceOptions
{
  // Windowed-sinc iterations; 0 = the voxel staircase as extracted. 10, not 20: on seven labelmap phantoms
  // (0.3-0.5 mm voxels, 12-30 degrees oblique) 10 put the surface nearer the phantom's mesh (varied seed 3's
  // LCA: mean 0.034 against 0.050 mm, max 0.22 against 0.33) and the centerlines nearer the truth on every
  // artery (LCA mean 0.043-0.064 r against 0.064-0.116); the error is not monotonic in the count (20, 30
  // and 60 worse than 10, 25 or 40), so the count is measured, not reasoned (README).
  int smoothingIterations = 10;
  double passBand = 0.05;        // windowed-sinc pass band: 0.01 (3D Slicer's default) took 8 % off a 3 mm tube
  double targetEdgeLength = 0.0; // mm: collapse edges shorter than this; 0 = no decimation
};

struct LabelSurface
{
  vtkSmartPointer<vtkPolyData> surface;  // LPS mm, outward triangles
  MeshDiagnostics diagnostics;           // of `surface` (MeshCheck)
  double volume = 0.0;                   // enclosed, mm^3
  std::int64_t voxels = 0;               // of the label (all components)
  std::vector<std::string> warnings;
};

/// `surface` (a closed 2-manifold) with every edge shorter than `edgeLength` mm collapsed where the
/// quadric error decides, no collapse turning a face normal by more than 20 degrees, making a triangle
/// of aspect ratio above 5 or breaking the manifold (OpenMesh's link condition).
vtkSmartPointer<vtkPolyData> Decimated(vtkPolyData* surface, double edgeLength);

/// The value and layer a label given as a number or a .seg.nrrd segment name stands for. Throws Error
/// listing the segment names when `label` is neither a number nor one of them.
LabelmapSegment ResolveLabel(const Labelmap& map, const std::string& label, const std::string& file);

/// The surface of the voxels equal to `segment.label` in `segment.layer`. Throws Error (naming `name`,
/// the label as the user gave it) when no voxel has the label, when one touches the image border (the
/// surface would be open) or when the result is not a closed 2-manifold. Keeps the largest connected
/// component, with a warning giving the others' volumes. One pass over the image for the label's
/// bounding box, then O(voxels of the box).
LabelSurface ExtractLabelSurface(const Labelmap& map, const LabelmapSegment& segment, const std::string& name,
                                 const LabelSurfaceOptions& options = {});

/// ExtractLabelSurface of each (segment, name) of `labels`, the results in that order: one pass over the
/// image for all the bounding boxes, then the surfaces on the machine's cores (the largest label first).
/// Throws the Error ExtractLabelSurface would throw for the first label that fails, in `labels`' order.
std::vector<LabelSurface> ExtractLabelSurfaces(const Labelmap& map,
                                               const std::vector<std::pair<LabelmapSegment, std::string>>& labels,
                                               const LabelSurfaceOptions& options = {});

} // namespace medialabc
