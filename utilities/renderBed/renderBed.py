#!/usr/bin/python3
"""renderBed: a picture of the bed (the paper's Fig 1) from a particles .vtp.

Reads one VTK/particles_N.vtp of the solver (points, 'diameter', 'group'),
draws every particle as a sphere of its diameter: the packing (the largest
diameter) grey and cut away in front of the plane y = 0 so that the axis,
where the fines are released, is seen; the fines coloured by their height
z / D (D the packing's diameter), with a colour bar. Offscreen: run it
through the `renderBed` wrapper, which starts a virtual X server (xvfb-run)
when there is no display.

    renderBed IN.vtp OUT.png [--size 1200x900] [--title TEXT] [--no-cut]
              [--opacity 0.35] [--resolution 12]

Writes OUT.png of exactly the requested size; exits 1 with a message naming
the file on a bad input.
"""
import argparse
import os
import sys


def fail(message):
    print("renderBed: " + message, file=sys.stderr)
    sys.exit(1)


def parseSize(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        fail("--size '%s': expected WIDTHxHEIGHT in pixels, e.g. 1200x900" % text)
    if w < 16 or h < 16 or w > 8192 or h > 8192:
        fail("--size '%s': width and height must be within 16..8192 pixels" % text)
    return w, h


def main():
    ap = argparse.ArgumentParser(description="a picture of the bed from a particles .vtp")
    ap.add_argument("input", help="particles .vtp (the solver's VTK/particles_N.vtp)")
    ap.add_argument("output", help="PNG to write")
    ap.add_argument("--size", default="1200x900", help="WIDTHxHEIGHT in pixels (default 1200x900)")
    ap.add_argument("--title", default="", help="text at the top left")
    ap.add_argument("--no-cut", action="store_true", help="draw the whole packing (no cut-away)")
    ap.add_argument("--opacity", type=float, default=0.35, help="of the packing (default 0.35)")
    ap.add_argument("--resolution", type=int, default=12, help="of the sphere glyphs (default 12)")
    args = ap.parse_args()
    width, height = parseSize(args.size)
    if not 0.0 < args.opacity <= 1.0:
        fail("--opacity %g: expected a value in (0, 1]" % args.opacity)
    if not os.path.isfile(args.input):
        fail("%s: no such file" % args.input)

    import vtk

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(args.input)
    reader.Update()
    data = reader.GetOutput()
    n = data.GetNumberOfPoints()
    if n == 0:
        fail("%s: no particles (expected a PolyData .vtp with one point per particle)" % args.input)
    diam = data.GetPointData().GetArray("diameter")
    if diam is None:
        fail("%s: no point array 'diameter' (expected the solver's particles .vtp)" % args.input)
    x = [data.GetPoint(i) for i in range(n)]
    d = [diam.GetValue(i) for i in range(n)]
    dMax = max(d)
    coarse = [di > 0.5 * dMax for di in d]
    nCoarse = sum(coarse)
    nFines = n - nCoarse

    def spheres(ids, scalars=None):
        pts = vtk.vtkPoints()
        scale = vtk.vtkDoubleArray()
        scale.SetName("diameter")
        for i in ids:
            pts.InsertNextPoint(x[i])
            scale.InsertNextValue(d[i])
        poly = vtk.vtkPolyData()
        poly.SetPoints(pts)
        poly.GetPointData().AddArray(scale)
        if scalars is not None:
            s = vtk.vtkDoubleArray()
            s.SetName("height")
            for v in scalars:
                s.InsertNextValue(v)
            poly.GetPointData().AddArray(s)
        src = vtk.vtkSphereSource()
        src.SetRadius(0.5)
        src.SetThetaResolution(args.resolution)
        src.SetPhiResolution(args.resolution)
        glyph = vtk.vtkGlyph3DMapper()
        glyph.SetInputData(poly)
        glyph.SetSourceConnection(src.GetOutputPort())
        glyph.SetScaleArray("diameter")
        glyph.SetScaleModeToScaleByMagnitude()
        if scalars is not None:
            glyph.SetScalarModeToUsePointFieldData()
            glyph.SelectColorArray("height")
            glyph.ScalarVisibilityOn()
        else:
            glyph.ScalarVisibilityOff()
        actor = vtk.vtkActor()
        actor.SetMapper(glyph)
        return actor, glyph

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    shown = [i for i in range(n) if coarse[i] and (args.no_cut or x[i][1] >= 0.0)]
    if shown:
        packing, _ = spheres(shown)
        packing.GetProperty().SetColor(0.55, 0.55, 0.6)
        packing.GetProperty().SetOpacity(args.opacity)
        renderer.AddActor(packing)
    fineIds = [i for i in range(n) if not coarse[i]]
    if fineIds:
        zOverD = [x[i][2] / dMax for i in fineIds]
        actor, mapper = spheres(fineIds, zOverD)
        lut = vtk.vtkLookupTable()
        lut.SetHueRange(0.667, 0.0)  # blue (low) to red (high)
        lut.Build()
        zTop = max(x[i][2] for i in range(n) if coarse[i]) / dMax if nCoarse else max(zOverD)
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(0.0, max(zTop, 1e-9))
        renderer.AddActor(actor)
        bar = vtk.vtkScalarBarActor()
        bar.SetLookupTable(lut)
        bar.SetTitle("fines: z / D")
        bar.SetNumberOfLabels(5)
        bar.SetLabelFormat("%.0f")
        bar.UnconstrainedFontSizeOn()
        for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            prop.SetColor(0, 0, 0)
            prop.ItalicOff()
            prop.BoldOff()
            prop.ShadowOff()
            prop.SetFontSize(max(10, height // 45))
        bar.SetPosition(0.84, 0.15)
        bar.SetWidth(0.12)
        bar.SetHeight(0.7)
        bar.SetBarRatio(0.3)
        renderer.AddViewProp(bar)
    text = args.title or os.path.basename(args.input)
    label = vtk.vtkTextActor()
    label.SetInput("%s\n%d packing spheres, %d fines%s" % (
        text, nCoarse, nFines, "" if args.no_cut else "; packing cut at y = 0"))
    label.GetTextProperty().SetColor(0, 0, 0)
    label.GetTextProperty().SetFontSize(max(10, height // 45))
    label.SetDisplayPosition(10, height - 10 - 2 * max(10, height // 45) - 8)
    renderer.AddViewProp(label)

    # side view along +y (the cut-away faces the camera), z up
    lo = [min(p[k] for p in x) - dMax for k in range(3)]
    hi = [max(p[k] for p in x) + dMax for k in range(3)]
    centre = [0.5 * (lo[k] + hi[k]) for k in range(3)]
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(centre[0], centre[1] - 4.0 * (hi[2] - lo[2]), centre[2])
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCamera()
    camera.Zoom(1.15)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if not os.path.isfile(args.output) or os.path.getsize(args.output) == 0:
        fail("%s: not written" % args.output)
    print("renderBed: %s (%dx%d) from %s" % (args.output, width, height, args.input))


if __name__ == "__main__":
    main()
