// SPDX-License-Identifier: AGPL-3.0-or-later
// The defects medialabc-phantom can add to a clean phantom: a loop vessel joining two diagonals (--loop),
// vertex noise along the normals (--noise) and holes in the LCA wall (--holes). Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_PHANTOM_DEFECTS_H
#define MEDIALABC_PHANTOM_PHANTOM_DEFECTS_H

#include "CoronaryTree.h"
#include "PhantomGenerator.h"
#include "PhantomMesh.h"

#include <random>
#include <vector>

namespace medialabc::phantom {

// Joins D1 and D2 with a 0.5 mm vessel on the epicardium (makes the LCA genus 1); retries until clear.
LoopVessel BuildLoop(const std::vector<GrownBranch>& lca, std::mt19937& rng);

// Moves every vertex along its normal by uniform noise in [-sigma, sigma] mm.
void AddNoise(Mesh& m, double sigma, std::mt19937& rng);

// Cuts `count` holes (~1.2-1.8 mm across) on vessel walls of radius >= 1 mm, >= 3 mm from tips and
// junction regions and >= 6 mm apart; each must leave one more clean boundary loop.
std::vector<Hole> CutHoles(Mesh& m, const std::vector<Branch>& tree, int count, std::mt19937& rng);

} // namespace medialabc::phantom

#endif
