// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh files <-> core meshes. VTP through VTK's reader (after a size check); STL, OBJ, OFF, PLY and legacy
// VTK read here, because VTK's readers for those crash, hang or allocate without bound on malformed files.
#pragma once

#include "Types.h"

#include <optional>
#include <string>

class vtkPolyData;
class vtkXMLReader;

namespace medialabc {

/// Patient coordinate systems: LPS (DICOM, ITK, Slicer's files) and RAS (Slicer's world).
enum class Frame
{
  LPS,
  RAS
};

/// Reads a triangle surface in mm. Throws Error with one line naming the file and the problem
/// (missing, a directory, empty, not a mesh, truncated binary STL, non-finite coordinates, ...).
/// When `tag` is given it receives the coordinate system the file declares, as 3D Slicer writes it:
/// `SPACE=RAS` or `SPACE=LPS` in the header of an STL, OBJ, PLY or legacy VTK file, the `SPACE`
/// field-data string of a VTP; empty when the file declares none (OFF never does).
SurfaceMesh ReadSurfaceMesh(const std::string& path, std::optional<Frame>* tag = nullptr);

/// The mesh in LPS, the frame the core and every output use: a tagged file by its tag, an untagged one
/// as `untagged` (3D Slicer 5 reads untagged model files as LPS). `frame` receives the frame assumed.
SurfaceMesh ReadSurfaceMeshLPS(const std::string& path, Frame untagged, Frame* frame = nullptr);

/// "LPS" or "RAS".
const char* FrameName(Frame frame);

/// While alive, VTK's own warning output is off (a reader's messages would be more, less clear lines
/// beside the one error line); the previous setting comes back after.
class QuietVtkWarnings
{
public:
  QuietVtkWarnings();
  ~QuietVtkWarnings();
  QuietVtkWarnings(const QuietVtkWarnings&) = delete;
  QuietVtkWarnings& operator=(const QuietVtkWarnings&) = delete;

private:
  int saved_;
};

/// RAS <-> LPS: x and y change sign.
inline Vec3 FlipRasLps(const Vec3& p) { return {-p[0], -p[1], p[2]}; }

/// Runs the VTK XML `reader` on `path` after checks of what VTK's XML readers trust: the nesting and
/// tag lengths (RequireXmlShape), counts in the header that the file can hold (VTK allocates them before reading any data) and one array per name
/// in point and cell data (VTK crashes on two in cell data). Throws Error naming `path` ("not a
/// readable `what`") when VTK reports an error, and also when VTK runs out of memory on a length that
/// the file's binary data claims (VTK allocates cell arrays by their last offset before it can check it).
void ReadXmlFile(vtkXMLReader* reader, const std::string& path, const std::string& what);

/// Bounds on the XML MedialABC reads (VTK files and scenes nest a few elements, with short tags).
constexpr int kMaxXmlDepth = 64;
constexpr std::size_t kMaxXmlTag = std::size_t(1) << 20;

/// Throws Error naming `path` if `text` nests more than `maxDepth` XML elements or holds a start tag
/// (with its attributes) longer than `maxTag` bytes: checked before VTK's parser sees the file.
void RequireXmlShape(const std::string& text, const std::string& path, int maxDepth = kMaxXmlDepth,
                     std::size_t maxTag = kMaxXmlTag);

/// Triangles and points of a vtkPolyData (polygons are triangulated; lines and vertices ignored).
SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name);

} // namespace medialabc
