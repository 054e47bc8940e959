// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCMarkupsJsonStorage.h"

#include "vtkMRMLMedialABCStorageText.h"

#include <nlohmann/json.hpp>

namespace medialabc::mrml {

namespace {

const char* const kSchemaURL =
  "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
  "markups-schema-v1.0.3.json#";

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

std::array<double, 3> JsonColor(const nlohmann::json& j, const std::array<double, 3>& fallback)
{
  if (!j.is_array() || j.size() != 3)
    return fallback;
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

} // namespace

void WriteMarkupsJsonFile(const MRMLMarkups& markups, const std::string& path)
{
  WriteText(path, MarkupsJson(markups).dump(4) + "\n");
}

MRMLMarkups ReadMarkupsJsonFile(const std::string& path)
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

} // namespace medialabc::mrml
