#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test damaged_checkpoint_restarts_from_the_previous_write
#
# A checkpoint damaged as a kill or a full disk during its write leaves it
# (cut in half), or as a bad copy does (a bit flipped), must not stop a
# restart nor make it start afresh: the run starts from the newest earlier
# time folder whose checkpoint is intact, says which file was damaged and
# why, and ends in the same state as the uninterrupted run.
#
# Gas off (cases/dropOnPlane, startFrom latestTime, writes every 0.05 s to
# 0.3 s), in copies of the finished run:
#   cut     0.3/dem/state.bin cut in half: restarts from 0.25; the final
#           checkpoint, the final .vtp and the .pvd byte-equal to the
#           uninterrupted run's
#   two     0.3 cut, 0.25 with a bit flipped: restarts from 0.2; the same
#   tmp     0.3/dem/state.bin missing, state.bin.tmp there (a write cut
#           before its rename): restarts from 0.25; the same
#   empty   0.3 an empty folder (a write cut right after OpenFOAM created
#           it): restarts from 0.25; the same
#   first   only 0.05, without its checkpoint (the first write cut between
#           uniform/time and the checkpoint): starts from the beginning,
#           time 0, and ends as the uninterrupted run
#   none    every checkpoint cut: stops with an error naming the file, the
#           restart it could not find, and nothing changed (no file removed)
# Gas on (the fixed bed of fixed_bed_pressure_drop_follows_ergun to 0.16 s,
# writes every 0.04 s), with startFrom startTime; startTime 0.16: 0.16 cut,
# the run starts from 0.12, DEM and gas fields (the log's "Create mesh for
# time = 0.12"), and ends with voidfraction equal and U, p equal to 1e-9
# of their largest magnitude to the uninterrupted run's (the gas restart is
# exact to round-off only: restarted_gas_run_continues_to_round_off).
#
#   run.sh [runDir]     runDir: parent of the copies (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/damagedCheckpointRestart.XXXXXX")}"
full="$(copyCase "$top/cases/dropOnPlane" "$base/full")" || exit 1
runCase "$top" "$full"
endTime=0.3
last=$(lastPvdFile "$full/VTK/particles.pvd")

# cutInHalf file
cutInHalf()
{
    local n
    n=$(stat -c %s "$1") || fail "no $1"
    head -c $((n / 2)) "$1" > "$1.half" && mv "$1.half" "$1"
}

# flipBit file: one bit of the byte in the middle of the file
flipBit()
{
    local n
    n=$(stat -c %s "$1") || fail "no $1"
    python3 -c "import sys; p = sys.argv[1]; b = bytearray(open(p, 'rb').read()); b[len(b) // 2] ^= 0x10; open(p, 'wb').write(b)" "$1" ||
        fail "cannot flip a bit of $1"
}

# restartCopy name: a copy of the finished run, its log set aside
restartCopy()
{
    local dir="$base/$1"
    rm -rf "$dir"
    cp -r "$full" "$dir"
    mv "$dir/log.percolationFoam" "$dir/log.percolationFoam.first"
    echo "$dir"
}

# expectRestart dir damagedTime restartTime: ran, restarted from restartTime
# saying that damagedTime's checkpoint was damaged, and ended as the
# uninterrupted run
expectRestart()
{
    local dir="$1" damaged="$2" from="$3" log="$1/log.percolationFoam"
    (cd "$dir" && . "$top/etc/openfoamEnv.sh" run && percolationFoam > log.percolationFoam 2>&1) ||
        fail "the restart failed in $dir (see $log)"
    grep -q "the checkpoint of the start time $damaged cannot be used" "$log" ||
        fail "$log does not say that the checkpoint of $damaged cannot be used"
    grep -q "starting from time $from instead of $damaged" "$log" ||
        fail "$log does not say that it restarts from $from"
    grep -q "Restarting the DEM from .*/$from/dem/state.bin" "$log" ||
        fail "the DEM did not restart from $from/dem/state.bin (see $log)"
    grep -q "Create mesh for time = $from\$" "$log" ||
        fail "OpenFOAM did not start at $from (see $log)"
    cmp "$full/$endTime/dem/state.bin" "$dir/$endTime/dem/state.bin" ||
        fail "$(basename "$dir"): the final checkpoints differ from the uninterrupted run's"
    cmp "$full/VTK/$last" "$dir/VTK/$last" ||
        fail "$(basename "$dir"): VTK/$last differs from the uninterrupted run's"
    cmp "$full/VTK/particles.pvd" "$dir/VTK/particles.pvd" ||
        fail "$(basename "$dir"): the .pvd differs from the uninterrupted run's"
    checkPvd "$dir/VTK/particles.pvd" "$endTime" > /dev/null
    echo "$(basename "$dir"): $damaged damaged, restarted from $from, final state equal to the uninterrupted run's"
}

# cut: the latest checkpoint cut in half
dir=$(restartCopy cut)
cutInHalf "$dir/0.3/dem/state.bin"
expectRestart "$dir" 0.3 0.25
grep -q "$dir/0.3/dem/state.bin: truncated checkpoint ([0-9]* bytes of the [0-9]* written)" "$dir/log.percolationFoam" ||
    fail "cut: the log does not name the truncated file with its lengths"

# two: and the one before with a bit flipped
dir=$(restartCopy two)
cutInHalf "$dir/0.3/dem/state.bin"
flipBit "$dir/0.25/dem/state.bin"
expectRestart "$dir" 0.3 0.2
grep -q "earlier checkpoint damaged too: $dir/0.25/dem/state.bin: damaged checkpoint (checksum" "$dir/log.percolationFoam" ||
    fail "two: the log does not name the bit-flipped 0.25/dem/state.bin"

# tmp: the write cut before the rename
dir=$(restartCopy tmp)
mv "$dir/0.3/dem/state.bin" "$dir/0.3/dem/state.bin.tmp"
cutInHalf "$dir/0.3/dem/state.bin.tmp"
expectRestart "$dir" 0.3 0.25

# empty: the write cut right after OpenFOAM created the folder
dir=$(restartCopy empty)
rm -rf "$dir/0.3"/*
expectRestart "$dir" 0.3 0.25

# first: the first write cut before its checkpoint (0.05 holds uniform/time
# only, no later folder): no checkpoint to restart from, so the run starts
# from its beginning (time 0), as the first run did
dir=$(restartCopy first)
for d in "$dir"/[0-9]*; do [ "$(basename "$d")" = 0.05 ] || rm -rf "$d"; done
rm -r "$dir/0.05/dem"
(cd "$dir" && . "$top/etc/openfoamEnv.sh" run && percolationFoam > log.percolationFoam 2>&1) ||
    fail "first: the run failed (see $dir/log.percolationFoam)"
grep -q "the run that wrote 0.05 was stopped in its first write. Starting from its beginning, time 0 " "$dir/log.percolationFoam" ||
    fail "first: $dir/log.percolationFoam does not say that it starts from the beginning"
grep -q "Create mesh for time = 0\$" "$dir/log.percolationFoam" || fail "first: OpenFOAM did not start at 0"
cmp "$full/$endTime/dem/state.bin" "$dir/$endTime/dem/state.bin" ||
    fail "first: the final checkpoints differ from the uninterrupted run's"
cmp "$full/VTK/particles.pvd" "$dir/VTK/particles.pvd" || fail "first: the .pvd differs from the uninterrupted run's"
echo "first: the first write cut: started from the beginning, final state equal to the uninterrupted run's"

# none: no intact checkpoint anywhere
dir=$(restartCopy none)
for f in "$dir"/[0-9]*/dem/state.bin; do cutInHalf "$f"; done
before="$(cd "$dir" && find . -type f | sort | xargs md5sum)"
(cd "$dir" && . "$top/etc/openfoamEnv.sh" run && percolationFoam > log.percolationFoam 2>&1) &&
    fail "none: the run went on although no checkpoint is intact"
log="$dir/log.percolationFoam"
grep -q "Cannot restart at time 0.3:" "$log" || fail "none: no 'Cannot restart at time 0.3' in $log"
grep -q "no earlier time folder holds an intact checkpoint" "$log" ||
    fail "none: $log does not say that no earlier checkpoint is intact"
grep -q "Nothing was changed or removed" "$log" || fail "none: $log does not say that nothing was changed"
grep -qi "remove\b.*to start afresh" "$log" && fail "none: $log advises removing a folder"
after="$(cd "$dir" && find . -type f ! -name log.percolationFoam | sort | xargs md5sum)"
[ "$before" = "$after" ] || fail "none: files changed although the run stopped"
echo "none: every checkpoint damaged: stopped, nothing changed"

# Gas on: startFrom startTime; startTime 0.16, its checkpoint cut
gasFull="$(copyCase "$here/../fixedBedErgun/case" "$base/gasFull")" || exit 1
editFile "$gasFull/system/controlDict" 's/^writePrecision  *10;/writePrecision  17;/'
editFile "$gasFull/system/controlDict" 's/^endTime  *0\.24;/endTime         0.16;/'
runCase "$top" "$gasFull"
gas="$base/gasCut"
rm -rf "$gas"
cp -r "$gasFull" "$gas"
mv "$gas/log.percolationFoam" "$gas/log.percolationFoam.first"
editFile "$gas/system/controlDict" 's/^startTime  *0;/startTime       0.16;/'
cutInHalf "$gas/0.16/dem/state.bin"
(cd "$gas" && . "$top/etc/openfoamEnv.sh" run && percolationFoam > log.percolationFoam 2>&1) ||
    fail "gas: the restart failed (see $gas/log.percolationFoam)"
log="$gas/log.percolationFoam"
grep -q "starting from time 0.12 instead of 0.16" "$log" || fail "gas: $log does not say that it restarts from 0.12"
grep -q "Create mesh for time = 0.12\$" "$log" || fail "gas: OpenFOAM did not start at 0.12 (see $log)"
grep -q "Restarting the DEM from .*/0.12/dem/state.bin" "$log" || fail "gas: the DEM did not restart from 0.12"
for f in U p; do
    fieldsAgree "$gasFull/0.16/$f" "$gas/0.16/$f" "gas: $f" || fail "gas: 0.16/$f differs from the uninterrupted run's"
done
cmp -s "$gasFull/0.16/voidfraction" "$gas/0.16/voidfraction" ||
    fail "gas: 0.16/voidfraction differs from the uninterrupted run's"

echo "PASS: damaged_checkpoint_restarts_from_the_previous_write ($base)"
