#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test outputs_open_in_vtk_readers
#
# The outputs of small runs opened with VTK's own readers (the readers of
# ParaView; Debian's python3-vtk9), as a user opens them (readOutputs.py):
#   1. cases/dropOnPlane, gas off: every .vtp of VTK/particles.pvd with
#      vtkXMLPolyDataReader, the point arrays with their components and one
#      tuple per point; then a restart of it from 0.1 s: the restarted
#      series reads the same and its times go on increasing;
#   2. the fixed bed of fixed_bed_pressure_drop_follows_ergun, gas on (run to
#      0.08 s): the particles with the gas's arrays (drag,
#      pressureGradientForce), and every time folder, time 0 included, with
#      vtkOpenFOAMReader through the .foam file its Allrun writes: U, p,
#      voidfraction, one tuple per cell;
#   3. cases/counterCurrent's initial fields as its Allrun sets them up (its
#      $_U0 expanded, expandInitialFields): time 0 read by vtkOpenFOAMReader;
#   4. where ParaView is installed (pvbatch): README's "Opening the results"
#      as written (paraviewSteps.py): the Glyph filter draws every particle,
#      the built-in OpenFOAM reader lists time 0 once Skip Zero Time is
#      unticked and reads U and p at every time.
# Skipped (ctest: return code 77) with a message when VTK's Python module is
# not installed.
#
#   run.sh [runDir]     runDir: parent of the copies (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

# Debian's python3 (VTK's module is installed for it), else the one on PATH
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" -c "import vtkmodules.vtkIOXML" 2>/dev/null || {
    echo "SKIP: outputs_open_in_vtk_readers: VTK's Python module is missing (apt-get install python3-vtk9; ./Allwmake installs it)"
    exit 77
}
reader="$here/readOutputs.py"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/readers.XXXXXX")}"

# 1. gas off, and a restart
drop="$(copyCase "$top/cases/dropOnPlane" "$base/drop")" || exit 1
runCase "$top" "$drop"
"$python" "$reader" "$drop" || fail "cases/dropOnPlane: its outputs do not read (see above)"
[ -f "$drop/drop.foam" ] || fail "cases/dropOnPlane/Allrun wrote no drop.foam"
restarted="$base/dropRestarted"
stoppedRunCopy "$drop" "$restarted" 0.1
( cd "$restarted" && . "$top/etc/openfoamEnv.sh" run && percolationFoam > log.percolationFoam 2>&1 ) ||
    fail "the restart of cases/dropOnPlane failed: see $restarted/log.percolationFoam"
"$python" "$reader" "$restarted" || fail "the restarted run's outputs do not read (see above)"

# 2. gas on: particles and every time folder
bed="$(copyCase "$here/../fixedBedErgun/case" "$base/bed")" || exit 1
editFile "$bed/system/controlDict" 's/^endTime  *0\.24;/endTime         0.08;/'
runCase "$top" "$bed"
"$python" "$reader" "$bed" --fields || fail "the fixed bed's outputs do not read (see above)"

# 3. the counter-current case's time 0 as its Allrun writes it
cc="$base/counterCurrent"
rm -rf "$cc" && mkdir -p "$cc" && cp -r "$top/cases/counterCurrent/0" "$top/cases/counterCurrent/constant" \
    "$top/cases/counterCurrent/system" "$cc/" || fail "cannot copy cases/counterCurrent"
(
    cd "$cc" && . "$top/etc/openfoamEnv.sh" run && . "$top/etc/RunFunctions" &&
    expandInitialFields . && foamFile . && blockMesh > log.blockMesh 2>&1
) || fail "cannot set up the counter-current case (see $cc)"
grep -q '\$' "$cc/0/U" && fail "expandInitialFields left a \$ in $cc/0/U"
"$python" "$reader" "$cc" --initial || fail "the counter-current case's time 0 does not read (see above)"

# 4. README's steps in ParaView itself, where ParaView is installed (pvbatch,
# Debian packages paraview and python3-paraview; not installed by Allwmake)
if command -v pvbatch > /dev/null && /usr/bin/python3 -c 'import paraview' 2> /dev/null; then
    nBed=$("$python" -c "import vtk,sys; r=vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update(); print(r.GetOutput().GetNumberOfPoints())" \
        "$bed/VTK/$(ls "$bed/VTK" | grep -m1 '\.vtp$')")
    pv=(pvbatch)
    [ -n "${DISPLAY:-}" ] || pv=(xvfb-run -a pvbatch)
    "${pv[@]}" "$here/paraviewSteps.py" "$bed/VTK/particles.pvd" "$nBed" "$bed/bed.foam" "$cc/counterCurrent.foam" \
        > "$base/log.paraview" 2>&1 || { grep -v 'nested list' "$base/log.paraview"; fail "README's ParaView steps do not work as written"; }
    grep '^ParaView' "$base/log.paraview"
else
    echo "ParaView (pvbatch, python3-paraview) not installed: README's steps in ParaView itself not tried"
fi

echo "PASS: outputs_open_in_vtk_readers ($base)"
