// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCSceneStorage.h"

#include "QuietVtkWarnings.h"
#include "XmlGuard.h"
#include "vtkMRMLMedialABCColorTableStorage.h"
#include "vtkMRMLMedialABCMarkupsJsonStorage.h"
#include "vtkMRMLMedialABCModelStorage.h"
#include "vtkMRMLMedialABCStorageText.h"
#include "vtkMRMLMedialABCTableStorage.h"

#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace medialabc::mrml {

namespace {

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

} // namespace

SceneWriter::SceneWriter(std::string dir) : dir_(std::move(dir))
{
  const std::string data = dir_ + "/Data";
  std::error_code ec;
  fs::create_directories(data, ec);
  if (ec)
    throw Error(data + ": cannot create the folder (" + ec.message() + ")");
  mrml_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<MRML  version=\"Slicer4.4.0\" userTags=\"\">\n";
}

void SceneWriter::Add(const MRMLColorTable& c)
{
  const std::string storage = "vtkMRMLColorTableStorageNode" + std::to_string(++colorTables_);
  const std::string file = "Data/" + FileStem(c.name, stems_) + ".ctbl";
  WriteColorTableFile(c, dir_ + "/" + file, file);
  NodeElement("ColorTable", c.id, c.name, false, "", storage)
    .Set("type", "13")
    .Set("numcolors", std::to_string(c.NumberOfColors()))
    .Write(mrml_);
  StorageElement("ColorTableStorage", storage, file, "ctbl").Write(mrml_);
}

void SceneWriter::Add(const MRMLModel& m)
{
  const std::string suffix = std::to_string(++models_);
  const std::string display = "vtkMRMLModelDisplayNode" + suffix, storage = "vtkMRMLModelStorageNode" + suffix;
  const std::string file = "Data/" + FileStem(m.name, stems_) + ".vtp";
  WriteModelFile(m, dir_ + "/" + file);
  NodeElement("Model", m.id, m.name, false, display, storage).Set("userTags", "").Write(mrml_);
  XmlElement d("ModelDisplay");
  d.Set("id", display).Set("name", "ModelDisplay").Set("hideFromEditors", "true").Set("selectable", "true").Set("selected", "false");
  SetDisplayAttributes(d, m.display);
  d.Set("sliceDisplayMode", "intersection").Set("backfaceColorHSVOffset", "0 0 0").Set("thresholdEnabled", "false");
  d.Write(mrml_);
  StorageElement("ModelStorage", storage, file, "vtk").Set("coordinateSystem", m.coordinateSystem).Write(mrml_);
}

void SceneWriter::Add(const MRMLMarkups& m)
{
  const std::string suffix = std::to_string(++markups_);
  const std::string display = "vtkMRMLMarkupsFiducialDisplayNode" + suffix;
  const std::string storage = "vtkMRMLMarkupsJsonStorageNode" + suffix;
  const std::string file = "Data/" + FileStem(m.name, stems_) + ".mrk.json";
  WriteMarkupsJsonFile(m, dir_ + "/" + file);
  NodeElement("MarkupsFiducial", m.id, m.name, false, display, storage)
    .Set("userTags", "")
    .Set("locked", Bool(m.locked))
    .Set("controlPointLabelFormat", "%N-%d")
    .Write(mrml_);
  XmlElement d("MarkupsFiducialDisplay");
  d.Set("id", display).Set("name", "MarkupsFiducialDisplay").Set("hideFromEditors", "true").Set("selectable", "true").Set("selected", "false");
  SetDisplayAttributes(d, m.display);
  d.Set("textScale", "3").Set("glyphScale", FormatDouble(m.glyphScale)).Set("glyphSize", "5").Set("useGlyphScale", "true")
    .Set("glyphType", "Sphere3D").Set("pointLabelsVisibility", "true");
  d.Write(mrml_);
  StorageElement("MarkupsJsonStorage", storage, file, "mrk.json").Set("coordinateSystem", m.coordinateSystem).Write(mrml_);
}

void SceneWriter::Add(const MRMLTable& t)
{
  const std::string storage = "vtkMRMLTableStorageNode" + std::to_string(++tables_);
  const std::string stem = "Data/" + FileStem(t.name, stems_);
  WriteTableFiles(t, dir_ + "/" + stem + ".tsv", dir_ + "/" + stem + ".schema.tsv");
  NodeElement("Table", t.id, t.name, false, "", storage)
    .Set("userTags", "")
    .Set("locked", "false")
    .Set("useFirstColumnAsRowHeader", "false")
    .Set("useColumnNameAsColumnHeader", "true")
    .Write(mrml_);
  StorageElement("TableStorage", storage, stem + ".tsv", "tsv").Set("fileListMember0", URLEncode(stem + ".schema.tsv")).Write(mrml_);
}

void SceneWriter::Commit(vtkMRMLMedialABCParameterNode* parameterNode)
{
  mrml_ << " <ScriptedModule\n  ";
  parameterNode->WriteXML(mrml_, 0);
  mrml_ << " ></ScriptedModule>\n</MRML>\n";
  WriteText(dir_ + "/Scene.mrml", mrml_.str());
}

SceneNodes ReadScene(const std::string& path, vtkMRMLMedialABCParameterNode* parameterNode)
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

  SceneNodes nodes;
  bool haveParameters = false;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* e = root->GetNestedElement(i);
    const std::string tag = e->GetName(), id = ReadString(e, "id", ""), name = ReadString(e, "name", "");
    const std::string where = file + ": node " + id;
    if (tag == "Model")
    {
      const std::string dataFile = storageFile(e);
      if (dataFile.empty())
        throw Error(where + ": model without a storage file");
      vtkXMLDataElement* storage = byID[Reference(e, "storage", "storageNodeRef")];
      MRMLModel m = ReadModelFile(dataFile, ReadString(storage, "coordinateSystem", "LPS"));
      m.id = id, m.name = name;
      m.display = ReadDisplay(displayOf(e), where);
      nodes.models.push_back(std::move(m));
    }
    else if (tag == "MarkupsFiducial")
    {
      const std::string dataFile = storageFile(e);
      if (dataFile.empty())
        throw Error(where + ": markups without a storage file");
      MRMLMarkups m = ReadMarkupsJsonFile(dataFile);
      m.id = id, m.name = name;
      if (vtkXMLDataElement* d = displayOf(e))
        m.display.visibility2D = ReadBool(d, "visibility2D", m.display.visibility2D);
      nodes.markups.push_back(std::move(m));
    }
    else if (tag == "Table")
    {
      const std::string dataFile = storageFile(e);
      if (dataFile.empty())
        throw Error(where + ": table without a storage file");
      MRMLTable t = ReadTableFiles(dataFile, storageFile(e, "fileListMember0"));
      t.id = id, t.name = name;
      nodes.tables.push_back(std::move(t));
    }
    else if (tag == "ColorTable")
    {
      const std::string dataFile = storageFile(e);
      if (dataFile.empty())
        throw Error(where + ": colour table without a storage file");
      MRMLColorTable c = ReadColorTableFile(dataFile);
      c.id = id, c.name = name;
      nodes.colorTables.push_back(std::move(c));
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
        parameterNode->ReadXMLAttributes(atts.data());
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
  auto inScene = [&](const std::string& id) {
    auto named = [&](const auto& node) { return node.id == id; };
    return std::any_of(nodes.models.begin(), nodes.models.end(), named) ||
           std::any_of(nodes.markups.begin(), nodes.markups.end(), named) ||
           std::any_of(nodes.tables.begin(), nodes.tables.end(), named) ||
           std::any_of(nodes.colorTables.begin(), nodes.colorTables.end(), named);
  };
  for (const std::string& role : parameterNode->GetReferenceRoles())
    for (int n = 0; n < parameterNode->GetNumberOfNodeReferences(role); ++n)
    {
      const std::string id = parameterNode->GetNthNodeReferenceID(role, n);
      if (!inScene(id))
        throw Error(file + ": the parameter node's " + role + " reference names no node of the scene (" + id + ")");
    }
  return nodes;
}

} // namespace medialabc::mrml
