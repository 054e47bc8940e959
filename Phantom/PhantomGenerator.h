// SPDX-License-Identifier: AGPL-3.0-or-later
// The synthetic heart phantom of the tests, benchmarks and the workbench's sample case: a left-ventricle
// shell and two coronary trees on it (LCA, RCA), with the exact centerlines and radii they were built
// from. Deterministic: the same options give the same surfaces and, written, the same bytes.
// All lengths in mm, frame LPS (+x left, +y posterior, +z toward the base). README.md has the geometry.
#ifndef MEDIALABC_PHANTOM_GENERATOR_H
#define MEDIALABC_PHANTOM_GENERATOR_H

#include "PhantomTruth.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

namespace medialabc::phantom {

enum class Anatomy {
  Classic, // side branches leave at 42-68 degrees
  Varied,  // at 15-70 degrees on either side, some in pairs 2.5-5 mm apart, radii by Murray's law +-20 %
};

// The options of medialabc-phantom (its --help gives the same ranges, which it checks).
struct PhantomOptions {
  unsigned seed = 1;
  Anatomy anatomy = Anatomy::Classic;
  int arteryFaces = 12000; // faces per artery mesh, 2000..200000
  int lvFaces = 70000;     // faces of the LV mesh, 2000..1000000
  bool loop = false;       // join D1 and D2 by a 0.5 mm vessel: the LCA becomes genus 1
  int holes = 0;           // holes cut into the LCA wall, 0..8
  double noiseMm = 0.0;    // artery vertices moved along their normals by U[-noise, noise] mm, 0..0.1
};

// A thin vessel from point `indexA` of branch `branchA` to point `indexB` of branch `branchB`; its end
// points equal those points.
struct LoopVessel {
  int branchA, indexA, branchB, indexB;
  Branch path;
};

// Faces whose centroid lies within `radius` of `centre` were removed.
struct Hole {
  Point centre;
  double radius;
};

struct PhantomArtery {
  ArteryTruth truth; // name, file (lca.stl, rca.stl), ostium, root click, branches
  std::vector<LoopVessel> loops;
  std::vector<Hole> holes;
  vtkSmartPointer<vtkPolyData> surface; // triangles, counter-clockwise seen from outside
  double voxelMm = 0.0;                 // grid the surface was extracted on
};

struct Phantom {
  PhantomOptions options;
  std::vector<PhantomArtery> arteries; // LCA, RCA
  LVTruth lv;                          // file lv.stl
  vtkSmartPointer<vtkPolyData> lvSurface;
  int treeAttempts = 0; // draws until both trees were clear of themselves and of each other

  // The truth as LoadTruth reads it back from the written truth.json.
  Truth GetTruth() const;
};

// One line of progress (what medialabc-phantom prints on stdout), without the newline.
using PhantomLog = std::function<void(const std::string& line)>;

// Builds the phantom in memory (~7 s on 2 cores with the default sizes). Throws std::runtime_error if
// the trees, the loop or the holes cannot be placed, std::invalid_argument if an option is out of range.
Phantom GeneratePhantom(const PhantomOptions& options, const PhantomLog& log = {});

// Writes DIR/lca.stl, DIR/rca.stl, DIR/lv.stl (binary STL) and DIR/truth.json; creates DIR if missing.
// Throws std::runtime_error naming the file that cannot be written.
void WritePhantom(const Phantom& phantom, const std::string& dir);

// Re-reads what WritePhantom wrote to `dir` and checks it: every mesh one component, manifold, consistently
// oriented, V - E + F = 2 - 2 genus - holes, no intersecting faces, positive volume; arteries outside
// the epicardium and, without holes, at the true radius from the true centerline within 0.15 mm + noise;
// truth.json scoring perfectly against itself. One log line per check; true if all pass.
bool VerifyPhantom(const Phantom& phantom, const std::string& dir, const PhantomLog& log = {});

} // namespace medialabc::phantom

#endif
