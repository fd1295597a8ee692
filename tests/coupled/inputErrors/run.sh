#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test input_errors_name_file_line_and_keyword
#
# Breaks cases/dropOnPlane's constant/demProperties in one way at a time (a
# typo, a missing required keyword, a value out of range, an unknown name,
# a keyword that does not belong to a wall type), then its constant/particles
# (unknown group, duplicate id, missing column), and runs percolationFoam.
# Pass: each run stops before any DEM step with a FOAM FATAL IO ERROR that
# names the file, the line of the offending entry and the keyword, and says
# what is valid.
#
#   run.sh [runDir]     runDir: where the case is copied (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
runDir="$(copyCase "$top/cases/dropOnPlane" "${1:-}")" || exit 1
cd "$runDir" || fail "no folder $runDir"
. "$top/etc/openfoamEnv.sh" run
blockMesh > log.blockMesh 2>&1 || fail "blockMesh failed: see $runDir/log.blockMesh"
cp constant/demProperties demProperties.orig

nChecked=0
# expectError name sed-expression line-pattern message-pattern...
#   Apply sed-expression to demProperties; the error must point at the line
#   matching line-pattern in the broken file and contain every message-pattern.
expectError()
{
    local name="$1" edit="$2" linePattern="$3"
    shift 3
    sed -e "$edit" demProperties.orig > constant/demProperties
    cmp -s demProperties.orig constant/demProperties && fail "$name: the edit changed nothing"
    local line log="log.$name"
    line=$(grep -n -- "$linePattern" constant/demProperties | head -n 1 | cut -d: -f1)
    [ -n "$line" ] || fail "$name: no line matches '$linePattern'"

    percolationFoam > "$log" 2>&1 && fail "$name: percolationFoam accepted the broken file (see $runDir/$log)"
    grep -q "FOAM FATAL IO ERROR" "$log" || fail "$name: no FOAM FATAL IO ERROR in $runDir/$log"
    grep -q "constant/demProperties.* line $line\b" "$log" ||
        grep -q "constant/demProperties.* from line $line to" "$log" ||
        fail "$name: the error does not point at constant/demProperties line $line (see $runDir/$log)"
    local p
    for p in "$@"; do
        grep -q -- "$p" "$log" || fail "$name: '$p' missing from the message (see $runDir/$log)"
    done
    grep -q "Starting time loop\|Insertion stage\|Added .* particles" "$log" &&
        fail "$name: the run went on after reading the broken file (see $runDir/$log)"
    echo "ok: $name -> line $line: $(grep -A1 'FOAM FATAL IO ERROR' "$log" | tail -n 1)"
    nChecked=$((nChecked + 1))
}

expectError typo \
    's/^\( *\)youngModulus\( .*\)/\1youngModulis\2/' 'youngModulis' \
    "Unknown keyword 'youngModulis' in materials.glass" "valid keywords: youngModulus"
expectError missingRequired \
    '/^ *youngModulus /d' 'poissonRatio' \
    "youngModulus" "not found"
expectError outOfRange \
    's/^\( *poissonRatio *\)0.3;/\10.6;/' 'poissonRatio' \
    "materials.glass.poissonRatio = 0.6" "valid: in \[0, 0.5)"
expectError unknownMaterial \
    's/^\( *material *\)glass;\(.*\)/\1steel;\2/' 'steel' \
    "Unknown material 'steel'" "valid: glass"
expectError unknownParallelDem \
    's/^\( *rollingModel *none;\)/\1\n    parallel            divided;/' 'divided;' \
    "Unknown DEM mode of a parallel run 'divided' in simulation.parallel" "valid: auto, domains, replicated"
expectError unknownWallType \
    's/^\( *type *\)plane;/\1sphere;/' 'sphere;' \
    "Unknown wall type 'sphere' in walls.floor.type" "valid: plane, rectangle, cylinder, box"
expectError keywordOfOtherWallType \
    's/^\( *normal *(0 0 1);\)/\1 radius 0.1;/' 'radius 0.1' \
    "Unknown keyword 'radius' in walls.floor (wall of type plane)"
expectError boxKeywords \
    's/^\( *type *\)plane;/\1box;/' 'point' \
    "Unknown keyword 'point' in walls.floor (wall of type box)" "valid keywords: .*min, max, open"
expectError boxUnknownFace \
    's/^\( *type *\)plane;/\1box; min (-0.1 -0.1 0); max (0.1 0.1 0.1); open (top);/; /^ *point  *(0 0 0);/d; /^ *normal  *(0 0 1);/d' 'open (top)' \
    "Unknown box face 'top' in walls.floor.open" "valid: xMin, xMax, yMin, yMax, zMin, zMax"
expectError boxInsideOut \
    's/^\( *type *\)plane;/\1box; min (-0.1 -0.1 0); max (0.1 -0.2 0.1);/; /^ *point  *(0 0 0);/d; /^ *normal  *(0 0 1);/d' 'max (0.1 -0.2 0.1)' \
    "Invalid walls.floor.max = (0.1 -0.2 0.1)" "above min in x, y and z"
expectError unknownRollingModel \
    's/^\( *rollingModel *\)none;/\1rolling;/' 'rollingModel' \
    "Unknown rolling model 'rolling'" "valid: none, constantTorque, epsd"
expectError negativeSpatialSort \
    's/^\( *rollingModel *none;\)/\1 spatialSortFrom -5;/' 'spatialSortFrom' \
    "simulation.spatialSortFrom = -5" "valid: >= 0"
expectError zeroParallelFrom \
    's/^\( *rollingModel *none;\)/\1 parallelFrom 0;/' 'parallelFrom' \
    "simulation.parallelFrom = 0" "valid: >= 1"
# a holdUp dictionary appended, one keyword a line; the profiles' keywords
holdUpWith="s/^\\(particlesFile .*\\)/\\1\\nholdUp\\n{\\n    group sphere;\\n    zBottom 0;\\n    zTop 0.1;\\n    interval 0.01;"
expectError holdUpAnnuliWithoutColumn \
    "$holdUpWith\\n    radialBins 3;\\n}/" 'radialBins 3' \
    "Invalid holdUp.radialBins = 3" "valid: 0 without holdUp.column"
expectError holdUpQuantileAboveOne \
    "$holdUpWith\\n    residenceQuantiles (0.5 2);\\n}/" 'residenceQuantiles' \
    "Invalid holdUp.residenceQuantiles" "valid: a list of fractions between 0 and 1"
expectError holdUpUnknownPacking \
    "$holdUpWith\\n    packing bed;\\n}/" 'packing bed' \
    "Unknown particle group (the bed's, not holdUp.group) 'bed' in holdUp.packing"
expectError unknownTopLevel \
    's/^gas *off;/gaz off;/' 'gaz' \
    "Unknown keyword 'gaz' in demProperties"

cp demProperties.orig constant/demProperties

# The particles file: errors name constant/particles and the line
cp constant/particles particles.orig
# expectParticlesError name line-to-append message-pattern
expectParticlesError()
{
    local name="$1" extra="$2" pattern="$3" line log="log.$1"
    { cat particles.orig; echo "$extra"; } > constant/particles
    line=$(wc -l < constant/particles)
    percolationFoam > "$log" 2>&1 && fail "$name: percolationFoam accepted the broken particles file (see $runDir/$log)"
    grep -q "constant/particles at line $line\b" "$log" ||
        fail "$name: the error does not point at constant/particles line $line (see $runDir/$log)"
    grep -q -- "$pattern" "$log" || fail "$name: '$pattern' missing from the message (see $runDir/$log)"
    grep -q "Starting time loop" "$log" && fail "$name: the run went on (see $runDir/$log)"
    echo "ok: $name -> constant/particles line $line: $(grep -A1 'FOAM FATAL IO ERROR' "$log" | tail -n 1)"
    nChecked=$((nChecked + 1))
}
expectParticlesError particlesUnknownGroup "1 fines 0.01  0 0 0.03  0 0 0  0 0 0" "Unknown particle group 'fines'"
expectParticlesError particlesDuplicateId "0 sphere 0.01  0 0 0.03  0 0 0  0 0 0" "ids must be unique"
expectParticlesError particlesMissingColumn "1 sphere 0.01  0 0 0.03  0 0 0  0 0" "Expected 12 columns"
cp particles.orig constant/particles

echo "PASS: input_errors_name_file_line_and_keyword ($nChecked broken files, $runDir)"
