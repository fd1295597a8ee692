# Shell functions of the coupled tests (sourced by tests/coupled/*/run.sh).

fail()
{
    echo "FAIL: $*" >&2
    exit 1
}

# requireSolver top: the solver must have been built
requireSolver()
{
    local exe="$1/platforms/bin/percolationFoam"
    [ -x "$exe" ] || fail "the solver $exe is missing: run ./Allwmake"
}

# copyCase caseDir [runDir]: copy a case to runDir (default: a new temporary
# folder), cleaned; prints the run folder
copyCase()
{
    local src="$1" dst="${2:-}"
    if [ -z "$dst" ]; then
        dst="$(mktemp -d "${TMPDIR:-/tmp}/$(basename "$src").XXXXXX")" || return 1
    fi
    rm -rf "$dst"
    mkdir -p "$(dirname "$dst")"
    cp -r "$src" "$dst" || { echo "FAIL: cannot copy $src to $dst" >&2; return 1; }
    (cd "$dst" && ./Allclean) || { echo "FAIL: Allclean failed in $dst" >&2; return 1; }
    echo "$dst"
}

# runCase top runDir: Allrun with the project's environment
runCase()
{
    local top="$1" dir="$2"
    echo "running $dir"
    percolationTop="$top" "$dir/Allrun" || fail "Allrun failed in $dir (see its log.* files)"
    grep -q '^End' "$dir/log.percolationFoam" ||
        fail "percolationFoam did not end normally: see $dir/log.percolationFoam"
}

# checkPvd pvd endTime: a well-formed .pvd whose entries are the .vtp files
# of its folder, each well-formed, at increasing times ending at endTime
checkPvd()
{
    local pvd="$1" endTime="$2" dir file
    dir="$(dirname "$pvd")"
    [ -f "$pvd" ] || fail "no $pvd"
    head -n 1 "$pvd" | grep -q '^<?xml' || fail "$pvd: no XML declaration"
    grep -q '<VTKFile type="Collection"' "$pvd" || fail "$pvd: not a VTK Collection"
    grep -q '</Collection>' "$pvd" && grep -q '</VTKFile>' "$pvd" || fail "$pvd: not closed"

    awk -v endTime="$endTime" '
        /<DataSet/ {
            if (!match($0, /timestep="[^"]*"/)) { print "DataSet without timestep"; exit 1 }
            t = substr($0, RSTART + 10, RLENGTH - 11) + 0
            if (n > 0 && t <= last) { print "times not increasing: " last " then " t; exit 1 }
            last = t; n++
        }
        END {
            if (n < 2) { print "fewer than 2 entries"; exit 1 }
            if (last < endTime - 1e-9 || last > endTime + 1e-9) { print "last entry at " last ", not at endTime " endTime; exit 1 }
        }' "$pvd" || fail "$pvd: bad entries (see above)"

    local listed onDisk
    listed="$(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$pvd" | sort)"
    onDisk="$(cd "$dir" && ls -1 -- *.vtp 2>/dev/null | sort)"
    [ "$listed" = "$onDisk" ] ||
        fail "$pvd lists [$(echo $listed)] but $dir holds [$(echo $onDisk)]"
    for file in $listed; do
        awk -f "$(dirname "${BASH_SOURCE[0]}")/checkVtk.awk" "$dir/$file" ||
            fail "$dir/$file is not well-formed VTK PolyData"
    done
    echo "$pvd: $(echo "$listed" | wc -l) well-formed .vtp files, last at t = $endTime"
}

# lastPvdFile pvd: the file of the last entry
lastPvdFile()
{
    sed -n 's/.*file="\([^"]*\)".*/\1/p' "$1" | tail -n 1
}

# vtpArray vtp name: the values of a DataArray (one line per point)
vtpArray()
{
    awk -v name="$2" '
        /<DataArray/ { inside = ($0 ~ "Name=\"" name "\""); next }
        /<\/DataArray>/ { inside = 0; next }
        inside { print }' "$1"
}

# editFile file sed-expression: apply the edit, fail if it changed nothing
editFile()
{
    local file="$1" expr="$2"
    cp "$file" "$file.orig"
    sed -i -e "$expr" "$file"
    cmp -s "$file" "$file.orig" && fail "editing $file with '$expr' changed nothing"
    rm -f "$file.orig"
}

# smallPercolationCase top runDir: cases/percolation made small enough for a
# test (a few seconds): a column of 6 D, the bed trimmed to 8 D (about 240
# spheres of the 320 poured), 40 fines, stopWhen noExitFor 0.3 s, endTime 3 s.
# One run in runDir itself (not the case's replicates).
smallPercolationCase()
{
    local top="$1" dir="$2"
    copyCase "$top/cases/percolation" "$dir" > /dev/null || exit 1
    local dict="$dir/constant/demProperties"
    editFile "$dict" 's/^_R  *0\.075;/_R              0.03;/'
    editFile "$dict" 's/^_H  *0\.15;/_H              0.08;/'
    editFile "$dict" 's/^_nPacking  *3300;/_nPacking       320;/'
    editFile "$dict" 's/^\( *count  *\)500;/\140;/'
    editFile "$dict" 's/^_noExitFor  *0\.5;/_noExitFor      0.3;/'
    editFile "$dir/system/controlDict" 's/^endTime  *5;/endTime         3;/'
    editFile "$dir/system/controlDict" 's/^writeInterval  *50;/writeInterval   20;/'
}

# runSolver top runDir [log]: blockMesh (once) and percolationFoam in runDir
runSolver()
{
    local top="$1" dir="$2" log="${3:-log.percolationFoam}"
    (
        cd "$dir" || exit 1
        . "$top/etc/openfoamEnv.sh" run
        [ -d constant/polyMesh ] || blockMesh > log.blockMesh 2>&1 ||
            fail "blockMesh failed in $dir (see log.blockMesh)"
        percolationFoam > "$log" 2>&1 || fail "percolationFoam failed in $dir (see $dir/$log)"
        grep -q '^End' "$log" || fail "percolationFoam did not end normally: see $dir/$log"
    ) || exit 1
}

# runRanks top runDir np: blockMesh (once), then percolationFoam on np MPI
# ranks as a user runs it (etc/RunFunctions runPercolationFoam: decomposePar,
# mpirun -np np percolationFoam -parallel, reconstructPar; np 1: serial);
# fails unless the run ended normally
# cutAt top dir t: the run in dir as if stopped at time t (later time
# folders removed, in the case and its pieces), set to continue (startFrom
# latestTime); its log kept as log.percolationFoam.first
cutAt()
{
    local top="$1" dir="$2" t="$3" d
    for d in "$dir"/[0-9]* "$dir"/processor[0-9]*/[0-9]*; do
        if [ -d "$d" ] && awk -v a="$(basename "$d")" -v b="$t" 'BEGIN { exit !(a > b + 1e-12) }'; then
            rm -rf "$d"
        fi
    done
    mv "$dir/log.percolationFoam" "$dir/log.percolationFoam.first"
    (cd "$dir" && . "$top/etc/openfoamEnv.sh" run &&
        foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null) ||
        fail "cannot set startFrom latestTime in $dir/system/controlDict"
}

# setParallelDem dir mode [from]: simulation.parallel of dir's
# constant/demProperties (domains | replicated | auto), and with from
# simulation.parallelFrom, added after the opening brace of simulation
setParallelDem()
{
    local file="$1/constant/demProperties" mode="$2" from="${3:-}"
    awk -v mode="$mode" -v from="$from" '
        /^simulation[ \t]*$/ { inSim = 1 }
        { print }
        inSim && /^[ \t]*\{/ {
            print "    parallel            " mode ";"
            if (from != "") print "    parallelFrom        " from ";"
            inSim = 0
        }
    ' "$file" > "$file.new" && mv "$file.new" "$file" &&
        grep -q "^    parallel  *$mode;" "$file" ||
        fail "cannot set simulation.parallel $mode in $file"
}

runRanks()
{
    local top="$1" dir="$2" np="$3"
    (
        cd "$dir" || exit 1
        . "$top/etc/openfoamEnv.sh" run
        . "$top/etc/RunFunctions"
        [ -d constant/polyMesh ] || blockMesh > log.blockMesh 2>&1 ||
            fail "blockMesh failed in $dir (see log.blockMesh)"
        runPercolationFoam "$np" ||
            fail "percolationFoam on $np ranks failed in $dir (see $dir/log.*)"
        grep -q '^End' log.percolationFoam ||
            fail "percolationFoam on $np ranks did not end normally: see $dir/log.percolationFoam"
    ) || exit 1
}

# exchangeCloses file minSteps label: in couplingForces.dat, each gas step's
# drag on the particles plus the drag source the gas received is zero to
# round-off, |drag + source| <= 1e-12 |drag| (rows without drag skipped),
# over at least minSteps steps; prints label with the worst ratio
exchangeCloses()
{
    awk -v minSteps="$2" -v label="$3" '!/^#/ {
            n++
            d = sqrt($2^2 + $3^2 + $4^2)
            if (d == 0) next
            r = sqrt(($2 + $5)^2 + ($3 + $6)^2 + ($4 + $7)^2) / d
            if (r > m) m = r
         }
         END {
            printf "%s: %d gas steps, max |drag + gas source|/|drag| = %.3g (limit 1e-12)\n", label, n, m
            exit (n >= minSteps && m <= 1e-12) ? 0 : 1
         }' "$1"
}

# stoppedRunCopy full restarted restartTime: a copy of the run folder full
# in restarted holding only the time folders up to restartTime, as if the
# run had stopped there (its checkpoint must exist); its log is set aside
stoppedRunCopy()
{
    local full="$1" restarted="$2" restartTime="$3" d
    rm -rf "$restarted"
    cp -r "$full" "$restarted"
    for d in "$restarted"/[0-9]*; do
        if [ -d "$d" ] && awk -v t="$(basename "$d")" -v r="$restartTime" 'BEGIN { exit !(t > r + 1e-12) }'; then
            rm -rf "$d"
        fi
    done
    [ -f "$restarted/$restartTime/dem/state.bin" ] ||
        fail "no checkpoint $restartTime/dem/state.bin in the first run"
    mv "$restarted/log.percolationFoam" "$restarted/log.percolationFoam.first"
}

# fieldValues FILE: the internalField values of an OpenFOAM field file, one
# number per line (vector components one after the other)
fieldValues()
{
    awk '/^internalField/ { getline; getline; inside = 1; next }
         inside && /^\)/ { exit }
         inside { gsub(/[()]/, ""); for (i = 1; i <= NF; i++) print $i }' "$1"
}

# fieldsAgree A B LABEL: the fields A and B have the same number of values,
# each within 1e-9 of the largest magnitude (a gas restart agrees to
# round-off, not bit for bit); prints LABEL with the largest difference
fieldsAgree()
{
    paste <(fieldValues "$1") <(fieldValues "$2") |
    awk -v f="$3" '
        { n++; a = $1 < 0 ? -$1 : $1; if (a > big) big = a
          d = $1 - $2; if (d < 0) d = -d; if (d > worst) worst = d
          if (NF != 2) bad = 1 }
        END {
            if (n == 0 || bad) { printf "%s: values missing or of different counts\n", f; exit 1 }
            printf "%s: %d values, largest difference %.3e of the largest magnitude %.6g (limit 1e-9)\n", f, n, worst / big, big
            exit (worst <= 1e-9 * big) ? 0 : 1
        }'
}
