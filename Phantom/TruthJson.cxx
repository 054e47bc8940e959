// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TruthJson.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace medialabc::phantom {

namespace {

using OJson = nlohmann::ordered_json;

OJson PointJson(const Point& p) { return OJson::array({p[0], p[1], p[2]}); }

// [[x, y, z], ...] of a branch's centerline.
OJson PolylineJson(const Branch& b) {
  OJson points = OJson::array();
  for (const Point& p : b.points) points.push_back(PointJson(p));
  return points;
}

// One artery entry of the truth.json schema.
OJson ArteryJson(const PhantomArtery& a) {
  OJson branches = OJson::array();
  for (const Branch& b : a.truth.branches)
    branches.push_back({{"id", b.id}, {"name", b.name}, {"parent", b.parent},
                        {"parent_point_index", b.parentPointIndex}, {"points", PolylineJson(b)},
                        {"radii", b.radii}});
  OJson loops = OJson::array();
  for (const LoopVessel& l : a.loops)
    loops.push_back({{"branches", {l.branchA, l.branchB}}, {"point_indices", {l.indexA, l.indexB}},
                     {"points", PolylineJson(l.path)}, {"radii", l.path.radii}});
  OJson holes = OJson::array();
  for (const Hole& h : a.holes) holes.push_back({{"center", PointJson(h.centre)}, {"radius", h.radius}});
  return {{"name", a.truth.name}, {"file", a.truth.file}, {"ostium", PointJson(a.truth.ostium)},
          {"root_click", PointJson(a.truth.rootClick)}, {"branches", branches}, {"loops", loops}, {"holes", holes}};
}

} // namespace

void WriteTruth(const std::string& path, const Phantom& phantom) {
  OJson list = OJson::array();
  for (const PhantomArtery& a : phantom.arteries) list.push_back(ArteryJson(a));
  const LVTruth& lv = phantom.lv;
  const OJson truth = {{"generator", "medialabc-phantom"}, {"seed", phantom.options.seed}, {"units", "mm"},
                       {"frame", "LPS"}, {"arteries", list},
                       {"lv", {{"file", lv.file}, {"outer_semi_axes", lv.outerSemiAxes},
                               {"inner_semi_axes", lv.innerSemiAxes}, {"base_z", lv.baseZ}, {"wall_mm", lv.wallMm}}},
                       {"noise_mm", phantom.options.noiseMm}};
  std::ofstream out(path);
  out << truth.dump(1) << '\n';
  if (!out) throw std::runtime_error(path + ": cannot write");
}

} // namespace medialabc::phantom
