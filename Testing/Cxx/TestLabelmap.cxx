// SPDX-License-Identifier: AGPL-3.0-or-later
// Labelmaps to surfaces (IO/LabelmapReader, LabelmapSurface): an asymmetric shape (an ellipsoid with three
// different axes and a bump on one side) rasterized on an oblique (25 degrees), anisotropic grid and
// written by hand here -- headers byte by byte from the format specifications, not with the reader's
// libraries -- as NIfTI (RAS, sform and qform), NRRD (LPS and RAS, raw and gzip), .seg.nrrd and
// MetaImage (.mha, .mhd). Each surface must lie on the analytic shape in LPS, so that any axis flip,
// transposition or RAS/LPS mix-up of a reader moves it off.
#include "LabelmapReader.h"
#include "LabelmapSurface.h"
#include "Types.h"

#include <gtest/gtest.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <zlib.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace medialabc;

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;  // [row][column]; column c = the step of index axis c

const Vec3 kCentre{10, -20, 30};
const Vec3 kAxes{6, 4, 3};             // ellipsoid semi-axes along L, P, S (mm)
const Vec3 kBump{10, -16.4, 31.2};     // a sphere on the +P, +S side
const double kBumpRadius = 1.6;
const Vec3 kSpacing{0.4, 0.5, 0.7};
const std::array<int, 3> kDims{48, 40, 30};

double SignedDistance(const Vec3& p)
{
  const Vec3 q{p[0] - kCentre[0], p[1] - kCentre[1], p[2] - kCentre[2]};
  double s2 = 0, g2 = 0;
  for (int a = 0; a < 3; ++a)
    s2 += q[a] * q[a] / (kAxes[a] * kAxes[a]);
  const double s = std::sqrt(s2);
  for (int a = 0; a < 3; ++a)
    g2 += std::pow(q[a] / (kAxes[a] * kAxes[a]) / s, 2);
  const double ellipsoid = (s - 1.0) / std::sqrt(g2);  // first order, exact enough within a voxel
  const double bump = std::sqrt(std::pow(p[0] - kBump[0], 2) + std::pow(p[1] - kBump[1], 2) + std::pow(p[2] - kBump[2], 2)) - kBumpRadius;
  return std::min(ellipsoid, bump);
}

bool Inside(const Vec3& p) { return SignedDistance(p) <= 0.0; }

/// The shape's volume on a 0.05 mm grid.
double TrueVolume()
{
  const double h = 0.05;
  long count = 0;
  for (double x = -6.2; x < 6.2; x += h)
    for (double y = -4.2; y < 5.8; y += h)
      for (double z = -3.2; z < 3.2; z += h)
        count += Inside({kCentre[0] + x, kCentre[1] + y, kCentre[2] + z});
  return count * h * h * h;
}

/// A rotation of `degrees` about (1, 2, 3).
Mat3 Rotation(double degrees)
{
  const double n = std::sqrt(14.0), t = degrees * M_PI / 180.0;
  const Vec3 u{1 / n, 2 / n, 3 / n};
  const double c = std::cos(t), s = std::sin(t);
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (i == j ? c : 0.0) + (1 - c) * u[i] * u[j];
  r[0][1] -= s * u[2], r[0][2] += s * u[1], r[1][0] += s * u[2], r[1][2] -= s * u[0], r[2][0] -= s * u[1], r[2][1] += s * u[0];
  return r;
}

/// A grid in LPS: index -> LPS is `steps` * ijk + `origin`, its centre on the shape's centre.
struct Grid
{
  Mat3 steps{};
  Vec3 origin{};
  std::vector<std::uint8_t> labels;  // i fastest

  Vec3 Point(double i, double j, double k) const
  {
    Vec3 p;
    for (int r = 0; r < 3; ++r)
      p[r] = steps[r][0] * i + steps[r][1] * j + steps[r][2] * k + origin[r];
    return p;
  }
};

/// `mirror` reverses the third axis (a left-handed grid, negative determinant).
Grid MakeGrid(bool mirror)
{
  Grid g;
  const Mat3 r = Rotation(25.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      g.steps[i][j] = r[i][j] * kSpacing[j] * (mirror && j == 2 ? -1.0 : 1.0);
  const Vec3 c = g.Point((kDims[0] - 1) / 2.0, (kDims[1] - 1) / 2.0, (kDims[2] - 1) / 2.0);
  for (int a = 0; a < 3; ++a)
    g.origin[a] = kCentre[a] - c[a];
  for (int k = 0; k < kDims[2]; ++k)
    for (int j = 0; j < kDims[1]; ++j)
      for (int i = 0; i < kDims[0]; ++i)
        g.labels.push_back(Inside(g.Point(i, j, k)) ? 1 : 0);
  return g;
}

/// LPS -> RAS (or back): the first two coordinates negated.
Grid ToRas(Grid g)
{
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 3; ++c)
      g.steps[r][c] = -g.steps[r][c];
    g.origin[r] = -g.origin[r];
  }
  return g;
}

std::string Bytes(const std::vector<std::uint8_t>& v) { return std::string(v.begin(), v.end()); }

void WriteFile(const std::string& path, const std::string& bytes, bool gzip)
{
  if (gzip)
  {
    gzFile f = gzopen(path.c_str(), "wb");
    ASSERT_TRUE(f);
    ASSERT_EQ(gzwrite(f, bytes.data(), unsigned(bytes.size())), int(bytes.size()));
    gzclose(f);
  }
  else
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string Gzipped(const std::string& bytes)
{
  const std::string tmp = std::filesystem::temp_directory_path() / ("medialabc-gz-" + std::to_string(::getpid()));
  WriteFile(tmp, bytes, true);
  std::ifstream in(tmp, std::ios::binary);
  std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(tmp);
  return out;
}

std::string Full(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// NRRD 4 (teem's format definition): `space` names the frame the directions and origin are in. With
/// `layers` > 1 (3D Slicer's overlapping segments), a first "list" axis of that many values per voxel.
void WriteNrrd(const std::string& path, const Grid& g, const std::string& space, bool gzip, const std::string& extra = "",
               int layers = 1)
{
  std::ostringstream h;
  h << "NRRD0004\n# written by TestLabelmap\ntype: uint8\ndimension: " << (layers > 1 ? 4 : 3) << "\nspace: " << space
    << "\nsizes: " << (layers > 1 ? std::to_string(layers) + " " : "") << kDims[0] << " " << kDims[1] << " " << kDims[2]
    << "\nspace directions:" << (layers > 1 ? " none" : "");
  for (int c = 0; c < 3; ++c)
    h << " (" << Full(g.steps[0][c]) << "," << Full(g.steps[1][c]) << "," << Full(g.steps[2][c]) << ")";
  h << "\nkinds: " << (layers > 1 ? "list " : "") << "domain domain domain\nendian: little\nencoding: "
    << (gzip ? "gzip" : "raw") << "\nspace origin: ("
    << Full(g.origin[0]) << "," << Full(g.origin[1]) << "," << Full(g.origin[2]) << ")\n"
    << extra << "\n";
  const std::string data = Bytes(g.labels);
  WriteFile(path, h.str() + (gzip ? Gzipped(data) : data), false);
}

/// MetaImage (ITK's MetaIO): TransformMatrix lists the direction of index axis 0, then 1, then 2 (unit
/// vectors), Offset the first voxel's centre, ElementSpacing the steps; LPS. `.mhd` keeps the voxels in a .raw.
void WriteMeta(const std::string& path, const Grid& g, bool compressed)
{
  const bool detached = path.size() > 4 && path.substr(path.size() - 4) == ".mhd";
  std::string payload = Bytes(g.labels);
  if (compressed)
  {
    uLongf size = compressBound(uLong(payload.size()));
    std::string z(size, '\0');
    compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(payload.data()), uLong(payload.size()));
    payload = z.substr(0, size);
  }
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = "
    << (compressed ? "True" : "False") << "\n";
  if (compressed)
    h << "CompressedDataSize = " << payload.size() << "\n";
  h << "TransformMatrix =";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      h << " " << Full(g.steps[r][c] / kSpacing[c]);
  h << "\nOffset = " << Full(g.origin[0]) << " " << Full(g.origin[1]) << " " << Full(g.origin[2])
    << "\nElementSpacing = " << kSpacing[0] << " " << kSpacing[1] << " " << kSpacing[2] << "\nDimSize = " << kDims[0]
    << " " << kDims[1] << " " << kDims[2] << "\nElementType = MET_UCHAR\nElementDataFile = ";
  if (detached)
  {
    const std::string raw = std::filesystem::path(path).replace_extension(".raw").string();
    h << std::filesystem::path(raw).filename().string() << "\n";
    WriteFile(path, h.str(), false);
    WriteFile(raw, payload, false);
  }
  else
    WriteFile(path, h.str() + "LOCAL\n" + payload, false);
}

/// NIfTI-1 (nifti1.h): a 348-byte header, 4 extension bytes, the voxels from byte 352. The sform's rows
/// map (i, j, k, 1) to RAS; the qform is a rotation quaternion (b, c, d), pixdim and qfac = pixdim[0]
/// (-1 reverses the third axis).
void WriteNifti(const std::string& path, const Grid& ras, bool useSform, bool gzip)
{
  std::string h(352, '\0');
  auto put = [&](int at, auto v) { std::memcpy(&h[at], &v, sizeof v); };
  put(0, std::int32_t(348));
  const std::int16_t dim[8] = {3, std::int16_t(kDims[0]), std::int16_t(kDims[1]), std::int16_t(kDims[2]), 1, 1, 1, 1};
  std::memcpy(&h[40], dim, sizeof dim);
  put(70, std::int16_t(2));  // DT_UNSIGNED_CHAR
  put(72, std::int16_t(8));
  // The grid's own handedness decides qfac; the rotation is the steps' directions with the third flipped if so.
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = ras.steps[i][j] / kSpacing[j];
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  const float qfac = det < 0 ? -1.0f : 1.0f;
  if (qfac < 0)
    for (int i = 0; i < 3; ++i)
      r[i][2] = -r[i][2];
  const float pixdim[8] = {qfac, float(kSpacing[0]), float(kSpacing[1]), float(kSpacing[2]), 0, 0, 0, 0};
  std::memcpy(&h[76], pixdim, sizeof pixdim);
  put(108, float(352));  // vox_offset
  put(112, float(1));    // scl_slope
  if (useSform)
  {
    put(254, std::int16_t(2));  // sform_code NIFTI_XFORM_ALIGNED_ANAT
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 4; ++c)
        put(280 + 16 * row + 4 * c, float(c < 3 ? ras.steps[row][c] : ras.origin[row]));
  }
  else
  {
    put(252, std::int16_t(1));  // qform_code NIFTI_XFORM_SCANNER_ANAT; the quaternion of a proper rotation
    const double a = 0.5 * std::sqrt(1 + r[0][0] + r[1][1] + r[2][2]);
    put(256, float(0.25 * (r[2][1] - r[1][2]) / a));
    put(260, float(0.25 * (r[0][2] - r[2][0]) / a));
    put(264, float(0.25 * (r[1][0] - r[0][1]) / a));
    for (int c = 0; c < 3; ++c)
      put(268 + 4 * c, float(ras.origin[c]));
  }
  std::memcpy(&h[344], "n+1\0", 4);
  WriteFile(path, h + Bytes(ras.labels), gzip);
}

class LabelmapFiles : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    dir_ = std::filesystem::temp_directory_path() / ("medialabc-labelmaps-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    trueVolume_ = TrueVolume();
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static std::string Path(const std::string& name) { return (dir_ / name).string(); }

  /// The surface of label 1 of `file` against the analytic shape: every vertex within half a voxel
  /// diagonal (plus 0.15 mm for smoothing and the first-order distance), the volume within 3 %.
  static LabelSurface ExpectShape(const std::string& file, int smoothing = LabelSurfaceOptions{}.smoothingIterations, double edgeLength = 0.0,
                                  double extraTolerance = 0.0, double volumeTolerance = 0.03)
  {
    const Labelmap map = ReadLabelmap(file);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(map.Spacing(a), kSpacing[a], 1e-5) << file;
    LabelSurfaceOptions options;
    options.smoothingIterations = smoothing;
    options.targetEdgeLength = edgeLength;
    const LabelSurface s = ExtractLabelSurface(map, ResolveLabel(map, "1", file), "1", options);
    const double tolerance = 0.5 * std::sqrt(0.4 * 0.4 + 0.5 * 0.5 + 0.7 * 0.7) + 0.15 + extraTolerance;
    double worst = 0;
    vtkPoints* points = s.surface->GetPoints();
    for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
    {
      double p[3];
      points->GetPoint(v, p);
      worst = std::max(worst, std::abs(SignedDistance({p[0], p[1], p[2]})));
    }
    EXPECT_LT(worst, tolerance) << file << ": a vertex is " << worst << " mm off the true surface";
    EXPECT_GT(s.volume, 0) << file << ": inward triangles";
    EXPECT_NEAR(s.volume, trueVolume_, volumeTolerance * trueVolume_) << file;
    EXPECT_TRUE(s.diagnostics.IsClosedManifold()) << file;
    EXPECT_EQ(s.diagnostics.components, 1) << file;
    EXPECT_TRUE(s.warnings.empty()) << file;
    std::printf("%s: %d faces, worst vertex %.3f mm (tolerance %.3f), volume %.1f mm^3 (true %.1f)\n",
                std::filesystem::path(file).filename().c_str(), s.diagnostics.faces, worst, tolerance, s.volume,
                trueVolume_);
    return s;
  }

  static std::filesystem::path dir_;
  static double trueVolume_;
};

std::filesystem::path LabelmapFiles::dir_;
double LabelmapFiles::trueVolume_ = 0;

TEST_F(LabelmapFiles, NrrdLpsRawAndGzip)
{
  WriteNrrd(Path("lps.nrrd"), MakeGrid(false), "left-posterior-superior", false);
  ExpectShape(Path("lps.nrrd"));
  WriteNrrd(Path("lps-mirrored.nrrd"), MakeGrid(true), "LPS", true);
  ExpectShape(Path("lps-mirrored.nrrd"));
}

TEST_F(LabelmapFiles, NrrdRas)
{
  WriteNrrd(Path("ras.nrrd"), ToRas(MakeGrid(false)), "right-anterior-superior", true);
  ExpectShape(Path("ras.nrrd"));
}

TEST_F(LabelmapFiles, MetaImage)
{
  WriteMeta(Path("shape.mha"), MakeGrid(false), false);
  ExpectShape(Path("shape.mha"));
  WriteMeta(Path("mirrored.mhd"), MakeGrid(true), true);
  ExpectShape(Path("mirrored.mhd"));
}

TEST_F(LabelmapFiles, NiftiSformAndQform)
{
  WriteNifti(Path("sform.nii"), ToRas(MakeGrid(false)), true, false);
  ExpectShape(Path("sform.nii"));
  WriteNifti(Path("sform-mirrored.nii.gz"), ToRas(MakeGrid(true)), true, true);
  ExpectShape(Path("sform-mirrored.nii.gz"));
  WriteNifti(Path("qform.nii.gz"), ToRas(MakeGrid(false)), false, true);
  ExpectShape(Path("qform.nii.gz"));
  WriteNifti(Path("qform-mirrored.nii"), ToRas(MakeGrid(true)), false, false);
  ExpectShape(Path("qform-mirrored.nii"));
}

TEST_F(LabelmapFiles, UnsmoothedStaircase)
{
  WriteNrrd(Path("staircase.nrrd"), MakeGrid(false), "LPS", false);
  ExpectShape(Path("staircase.nrrd"), 0);
}

/// Decimation to 1.2 mm edges: far fewer faces, still closed and on the shape (0.1 mm more allowed; the
/// halfedge collapses cut corners of the convex shape: 2.4 % of volume measured, 5 % allowed).
TEST_F(LabelmapFiles, DecimatedToEdgeLength)
{
  WriteNrrd(Path("decimate.nrrd"), MakeGrid(true), "LPS", false);
  const LabelSurface s = ExpectShape(Path("decimate.nrrd"), 20, 1.2, 0.1, 0.05);
  EXPECT_LT(s.diagnostics.faces, 1500);
  EXPECT_EQ(s.diagnostics.selfIntersections, 0);
}

/// A .seg.nrrd as 3D Slicer writes it: segments named in the header; a label picked by name.
TEST_F(LabelmapFiles, SegNrrdSegmentsByName)
{
  Grid g = MakeGrid(false);
  for (std::size_t v = 0; v < g.labels.size(); ++v)
    g.labels[v] = g.labels[v] ? 3 : 0;
  g.labels[(std::size_t(3) * kDims[1] + 3) * kDims[0] + 3] = 7;  // a one-voxel segment in a corner
  WriteNrrd(Path("shape.seg.nrrd"), g, "left-posterior-superior", true,
            "Segment0_ID:=Segment_1\nSegment0_Name:=left ventricle\nSegment0_LabelValue:=3\nSegment0_Layer:=0\n"
            "Segment1_ID:=Segment_2\nSegment1_Name:=speck\nSegment1_LabelValue:=7\nSegment1_Layer:=0\n");
  const Labelmap map = ReadLabelmap(Path("shape.seg.nrrd"));
  ASSERT_EQ(map.segments.size(), 2u);
  const LabelmapSegment lv = ResolveLabel(map, "left ventricle", "shape.seg.nrrd");
  EXPECT_EQ(lv.label, 3);
  const LabelSurface s = ExtractLabelSurface(map, lv, "left ventricle");
  EXPECT_NEAR(s.volume, trueVolume_, 0.03 * trueVolume_);
  EXPECT_EQ(ResolveLabel(map, "7", "f").label, 7);
  try
  {
    ResolveLabel(map, "aorta", "shape.seg.nrrd");
    FAIL() << "an unknown name was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("'left ventricle', 'speck'"), std::string::npos) << e.what();
  }
}

/// Overlapping segments: two layers, the shape in layer 1 (label 1), a box overlapping it in layer 0
/// (also label 1); the name picks the layer, the bare number is ambiguous.
TEST_F(LabelmapFiles, SegNrrdLayers)
{
  const Grid shape = MakeGrid(false);
  Grid layered = shape;
  layered.labels.assign(2 * shape.labels.size(), 0);
  for (std::size_t v = 0; v < shape.labels.size(); ++v)
  {
    const int i = int(v % kDims[0]), j = int(v / kDims[0] % kDims[1]), k = int(v / (kDims[0] * kDims[1]));
    layered.labels[2 * v] = (i > 10 && i < 30 && j > 10 && j < 30 && k > 5 && k < 20) ? 1 : 0;
    layered.labels[2 * v + 1] = shape.labels[v];
  }
  WriteNrrd(Path("layers.seg.nrrd"), layered, "LPS", true,
            "Segment0_Name:=box\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
            "Segment1_Name:=shape\nSegment1_LabelValue:=1\nSegment1_Layer:=1\n", 2);
  const Labelmap map = ReadLabelmap(Path("layers.seg.nrrd"));
  ASSERT_EQ(map.layers, 2);
  const LabelmapSegment segment = ResolveLabel(map, "shape", "layers.seg.nrrd");
  EXPECT_EQ(segment.layer, 1);
  const LabelSurface s = ExtractLabelSurface(map, segment, "shape");
  EXPECT_NEAR(s.volume, trueVolume_, 0.03 * trueVolume_);
  const LabelSurface box = ExtractLabelSurface(map, ResolveLabel(map, "box", "f"), "box");
  EXPECT_NEAR(box.volume, 19 * 19 * 14 * 0.4 * 0.5 * 0.7, 0.05 * 19 * 19 * 14 * 0.4 * 0.5 * 0.7);
  EXPECT_THROW(ResolveLabel(map, "1", "f"), Error);
}

TEST_F(LabelmapFiles, LargestPieceKeptWithWarning)
{
  Grid g = MakeGrid(false);
  for (int k = 3; k < 6; ++k)
    for (int j = 3; j < 6; ++j)
      for (int i = 3; i < 6; ++i)
        g.labels[(std::size_t(k) * kDims[1] + j) * kDims[0] + i] = 1;  // a detached 3x3x3 cube
  WriteNrrd(Path("pieces.nrrd"), g, "LPS", false);
  const Labelmap map = ReadLabelmap(Path("pieces.nrrd"));
  const LabelSurface s = ExtractLabelSurface(map, ResolveLabel(map, "1", "f"), "1");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("dropped 1"), std::string::npos) << s.warnings[0];
  EXPECT_NEAR(s.volume, trueVolume_, 0.03 * trueVolume_);
}

TEST_F(LabelmapFiles, RefusedLabels)
{
  Grid g = MakeGrid(false);
  g.labels[5] = 2;  // on the border (j = k = 0)
  WriteNrrd(Path("border.nrrd"), g, "LPS", false);
  const Labelmap map = ReadLabelmap(Path("border.nrrd"));
  EXPECT_THROW(ExtractLabelSurface(map, ResolveLabel(map, "2", "f"), "2"), Error);
  EXPECT_THROW(ExtractLabelSurface(map, ResolveLabel(map, "4", "f"), "4"), Error);
  EXPECT_THROW(ResolveLabel(map, "aorta", "f"), Error);
}

} // namespace
