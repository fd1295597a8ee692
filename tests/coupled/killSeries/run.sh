#!/bin/bash
#------------------------------------------------------------------------------
# killSeries: the small percolation case (support.sh smallPercolationCase)
# run to its endTime (3 s) and written at every outer step (writeInterval
# 1, so that a good share of the run is spent writing), killed with SIGKILL
# at random instants again and again, each time run again (startFrom
# latestTime), until it ends. Pass: every run after a kill starts (from its
# latest time folder, or from an earlier one when the kill cut the latest
# write), no run starts afresh while a checkpoint exists, every .vtp the
# .pvd lists is whole, and the final checkpoint and .vtp equal an
# uninterrupted run's byte for byte. Prints each kill, where the next run
# started, and the counts. Not part of ctest (15 to 40 s; about 200 MB in
# runDir: a .vtp and a checkpoint per step, twice); its result is in
# docs/reliability.md.
#
#   run.sh [kills] [runDir]    kills: default 20; runDir: default mktemp
#   KILL_SEED=n                the seed of the random instants (default 1)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
kills="${1:-20}"
base="${2:-$(mktemp -d "${TMPDIR:-/tmp}/killSeries.XXXXXX")}"
RANDOM="${KILL_SEED:-1}"

prepare()
{
    smallPercolationCase "$top" "$1"
    editFile "$1/system/controlDict" 's/^writeInterval  *20;/writeInterval   1;/'
    # to endTime (3 s, 600 outer steps), not to the stopWhen of the fines
    editFile "$1/constant/demProperties" 's/^_noExitFor  *0\.3;/_noExitFor      10;/'
}

full="$base/full"
prepare "$full"
runSolver "$top" "$full"
ended=$(sed -n 's/^Run ended at time \([^:]*\):.*/\1/p' "$full/log.percolationFoam")
final=$(lastPvdFile "$full/VTK/particles.pvd")
echo "uninterrupted: ended at $ended s, $final"

k="$base/killed"
prepare "$k"
(cd "$k" && . "$top/etc/openfoamEnv.sh" run && blockMesh > log.blockMesh 2>&1) || fail "blockMesh failed in $k"
done=0 n=0 fallbacks=0 tmps=0 runs=0
while [ "$done" -eq 0 ]; do
    runs=$((runs + 1))
    log="$k/log.run$runs"
    hadCheckpoint=$(ls "$k"/[0-9]*/dem/state.bin 2>/dev/null | wc -l)
    (cd "$k" && . "$top/etc/openfoamEnv.sh" run && exec percolationFoam > "$log" 2>&1) &
    pid=$!
    if [ "$n" -lt "$kills" ]; then
        # 0.05 to 0.6 s after the start
        delay=$(awk -v r="$RANDOM" 'BEGIN { printf "%.3f", 0.05 + 0.55 * r / 32767 }')
        sleep "$delay"
    fi
    if [ "$n" -lt "$kills" ] && kill -KILL "$pid" 2>/dev/null; then
        wait "$pid" 2>/dev/null
        n=$((n + 1))
        latest=$(cd "$k" && ls -d [0-9]* 2>/dev/null | sort -g | tail -n 1)
        latest=${latest:-"(none: killed before the first write)"}
        # temporary files this run left: a write cut by the kill
        t=$(find "$k" -name '*.tmp' -newer "$log" | wc -l)
        tmps=$((tmps + t))
        printf 'kill %2d after %s s: latest folder %s%s\n' "$n" "$delay" "$latest" \
            "$([ "$t" -gt 0 ] && echo ", killed writing a file (temporary file left)")"
    else
        wait "$pid" || fail "run $runs failed (see $log)"
        done=1
    fi
    if [ "$hadCheckpoint" -gt 0 ]; then
        # a checkpoint was there: this run must not have started afresh
        grep -q "Restarting the DEM from" "$log" || ! grep -q "Starting time loop" "$log" ||
            fail "run $runs started afresh although a checkpoint was there (see $log)"
        if grep -q "cannot be used" "$log"; then
            fallbacks=$((fallbacks + 1))
            echo "    run $runs: $(grep -A1 'cannot be used' "$log" | tail -n 1 | sed 's/^ *//')"
            echo "    run $runs: $(grep '^Restart: ' "$log" | cut -c1-100)"
        fi
    fi
    [ "$runs" -lt $((kills + 20)) ] || fail "more than $((kills + 20)) runs"
done
grep -q '^End' "$log" || fail "the last run did not end normally (see $log)"
endedK=$(sed -n 's/^Run ended at time \([^:]*\):.*/\1/p' "$log")
[ "$endedK" = "$ended" ] || fail "the killed series ended at $endedK, the uninterrupted run at $ended"
cmp "$full/$ended/dem/state.bin" "$k/$ended/dem/state.bin" || fail "the final checkpoints differ"
cmp "$full/VTK/$final" "$k/VTK/$final" || fail "the final .vtp files differ"
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$k/VTK/particles.pvd"); do
    awk -f "$here/../checkVtk.awk" "$k/VTK/$f" || fail "VTK/$f is not whole"
done
echo "PASS: $n kills, $runs runs, $fallbacks restarts from an earlier folder, $tmps kills during a file's write (temporary file left); final state byte-equal to the uninterrupted run's ($base)"
