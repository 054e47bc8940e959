// SPDX-License-Identifier: AGPL-3.0-or-later
// The OFF reader (Logic/IO/OffReader), the one format with no VTK writer to make its test files:
// polygons, comments, the COFF / NOFF variants, and the one-line refusals of malformed files.
#include "MedialABCIO.h"
#include "TestScratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using namespace medialabc;

/// Writes `text` to a fresh file `name` in this process's scratch folder and returns its path.
std::string OffFile(const std::string& name, const std::string& text)
{
  const std::filesystem::path dir = medialabc::testing::ScratchFolder("medialabc-offreader-");
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The one-line message ReadSurfaceMesh throws on `path`, or "" if it reads.
std::string Refusal(const std::string& path)
{
  try
  {
    ReadSurfaceMesh(path);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

TEST(OffReader, QuadCubeWithCommentsIsFanTriangulated)
{
  const std::string path = OffFile("cube.off", "OFF # a unit cube\n"
                                               "8 6 12\n"
                                               "0 0 0\n1 0 0\n1 1 0\n0 1 0 # corner 3\n"
                                               "0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                               "# faces, outward\n"
                                               "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n"
                                               "4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
  std::optional<Frame> tag = Frame::RAS;
  const SurfaceMesh mesh = ReadSurfaceMesh(path, &tag);
  EXPECT_EQ(tag, std::nullopt); // OFF has no place for a SPACE tag
  ASSERT_EQ(mesh.points.size(), 8u);
  EXPECT_EQ(mesh.points[6], (Vec3{1, 1, 1}));
  ASSERT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.triangles[0], (std::array<int, 3>{0, 3, 2}));
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ(mesh.triangles[11], (std::array<int, 3>{0, 7, 3}));
}

TEST(OffReader, ColoursAndNormalsAfterTheNumbersAreSkipped)
{
  for (const std::string magic : {"COFF", "NOFF"})
  {
    const std::string extra = magic == "COFF" ? " 0.5 0.5 0.5 1\n" : " 0 0 1\n";
    const std::string path = OffFile(magic + ".off", magic + "\n4 4 6\n0 0 0" + extra + "10 0 0" + extra + "0 10 0" +
                                                         extra + "0 0 10" + extra +
                                                         "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2 0 255 0\n3 1 2 3\n");
    const SurfaceMesh mesh = ReadSurfaceMesh(path);
    ASSERT_EQ(mesh.points.size(), 4u) << magic;
    EXPECT_EQ(mesh.points[3], (Vec3{0, 0, 10})) << magic;
    ASSERT_EQ(mesh.triangles.size(), 4u) << magic;
    EXPECT_EQ(mesh.triangles[3], (std::array<int, 3>{1, 2, 3})) << magic;
  }
}

TEST(OffReader, MalformedFilesAreRefusedWithOneLine)
{
  const std::string tet = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  struct Case
  {
    std::string name, text, message;
  };
  const Case cases[] = {
    {"noheader.off", "4 4 6\n" + tet + faces, ": not a mesh (no OFF header with vertex and face counts)"},
    {"huge.off", "OFF\n1000000 1 0\n" + tet + faces, ": OFF header claims 1000000 vertices and 1 faces, more than the file can hold"},
    {"short.off", "OFF\n4 4 0\n" + tet + "3 0 2 1\n3 0 1 3\n3 0 3 2\n", ": truncated or malformed OFF face 3"},
    {"letters.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 x 0\n0 0 1\n3 0 1 2\n", ": truncated OFF file: fewer than 4 vertices"},
    {"twovertices.off", "OFF\n4 1 0\n" + tet + "2 0 1\n", ": truncated or malformed OFF face 0"},
    {"missing.off", "OFF\n4 4 0\n" + tet + "3 0 2 1\n3 0 1 4\n3 0 3 2\n3 1 2 3\n", ": OFF face 1 names a vertex that does not exist"},
    {"nofaces.off", "OFF\n4 0 0\n" + tet, ": not a mesh (no triangles)"},
  };
  for (const Case& c : cases)
  {
    const std::string path = OffFile(c.name, c.text);
    EXPECT_EQ(Refusal(path), path + c.message) << c.name;
  }
}

} // namespace
