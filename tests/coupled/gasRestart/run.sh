#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test restarted_gas_run_continues_to_round_off
#
# The fixed-bed case of fixed_bed_pressure_drop_follows_ergun (gas on: a
# poured, settled, frozen packing and a fine held in it; the inlet velocity
# steps through its plateaus), written in binary so that a restart reads the
# exact state. Runs it to its end; then, in a second copy holding only the
# time folders up to restartTime (as if the run had stopped there), runs
# percolationFoam again from the latest time. Pass: the restart reads the DEM
# checkpoint and the gas fields of that time, and at the end the gas fields
# U, p, phi equal the uninterrupted run's to 1e-9 of each field's largest
# magnitude, voidfraction exactly, and the pressure drop written after the
# restart (continued in the run's postProcessing folder) equals the
# uninterrupted run's at every step to 1e-9 relative.
# Not bit for bit: the restarted gas differs from the continued one at about
# 1e-12 relative (seen; the DEM restart alone is exact, see
# restarted_drop_continues_exactly). Fields are written with 17 digits.
#
#   run.sh [runDir]     runDir: parent of the two copies (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/gasRestart.XXXXXX")}"
full="$(copyCase "$here/../fixedBedErgun/case" "$base/full")" || exit 1
editFile "$full/system/controlDict" 's/^writePrecision  *10;/writePrecision  17;/'
editFile "$full/system/controlDict" 's/^startFrom  *startTime;/startFrom       latestTime;/'
editFile "$full/system/controlDict" 's/^endTime  *0\.24;/endTime         0.16;/'
runCase "$top" "$full"

restartTime=0.08
endTime=0.16
restarted="$base/restarted"
stoppedRunCopy "$full" "$restarted" "$restartTime"
cd "$restarted" || fail "no folder $restarted"
[ -f "$restartTime/U" ] && [ -f "$restartTime/p" ] || fail "no gas fields in $restartTime of the first run"

. "$top/etc/openfoamEnv.sh" run
percolationFoam > log.percolationFoam 2>&1 || fail "restarted run failed: see $restarted/log.percolationFoam"
grep -q "Restarting the DEM from .*$restartTime/dem/state.bin" log.percolationFoam ||
    fail "the second run did not restart from $restartTime/dem/state.bin (see $restarted/log.percolationFoam)"

# fieldValues file: the numbers of the internalField list, one a line
for f in U p phi; do
    [ -f "$full/$endTime/$f" ] || fail "the uninterrupted run wrote no $endTime/$f"
    fieldsAgree "$full/$endTime/$f" "$restarted/$endTime/$f" "$f" ||
        fail "$endTime/$f of the restarted run differs from the uninterrupted run's"
done
cmp -s "$full/$endTime/voidfraction" "$restarted/$endTime/voidfraction" ||
    fail "$endTime/voidfraction differs between the uninterrupted and the restarted run"
dpFull=$full/postProcessing/pressureDrop/0/pressureDrop.dat
dpRestart=$restarted/postProcessing/pressureDrop/0/pressureDrop.dat
[ -f "$dpRestart" ] || fail "the restarted run wrote no $dpRestart"
for series in "$restarted"/postProcessing/*; do
    [ "$(ls -d "$series"/* | wc -l)" -eq 1 ] ||
        fail "the restart opened a new folder of $(basename "$series"): $(ls -d "$series"/*)"
done
awk -v r="$restartTime" 'FNR == NR { if (!/^#/ && $1 > r + 1e-12) dp[$1] = $4; next }
    !/^#/ && $1 > r + 1e-12 { n++; if (!($1 in dp)) { printf "time %s of the restart not in the full run\n", $1; exit 1 }
            d = ($4 - dp[$1]) / dp[$1]; if (d < 0) d = -d; if (d > worst) worst = d }
    END { printf "pressure drop after the restart: %d steps, largest relative difference %.3e (limit 1e-9)\n", n, worst
          exit (n > 0 && worst <= 1e-9) ? 0 : 1 }' "$dpFull" "$dpRestart" ||
    fail "the pressure drop after the restart differs from the uninterrupted run's"

echo "PASS: restarted_gas_run_continues_to_round_off (restart at $restartTime s; $base)"
