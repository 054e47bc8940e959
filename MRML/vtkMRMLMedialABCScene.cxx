// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCScene.h"

#include "QuietVtkWarnings.h"
#include "TaggedWriter.h"
#include "XmlGuard.h"

#include <nlohmann/json.hpp>
#include <vtkAbstractArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkMRMLMedialABCScene);

using namespace medialabc;
namespace fs = std::filesystem;

namespace {

const char* const kSchemaURL =
  "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
  "markups-schema-v1.0.3.json#";

const char* Bool(bool b) { return b ? "true" : "false"; }

std::string Vector(const double* v, int n)
{
  std::string s;
  for (int i = 0; i < n; ++i)
    s += (i ? " " : "") + FormatDouble(v[i]);
  return s;
}

/// Slicer's vtkMRMLNode::URLEncodeString, used for file names in storage nodes.
std::string URLEncode(const std::string& text)
{
  std::string out;
  for (char c : text)
    switch (c)
    {
      case '%': out += "%25"; break;
      case ' ': out += "%20"; break;
      case '\'': out += "%27"; break;
      case '>': out += "%3E"; break;
      case '<': out += "%3C"; break;
      case '"': out += "%22"; break;
      default: out += c;
    }
  return out;
}

std::string URLDecode(const std::string& text)
{
  static const std::pair<const char*, char> codes[] = {{"%22", '"'}, {"%3C", '<'}, {"%3E", '>'},
                                                       {"%27", '\''}, {"%20", ' '}, {"%25", '%'}};
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    bool decoded = false;
    for (const auto& [code, c] : codes)
      if (text.compare(i, 3, code) == 0)
      {
        out += c, i += 2, decoded = true;
        break;
      }
    if (!decoded)
      out += text[i];
  }
  return out;
}

/// A file name Slicer would choose: the node name with anything but letters, digits, '-', '_' replaced.
std::string FileStem(const std::string& name, std::set<std::string>& used)
{
  std::string stem;
  for (char c : name)
    stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  if (stem.empty())
    stem = "node";
  std::string unique = stem;
  for (int k = 1; used.count(unique); ++k)
    unique = stem + "_" + std::to_string(k);
  used.insert(unique);
  return unique;
}

/// Writes `text` to `path` or throws naming it.
void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw Error(path + ": could not be written");
}

std::string ReadText(const std::string& path)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path + ": no such file (referenced by the scene)");
  if (!fs::is_regular_file(path, ec))
    throw Error(path + ": is not a regular file (a folder, FIFO or device; referenced by the scene)");
  if (fs::file_size(path, ec) > (std::uintmax_t(64) << 20))
    throw Error(path + ": larger than 64 MB, more than a scene's text file holds (a corrupt or hostile file?)");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(path + ": cannot be opened for reading (referenced by the scene)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One element of Scene.mrml: ` name="value"` attributes in order.
class XmlElement
{
public:
  explicit XmlElement(std::string tag) : tag_(std::move(tag)) {}
  XmlElement& Set(const std::string& name, const std::string& value)
  {
    attributes_.emplace_back(name, value);
    return *this;
  }
  void Write(std::ostream& of) const
  {
    of << " <" << tag_ << "\n  ";
    for (const auto& [name, value] : attributes_)
      of << " " << name << "=\"" << XMLAttributeEncode(value) << "\"";
    of << " ></" << tag_ << ">\n";
  }

private:
  std::string tag_;
  std::vector<std::pair<std::string, std::string>> attributes_;
};

/// id, name and the rest of vtkMRMLNode's attributes, then node references Slicer's way: each role's
/// registered attribute (displayNodeRef, storageNodeRef) and the generic `references`.
XmlElement NodeElement(const std::string& tag, const std::string& id, const std::string& name, bool hidden,
                       const std::string& displayID, const std::string& storageID)
{
  XmlElement e(tag);
  e.Set("id", id).Set("name", name).Set("hideFromEditors", Bool(hidden)).Set("selectable", "true").Set("selected", "false");
  std::string references;
  if (!displayID.empty())
  {
    e.Set("displayNodeRef", displayID);
    references += "display:" + displayID + ";";
  }
  if (!storageID.empty())
  {
    e.Set("storageNodeRef", storageID);
    references += "storage:" + storageID + ";";
  }
  if (!references.empty())
    e.Set("references", references);
  return e;
}

/// vtkMRMLDisplayNode::WriteXML's attributes (all of them, so Slicer needs no defaults of its own).
void SetDisplayAttributes(XmlElement& e, const MRMLDisplay& d)
{
  const double black[3] = {0, 0, 0};
  e.Set("color", Vector(d.color.data(), 3))
    .Set("edgeColor", Vector(black, 3))
    .Set("selectedColor", Vector(d.selectedColor.data(), 3))
    .Set("selectedAmbient", "0.4")
    .Set("ambient", "0")
    .Set("diffuse", "1")
    .Set("selectedSpecular", "0.5")
    .Set("specular", "0")
    .Set("power", "1")
    .Set("opacity", FormatDouble(d.opacity))
    .Set("sliceIntersectionOpacity", "1")
    .Set("pointSize", "1")
    .Set("lineWidth", FormatDouble(d.lineWidth))
    .Set("representation", "2")
    .Set("lighting", "true")
    .Set("interpolation", "1")
    .Set("shading", "true")
    .Set("visibility", Bool(d.visibility))
    .Set("visibility2D", Bool(d.visibility2D))
    .Set("visibility3D", "true")
    .Set("edgeVisibility", "false")
    .Set("clipping", "false")
    .Set("sliceIntersectionThickness", "1")
    .Set("frontfaceCulling", "false")
    .Set("backfaceCulling", "false")
    .Set("scalarVisibility", Bool(d.scalarVisibility))
    .Set("vectorVisibility", "false")
    .Set("tensorVisibility", "false")
    .Set("interpolateTexture", "false")
    .Set("scalarRangeFlag", d.scalarRangeFlag)
    .Set("scalarRange", Vector(d.scalarRange.data(), 2));
  if (!d.colorNodeID.empty())
    e.Set("colorNodeID", d.colorNodeID);
  if (!d.activeScalarName.empty())
    e.Set("activeScalarName", d.activeScalarName);
  e.Set("activeAttributeLocation", d.activeAttributeLocation).Set("folderDisplayOverrideAllowed", "true");
}

/// vtkMRMLStorageNode::WriteXML's attributes.
XmlElement StorageElement(const std::string& tag, const std::string& id, const std::string& fileName,
                          const std::string& extension)
{
  XmlElement e(tag);
  e.Set("id", id).Set("name", tag).Set("hideFromEditors", "true").Set("selectable", "true").Set("selected", "false");
  e.Set("fileName", URLEncode(fileName));
  return e.Set("useCompression", "1").Set("defaultWriteFileExtension", extension).Set("readState", "0").Set("writeState", "0");
}

nlohmann::ordered_json Color(const std::array<double, 3>& c) { return {c[0], c[1], c[2]}; }

/// The .mrk.json Slicer 5 writes for a fiducial list (schema v1.0.3).
nlohmann::ordered_json MarkupsJson(const MRMLMarkups& m)
{
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.points.size(); ++i)
  {
    const Vec3& p = m.points[i];
    points.push_back({{"id", std::to_string(i + 1)},
                      {"label", i < m.labels.size() ? m.labels[i] : m.name + "-" + std::to_string(i + 1)},
                      {"description", ""},
                      {"associatedNodeID", ""},
                      {"position", {p[0], p[1], p[2]}},
                      {"orientation", {-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0}},
                      {"selected", true},
                      {"locked", m.locked},
                      {"visibility", true},
                      {"positionStatus", "defined"}});
  }
  const MRMLDisplay& d = m.display;
  nlohmann::ordered_json display = {{"visibility", d.visibility},
                            {"opacity", d.opacity},
                            {"color", Color(d.color)},
                            {"selectedColor", Color(d.selectedColor)},
                            {"activeColor", {0.4, 1.0, 0.0}},
                            {"propertiesLabelVisibility", false},
                            {"pointLabelsVisibility", true},
                            {"textScale", 3.0},
                            {"glyphType", "Sphere3D"},
                            {"glyphScale", m.glyphScale},
                            {"glyphSize", 5.0},
                            {"useGlyphScale", true},
                            {"sliceProjection", false},
                            {"sliceProjectionUseFiducialColor", true},
                            {"sliceProjectionOutlinedBehindSlicePlane", false},
                            {"sliceProjectionColor", {1.0, 1.0, 1.0}},
                            {"sliceProjectionOpacity", 0.6},
                            {"lineThickness", 0.2},
                            {"lineColorFadingStart", 1.0},
                            {"lineColorFadingEnd", 10.0},
                            {"lineColorFadingSaturation", 1.0},
                            {"lineColorFadingHueOffset", 0.0},
                            {"handlesInteractive", false},
                            {"snapMode", "toVisibleSurface"}};
  nlohmann::ordered_json markup = {{"type", "Fiducial"},
                           {"coordinateSystem", m.coordinateSystem},
                           {"coordinateUnits", "mm"},
                           {"locked", m.locked},
                           {"fixedNumberOfControlPoints", false},
                           {"labelFormat", "%N-%d"},
                           {"lastUsedControlPointNumber", m.points.size()},
                           {"controlPoints", points},
                           {"measurements", nlohmann::ordered_json::array()},
                           {"display", display}};
  return {{"@schema", kSchemaURL}, {"markups", nlohmann::ordered_json::array({markup})}};
}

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

/// Table text Slicer's vtkMRMLTableStorageNode reads: a header line, tab-separated values.
void WriteTable(const MRMLTable& t, const std::string& path, const std::string& schemaPath)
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

/// The discrete colour table text Slicer's vtkMRMLColorTableStorageNode writes (.ctbl).
std::string ColorTableText(const MRMLColorTable& c, const std::string& path)
{
  std::ostringstream s;
  s << "# Color table file " << path << "\n# " << c.NumberOfColors() << " values\n";
  for (const MRMLColorTable::Entry& e : c.entries)
  {
    std::string name = e.name;
    std::replace(name.begin(), name.end(), ' ', '_');
    s << e.index << " " << name << " " << e.rgba[0] << " " << e.rgba[1] << " " << e.rgba[2] << " " << e.rgba[3] << "\n";
  }
  return s.str();
}

// ---- reading ----------------------------------------------------------------------------------

std::map<std::string, std::vector<std::string>> ParseReferences(const char* text)
{
  std::map<std::string, std::vector<std::string>> refs;
  std::istringstream in(text ? text : "");
  for (std::string item; std::getline(in, item, ';');)
  {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos)
      continue;
    std::istringstream ids(item.substr(colon + 1));
    for (std::string id; ids >> id;)
      refs[item.substr(0, colon)].push_back(id);
  }
  return refs;
}

/// The element's reference of `role` (the generic attribute, or the role's own, e.g. storageNodeRef).
std::string Reference(vtkXMLDataElement* e, const std::string& role, const char* attribute)
{
  const auto refs = ParseReferences(e->GetAttribute("references"));
  if (auto it = refs.find(role); it != refs.end() && !it->second.empty())
    return it->second[0];
  const char* a = e->GetAttribute(attribute);
  return a ? std::string(a) : std::string();
}

bool ReadBool(vtkXMLDataElement* e, const char* name, bool fallback)
{
  const char* v = e ? e->GetAttribute(name) : nullptr;
  return v ? std::string(v) == "true" || std::string(v) == "1" : fallback;
}

template <std::size_t N>
void ReadVector(vtkXMLDataElement* e, const char* name, std::array<double, N>& out, const std::string& where)
{
  const char* v = e ? e->GetAttribute(name) : nullptr;
  if (!v)
    return;
  std::istringstream in(v);
  std::string word;
  for (std::size_t i = 0; i < N; ++i)
    if (!(in >> word) || !ParseDouble(word, out[i]))
      throw Error(where + ": attribute " + name + " must be " + std::to_string(N) + " numbers, got '" + v + "'");
}

void ReadNumber(vtkXMLDataElement* e, const char* name, double& out, const std::string& where)
{
  std::array<double, 1> v{out};
  ReadVector(e, name, v, where);
  out = v[0];
}

std::string ReadString(vtkXMLDataElement* e, const char* name, const std::string& fallback)
{
  const char* v = e ? e->GetAttribute(name) : nullptr;
  return v ? std::string(v) : fallback;
}

MRMLDisplay ReadDisplay(vtkXMLDataElement* e, const std::string& where)
{
  MRMLDisplay d;
  if (!e)
    return d;
  ReadVector(e, "color", d.color, where);
  ReadVector(e, "selectedColor", d.selectedColor, where);
  ReadNumber(e, "opacity", d.opacity, where);
  ReadNumber(e, "lineWidth", d.lineWidth, where);
  d.visibility = ReadBool(e, "visibility", d.visibility);
  d.visibility2D = ReadBool(e, "visibility2D", ReadBool(e, "sliceIntersectionVisibility", d.visibility2D));
  d.scalarVisibility = ReadBool(e, "scalarVisibility", d.scalarVisibility);
  d.activeScalarName = ReadString(e, "activeScalarName", "");
  d.activeAttributeLocation = ReadString(e, "activeAttributeLocation", d.activeAttributeLocation);
  d.colorNodeID = ReadString(e, "colorNodeID", ReadString(e, "colorNodeRef", ""));
  d.scalarRangeFlag = ReadString(e, "scalarRangeFlag", d.scalarRangeFlag);
  ReadVector(e, "scalarRange", d.scalarRange, where);
  return d;
}

std::array<double, 3> JsonColor(const nlohmann::json& j, const std::array<double, 3>& fallback)
{
  if (!j.is_array() || j.size() != 3)
    return fallback;
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

MRMLMarkups ReadMarkupsJson(const std::string& path)
{
  MRMLMarkups m;
  try
  {
    const nlohmann::json j = nlohmann::json::parse(ReadText(path));
    const nlohmann::json& markup = j.at("markups").at(0);
    if (markup.at("type") != "Fiducial")
      throw Error(path + ": not a fiducial list (type " + markup.at("type").dump() + ")");
    m.coordinateSystem = markup.value("coordinateSystem", "LPS");
    if (m.coordinateSystem != "LPS" && m.coordinateSystem != "RAS")
      throw Error(path + ": coordinateSystem must be LPS or RAS");
    m.locked = markup.value("locked", false);
    for (const nlohmann::json& p : markup.value("controlPoints", nlohmann::json::array()))
    {
      const nlohmann::json& pos = p.at("position");
      m.points.push_back({pos.at(0).get<double>(), pos.at(1).get<double>(), pos.at(2).get<double>()});
      m.labels.push_back(p.value("label", ""));
    }
    if (markup.contains("display"))
    {
      const nlohmann::json& d = markup["display"];
      m.display.visibility = d.value("visibility", true);
      m.display.opacity = d.value("opacity", 1.0);
      m.display.color = JsonColor(d.value("color", nlohmann::json()), m.display.color);
      m.display.selectedColor = JsonColor(d.value("selectedColor", nlohmann::json()), m.display.selectedColor);
      m.glyphScale = d.value("glyphScale", m.glyphScale);
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw Error(path + ": not a markups file (" + e.what() + ")");
  }
  return m;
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

MRMLTable ReadTable(const std::string& path, const std::string& schemaPath)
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

MRMLColorTable ReadColorTable(const std::string& path)
{
  MRMLColorTable c;
  std::istringstream in(ReadText(path));
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);)
  {
    ++lineNumber;
    if (line.empty() || line[0] == '#')
      continue;
    // Slicer writes the components as 255 * the lookup table's doubles, so they need not be integers.
    std::istringstream fields(line);
    MRMLColorTable::Entry e;
    std::string index, rgba[4];
    double v[5] = {};
    bool ok = bool(fields >> index >> e.name >> rgba[0] >> rgba[1] >> rgba[2] >> rgba[3]) && ParseDouble(index, v[0]) &&
              v[0] == std::floor(v[0]) && v[0] >= 0 && v[0] < 1e6 &&
              (c.entries.empty() || v[0] > c.entries.back().index);
    for (int k = 0; ok && k < 4; ++k)
      ok = ParseDouble(rgba[k], v[k + 1]) && v[k + 1] >= 0 && v[k + 1] <= 255;
    if (!ok)
      throw Error(path + ": line " + std::to_string(lineNumber) +
                  " is not 'index name r g b a' (0-255) with indices increasing from 0");
    e.index = int(v[0]);
    for (int k = 0; k < 4; ++k)
      e.rgba[k] = int(std::lround(v[k + 1]));
    c.entries.push_back(e);
  }
  return c;
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw Error(path + ": no such file (referenced by the scene)");
  const QuietVtkWarnings quiet;
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw Error(path + ": not a VTK XML PolyData file");
  ReadXmlFile(reader, path, "VTP model");
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->ShallowCopy(reader->GetOutput());
  return poly;
}

std::string SpaceTag(vtkPolyData* poly, const std::string& fallback)
{
  auto* space = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("SPACE"));
  return space && space->GetNumberOfValues() > 0 ? space->GetValue(0) : fallback;
}

} // namespace

vtkMRMLMedialABCScene::vtkMRMLMedialABCScene() { this->Clear(); }

vtkMRMLMedialABCScene::~vtkMRMLMedialABCScene() = default;

void vtkMRMLMedialABCScene::Clear()
{
  this->ParameterNode = vtkSmartPointer<vtkMRMLMedialABCParameterNode>::New();
  this->ParameterNode->SetID("vtkMRMLScriptedModuleNode1");
  this->Models.clear();
  this->Markups.clear();
  this->Tables.clear();
  this->ColorTables.clear();
  this->Modified();
}

std::string vtkMRMLMedialABCScene::NextID(const std::string& className) const
{
  std::set<std::string> used;
  for (const auto& m : this->Models)
    used.insert(m.id);
  for (const auto& m : this->Markups)
    used.insert(m.id);
  for (const auto& t : this->Tables)
    used.insert(t.id);
  for (const auto& c : this->ColorTables)
    used.insert(c.id);
  for (int k = 1;; ++k)
    if (!used.count(className + std::to_string(k)))
      return className + std::to_string(k);
}

namespace {

template <typename Node>
std::string AddOrReplace(std::vector<Node>& nodes, Node node)
{
  for (Node& n : nodes)
    if (n.id == node.id)
    {
      n = std::move(node);
      return n.id;
    }
  nodes.push_back(std::move(node));
  return nodes.back().id;
}

template <typename Node>
Node* Find(std::vector<Node>& nodes, const std::string& id)
{
  for (Node& n : nodes)
    if (n.id == id)
      return &n;
  return nullptr;
}

template <typename Node>
bool Erase(std::vector<Node>& nodes, const std::string& id)
{
  const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const Node& n) { return n.id == id; });
  if (it == nodes.end())
    return false;
  nodes.erase(it);
  return true;
}

} // namespace

std::string vtkMRMLMedialABCScene::AddModel(MRMLModel model)
{
  if (model.id.empty())
    model.id = this->NextID("vtkMRMLModelNode");
  this->Modified();
  return AddOrReplace(this->Models, std::move(model));
}

std::string vtkMRMLMedialABCScene::AddMarkups(MRMLMarkups markups)
{
  if (markups.id.empty())
    markups.id = this->NextID("vtkMRMLMarkupsFiducialNode");
  this->Modified();
  return AddOrReplace(this->Markups, std::move(markups));
}

std::string vtkMRMLMedialABCScene::AddTable(MRMLTable table)
{
  if (table.id.empty())
    table.id = this->NextID("vtkMRMLTableNode");
  this->Modified();
  return AddOrReplace(this->Tables, std::move(table));
}

std::string vtkMRMLMedialABCScene::AddColorTable(MRMLColorTable colorTable)
{
  if (colorTable.id.empty())
    colorTable.id = this->NextID("vtkMRMLColorTableNode");
  this->Modified();
  return AddOrReplace(this->ColorTables, std::move(colorTable));
}

bool vtkMRMLMedialABCScene::RemoveNode(const std::string& id)
{
  const bool removed =
    Erase(this->Models, id) || Erase(this->Markups, id) || Erase(this->Tables, id) || Erase(this->ColorTables, id);
  if (removed)
    this->Modified();
  return removed;
}

MRMLModel* vtkMRMLMedialABCScene::GetModel(const std::string& id) { return Find(this->Models, id); }
MRMLMarkups* vtkMRMLMedialABCScene::GetMarkups(const std::string& id) { return Find(this->Markups, id); }
MRMLTable* vtkMRMLMedialABCScene::GetTable(const std::string& id) { return Find(this->Tables, id); }
MRMLColorTable* vtkMRMLMedialABCScene::GetColorTable(const std::string& id) { return Find(this->ColorTables, id); }

void vtkMRMLMedialABCScene::Write(const std::string& dir) const
{
  const std::string data = dir + "/Data";
  std::error_code ec;
  fs::create_directories(data, ec);
  if (ec)
    throw Error(data + ": cannot create the folder (" + ec.message() + ")");
  std::set<std::string> stems;
  std::ostringstream mrml;
  mrml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<MRML  version=\"Slicer4.4.0\" userTags=\"\">\n";

  int k = 0;
  for (const MRMLColorTable& c : this->ColorTables)
  {
    const std::string storage = "vtkMRMLColorTableStorageNode" + std::to_string(++k);
    const std::string file = "Data/" + FileStem(c.name, stems) + ".ctbl";
    WriteText(dir + "/" + file, ColorTableText(c, file));
    NodeElement("ColorTable", c.id, c.name, false, "", storage)
      .Set("type", "13")
      .Set("numcolors", std::to_string(c.NumberOfColors()))
      .Write(mrml);
    StorageElement("ColorTableStorage", storage, file, "ctbl").Write(mrml);
  }
  k = 0;
  for (const MRMLModel& m : this->Models)
  {
    const std::string suffix = std::to_string(++k);
    const std::string display = "vtkMRMLModelDisplayNode" + suffix, storage = "vtkMRMLModelStorageNode" + suffix;
    const std::string file = "Data/" + FileStem(m.name, stems) + ".vtp";
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(m.polyData);
    vtkNew<vtkFieldData> fields; // a fresh field-data object, so that the tag is not added to the caller's data
    fields->DeepCopy(m.polyData->GetFieldData());
    fields->RemoveArray("SPACE");
    copy->SetFieldData(fields);
    WritePolyData(copy, dir + "/" + file, m.coordinateSystem);
    NodeElement("Model", m.id, m.name, false, display, storage).Set("userTags", "").Write(mrml);
    XmlElement d("ModelDisplay");
    d.Set("id", display).Set("name", "ModelDisplay").Set("hideFromEditors", "true").Set("selectable", "true").Set("selected", "false");
    SetDisplayAttributes(d, m.display);
    d.Set("sliceDisplayMode", "intersection").Set("backfaceColorHSVOffset", "0 0 0").Set("thresholdEnabled", "false");
    d.Write(mrml);
    StorageElement("ModelStorage", storage, file, "vtk").Set("coordinateSystem", m.coordinateSystem).Write(mrml);
  }
  k = 0;
  for (const MRMLMarkups& m : this->Markups)
  {
    const std::string suffix = std::to_string(++k);
    const std::string display = "vtkMRMLMarkupsFiducialDisplayNode" + suffix;
    const std::string storage = "vtkMRMLMarkupsJsonStorageNode" + suffix;
    const std::string file = "Data/" + FileStem(m.name, stems) + ".mrk.json";
    WriteText(dir + "/" + file, MarkupsJson(m).dump(4) + "\n");
    NodeElement("MarkupsFiducial", m.id, m.name, false, display, storage)
      .Set("userTags", "")
      .Set("locked", Bool(m.locked))
      .Set("controlPointLabelFormat", "%N-%d")
      .Write(mrml);
    XmlElement d("MarkupsFiducialDisplay");
    d.Set("id", display).Set("name", "MarkupsFiducialDisplay").Set("hideFromEditors", "true").Set("selectable", "true").Set("selected", "false");
    SetDisplayAttributes(d, m.display);
    d.Set("textScale", "3").Set("glyphScale", FormatDouble(m.glyphScale)).Set("glyphSize", "5").Set("useGlyphScale", "true")
      .Set("glyphType", "Sphere3D").Set("pointLabelsVisibility", "true");
    d.Write(mrml);
    StorageElement("MarkupsJsonStorage", storage, file, "mrk.json").Set("coordinateSystem", m.coordinateSystem).Write(mrml);
  }
  k = 0;
  for (const MRMLTable& t : this->Tables)
  {
    const std::string storage = "vtkMRMLTableStorageNode" + std::to_string(++k);
    const std::string stem = "Data/" + FileStem(t.name, stems);
    WriteTable(t, dir + "/" + stem + ".tsv", dir + "/" + stem + ".schema.tsv");
    NodeElement("Table", t.id, t.name, false, "", storage)
      .Set("userTags", "")
      .Set("locked", "false")
      .Set("useFirstColumnAsRowHeader", "false")
      .Set("useColumnNameAsColumnHeader", "true")
      .Write(mrml);
    StorageElement("TableStorage", storage, stem + ".tsv", "tsv").Set("fileListMember0", URLEncode(stem + ".schema.tsv")).Write(mrml);
  }
  mrml << " <ScriptedModule\n  ";
  this->ParameterNode->WriteXML(mrml, 0);
  mrml << " ></ScriptedModule>\n</MRML>\n";
  WriteText(dir + "/Scene.mrml", mrml.str());
}

void vtkMRMLMedialABCScene::Read(const std::string& path)
{
  // Into a fresh scene first: a scene that fails to load leaves this one as it was.
  vtkNew<vtkMRMLMedialABCScene> loaded;
  loaded->ReadReplacing(path);
  this->ParameterNode = loaded->ParameterNode;
  this->Models = std::move(loaded->Models);
  this->Markups = std::move(loaded->Markups);
  this->Tables = std::move(loaded->Tables);
  this->ColorTables = std::move(loaded->ColorTables);
}

void vtkMRMLMedialABCScene::ReadReplacing(const std::string& path)
{
  std::error_code ec;
  const std::string file = fs::is_directory(path, ec) ? path + "/Scene.mrml" : path;
  if (!fs::is_regular_file(file, ec))
    throw Error(file + ": no such scene file");
  const std::string dir = fs::path(file).parent_path().string();
  // Bounded before expat and VTK's element tree see it (deep nesting overflows the stack, a huge
  // attribute takes quadratic time; ReadText takes at most 64 MB). Slicer's scenes take a few 100 kB.
  const std::string text = ReadText(file);
  RequireXmlShape(text, file);
  const QuietVtkWarnings quiet;
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromString(text.c_str()));
  if (!root || std::string(root->GetName()) != "MRML")
    throw Error(file + ": not a MRML scene file");

  std::map<std::string, vtkXMLDataElement*> byID;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
    if (const char* id = root->GetNestedElement(i)->GetAttribute("id"))
      byID[id] = root->GetNestedElement(i);
  auto storageFile = [&](vtkXMLDataElement* node, const char* member = "fileName") {
    const std::string id = Reference(node, "storage", "storageNodeRef");
    vtkXMLDataElement* storage = byID.count(id) ? byID[id] : nullptr;
    const char* name = storage ? storage->GetAttribute(member) : nullptr;
    if (!name)
      return std::string();
    const std::string decoded = URLDecode(name);
    return fs::path(decoded).is_absolute() ? decoded : dir + "/" + decoded;
  };
  auto displayOf = [&](vtkXMLDataElement* node) {
    const std::string id = Reference(node, "display", "displayNodeRef");
    return byID.count(id) ? byID[id] : nullptr;
  };

  this->Clear();
  bool haveParameters = false;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* e = root->GetNestedElement(i);
    const std::string tag = e->GetName(), id = ReadString(e, "id", ""), name = ReadString(e, "name", "");
    const std::string where = file + ": node " + id;
    if (tag == "Model")
    {
      MRMLModel m;
      m.id = id, m.name = name;
      const std::string path = storageFile(e);
      if (path.empty())
        throw Error(where + ": model without a storage file");
      m.polyData = ReadPolyData(path);
      const std::string storageID = Reference(e, "storage", "storageNodeRef");
      m.coordinateSystem = SpaceTag(m.polyData, ReadString(byID[storageID], "coordinateSystem", "LPS"));
      if (m.coordinateSystem != "LPS" && m.coordinateSystem != "RAS")
        throw Error(path + ": SPACE must be LPS or RAS, got '" + m.coordinateSystem + "'");
      m.polyData->GetFieldData()->RemoveArray("SPACE");
      m.display = ReadDisplay(displayOf(e), where);
      this->Models.push_back(std::move(m));
    }
    else if (tag == "MarkupsFiducial")
    {
      const std::string path = storageFile(e);
      if (path.empty())
        throw Error(where + ": markups without a storage file");
      MRMLMarkups m = ReadMarkupsJson(path);
      m.id = id, m.name = name;
      if (vtkXMLDataElement* d = displayOf(e))
        m.display.visibility2D = ReadBool(d, "visibility2D", m.display.visibility2D);
      this->Markups.push_back(std::move(m));
    }
    else if (tag == "Table")
    {
      const std::string path = storageFile(e);
      if (path.empty())
        throw Error(where + ": table without a storage file");
      MRMLTable t = ReadTable(path, storageFile(e, "fileListMember0"));
      t.id = id, t.name = name;
      this->Tables.push_back(std::move(t));
    }
    else if (tag == "ColorTable")
    {
      const std::string path = storageFile(e);
      if (path.empty())
        throw Error(where + ": colour table without a storage file");
      MRMLColorTable c = ReadColorTable(path);
      c.id = id, c.name = name;
      this->ColorTables.push_back(std::move(c));
    }
    else if (tag == vtkMRMLMedialABCParameterNode::GetNodeTagName() &&
             ReadString(e, "ModuleName", "") == vtkMRMLMedialABCParameterNode::GetModuleName())
    {
      if (haveParameters)
        throw Error(file + ": more than one MedialABC parameter node");
      haveParameters = true;
      std::vector<std::string> strings;
      for (int a = 0; a < e->GetNumberOfAttributes(); ++a)
        strings.push_back(e->GetAttributeName(a)), strings.push_back(e->GetAttributeValue(a));
      std::vector<const char*> atts;
      for (const std::string& s : strings)
        atts.push_back(s.c_str());
      atts.push_back(nullptr);
      try
      {
        this->ParameterNode->ReadXMLAttributes(atts.data());
      }
      catch (const Error& error)
      {
        throw Error(file + ": " + error.what());
      }
    }
  }
  if (!haveParameters)
    throw Error(file + ": no MedialABC parameter node (a ScriptedModule node with ModuleName=\"MedialABC\")");
  // Every reference of the parameter node must name a node of this scene.
  for (const std::string& role : this->ParameterNode->GetReferenceRoles())
    for (int n = 0; n < this->ParameterNode->GetNumberOfNodeReferences(role); ++n)
    {
      const std::string id = this->ParameterNode->GetNthNodeReferenceID(role, n);
      if (!this->GetModel(id) && !this->GetMarkups(id) && !this->GetTable(id) && !this->GetColorTable(id))
        throw Error(file + ": the parameter node's " + role + " reference names no node of the scene (" + id + ")");
    }
  this->Modified();
}

void vtkMRMLMedialABCScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const MRMLModel& m : this->Models)
    os << indent << "Model " << m.id << " '" << m.name << "': " << (m.polyData ? m.polyData->GetNumberOfPoints() : 0)
       << " points, " << (m.polyData ? m.polyData->GetNumberOfCells() : 0) << " cells, " << m.coordinateSystem << "\n";
  for (const MRMLMarkups& m : this->Markups)
    os << indent << "MarkupsFiducial " << m.id << " '" << m.name << "': " << m.points.size() << " points, "
       << m.coordinateSystem << "\n";
  for (const MRMLTable& t : this->Tables)
    os << indent << "Table " << t.id << " '" << t.name << "': " << t.table->GetNumberOfRows() << " rows\n";
  for (const MRMLColorTable& c : this->ColorTables)
    os << indent << "ColorTable " << c.id << " '" << c.name << "': " << c.NumberOfColors() << " colours\n";
  this->ParameterNode->PrintSelf(os, indent.GetNextIndent());
}
