// SPDX-License-Identifier: AGPL-3.0-or-later
// The AHA 17-segment model (Logic/Core/AhaSegments): hand-made LVs whose frame is known (the
// phantom's shell with an open base, a flat lid and a rounded dome, voxelized into tets), a rotated
// LV, the numbering and handedness of Cerqueira 2002, bad input; then the phantoms' own LVs and the
// LAD found in the pipeline's axes, against truth.json.
#include "AhaSegments.h"

#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "PhantomTruth.h"
#include "Tetrahedralization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>

using namespace medialabc;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The phantom's LV (Phantom/README.md): epicardium 27, 27, 50 mm, endocardium 17, 17, 39 mm.
bool InEllipsoid(const Vec3& p, double a, double c) { return (p[0] * p[0] + p[1] * p[1]) / (a * a) + p[2] * p[2] / (c * c) <= 1.0; }

enum class Base { Open, Lid, Dome };

/// Where the myocardium is, and the true base plane (the cavity's basal end, or the cut of an open base).
bool InShell(Base base, const Vec3& p)
{
  switch (base)
  {
  case Base::Open: // cut at z = 12, the cavity open
    return p[2] <= 12 && InEllipsoid(p, 27, 50) && !InEllipsoid(p, 17, 39);
  case Base::Lid: // cut at z = 12, the cavity closed by a 3 mm lid: it ends at z = 9
    return p[2] <= 12 && InEllipsoid(p, 27, 50) && !(InEllipsoid(p, 17, 39) && p[2] < 9);
  case Base::Dome: // closed by a dome: epicardium up to z = 22, cavity up to z = 10
    return (p[2] < 0 ? InEllipsoid(p, 27, 50) : InEllipsoid(p, 27, 22)) &&
           !(p[2] < 0 ? InEllipsoid(p, 17, 39) : InEllipsoid(p, 17, 10));
  }
  return false;
}
double TrueBase(Base base) { return base == Base::Open ? 12.0 : base == Base::Lid ? 9.0 : 10.0; }

/// Cubes of side h whose centre is inside, six tets each (Kuhn's split along the main diagonal). The
/// grid has a face at z = -39 (the cavity tip) and none on the axis x = y = 0.
TetMesh Voxelize(const std::function<bool(const Vec3&)>& inside, double h = 1.0)
{
  const Vec3 lo{-28.37, -28.21, -51.0};
  const int n[3] = {int(57 / h), int(57 / h), int(75 / h)};
  TetMesh mesh;
  std::map<std::array<int, 3>, int> id;
  auto point = [&](int i, int j, int k) {
    const auto it = id.find({i, j, k});
    if (it != id.end())
      return it->second;
    mesh.points.push_back({lo[0] + i * h, lo[1] + j * h, lo[2] + k * h});
    return id[{i, j, k}] = int(mesh.points.size()) - 1;
  };
  static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
      {
        if (!inside({lo[0] + (i + 0.5) * h, lo[1] + (j + 0.5) * h, lo[2] + (k + 0.5) * h}))
          continue;
        int corner[8];
        for (int c = 0; c < 8; ++c)
          corner[c] = point(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& t : kTets)
          mesh.tets.push_back({corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]});
      }
  return mesh;
}

/// A polyline as one forest path (root first).
void AddPath(AxisForest& f, const std::vector<Vec3>& points, int artery)
{
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    f.position.push_back(points[k]);
    f.radius.push_back(1.0);
    f.parent.push_back(k == 0 ? -1 : f.NodeCount() - 2);
    f.segment.push_back(0);
    f.artery.push_back(artery);
    f.localNode.push_back(int(k));
  }
}

/// On the epicardium (27, 27, 50), 1 mm above it, at azimuth `degrees` (0: +x, 90: +y) and height z.
Vec3 OnEpicardium(double degrees, double z)
{
  const double r = 27.0 * std::sqrt(std::max(0.0, 1.0 - z * z / 2500.0)) + 1.0;
  return {r * std::cos(degrees * kPi / 180), r * std::sin(degrees * kPi / 180), z};
}

/// Phantom-like arteries: an LAD at azimuth `ladDegrees` from the base over the apex, an LCX round the
/// base, a PDA down the posterior groove to mid height.
AxisForest Arteries(double ladDegrees)
{
  AxisForest f;
  std::vector<Vec3> lad, lcx, pda;
  for (double z = 11; z >= -49; z -= 0.5)
    lad.push_back(OnEpicardium(ladDegrees, z));
  lad.push_back({0, 0, -51});
  for (double a = 0; a <= 120; a += 2)
    lcx.push_back(OnEpicardium(ladDegrees + a, 10));
  for (double z = 10; z >= -15; z -= 0.5)
    pda.push_back(OnEpicardium(ladDegrees + 180, z));
  AddPath(f, lcx, 0);
  AddPath(f, lad, 0);
  AddPath(f, pda, 1);
  f.segmentEnd = {0};
  return f;
}

double Volume(const TetMesh& m)
{
  double v = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    v += TetVolume(m, int(t));
  return v;
}

/// Segment volumes (index 1-17) and, per ring, the fraction of its true volume found in it.
struct Census
{
  std::vector<double> segmentVolume = std::vector<double>(18, 0.0);
  double total = 0.0;
  double ringAgreement[4] = {0, 0, 0, 0};
};

Census Count(const TetMesh& m, const std::vector<int>& segments, const AhaFrame& truth)
{
  Census c;
  double ringTotal[4] = {0, 0, 0, 0};
  for (std::size_t t = 0; t < m.tets.size(); ++t)
  {
    const double v = TetVolume(m, int(t));
    const int trueRing = AhaRing(AhaSegmentAt(truth, TetCentroid(m, int(t))));
    c.segmentVolume[segments[t]] += v;
    c.total += v;
    ringTotal[trueRing] += v;
    if (AhaRing(segments[t]) == trueRing)
      c.ringAgreement[trueRing] += v;
  }
  for (int r = 0; r < 4; ++r)
    c.ringAgreement[r] /= ringTotal[r];
  return c;
}

/// The frame the phantom was built with: apex (0, 0, -50), axis +z, the cavity tip at z = -39.
AhaFrame TrueFrame(double base, double ladDegrees = -90)
{
  AhaFrame f;
  f.apex = {0, 0, -50};
  f.axis = {0, 0, 1};
  f.cavityTipMm = 11.0;
  f.baseMm = base + 50.0;
  f.rvInsertion = {std::cos(ladDegrees * kPi / 180), std::sin(ladDegrees * kPi / 180), 0};
  f.septal = Cross(f.rvInsertion, f.axis);
  return f;
}

double AngleDegrees(const Vec3& a, const Vec3& b)
{
  return std::acos(std::max(-1.0, std::min(1.0, Dot(a, b) / (Norm(a) * Norm(b))))) * 180 / kPi;
}

void ExpectPlausibleSegments(const Census& c, const std::string& what)
{
  double sum = 0;
  for (int s = 1; s <= 17; ++s)
  {
    sum += c.segmentVolume[s];
    const double share = c.segmentVolume[s] / c.total;
    EXPECT_GE(share, 0.01) << what << ": segment " << s;
    EXPECT_LE(share, 0.13) << what << ": segment " << s;
  }
  EXPECT_NEAR(sum, c.total, 1e-9 * c.total) << what;
  for (int r = 0; r < 4; ++r)
    EXPECT_GE(c.ringAgreement[r], 0.95) << what << ": ring " << r;
}

} // namespace

class AhaBases : public ::testing::TestWithParam<Base>
{
};

TEST_P(AhaBases, FrameAndRingsFromTheMesh)
{
  const Base base = GetParam();
  const TetMesh lv = Voxelize([&](const Vec3& p) { return InShell(base, p); });
  const AhaFrame frame = FindAhaFrame(lv, Arteries(-90));
  EXPECT_EQ(frame.axisFrom, "mesh");
  EXPECT_EQ(frame.rvFrom, "LAD");
  EXPECT_LT(AngleDegrees(frame.axis, {0, 0, 1}), 1.0);
  EXPECT_LT(Distance(frame.apex, {0, 0, -50}), 1.0);
  EXPECT_NEAR(frame.apex[2] + frame.cavityTipMm, -39.0, 0.5);
  EXPECT_NEAR(frame.apex[2] + frame.baseMm, TrueBase(base), 0.5);
  EXPECT_LT(AngleDegrees(frame.rvInsertion, {0, -1, 0}), 1.0);
  const std::vector<int> segments = AhaSegments(lv, frame);
  const Census c = Count(lv, segments, TrueFrame(TrueBase(base)));
  EXPECT_NEAR(c.total, Volume(lv), 1e-9 * c.total);
  ExpectPlausibleSegments(c, "base " + std::to_string(int(base)));
}

INSTANTIATE_TEST_SUITE_P(OpenLidDome, AhaBases, ::testing::Values(Base::Open, Base::Lid, Base::Dome),
                         [](const ::testing::TestParamInfo<Base>& info) {
                           return std::string(info.param == Base::Open ? "open" : info.param == Base::Lid ? "lid" : "dome");
                         });

TEST(AhaSegments, NumberingAndHandednessOfTheStandard)
{
  // Axis +z (apex below), the RV insertion at -y: seen from the apex the septum (-x) is on the left.
  const AhaFrame f = TrueFrame(12.0);
  auto at = [&](double degreesPastInsertion, double z) {
    const double a = degreesPastInsertion * kPi / 180;
    const Vec3 d = std::cos(a) * f.rvInsertion + std::sin(a) * f.septal;
    return AhaSegmentAt(f, Vec3{0, 0, z} + 22.0 * d);
  };
  EXPECT_LT(AngleDegrees(f.septal, {-1, 0, 0}), 1e-9);
  const double basal = 5, mid = -12, apical = -30;
  const int basalExpected[6] = {2, 3, 4, 5, 6, 1}; // each 60-degree sector from the insertion on
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(at(30 + 60 * k, basal), basalExpected[k]) << k;
    EXPECT_EQ(at(30 + 60 * k, mid), basalExpected[k] + 6) << k;
  }
  EXPECT_EQ(at(-10, apical), 13);
  EXPECT_EQ(at(10, apical), 13);
  EXPECT_EQ(at(20, apical), 14);
  EXPECT_EQ(at(60, apical), 14); // the septum's middle
  EXPECT_EQ(at(150, apical), 15);
  EXPECT_EQ(at(240, apical), 16);
  EXPECT_EQ(at(280, apical), 16);
  EXPECT_EQ(at(290, apical), 13);
  EXPECT_EQ(AhaSegmentAt(f, {0, 0, -45}), 17);
  EXPECT_EQ(AhaSegmentAt(f, {5, 0, -40}), 17);
  EXPECT_EQ(at(30, 11.9), 2);
  EXPECT_EQ(at(30, 15), 2); // above the base plane: basal
  // Thirds of base (12) .. cavity tip (-39): 17 mm each.
  EXPECT_EQ(at(30, -4.9), 2);
  EXPECT_EQ(at(30, -5.1), 8);
  EXPECT_EQ(at(30, -21.9), 8);
  EXPECT_EQ(at(30, -22.1), 14);
  EXPECT_STREQ(AhaSegmentName(1), "basal anterior");
  EXPECT_STREQ(AhaSegmentName(9), "mid inferoseptal");
  EXPECT_STREQ(AhaSegmentName(16), "apical lateral");
  EXPECT_STREQ(AhaSegmentName(17), "apex");
  EXPECT_STREQ(AhaSegmentName(0), "");
}

TEST(AhaSegments, RotatedLVGivesTheSameSegments)
{
  const TetMesh lv = Voxelize([](const Vec3& p) { return InShell(Base::Open, p); }, 1.5);
  const AxisForest arteries = Arteries(-80);
  // A rotation by 40 degrees about (1, 2, 3) and a shift.
  Vec3 k{1, 2, 3};
  k = (1.0 / Norm(k)) * k;
  const double a = 40 * kPi / 180;
  auto rotate = [&](const Vec3& p) {
    const Vec3 r = std::cos(a) * p + std::sin(a) * Cross(k, p) + (Dot(k, p) * (1 - std::cos(a))) * k;
    return r + Vec3{12.5, -40, 7};
  };
  TetMesh moved = lv;
  for (Vec3& p : moved.points)
    p = rotate(p);
  AxisForest movedArteries = arteries;
  for (Vec3& p : movedArteries.position)
    p = rotate(p);
  const std::vector<int> before = AhaSegments(lv, FindAhaFrame(lv, arteries));
  const std::vector<int> after = AhaSegments(moved, FindAhaFrame(moved, movedArteries));
  ASSERT_EQ(before.size(), after.size());
  std::size_t differ = 0;
  for (std::size_t t = 0; t < before.size(); ++t)
    differ += before[t] != after[t];
  EXPECT_EQ(differ, 0u);
  // Landmarks on the rotated LV (the phantom's apex, base centre and LAD direction) agree too.
  AhaLandmarks marks;
  marks.apex = rotate({0, 0, -50});
  marks.base = rotate({0, 0, 12});
  marks.rvInsertion = rotate(OnEpicardium(-80, -10));
  const AhaFrame byHand = FindAhaFrame(moved, movedArteries, marks);
  EXPECT_EQ(byHand.axisFrom, "landmarks");
  EXPECT_EQ(byHand.rvFrom, "landmark");
  const std::vector<int> landmarked = AhaSegments(moved, byHand);
  double same = 0, total = 0;
  for (std::size_t t = 0; t < before.size(); ++t)
  {
    const double v = TetVolume(moved, int(t));
    same += landmarked[t] == after[t] ? v : 0.0;
    total += v;
  }
  EXPECT_GT(same / total, 0.97);
}

TEST(AhaSegments, RvInsertionFollowsTheLad)
{
  const TetMesh lv = Voxelize([](const Vec3& p) { return InShell(Base::Open, p); }, 1.5);
  for (double degrees : {-120.0, -90.0, -60.0, 0.0, 135.0})
  {
    const AhaFrame f = FindAhaFrame(lv, Arteries(degrees));
    EXPECT_LT(AngleDegrees(f.rvInsertion, {std::cos(degrees * kPi / 180), std::sin(degrees * kPi / 180), 0}), 1.5)
      << degrees;
    ASSERT_FALSE(f.ladPath.empty());
  }
}

TEST(AhaSegments, BadInputIsOneClearError)
{
  const TetMesh lv = Voxelize([](const Vec3& p) { return InShell(Base::Open, p); }, 1.5);
  const AxisForest arteries = Arteries(-90);
  auto message = [&](const TetMesh& mesh, const AhaLandmarks& marks, const AxisForest& f) {
    try
    {
      FindAhaFrame(mesh, f, marks);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  AhaLandmarks same;
  same.apex = Vec3{0, 0, -50};
  same.base = Vec3{0, 0, -49.5};
  EXPECT_NE(message(lv, same, arteries).find("are the same point"), std::string::npos) << message(lv, same, arteries);
  AhaLandmarks outside;
  outside.apex = Vec3{0, 0, -80};
  EXPECT_NE(message(lv, outside, arteries).find("apex landmark (0, 0, -80) lies 30.5 mm outside the LV"), std::string::npos)
    << message(lv, outside, arteries);
  AhaLandmarks rv;
  rv.rvInsertion = Vec3{0, 100, 0};
  EXPECT_NE(message(lv, rv, arteries).find("RV insertion landmark"), std::string::npos);
  AhaLandmarks onAxis;
  onAxis.rvInsertion = Vec3{0.2, 0, -10};
  EXPECT_NE(message(lv, onAxis, arteries).find("lies on the long axis"), std::string::npos);
  // A flat LV: a thick disc 60 mm across and 10 mm high with a hole.
  const TetMesh disc = Voxelize([](const Vec3& p) {
    const double r = std::hypot(p[0], p[1]);
    return r <= 27 && r >= 8 && std::abs(p[2]) <= 5;
  }, 1.5);
  EXPECT_NE(message(disc, {}, arteries).find("too flat to have a long axis"), std::string::npos)
    << message(disc, {}, arteries);
  // A symmetric shell (a hollow prolate ellipsoid about z = -14): apex and base cannot be told apart.
  const TetMesh symmetric = Voxelize([](const Vec3& p) {
    const Vec3 q = p - Vec3{0, 0, -14};
    return InEllipsoid(q, 24, 35) && !InEllipsoid(q, 14, 25);
  });
  EXPECT_NE(message(symmetric, {}, arteries).find("apex cannot be told from the base"), std::string::npos)
    << message(symmetric, {}, arteries);
  // No artery reaching the apical half.
  AxisForest shortOnly;
  std::vector<Vec3> lcx;
  for (double a = 0; a <= 120; a += 2)
    lcx.push_back(OnEpicardium(a, 10));
  AddPath(shortOnly, lcx, 0);
  EXPECT_NE(message(lv, {}, shortOnly).find("give the RV insertion"), std::string::npos);
  EXPECT_NE(message(lv, {}, AxisForest{}).find("give the RV insertion"), std::string::npos);
}

// ---- The phantoms: their LVs (TetGen's tets of lv.stl) and the LAD of the pipeline's axes.

namespace {

std::string PhantomDir(const std::string& name)
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/" + name;
}

/// The truth's LAD direction by the rule of FindAhaFrame, in the true frame.
Vec3 TrueLadDirection(const phantom::Truth& truth, const AhaFrame& f)
{
  for (const phantom::Branch& b : truth.arteries[0].branches)
    if (b.name == "LAD")
    {
      Vec3 sum{0, 0, 0};
      for (std::size_t k = 1; k < b.points.size(); ++k)
      {
        const double s = Dot(b.points[k] - f.apex, f.axis);
        if (s < 0.3 * f.baseMm || s > 0.8 * f.baseMm)
          continue;
        const Vec3 radial = (b.points[k] - f.apex) - s * f.axis;
        sum = sum + (Distance(b.points[k], b.points[k - 1]) / Norm(radial)) * radial;
      }
      return (1.0 / Norm(sum)) * sum;
    }
  throw std::runtime_error("no LAD in truth.json");
}

} // namespace

class AhaPhantoms : public ::testing::TestWithParam<std::string>
{
};

TEST_P(AhaPhantoms, RingsAndLadAgainstTruth)
{
  const std::string dir = PhantomDir(GetParam());
  const phantom::Truth truth = phantom::LoadTruth(dir + "/truth.json");
  HeartPipeline heart;
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    ArteryParameters p;
    p.rootPoints = {a.rootClick};
    heart.AddArtery(a.name, dir + "/" + a.file, ReadSurfaceMesh(dir + "/" + a.file)).SetParameters(p);
  }
  heart.SetLV(dir + "/" + truth.lv.file, ReadSurfaceMesh(dir + "/" + truth.lv.file));
  heart.Update();
  const TetMesh& lv = heart.LV().tets;
  const AhaFrame frame = FindAhaFrame(lv, heart.Forest());
  const Vec3 lad = TrueLadDirection(truth, TrueFrame(truth.lv.baseZ));
  const Vec3 found = frame.rvInsertion - Dot(frame.rvInsertion, {0, 0, 1}) * Vec3{0, 0, 1};
  const double off = AngleDegrees(found, lad);
  std::cout << GetParam() << ": axis " << AngleDegrees(frame.axis, {0, 0, 1}) << " deg off z, apex z "
            << frame.apex[2] << ", cavity tip z " << frame.apex[2] + frame.cavityTipMm << ", base z "
            << frame.apex[2] + frame.baseMm << ", RV insertion " << off << " deg from the true LAD's" << std::endl;
  EXPECT_LT(AngleDegrees(frame.axis, {0, 0, 1}), 2.0);
  EXPECT_LT(off, 5.0);
  // The true frame: the LAD's true direction as the insertion, so that the segment census compares rings.
  AhaFrame trueFrame = TrueFrame(truth.lv.baseZ);
  trueFrame.rvInsertion = lad;
  trueFrame.septal = Cross(lad, trueFrame.axis);
  const Census c = Count(lv, AhaSegments(lv, frame), trueFrame);
  EXPECT_NEAR(c.total, heart.LV().volume, 1e-6 * c.total);
  ExpectPlausibleSegments(c, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Phantoms, AhaPhantoms, ::testing::Values("seed1", "seed2", "seed3", "varied-seed1", "varied-seed2"));
