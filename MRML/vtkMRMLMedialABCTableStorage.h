// SPDX-License-Identifier: AGPL-3.0-or-later
// A table's files as Slicer's vtkMRMLTableStorageNode writes them: NAME.tsv (a header line of column
// names, then tab-separated values) and NAME.schema.tsv (per column: type, unit, description).
#pragma once

#include "vtkMRMLMedialABCScene.h"

#include <string>

namespace medialabc::mrml {

/// Writes table.table to `path` and its schema to `schemaPath`: int columns as int, double columns as
/// double (shortest text that reads back exactly), the rest as string; units and descriptions from
/// table.columns. Throws Error naming the file on failure.
void WriteTableFiles(const MRMLTable& table, const std::string& path, const std::string& schemaPath);

/// Reads a .tsv table with the column types, units and descriptions of `schemaPath` (none when it is
/// empty; a column the schema does not list is a string column); id and name stay empty. Throws
/// Error naming the file when it is empty, the schema has no columnName column, or a cell of an int or
/// double column is not one.
MRMLTable ReadTableFiles(const std::string& path, const std::string& schemaPath);

} // namespace medialabc::mrml
