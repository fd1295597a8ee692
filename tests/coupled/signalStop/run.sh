#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test signal_stops_the_run_with_its_state_written
#
# A batch system ends a job at its time limit with SIGTERM. The small
# percolation case (support.sh smallPercolationCase; it ends by stopWhen at
# about 1.5 s) is run uninterrupted; a second copy is sent SIGTERM once its
# log shows time 0.4 s. Pass: that run ends with status 0 at a time T before
# the uninterrupted run's end, logs "SIGTERM received: stopping at time T"
# and "Run ended at time T: SIGTERM received", wrote T/dem/state.bin, the
# .vtp of T (the last .pvd entry), the statistics rows up to T and
# runSummary's "stopCondition signal"; run again (startFrom latestTime) it
# ends at the same time as the uninterrupted run with the final checkpoint,
# the final .vtp, samples.dat, tracer.dat, exits.dat, bed.dat and
# trajectories.dat byte-equal to the uninterrupted run's (trajectories.dat
# without the frame at T, written at the stop as at any end, in both). The same with
# SIGUSR1 for the stop alone; stopOnSignals () leaves SIGTERM its default
# action (the run is killed); an unknown signal name is refused naming the
# valid ones.
#
#   run.sh [runDir]     runDir: parent of the copies (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/signalStop.XXXXXX")}"
full="$base/full"
smallPercolationCase "$top" "$full"
runSolver "$top" "$full"
ended=$(sed -n 's/^Run ended at time \([^:]*\):.*/\1/p' "$full/log.percolationFoam")
[ -n "$ended" ] || fail "no 'Run ended' line in $full/log.percolationFoam"

# signalledRun dir signal: percolationFoam in dir, sent signal once its log
# shows time 0.4; prints its exit status
signalledRun()
{
    local dir="$1" sig="$2" pid waited=0
    (
        cd "$dir" || exit 1
        . "$top/etc/openfoamEnv.sh" run
        [ -d constant/polyMesh ] || blockMesh > log.blockMesh 2>&1 || exit 1
        exec percolationFoam > log.percolationFoam 2>&1
    ) &
    pid=$!
    until grep -q '^Time = 0.4$' "$dir/log.percolationFoam" 2>/dev/null; do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.02
        waited=$((waited + 1))
        [ "$waited" -lt 3000 ] || { kill -KILL "$pid"; fail "$dir: time 0.4 not reached in 60 s"; }
    done
    kill -"$sig" "$pid" 2>/dev/null
    wait "$pid"
    echo $?
}

sig="$base/term"
smallPercolationCase "$top" "$sig"
status=$(signalledRun "$sig" TERM)
log="$sig/log.percolationFoam"
[ "$status" = 0 ] || fail "the run sent SIGTERM ended with status $status (see $log)"
grep -q '^End' "$log" || fail "the run sent SIGTERM did not end normally (see $log)"
T=$(sed -n 's/^SIGTERM received: stopping at time \([^,]*\),.*/\1/p' "$log")
[ -n "$T" ] || fail "no 'SIGTERM received: stopping at time' line in $log"
awk -v t="$T" -v e="$ended" 'BEGIN { exit !(t >= 0.4 && t < e) }' ||
    fail "stopped at $T, not between 0.4 s and the end $ended s of the uninterrupted run"
grep -q "^Run ended at time $T: SIGTERM received" "$log" || fail "no 'Run ended at time $T: SIGTERM received' in $log"
[ -f "$sig/$T/dem/state.bin" ] || fail "no checkpoint $T/dem/state.bin written at the stop"
[ -f "$sig/$T/uniform/time" ] || fail "no $T/uniform/time written at the stop"
grep -q "^stopCondition signal$" "$sig/postProcessing/runSummary/0/runSummary.dat" ||
    fail "runSummary.dat does not say stopCondition signal"
lastVtp=$(lastPvdFile "$sig/VTK/particles.pvd")
grep -q "timestep=\"$T\".*file=\"$lastVtp\"" "$sig/VTK/particles.pvd" || fail "the last .pvd entry is not at $T"
[ -f "$sig/VTK/$lastVtp" ] || fail "no VTK/$lastVtp"
lastSample=$(awk '!/^#/ { t = $1 } END { print t }' "$sig/postProcessing/percolation/0/samples.dat")
[ "$lastSample" = "$T" ] || fail "samples.dat ends at $lastSample, not at the stop $T"
echo "SIGTERM: status 0, stopped at $T s with checkpoint, .vtp and statistics written"

# the restart from the signal's write
mv "$log" "$sig/log.percolationFoam.first"
runSolver "$top" "$sig"
grep -q "Restarting the DEM from .*/$T/dem/state.bin" "$log" || fail "the restart did not start from $T/dem/state.bin"
endedAgain=$(sed -n 's/^Run ended at time \([^:]*\):.*/\1/p' "$log")
[ "$endedAgain" = "$ended" ] || fail "the restarted run ended at $endedAgain, the uninterrupted one at $ended"
final=$(lastPvdFile "$full/VTK/particles.pvd")
for f in "$ended/dem/state.bin" "VTK/$final" postProcessing/percolation/0/samples.dat \
         postProcessing/percolation/0/tracer.dat postProcessing/exits/0/exits.dat \
         postProcessing/percolation/0/bed.dat; do
    cmp "$full/$f" "$sig/$f" || fail "$f differs between the uninterrupted and the signalled, restarted run"
done
# the frame at T left out of both: written at the stop, and in the
# uninterrupted run too when T is a multiple of the trajectory interval
cmp <(awk -v t="$T" '$1 != t' "$sig/postProcessing/percolation/0/trajectories.dat") \
    <(awk -v t="$T" '$1 != t' "$full/postProcessing/percolation/0/trajectories.dat") ||
    fail "trajectories.dat (without the frame at $T) differs between the uninterrupted and the restarted run"
echo "restart from $T: ended at $ended s, final state byte-equal to the uninterrupted run's"

# SIGUSR1 stops it the same way
usr="$base/usr1"
smallPercolationCase "$top" "$usr"
status=$(signalledRun "$usr" USR1)
[ "$status" = 0 ] || fail "the run sent SIGUSR1 ended with status $status"
grep -q "^SIGUSR1 received: stopping at time" "$usr/log.percolationFoam" || fail "no 'SIGUSR1 received' line"
echo "SIGUSR1: status 0, stopped with the state written"

# stopOnSignals (): SIGTERM kills the run at once
off="$base/off"
smallPercolationCase "$top" "$off"
echo 'stopOnSignals ();' >> "$off/constant/demProperties"
status=$(signalledRun "$off" TERM)
[ "$status" = 143 ] || fail "with stopOnSignals () the run sent SIGTERM ended with status $status, not 143 (killed)"
grep -q "received: stopping" "$off/log.percolationFoam" && fail "with stopOnSignals () the run caught SIGTERM"
echo "stopOnSignals (): SIGTERM kills the run (status 143)"

# an unknown name is refused
bad="$base/bad"
smallPercolationCase "$top" "$bad"
echo 'stopOnSignals (TERM KILL);' >> "$bad/constant/demProperties"
(cd "$bad" && . "$top/etc/openfoamEnv.sh" run && blockMesh > log.blockMesh 2>&1 &&
    percolationFoam -checkOnly > log.checkOnly 2>&1) && fail "stopOnSignals (TERM KILL) was accepted"
grep -q "Unknown signal KILL in stopOnSignals" "$bad/log.checkOnly" || fail "no 'Unknown signal KILL' in $bad/log.checkOnly"
grep -q "valid: TERM, INT, HUP, USR1, USR2, XCPU" "$bad/log.checkOnly" || fail "the valid names are not listed"
echo "stopOnSignals (TERM KILL): refused, the valid names listed"

echo "PASS: signal_stops_the_run_with_its_state_written (SIGTERM at $T s; $base)"
