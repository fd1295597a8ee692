#!/bin/bash
#------------------------------------------------------------------------------
# Parallel test parallel_fixed_bed_gas_matches_serial_to_solver_tolerance
#
# Runs tests/coupled/fixedBedErgun/case (gas on: a frozen random packing of
# 5 mm spheres in a mesh of 4 x 4 x 12 cells, the inlet velocity stepping
# through six plateaus; see fixedBedErgun/run.sh) serially and on 2 ranks
# (decomposePar: two slabs of 6 cell layers, the bed across the boundary;
# mpirun -np 2 percolationFoam -parallel; reconstructPar). Each rank
# deposits the particles' volume and drag in its own cells and the
# per-particle sums are added over the ranks. Pass:
#   - the void fraction, reconstructed, equals the serial field in every
#     cell at every write time, as written (10 digits): the deposit does
#     not depend on the decomposition;
#   - the momentum exchange of the 2-rank run closes each gas step after the
#     sums over the ranks: |drag on the particles + source in the gas| below
#     1e-12 of the drag (couplingForces.dat, 17 digits);
#   - the pressure drop at the end of each plateau (steady) within 1e-6 of
#     the serial one; in every gas step within 1e-5 (the linear solvers
#     stop at relTol 0.01 inside a step, and their preconditioners differ
#     on two pieces, so the two runs agree to the solver tolerance, not to
#     round-off);
#   - the total drag on the particles within 1e-6 of the serial one at each
#     plateau end;
#   - each particle's drag, pressure-gradient force and external force in
#     the .vtp of each plateau end within 1e-5 of the largest (by id,
#     sameVectors.awk): the forces a rank computes for the particles with
#     points in its cells reach the rank that advances the particle and the
#     master that writes them.
#
# Twice on 2 ranks: the DEM divided among the ranks (simulation.parallel
# domains; the DEM's boxes cut at z = 0.050 m, the weighted median of the
# bed, the mesh at 0.06 m: the spheres between are advanced by a rank that
# has none of their points; the coupling reads the state gathered on every
# rank after each outer step), and
# replicated (every rank advances every particle: each force goes to the
# rank whose cells have no point of the particle).
#
#   fixedBedRanks.sh [runDir]     runDir: where the runs go (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/parallelFixedBed.XXXXXX")}"
mkdir -p "$base" || fail "cannot create $base"
caseDir="$top/tests/coupled/fixedBedErgun/case"

serial="$(copyCase "$caseDir" "$base/serial")" || exit 1

setParallelDem "$serial" domains
runRanks "$top" "$serial" 1
for mode in domains replicated; do
par="$(copyCase "$caseDir" "$base/np2$mode")" || exit 1
setParallelDem "$par" "$mode"
runRanks "$top" "$par" 2
grep -q "^Parallel: 2 ranks.*simulation.parallel $mode" "$par/log.percolationFoam" ||
    fail "$par/log.percolationFoam does not say it ran on 2 ranks with simulation.parallel $mode"
echo "== 2 ranks, the DEM $mode"

#--- void fraction: the reconstructed field is the serial one
n=0
for t in 0.04 0.08 0.12 0.16 0.2 0.24; do
    [ -f "$par/$t/voidfraction" ] || fail "no reconstructed $t/voidfraction in $par"
    diff <(fieldValues "$serial/$t/voidfraction") <(fieldValues "$par/$t/voidfraction") > /dev/null ||
        fail "the void fraction at $t on 2 ranks differs from the serial one"
    n=$((n + 1))
done
echo "void fraction: equal to the serial field in all $(fieldValues "$par/0.24/voidfraction" | wc -l) cells at $n write times"

#--- momentum exchange after the sums over the ranks
forceFile=postProcessing/couplingForces/0/couplingForces.dat
exchangeCloses "$par/$forceFile" 240 "momentum exchange on 2 ranks" || fail "drag on the particles and source in the gas differ on 2 ranks (see above)"

#--- pressure drop and drag against the serial run
dpFile=postProcessing/pressureDrop/0/pressureDrop.dat
paste <(grep -v '^#' "$serial/$dpFile") <(grep -v '^#' "$par/$dpFile") |
awk '
    function rel(a, b) { d = (a - b) / b; return d < 0 ? -d : d }
    {
        n++
        if ($1 != $9) { print "times differ: " $1 " and " $9; exit 1 }
        r = rel($12, $4); if (r > all) all = r
        t = $1 + 0
        if (t > 0 && (t / 0.04) - int(t / 0.04 + 0.5) < 1e-6 && (t / 0.04) - int(t / 0.04 + 0.5) > -1e-6) {
            m++; if (r > ends) ends = r
        }
    }
    END {
        printf "pressure drop, 2 ranks against serial: %d gas steps, largest relative difference %.3g (limit 1e-5); at the %d plateau ends %.3g (limit 1e-6)\n", n, all, m, ends
        exit (n >= 240 && m == 6 && all <= 1e-5 && ends <= 1e-6) ? 0 : 1
    }' || fail "the pressure drop on 2 ranks is off the serial one (see above)"
paste <(grep -v '^#' "$serial/$forceFile") <(grep -v '^#' "$par/$forceFile") |
awk '
    {
        t = $1 + 0; k = t / 0.04 - int(t / 0.04 + 0.5)
        if (t > 0 && k < 1e-6 && k > -1e-6) {
            m++; d = ($15 - $4) / $4; if (d < 0) d = -d; if (d > worst) worst = d
        }
    }
    END {
        printf "drag on the particles, 2 ranks against serial at the %d plateau ends: largest relative difference %.3g (limit 1e-6)\n", m, worst
        exit (m == 6 && worst <= 1e-6) ? 0 : 1
    }' || fail "the drag on the particles on 2 ranks is off the serial one (see above)"

#--- each particle's forces against the serial run's
n=0
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$serial/VTK/particles.pvd" | tail -n 6); do
    awk -v arrays="drag pressureGradientForce externalForce" -v limit=1e-5 \
        -f "$here/sameVectors.awk" "$par/VTK/$f" "$serial/VTK/$f" ||
        fail "the forces of the particles in VTK/$f on 2 ranks are off the serial ones (see above)"
    n=$((n + 1))
done
[ "$n" -eq 6 ] || fail "$n .vtp files compared, expected the 6 plateau ends"
done

echo "PASS: parallel_fixed_bed_gas_matches_serial_to_solver_tolerance ($base)"
