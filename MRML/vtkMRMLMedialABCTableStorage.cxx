// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCTableStorage.h"

#include "vtkMRMLMedialABCStorageText.h"

#include <vtkAbstractArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace medialabc::mrml {

namespace {

const char* TypeName(vtkAbstractArray* a)
{
  if (vtkIntArray::SafeDownCast(a))
    return "int";
  if (vtkDoubleArray::SafeDownCast(a))
    return "double";
  return "string";
}

std::string Cell(vtkAbstractArray* a, vtkIdType row)
{
  if (auto* i = vtkIntArray::SafeDownCast(a))
    return std::to_string(i->GetValue(row));
  if (auto* d = vtkDoubleArray::SafeDownCast(a))
    return FormatDouble(d->GetValue(row));
  return a->GetVariantValue(row).ToString();
}

std::vector<std::string> SplitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
    fields.push_back(line.substr(start, tab - start));
  fields.push_back(line.substr(start));
  if (!fields.empty() && !fields.back().empty() && fields.back().back() == '\r')
    fields.back().pop_back();
  return fields;
}

std::vector<std::vector<std::string>> ReadTsv(const std::string& path)
{
  std::istringstream in(ReadText(path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty())
      rows.push_back(SplitTabs(line));
  if (rows.empty())
    throw Error(path + ": empty table");
  return rows;
}

} // namespace

void WriteTableFiles(const MRMLTable& t, const std::string& path, const std::string& schemaPath)
{
  std::ostringstream tsv, schema;
  vtkTable* table = t.table;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    tsv << (c ? "\t" : "") << table->GetColumnName(c);
  tsv << "\n";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      tsv << (c ? "\t" : "") << Cell(table->GetColumn(c), r);
    tsv << "\n";
  }
  schema << "columnName\ttype\tunitLabel\tdescription\tcomponentNames\n";
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    const std::string name = table->GetColumnName(c);
    MRMLTable::Column column{name, "", ""};
    for (const MRMLTable::Column& k : t.columns)
      if (k.name == name)
        column = k;
    schema << name << "\t" << TypeName(table->GetColumn(c)) << "\t" << column.unit << "\t" << column.description << "\t\n";
  }
  WriteText(path, tsv.str());
  WriteText(schemaPath, schema.str());
}

MRMLTable ReadTableFiles(const std::string& path, const std::string& schemaPath)
{
  std::map<std::string, std::vector<std::string>> schema; // column -> type, unit, description
  if (!schemaPath.empty())
  {
    const auto rows = ReadTsv(schemaPath);
    const std::vector<std::string>& head = rows[0];
    auto column = [&](const char* name) { return int(std::find(head.begin(), head.end(), name) - head.begin()); };
    const int name = column("columnName"), type = column("type"), unit = column("unitLabel"),
              description = column("description");
    if (name >= int(head.size()))
      throw Error(schemaPath + ": no columnName column");
    auto field = [](const std::vector<std::string>& row, int k) { return k < int(row.size()) ? row[k] : std::string(); };
    for (std::size_t r = 1; r < rows.size(); ++r)
      schema[field(rows[r], name)] = {field(rows[r], type), field(rows[r], unit), field(rows[r], description)};
  }
  const auto rows = ReadTsv(path);
  MRMLTable t;
  t.table = vtkSmartPointer<vtkTable>::New();
  for (std::size_t c = 0; c < rows[0].size(); ++c)
  {
    const std::string& name = rows[0][c];
    const std::vector<std::string> info = schema.count(name) ? schema[name] : std::vector<std::string>{"string", "", ""};
    vtkSmartPointer<vtkAbstractArray> column;
    if (info[0] == "int")
      column = vtkSmartPointer<vtkIntArray>::New();
    else if (info[0] == "double" || info[0] == "float")
      column = vtkSmartPointer<vtkDoubleArray>::New();
    else
      column = vtkSmartPointer<vtkStringArray>::New();
    column->SetName(name.c_str());
    column->SetNumberOfValues(vtkIdType(rows.size() - 1));
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
      const std::string cell = c < rows[r].size() ? rows[r][c] : std::string();
      double v = 0.0;
      if (auto* strings = vtkStringArray::SafeDownCast(column))
        strings->SetValue(vtkIdType(r - 1), cell);
      else if (!cell.empty() && !ParseDouble(cell, v))
        throw Error(path + ": row " + std::to_string(r) + ", column " + name + ": '" + cell + "' is not a number");
      else if (auto* ints = vtkIntArray::SafeDownCast(column))
      {
        if (v != std::floor(v) || std::abs(v) > 2147483647.0)
          throw Error(path + ": row " + std::to_string(r) + ", column " + name + ": '" + cell + "' is not an int");
        ints->SetValue(vtkIdType(r - 1), int(v));
      }
      else
        vtkDoubleArray::SafeDownCast(column)->SetValue(vtkIdType(r - 1), v);
    }
    t.table->AddColumn(column);
    t.columns.push_back({name, info[1], info[2]});
  }
  return t;
}

} // namespace medialabc::mrml
