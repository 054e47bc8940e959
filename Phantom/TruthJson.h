// SPDX-License-Identifier: AGPL-3.0-or-later
// truth.json as medialabc-phantom writes it (the schema is in README.md; PhantomTruth.h reads it).
// Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_TRUTH_JSON_H
#define MEDIALABC_PHANTOM_TRUTH_JSON_H

#include "PhantomGenerator.h"

#include <string>

namespace medialabc::phantom {

// Writes truth.json (key order as in the documented schema); throws std::runtime_error if it cannot.
void WriteTruth(const std::string& path, const Phantom& phantom);

} // namespace medialabc::phantom

#endif
