"""README's "Opening the results", step by step, in ParaView itself (pvbatch):

    pvbatch paraviewSteps.py PVD NPARTICLES FOAM [FOAM...]

1. PVD with the Glyph filter as README sets it (Sphere, Scale Array
   'diameter', Scale Factor 1, Glyph Mode 'All Points'): one glyph per
   particle (NPARTICLES) at the first time; the point arrays README lists.
2. Each FOAM with ParaView's built-in OpenFOAM reader, Skip Zero Time
   unticked and Refresh: time 0 listed, and U and p (voidfraction where the
   case has it) read at every time with one value per cell.
Exits 1 with a message on the first step that does not work as written.
"""
import sys
from paraview.simple import OpenDataFile, Glyph, OpenFOAMReader


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


pvd, nParticles, foams = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
r = OpenDataFile(pvd)
times = list(r.TimestepValues)
if not times:
    fail("%s: no times" % pvd)
r.UpdatePipeline(times[0])
arrays = set(r.PointData.keys())
for a in ("id", "group", "diameter", "velocity", "angularVelocity", "contactForce", "externalForce"):
    if a not in arrays:
        fail("%s: no point array '%s' (has %s)" % (pvd, a, sorted(arrays)))
g = Glyph(Input=r, GlyphType="Sphere")
g.ScaleArray = ["POINTS", "diameter"]
g.ScaleFactor = 1.0
g.GlyphMode = "All Points"
g.UpdatePipeline(times[0])
glyphPoints = g.GetDataInformation().GetNumberOfPoints()
perGlyph = 50  # ParaView's sphere glyph: theta 8 x phi 8, 50 points
if glyphPoints != nParticles * perGlyph:
    fail("%s: the Glyph filter as README sets it draws %d points, expected %d particles x %d"
         % (pvd, glyphPoints, nParticles, perGlyph))
print("ParaView: %s: %d times, %d particles drawn as spheres (Glyph Mode All Points)" % (pvd, len(times), nParticles))

for f in foams:
    o = OpenFOAMReader(FileName=f)
    o.SkipZeroTime = 0
    o.SMProxy.InvokeCommand("Refresh")
    o.UpdatePipelineInformation()
    ts = list(o.TimestepValues)
    if not ts or ts[0] != 0.0:
        fail("%s: time 0 not listed with Skip Zero Time unticked (times %s)" % (f, ts))
    available = list(o.CellArrays.Available)
    o.CellArrays = available
    for t in ts:
        o.UpdatePipeline(t)
        cells = o.GetDataInformation().GetNumberOfCells()
        got = set(o.CellData.keys())
        for a in ("U", "p"):
            if a not in got:
                fail("%s: no '%s' at t = %g (has %s)" % (f, a, t, sorted(got)))
            n = o.CellData[a].GetNumberOfTuples()
            if n != cells:
                fail("%s: '%s' at t = %g has %d values for %d cells" % (f, a, t, n, cells))
    print("ParaView: %s: times %s, cell arrays %s" % (f, ts, available))
print("ParaView: README's steps work as written")
