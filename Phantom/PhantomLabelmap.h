// SPDX-License-Identifier: AGPL-3.0-or-later
// The phantom as a CT segmentation would give it: one labelmap (1 = LCA, 2 = RCA, 3 = LV myocardium,
// 4 = aortic root) on a grid that may be oblique and anisotropic, written as NIfTI (RAS on disk), NRRD,
// 3D Slicer's .seg.nrrd (segments named LCA, RCA, LV, Aorta) or MetaImage (LPS) with ITK's writers.
// The meshes are rasterized by VTK's polydata stencil (voxel centres inside the surface); a voxel inside
// an artery and the LV or the aorta is the artery's, one inside the LV and the aorta the LV's.
#ifndef MEDIALABC_PHANTOM_PHANTOM_LABELMAP_H
#define MEDIALABC_PHANTOM_PHANTOM_LABELMAP_H

#include "AorticRoot.h"
#include "PhantomGenerator.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace medialabc::phantom {

inline constexpr std::uint8_t kLcaLabel = 1, kRcaLabel = 2, kLvLabel = 3, kAortaLabel = 4;

struct LabelmapGrid {
  std::array<double, 3> spacing{0.4, 0.4, 0.4}; // mm along the grid's axes
  double obliqueDegrees = 25.0;                  // the axes turned by this about (1, 1, 1) from L, P, S
};

struct PhantomLabelmap {
  std::array<int, 3> dims{};
  std::array<double, 3> spacing{};
  std::array<double, 3> origin{};                     // LPS mm of voxel (0, 0, 0)'s centre
  std::array<std::array<double, 3>, 3> direction{};   // direction[row][axis]: axis unit vectors in LPS
  std::vector<std::uint8_t> labels;                   // i fastest, then j, then k
  AorticRoot aorta;
};

// Rasterizes the phantom's surfaces and its aortic root (placed at the ostia) onto `grid`, 3 voxels of
// background around them. Throws std::runtime_error when the aortic root would touch a tree away from
// its ostium (AorticRootClashes) or the grid would exceed 2^31 voxels.
PhantomLabelmap RasterizePhantom(const Phantom& phantom, const LabelmapGrid& grid);

// Writes `map` to `path`, the format from the extension: .nii / .nii.gz, .nrrd, .seg.nrrd, .mha / .mhd.
// Throws std::runtime_error naming the file when it cannot be written or the extension is none of those.
void WritePhantomLabelmap(const PhantomLabelmap& map, const std::string& path);

// The JSON describing `map` for `file` (labels, grid, the aortic root), as medialabc-phantom writes it to
// labelmap.json beside the labelmaps.
std::string LabelmapJson(const PhantomLabelmap& map, const LabelmapGrid& grid, const std::vector<std::string>& files);

} // namespace medialabc::phantom

#endif
