// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PhantomGenerator.h"

#include "CoronaryTree.h"
#include "ImplicitSurface.h"
#include "LvShell.h"
#include "MeshChecks.h"
#include "PhantomDefects.h"
#include "PhantomGeometry.h"
#include "PhantomMesh.h"
#include "TruthJson.h"
#include "TubeClearance.h"
#include "TubeSurface.h"

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace medialabc::phantom {

namespace {

namespace fs = std::filesystem;

// printf into a string, for the log lines.
std::string Format(const char* format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return text;
}

void Log(const PhantomLog& log, const std::string& line) {
  if (log) log(line);
}

// Wall-clock seconds elapsed since `since`.
double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void CheckRange(const char* what, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(Format("phantom option %s = %g is outside [%g, %g]", what, value, lo, hi));
}

// root_click: the tip of the ostium cap, i.e. the ostium moved back by its radius along the vessel.
Point RootClick(const Branch& root) {
  const Point back = Scale(TangentAt(root, 0), -root.radii[0]);
  const Point p = Add(root.points[0], back);
  return {Round4(p[0]), Round4(p[1]), Round4(p[2])};
}

PhantomArtery MakeArtery(const std::string& name, const std::string& file, const std::vector<GrownBranch>& tree) {
  PhantomArtery a;
  a.truth.name = name;
  a.truth.file = file;
  a.truth.branches = Branches(tree);
  const Branch& root = a.truth.branches[0];
  a.truth.ostium = root.points[0];
  a.truth.rootClick = RootClick(root);
  return a;
}

// Rasterises the artery's branches (and loop) and extracts its surface mesh.
Mesh MeshArtery(PhantomArtery& a, int faces) {
  std::vector<const Branch*> tubes = Tubes(a.truth.branches);
  for (const LoopVessel& l : a.loops) tubes.push_back(&l.path);
  return IsoSurface(TubeField(tubes, &a.voxelMm), faces);
}

// One summary line: branch count, radius range, voxel size, mesh size.
std::string RadiiLine(const PhantomArtery& a, const Mesh& m) {
  double lo = 1e9, hi = 0.0;
  for (const Branch& b : a.truth.branches)
    for (double r : b.radii) lo = std::min(lo, r), hi = std::max(hi, r);
  return Format("%s: %zu branches, radius %.3f..%.3f mm, voxel %.3f mm, %d vertices, %d faces", a.truth.name.c_str(),
                a.truth.branches.size(), lo, hi, a.voxelMm, VertexCount(m), FaceCount(m));
}

// Checks one re-read mesh; logs a line and returns whether it is as intended.
bool VerifyMesh(const std::string& label, const Mesh& m, int genus, int holes, const std::vector<Branch>* tree,
                double noise, const PhantomLog& log) {
  const Topology t = Analyse(m);
  const int expectedEuler = 2 - 2 * genus - holes;
  const int intersections = CountSelfIntersections(m);
  const double volume = SignedVolume(m);
  bool ok = t.components == 1 && t.nonManifoldEdges == 0 && t.nonManifoldVertices == 0 && t.misorientedEdges == 0 &&
            t.boundaryLoops == holes && t.Euler() == expectedEuler &&
            intersections == 0 && volume > 0.0;
  std::string line =
      Format("verify %s: V-E+F=%d (expected %d), components %d, boundary edges %d in %d loops, non-manifold edges %d, "
             "pinched vertices %d, misoriented edges %d, self-intersections %d, volume %.1f mm^3",
             label.c_str(), t.Euler(), expectedEuler, t.components, t.boundaryEdges, t.boundaryLoops,
             t.nonManifoldEdges, t.nonManifoldVertices, t.misorientedEdges, intersections, volume);
  if (tree) {
    const double clearance = MinEpicardiumClearance(m);
    ok = ok && clearance > 0.0;
    line += Format(", min clearance to epicardium %.3f mm", clearance);
    if (holes == 0) {
      const double radiusError = WorstRadiusError(m, *tree);
      ok = ok && radiusError <= 0.15 + noise;
      line += Format(", max |dist-radius| %.3f mm", radiusError);
    }
  }
  Log(log, line + Format(": %s", ok ? "OK" : "FAILED"));
  return ok;
}

// Re-reads truth.json and scores each true centerline against itself (must be perfect).
bool VerifyTruth(const std::string& path, const Phantom& phantom, const PhantomLog& log) {
  const Truth truth = LoadTruth(path);
  bool ok = truth.arteries.size() == phantom.arteries.size();
  for (std::size_t i = 0; ok && i < phantom.arteries.size(); ++i) {
    std::vector<std::vector<Point>> lines;
    for (const Branch& b : truth.arteries[i].branches) lines.push_back(b.points);
    const CenterlineScore s = ScoreCenterline(truth.arteries[i], lines);
    const bool good = s.meanOverRadius < 1e-9 && s.branchesFound == s.branchesTotal && s.samples > 0;
    Log(log, Format("verify truth %s: %zu samples, %d/%d branches found, %d end points, self mean d/r %.2g: %s",
                    truth.arteries[i].name.c_str(), s.samples, s.branchesFound, s.branchesTotal, s.trueEndPoints,
                    s.meanOverRadius, good ? "OK" : "FAILED"));
    ok = ok && good;
  }
  return ok;
}

} // namespace

Truth Phantom::GetTruth() const {
  Truth truth;
  truth.seed = this->options.seed;
  for (const PhantomArtery& a : this->arteries) truth.arteries.push_back(a.truth);
  truth.lv = this->lv;
  return truth;
}

Phantom GeneratePhantom(const PhantomOptions& options, const PhantomLog& log) {
  CheckRange("arteryFaces", options.arteryFaces, 2000, 200000);
  CheckRange("lvFaces", options.lvFaces, 2000, 1000000);
  CheckRange("holes", options.holes, 0, 8);
  CheckRange("noiseMm", options.noiseMm, 0.0, 0.1);
  Phantom phantom;
  phantom.options = options;
  auto [lcaTree, rcaTree] = BuildTrees(options.seed, options.anatomy == Anatomy::Varied, &phantom.treeAttempts);
  phantom.arteries = {MakeArtery("LCA", "lca.stl", lcaTree), MakeArtery("RCA", "rca.stl", rcaTree)};
  if (options.loop) {
    std::mt19937 rng = Stream(options.seed, 1);
    phantom.arteries[0].loops.push_back(BuildLoop(lcaTree, rng));
  }
  Log(log, Format("medialabc-phantom: seed %u, trees accepted after %d attempt(s)", options.seed, phantom.treeAttempts));
  std::mt19937 noiseRng = Stream(options.seed, 2);
  std::vector<Mesh> meshes;
  for (PhantomArtery& a : phantom.arteries) {
    const auto t = std::chrono::steady_clock::now();
    meshes.push_back(MeshArtery(a, options.arteryFaces));
    if (options.noiseMm > 0.0) AddNoise(meshes.back(), options.noiseMm, noiseRng);
    Log(log, RadiiLine(a, meshes.back()));
    Log(log, Format("%s: meshed in %.2f s", a.truth.name.c_str(), Seconds(t)));
  }
  if (options.holes > 0) {
    std::mt19937 rng = Stream(options.seed, 3);
    phantom.arteries[0].holes = CutHoles(meshes[0], phantom.arteries[0].truth.branches, options.holes, rng);
  }
  for (std::size_t i = 0; i < meshes.size(); ++i) phantom.arteries[i].surface = ToPolyData(meshes[i]);
  const auto tLv = std::chrono::steady_clock::now();
  const Mesh lv = IsoSurface(LvField(), options.lvFaces);
  Log(log, Format("LV: %d vertices, %d faces, meshed in %.2f s", VertexCount(lv), FaceCount(lv), Seconds(tLv)));
  phantom.lv = {"lv.stl", kOuter, kInner, kBaseZ, kWallMm};
  phantom.lvSurface = ToPolyData(lv);
  return phantom;
}

void WritePhantom(const Phantom& phantom, const std::string& dir) {
  fs::create_directories(dir);
  for (const PhantomArtery& a : phantom.arteries) WriteStl(a.surface, (fs::path(dir) / a.truth.file).string());
  WriteStl(phantom.lvSurface, (fs::path(dir) / phantom.lv.file).string());
  WriteTruth((fs::path(dir) / "truth.json").string(), phantom);
}

bool VerifyPhantom(const Phantom& phantom, const std::string& dir, const PhantomLog& log) {
  const double noise = phantom.options.noiseMm;
  bool ok = true;
  for (const PhantomArtery& a : phantom.arteries)
    ok = VerifyMesh(a.truth.name, ReadStl((fs::path(dir) / a.truth.file).string()), static_cast<int>(a.loops.size()),
                    static_cast<int>(a.holes.size()), &a.truth.branches, noise, log) && ok;
  ok = VerifyMesh("LV", ReadStl((fs::path(dir) / phantom.lv.file).string()), 0, 0, nullptr, 0.0, log) && ok;
  ok = VerifyTruth((fs::path(dir) / "truth.json").string(), phantom, log) && ok;
  return ok;
}

} // namespace medialabc::phantom
