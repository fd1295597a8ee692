#!/bin/bash
#------------------------------------------------------------------------------
# Test bed_picture_is_a_png_of_the_requested_size
#
# utilities/renderBed on a small particles .vtp written here (four packing
# spheres of 10 mm, three fines of 1 mm, the solver's point arrays 'diameter'
# and 'group'): the PNG has exactly the requested size (320 x 240, read back
# with vtkPNGReader), the packing's grey and the fines' colours are drawn
# (pixels that are neither white nor grey, left of the colour bar); a .vtp without 'diameter' is
# refused with a message naming the file and the array. Skipped (return code
# 77) when VTK's Python module or a display (xvfb-run) is missing.
#
#   run.sh [runDir]
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
python=/usr/bin/python3
if ! "$python" -c 'import vtk' 2> /dev/null; then
    echo "SKIP: VTK's Python module is not installed (python3-vtk9; ./Allwmake installs it)"
    exit 77
fi
if [ -z "${DISPLAY:-}" ] && ! command -v xvfb-run > /dev/null; then
    echo "SKIP: no display and no xvfb-run (xvfb; ./Allwmake installs it)"
    exit 77
fi
dir="${1:-$(mktemp -d)}"
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1

"$python" - <<'PY' || { echo "FAIL: could not write the input .vtp"; exit 1; }
import vtk
def write(name, withDiameter):
    pts = vtk.vtkPoints(); d = vtk.vtkDoubleArray(); d.SetName("diameter")
    g = vtk.vtkIntArray(); g.SetName("group")
    for (x, y, z, di, gi) in [(-0.005, 0.002, 0.005, 0.01, 0), (0.005, 0.002, 0.005, 0.01, 0),
                              (0.0, 0.006, 0.013, 0.01, 0), (0.0, -0.004, 0.013, 0.01, 0),
                              (0.0, 0.0, 0.020, 0.001, 1), (0.001, -0.001, 0.016, 0.001, 1),
                              (-0.001, -0.008, 0.002, 0.001, 1)]:
        pts.InsertNextPoint(x, y, z); d.InsertNextValue(di); g.InsertNextValue(gi)
    poly = vtk.vtkPolyData(); poly.SetPoints(pts)
    if withDiameter:
        poly.GetPointData().AddArray(d)
    poly.GetPointData().AddArray(g)
    w = vtk.vtkXMLPolyDataWriter(); w.SetFileName(name); w.SetInputData(poly); w.SetDataModeToAscii(); w.Write()
write("small.vtp", True)
write("noDiameter.vtp", False)
PY

status=0
if ! "$top/utilities/renderBed/renderBed" small.vtp small.png --size 320x240 --title "test" > log.render 2>&1; then
    echo "FAIL: renderBed failed:"; cat log.render; exit 1
fi
"$python" - <<'PY' || status=1
import vtk, sys
r = vtk.vtkPNGReader(); r.SetFileName("small.png"); r.Update()
img = r.GetOutput()
dims = img.GetDimensions()
ok = True
if (dims[0], dims[1]) != (320, 240):
    print("FAIL: small.png is %dx%d, expected 320x240" % (dims[0], dims[1])); ok = False
s = img.GetPointData().GetScalars()
nc = s.GetNumberOfComponents()
grey = coloured = 0
for i in range(s.GetNumberOfTuples()):
    p = [s.GetComponent(i, k) for k in range(3)]
    if i % dims[0] >= 0.8 * dims[0]:
        continue  # the colour bar's side
    if max(p) - min(p) > 60:
        coloured += 1
    elif max(p) < 235:
        grey += 1
print("small.png: %dx%d, %d components, %d grey pixels (packing, text), %d coloured (fines) left of the colour bar"
      % (dims[0], dims[1], nc, grey, coloured))
if grey < 500:
    print("FAIL: the packing is not drawn (fewer than 500 grey pixels)"); ok = False
if coloured < 30:
    print("FAIL: the fines are not drawn (fewer than 30 coloured pixels left of the colour bar)"); ok = False
sys.exit(0 if ok else 1)
PY

if "$top/utilities/renderBed/renderBed" noDiameter.vtp bad.png > log.bad 2>&1; then
    echo "FAIL: a .vtp without 'diameter' was accepted"; status=1
elif ! grep -q "noDiameter.vtp: no point array 'diameter'" log.bad; then
    echo "FAIL: the error does not name the file and the array:"; cat log.bad; status=1
else
    echo "bad input refused: $(tail -n 1 log.bad)"
fi
[ "$status" -eq 0 ] && echo "PASS"
exit $status
