#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Render a medialabc result folder to a PNG: artery surfaces (translucent) and the centerline
coloured by SegmentId. Usage: render_result.py RESULT_DIR OUT.png [--view x|y|z] [--zoom F] [--lv LV.stl]"""
import argparse

import vtk


def segment_lut(n):
    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(max(n, 1))
    colors = vtk.vtkNamedColors()
    names = ["Red", "Green", "Blue", "Orange", "Magenta", "Cyan", "Gold", "Purple", "Brown", "Lime",
             "Pink", "Teal", "Navy", "Olive", "Maroon", "Coral", "Turquoise", "Violet", "Salmon", "Khaki"]
    for i in range(max(n, 1)):
        c = colors.GetColor3d(names[i % len(names)])
        lut.SetTableValue(i, c[0], c[1], c[2], 1.0)
    lut.SetTableRange(0, max(n - 1, 1))
    lut.Build()
    return lut


def save_png(ren, path, size, direction, up, zoom):
    """Render `ren` off screen, looking at the origin from `direction`, and write a PNG."""
    w, h = (int(v) for v in size.split("x"))
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(w, h)
    win.AddRenderer(ren)
    cam = ren.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(*direction)
    cam.SetViewUp(*up)
    ren.ResetCamera()
    cam.Zoom(zoom)
    win.Render()
    shot = vtk.vtkWindowToImageFilter()
    shot.SetInput(win)
    shot.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(path)
    png.SetInputConnection(shot.GetOutputPort())
    png.Write()


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("result")
    ap.add_argument("png")
    ap.add_argument("--view", default="z")
    ap.add_argument("--zoom", type=float, default=1.0)
    ap.add_argument("--size", default="1200x900")
    ap.add_argument("--lv", help="an LV surface (STL) to draw translucent behind the arteries")
    a = ap.parse_args()
    cl = read(a.result + "/centerline.vtp")
    art = read(a.result + "/arteries.vtp")
    nseg = int(cl.GetCellData().GetArray("SegmentId").GetRange()[1]) + 1
    lut = segment_lut(nseg)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(art)
    m.SetScalarModeToUseCellFieldData()
    m.SelectColorArray("SegmentId")
    m.SetLookupTable(lut)
    m.SetScalarRange(0, max(nseg - 1, 1))
    m.ScalarVisibilityOn()
    act = vtk.vtkActor()
    act.SetMapper(m)
    act.GetProperty().SetOpacity(0.25)
    ren.AddActor(act)

    if a.lv:
        lvr = vtk.vtkSTLReader()
        lvr.SetFileName(a.lv)
        lvm = vtk.vtkPolyDataMapper()
        lvm.SetInputConnection(lvr.GetOutputPort())
        lva = vtk.vtkActor()
        lva.SetMapper(lvm)
        lva.GetProperty().SetColor(0.85, 0.6, 0.55)
        lva.GetProperty().SetOpacity(0.35)
        ren.AddActor(lva)

    tube = vtk.vtkTubeFilter()
    tube.SetInputData(cl)
    tube.SetRadius(0.08)
    tube.SetNumberOfSides(8)
    cm = vtk.vtkPolyDataMapper()
    cm.SetInputConnection(tube.GetOutputPort())
    cm.SetScalarModeToUseCellFieldData()
    cm.SelectColorArray("SegmentId")
    cm.SetLookupTable(lut)
    cm.SetScalarRange(0, max(nseg - 1, 1))
    ca = vtk.vtkActor()
    ca.SetMapper(cm)
    ren.AddActor(ca)

    pos = {"x": (1, 0, 0), "y": (0, -1, 0), "z": (0, 0, 1)}[a.view]
    save_png(ren, a.png, a.size, pos, (0, 0, 1) if a.view != "z" else (0, 1, 0), a.zoom)

if __name__ == "__main__":
    main()
