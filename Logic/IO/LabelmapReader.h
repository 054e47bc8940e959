// SPDX-License-Identifier: AGPL-3.0-or-later
// Labelmap images with their geometry: NIfTI (.nii, .nii.gz; VTK's reader, RAS), NRRD and 3D Slicer's
// .seg.nrrd (ITK's NrrdImageIO) and MetaImage (.mha, .mhd; ITK's MetaImageIO, LPS). VTK 9.1's NRRD and
// MetaImage readers drop the direction matrix (measured), hence ITK for those two.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace medialabc {

/// A segment of a .seg.nrrd: its label value in its layer.
struct LabelmapSegment
{
  int label = 0;
  int layer = 0;
};

/// A labelmap in memory: integer labels on a grid, and where each voxel centre is in LPS mm.
struct Labelmap
{
  std::array<int, 3> dims{0, 0, 0};
  int layers = 1;                           // a .seg.nrrd with overlapping segments has several
  std::vector<std::int32_t> labels;         // layer fastest, then i, then j, then k; empty when `smallLabels` holds them
  std::vector<std::uint8_t> smallLabels;    // the same when every label is in 0..255 (ReadLabelmap's choice then:
                                            // a quarter of the memory and of the time to fill it)
  std::array<double, 16> indexToLPS{};      // row-major 4x4: voxel index (i, j, k, 1) -> LPS mm
  std::map<std::string, LabelmapSegment> segments;  // .seg.nrrd segment names
  std::vector<std::string> warnings;

  std::int32_t At(int i, int j, int k, int layer = 0) const
  {
    return Value(((std::size_t(k) * dims[1] + j) * dims[0] + i) * layers + layer);
  }
  /// Value `v` of the flat array (layer fastest, then i, j, k), whichever of the two holds them.
  std::int32_t Value(std::size_t v) const { return smallLabels.empty() ? labels[v] : std::int32_t(smallLabels[v]); }
  std::size_t Size() const { return smallLabels.empty() ? labels.size() : smallLabels.size(); }
  /// The length in mm of one step along index axis `axis`.
  double Spacing(int axis) const;
};

/// Reads `path` (the format from its extension). Refuses, with one line naming the file, before any
/// voxel is read: a missing or unreadable file, a 2-D image, floating-point or multi-component voxels
/// (other than a .seg.nrrd's layers), a geometry that is not finite, singular or absurd, and an image
/// this machine's memory cannot hold (with the estimate). Then refuses a corrupt or truncated file.
Labelmap ReadLabelmap(const std::string& path);

} // namespace medialabc
