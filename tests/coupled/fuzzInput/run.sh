#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test fuzzed_input_ends_in_a_named_error_or_a_correct_run
#
# Mutates constant/demProperties and constant/particles of the small cases
# (cases/dropOnPlane, tests/coupled/*/case (feedHoldUp: the feed and hold-up
# keywords), the small percolation case of
# support.sh) many times, deterministically (FUZZ_SEED, default 1): deleted
# keywords, wrong types, values outside their documented range, nan/inf and
# numbers beyond a double, huge counts and ids, binary junk, truncated files,
# missing braces, parentheses and semicolons, duplicate particle ids, columns
# missing or added, particles outside the domain. Each mutation is run with
# percolationFoam -checkOnly (demProperties), or for two outer steps (the
# particles, which -checkOnly does not read, and a sample of the
# demProperties mutations -checkOnly accepted), under a timeout.
# Pass: every run ends with a FOAM FATAL (IO) ERROR naming the mutated file
# (and the keyword or a line) and a non-zero status, or ends normally; no
# signal, abort or hang, and no mutation that breaks a documented rule is
# accepted. fuzz.py prints the count of mutations and their outcome classes;
# the inputs and logs of failures are kept in runDir/failures/.
#
#   run.sh [runDir]     FUZZ_SEED, FUZZ_COUNT (demProperties mutations per
#                       case, default 100), FUZZ_PARTICLES (particles
#                       mutations per run case, default 40), FUZZ_RUNS
#                       (accepted ones run for two steps, default 20),
#                       FUZZ_JOBS (default 2)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
runDir="${1:-$(mktemp -d "${TMPDIR:-/tmp}/fuzzInput.XXXXXX")}"
rm -rf "$runDir"
mkdir -p "$runDir/cases" || fail "cannot create $runDir"
. "$top/etc/openfoamEnv.sh" run
unset FOAM_ABORT

# The base cases, each with its mesh; run: also run for two outer steps
copyCase "$top/cases/dropOnPlane" "$runDir/cases/dropOnPlane" > /dev/null || exit 1
for c in settlingSphere fixedBedErgun gasOffMatchesDem feedHoldUp; do
    copyCase "$here/../$c/case" "$runDir/cases/$c" > /dev/null || exit 1
done
smallPercolationCase "$top" "$runDir/cases/smallPercolation"
for c in "$runDir"/cases/*; do
    (cd "$c" && blockMesh > log.blockMesh 2>&1) || fail "blockMesh failed in $c"
done

python3 "$here/fuzz.py" --work "$runDir/work" --seed "${FUZZ_SEED:-1}" \
    --count "${FUZZ_COUNT:-100}" --particles "${FUZZ_PARTICLES:-40}" --runs "${FUZZ_RUNS:-20}" --jobs "${FUZZ_JOBS:-2}" --timeout "${FUZZ_TIMEOUT:-60}" \
    --cases dropOnPlane="$runDir/cases/dropOnPlane:run" \
            settlingSphere="$runDir/cases/settlingSphere:run" \
            gasOffMatchesDem="$runDir/cases/gasOffMatchesDem" \
            fixedBedErgun="$runDir/cases/fixedBedErgun" \
            feedHoldUp="$runDir/cases/feedHoldUp" \
            smallPercolation="$runDir/cases/smallPercolation" ||
    fail "fuzzed input: see the FAIL lines above"
echo "PASS"
