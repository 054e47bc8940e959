#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Render the answer like the paper's Fig. 20: the LV coloured by territory, the myocardium at risk
dark green, the at-risk part of the artery light grey, the rest of the arteries by segment.
Usage: render_territories.py RESULT_DIR QUERY_DIR OUT.png [--view NAME]"""
import argparse
import json

import vtk

import render_result


def read_xml(path, reader):
    r = reader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def surface_of(grid):
    g = vtk.vtkGeometryFilter()
    g.SetInputData(grid)
    g.Update()
    return g.GetOutput()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("result")
    ap.add_argument("query")
    ap.add_argument("png")
    ap.add_argument("--view", default="anterior", choices=["anterior", "lateral", "posterior", "base"])
    ap.add_argument("--size", default="1400x1000")
    a = ap.parse_args()

    lv = surface_of(read_xml(a.query + "/at_risk.vtu", vtk.vtkXMLUnstructuredGridReader))
    art = read_xml(a.result + "/arteries.vtp", vtk.vtkXMLPolyDataReader)
    answer = json.load(open(a.query + "/query.json"))
    at_risk_segments = set(answer["union"]["downstream_segments"])
    nseg = int(art.GetCellData().GetArray("SegmentId").GetRange()[1]) + 1
    lut = render_result.segment_lut(nseg)

    # LV: territory colour, dark green where at risk (one RGB per cell).
    colors = vtk.vtkUnsignedCharArray()
    colors.SetNumberOfComponents(3)
    colors.SetName("Colors")
    seg = lv.GetCellData().GetArray("SegmentId")
    risk = lv.GetCellData().GetArray("AtRisk")
    rgb = [0.0, 0.0, 0.0]
    for c in range(lv.GetNumberOfCells()):
        if risk.GetValue(c):
            colors.InsertNextTuple3(0, 100, 0)
        else:
            lut.GetColor(seg.GetValue(c), rgb)
            colors.InsertNextTuple3(*(int(150 + 105 * x) for x in rgb))  # pastel territories
    lv.GetCellData().SetScalars(colors)

    acolors = vtk.vtkUnsignedCharArray()
    acolors.SetNumberOfComponents(3)
    aseg = art.GetCellData().GetArray("SegmentId")
    for c in range(art.GetNumberOfCells()):
        s = aseg.GetValue(c)
        if s in at_risk_segments:
            acolors.InsertNextTuple3(215, 215, 215)
        else:
            lut.GetColor(s, rgb)
            acolors.InsertNextTuple3(*(int(255 * x) for x in rgb))
    art.GetCellData().SetScalars(acolors)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    for data in (lv, art):
        m = vtk.vtkPolyDataMapper()
        m.SetInputData(data)
        m.SetScalarModeToUseCellData()
        act = vtk.vtkActor()
        act.SetMapper(m)
        ren.AddActor(act)

    u = answer["union"]
    text = vtk.vtkTextActor()
    text.SetInput("myocardium at risk: %.1f mL (%.1f %% of LV)" % (u["at_risk_volume_mm3"] / 1000.0,
                                                                   100 * u["at_risk_fraction"]))
    text.GetTextProperty().SetFontSize(28)
    text.GetTextProperty().SetColor(0, 0.3, 0)
    text.SetPosition(20, 20)
    ren.AddActor2D(text)

    pos = {"anterior": (0, -1, 0.15), "lateral": (1, 0, 0.15), "posterior": (0, 1, 0.15), "base": (0, 0, 1)}[a.view]
    render_result.save_png(ren, a.png, a.size, pos, (0, 0, 1) if a.view != "base" else (0, 1, 0), 1.3)

if __name__ == "__main__":
    main()
