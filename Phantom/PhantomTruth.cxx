// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PhantomTruth.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace medialabc::phantom {
namespace {

using Json = nlohmann::json;

// Parses [x, y, z]; throws if the value is not three numbers.
Point ReadPoint(const Json& j) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected [x, y, z]");
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

// Parses an integer that T can hold; throws otherwise (converting 1e24 to an int is undefined).
template <typename T>
T ReadInteger(const Json& j) {
  if (!j.is_number_integer()) throw std::runtime_error("expected an integer");
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) throw std::runtime_error("integer out of range");
    return static_cast<T>(v);
  }
  const auto v = j.get<std::int64_t>();
  if (v < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
      (v > 0 && static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(std::numeric_limits<T>::max())))
    throw std::runtime_error("integer out of range");
  return static_cast<T>(v);
}

// Parses one branch object of the schema.
Branch ReadBranch(const Json& j) {
  Branch b{ReadInteger<int>(j.at("id")), j.at("name").get<std::string>(), ReadInteger<int>(j.at("parent")),
           ReadInteger<int>(j.at("parent_point_index")), {}, {}};
  for (const Json& p : j.at("points")) b.points.push_back(ReadPoint(p));
  b.radii = j.at("radii").get<std::vector<double>>();
  return b;
}

// Throws unless the branch list forms a tree whose children start at their parent's point.
void CheckTree(const ArteryTruth& a) {
  for (std::size_t i = 0; i < a.branches.size(); ++i) {
    const Branch& b = a.branches[i];
    const std::string where = a.name + " branch " + std::to_string(i) + ": ";
    if (b.id != static_cast<int>(i)) throw std::runtime_error(where + "id out of order");
    if (b.points.size() < 2 || b.points.size() != b.radii.size())
      throw std::runtime_error(where + "needs >= 2 points and one radius per point");
    if (i == 0) {
      if (b.parent != -1) throw std::runtime_error(where + "root must have parent -1");
      continue;
    }
    if (b.parent < 0 || b.parent >= static_cast<int>(i)) throw std::runtime_error(where + "bad parent");
    const Branch& p = a.branches[b.parent];
    if (b.parentPointIndex < 0 || b.parentPointIndex >= static_cast<int>(p.points.size()))
      throw std::runtime_error(where + "bad parent_point_index");
    const Point& j = p.points[b.parentPointIndex];
    if (std::hypot(j[0] - b.points[0][0], j[1] - b.points[0][1], j[2] - b.points[0][2]) > 1e-9)
      throw std::runtime_error(where + "first point is not the parent's junction point");
  }
}

// Parses one artery object of the schema.
ArteryTruth ReadArtery(const Json& j) {
  ArteryTruth a{j.at("name").get<std::string>(), j.at("file").get<std::string>(),
                ReadPoint(j.at("ostium")), ReadPoint(j.at("root_click")), {}, {}};
  for (const Json& b : j.at("branches")) a.branches.push_back(ReadBranch(b));
  if (a.branches.empty()) throw std::runtime_error(a.name + ": no branches");
  if (j.contains("loops"))
    for (const Json& l : j.at("loops")) {
      a.loops.emplace_back();
      for (const Json& p : l.at("points")) a.loops.back().push_back(ReadPoint(p));
    }
  CheckTree(a);
  return a;
}

double Dist2(const Point& a, const Point& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Squared distance from p to segment [a, b] (a == b allowed).
double SegmentDist2(const Point& p, const Point& a, const Point& b) {
  const Point ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  double t = len2 > 0.0 ? ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2]) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return Dist2(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

// A point of a true branch at arc length s, with its radius and whether it is scored.
struct Sample {
  Point x;
  double r;
  bool kept;
};

// A junction point and the exclusion radius around it: 1.5 radii of the branch that starts there
// (scored from 1.5 child radii past the true take-off, no wider).
struct Junction {
  Point x;
  double exclusion;
};

std::vector<Junction> Junctions(const ArteryTruth& t) {
  std::vector<Junction> out;
  for (const Branch& b : t.branches)
    if (b.parent >= 0)
      out.push_back({b.points[0], 1.5 * b.radii[0]});
  return out;
}

// True if some child branch starts at the last point of branch `id` (its end is then no free end).
bool EndIsJunction(const ArteryTruth& t, int id) {
  const int last = static_cast<int>(t.branches[id].points.size()) - 1;
  return std::any_of(t.branches.begin(), t.branches.end(),
                     [&](const Branch& c) { return c.parent == id && c.parentPointIndex == last; });
}

// Samples branch `id` every `step` mm of arc length and marks the samples that are scored.
std::vector<Sample> SampleBranch(const ArteryTruth& t, int id, double step, const std::vector<Junction>& junctions) {
  const Branch& b = t.branches[id];
  std::vector<double> arc(b.points.size(), 0.0);
  for (std::size_t i = 1; i < arc.size(); ++i) arc[i] = arc[i - 1] + std::sqrt(Dist2(b.points[i - 1], b.points[i]));
  const double length = arc.back();
  const double startCut = b.parent < 0 ? b.radii.front() + 1.0 : -1.0;
  const double endCut = EndIsJunction(t, id) ? -1.0 : b.radii.back() + 1.0;
  std::vector<Sample> out;
  std::size_t seg = 0;
  const long count = static_cast<long>(std::floor(length / step + 1e-9));
  for (long k = 0; k <= count; ++k) {
    const double s = k * step;
    while (seg + 2 < arc.size() && arc[seg + 1] < s) ++seg;
    const double span = arc[seg + 1] - arc[seg];
    const double w = span > 0.0 ? std::clamp((s - arc[seg]) / span, 0.0, 1.0) : 0.0;
    Sample smp{{}, (1.0 - w) * b.radii[seg] + w * b.radii[seg + 1], true};
    for (int k = 0; k < 3; ++k) smp.x[k] = (1.0 - w) * b.points[seg][k] + w * b.points[seg + 1][k];
    smp.kept = s >= startCut && length - s >= endCut;
    for (const Junction& j : junctions)
      if (Dist2(smp.x, j.x) < j.exclusion * j.exclusion) smp.kept = false;
    out.push_back(smp);
  }
  return out;
}

// Distance from p to the nearest point of any of our polylines (infinite if there is none).
double DistanceToOurs(const Point& p, const std::vector<std::vector<Point>>& ours) {
  double best = std::numeric_limits<double>::infinity();
  for (const std::vector<Point>& line : ours) {
    if (line.size() == 1) best = std::min(best, Dist2(p, line[0]));
    for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, SegmentDist2(p, line[i - 1], line[i]));
  }
  return std::sqrt(best);
}

} // namespace

Truth LoadTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  try {
    const Json j = Json::parse(in);
    if (j.at("generator").get<std::string>() != "medialabc-phantom" || j.at("units").get<std::string>() != "mm")
      throw std::runtime_error("not a medialabc-phantom truth file in mm");
    Truth t{ReadInteger<unsigned>(j.at("seed")), {}, {}};
    for (const Json& a : j.at("arteries")) t.arteries.push_back(ReadArtery(a));
    const Json& lv = j.at("lv");
    const auto outer = lv.at("outer_semi_axes").get<std::array<double, 3>>();
    const auto inner = lv.at("inner_semi_axes").get<std::array<double, 3>>();
    t.lv = {lv.at("file").get<std::string>(), outer, inner, lv.at("base_z").get<double>(), lv.at("wall_mm").get<double>()};
    if (t.arteries.empty()) throw std::runtime_error("no arteries");
    return t;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

CenterlineScore ScoreCenterline(const ArteryTruth& truth, const std::vector<std::vector<Point>>& ours, double step) {
  if (!(step > 0.0)) throw std::invalid_argument("ScoreCenterline: step must be > 0");
  const std::vector<Junction> junctions = Junctions(truth);
  CenterlineScore score{0.0, 0.0, 0, 0, static_cast<int>(truth.branches.size()), 1};
  std::vector<double> kept;
  for (int id = 0; id < static_cast<int>(truth.branches.size()); ++id) {
    if (!EndIsJunction(truth, id)) ++score.trueEndPoints;
    const std::vector<Sample> samples = SampleBranch(truth, id, step, junctions);
    const bool anyKept = std::any_of(samples.begin(), samples.end(), [](const Sample& s) { return s.kept; });
    std::size_t judged = 0, close = 0;
    for (const Sample& s : samples) {
      if (anyKept && !s.kept) continue;
      const double rel = DistanceToOurs(s.x, ours) / s.r;
      ++judged;
      if (rel <= 0.5) ++close;
      if (s.kept) kept.push_back(rel);
    }
    if (judged > 0 && close >= 0.9 * judged) ++score.branchesFound;
  }
  score.samples = kept.size();
  if (kept.empty()) return score;
  double sum = 0.0;
  for (double v : kept) sum += v;
  score.meanOverRadius = sum / kept.size();
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * kept.size())) - 1;
  std::nth_element(kept.begin(), kept.begin() + rank, kept.end());
  score.p95OverRadius = kept[rank];
  return score;
}

} // namespace medialabc::phantom
