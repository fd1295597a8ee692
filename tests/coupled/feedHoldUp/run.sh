#!/bin/bash
#------------------------------------------------------------------------------
# Coupled test fed_spheres_hold_up_rate_times_height_over_terminal_velocity
#
# Runs tests/coupled/feedHoldUp/case (gas on: glass spheres d = 50 um fed at
# 500 per second at rest near the top of a closed box of still air, falling
# to an exit plane at z = 5 mm; the hold-up slab 10 mm <= z <= 40 mm) for
# 0.8 s and checks postProcessing/holdUp/0/holdUp.dat:
#   - nothing lost or made: balance = 0 in every row (present + exited =
#     fed, exactly), and present = fed - exited;
#   - the feed: fed = floor(500 t) in every row (0.01 s apart);
#   - the steady state: found (the log line "Hold-up: steady at time") once
#     the outflow has caught up, with the outflow rate of every later row
#     within 5 % of the feed rate;
#   - the hold-up at steady state: the mean of inBed over the steady rows
#     against rate x (zTop - zBottom) / v_t, with v_t the terminal velocity
#     of the singleSphere law (Schiller-Naumann), solved here by bisection
#     of 3 pi mu d v (1 + 0.15 Re^0.687) = (rho_p - rho) V_p g: within 5 %
#     (the spheres are at v_t within the slab: their relaxation time is
#     19 ms and they fall 10 mm before it; the count of about 87 moves by
#     1-3 from row to row); every sphere in the slab moving (static 0);
#   - the profiles and fluxes against holdUp.dat (the case's cylinder about
#     the box, which no sphere reaches, is their column): in every block of
#     heightProfile.dat and radialProfile.dat the bins add up to the
#     spheres at rest and moving in the bed, and to their masses, and each
#     bin's kg/m3 times its volume is its mass (1e-9); the flux per m2 of
#     section times the section and the interval is the net mass of a row
#     through each plane; in planeFlux.dat the net
#     downward crossings summed over the rows are, through the bed's
#     bottom, the exited spheres and those below the bed at the end (the
#     mass likewise, 1e-9), through its top the fed less those above it;
#   - the residence times: a row of residenceByParticle.dat for every exit,
#     each with the time of exits.dat and the feed time of fed.dat for its
#     id; the last row of residence.dat counts them all, with their mean;
#     the mean against the fall time from rest of a sphere from the middle
#     of the feed box to the exit plane with the singleSphere law (within
#     5 %, as the hold-up);
#   - a restart at 0.4 s continues the feed exactly: at 0.8 s the same fed
#     count, balance 0 in every row after the restart; fed.dat,
#     residenceByParticle.dat, residence.dat, planeFlux.dat,
#     heightProfile.dat and radialProfile.dat as the uninterrupted run's
#     (every number within 1e-9 relative).
#
#   run.sh [runDir]     runDir: where the runs go (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/feedHoldUp.XXXXXX")}"
mkdir -p "$base" || fail "cannot create $base"

full="$(copyCase "$here/case" "$base/full")" || exit 1
runCase "$top" "$full"
file="$full/postProcessing/holdUp/0/holdUp.dat"
[ -f "$file" ] || fail "no $file"

entry() { (cd "$full" && . "$top/etc/openfoamEnv.sh" run && foamDictionary -entry "$1" -value constant/demProperties 2>/dev/null); }
rate=$(entry feed/rate)
zBottom=$(entry holdUp/zBottom)
zTop=$(entry holdUp/zTop)
rho=$(entry gasCoeffs/density)
mu=$(entry gasCoeffs/viscosity)
rhoP=$(entry materials/glass/density)
d=$(entry groups/sphere/diameter)
g=$(entry simulation/gravity | tr -d '()' | awk '{print -$3}')
for v in rate zBottom zTop rho mu rhoP d g; do
    [ -n "${!v}" ] || fail "cannot read $v from the case (foamDictionary)"
done

#--- balance and feed count, every row
awk -v rate="$rate" '
    !/^#/ {
        n++
        t = $1; fed = $2; present = $3; exited = $9; balance = $10
        due = int(rate * t + 1e-6)
        if (balance != 0) { printf "t = %s: balance %s\n", t, balance; bad = 1 }
        if (present != fed - exited) { printf "t = %s: present %s, fed - exited %s\n", t, present, fed - exited; bad = 1 }
        if (fed != due) { printf "t = %s: fed %s, floor(rate t) = %s\n", t, fed, due; bad = 1 }
        last = fed
    }
    END {
        printf "%d rows: balance 0, present = fed - exited and fed = floor(%s t) in every row (%d fed by the end)\n", n, rate, last
        exit (n >= 80 && !bad) ? 0 : 1
    }' "$file" || fail "particles lost or made, or the feed off its rate (see above)"

#--- steady state and the hold-up against the terminal velocity
grep -q "^Hold-up: steady at time" "$full/log.percolationFoam" ||
    fail "the log does not report the steady state"
awk -v rate="$rate" -v L="$(awk -v a="$zTop" -v b="$zBottom" 'BEGIN { print a - b }')" \
    -v rho="$rho" -v mu="$mu" -v rhoP="$rhoP" -v d="$d" -v g="$g" '
    function drag(v,   re) { re = rho * d * v / mu; return 3 * pi * mu * d * v * (1 + 0.15 * re^0.687) }
    BEGIN { pi = atan2(0, -1) }
    !/^#/ && $18 == 1 {
        n++; s += $4; if ($5 != 0) staticBad = 1
        r = ($17 - rate) / rate; if (r < 0) r = -r; if (r > worst) worst = r
    }
    END {
        w = (rhoP - rho) * pi * d^3 / 6 * g
        lo = 1e-9; hi = 100
        for (i = 0; i < 200; i++) { mid = 0.5 * (lo + hi); if (drag(mid) < w) lo = mid; else hi = mid }
        vt = 0.5 * (lo + hi)
        expect = rate * L / vt
        mean = n > 0 ? s / n : 0
        err = (mean - expect) / expect
        printf "steady rows %d: outflow within %.2f%% of the feed (limit 5%%); in the slab %.2f spheres, rate x L / v_t = %g x %g / %.5f = %.2f, error %+.2f%% (limit 5%%)\n", n, 100 * worst, mean, rate, L, vt, expect, 100 * err
        exit (n >= 10 && worst <= 0.05 && err <= 0.05 && err >= -0.05 && !staticBad) ? 0 : 1
    }' "$file" || fail "the steady hold-up is off rate x height / terminal velocity, or the outflow off the feed (see above)"

#--- the profiles and the plane fluxes against holdUp.dat
dir="$full/postProcessing/holdUp/0"
for f in heightProfile.dat radialProfile.dat planeFlux.dat fed.dat residenceByParticle.dat residence.dat; do
    [ -f "$dir/$f" ] || fail "no $dir/$f"
done
R=$(entry walls/column/radius)
[ -n "$R" ] || fail "cannot read walls/column/radius from the case (foamDictionary)"
# profileAgrees kind FILE: every block adds up to the bed's counts and
# masses of holdUp.dat, and kg/m3 x the bin's volume (slab: pi R^2 dz;
# annulus: pi (r1^2 - r0^2) (zTop - zBottom)) is the bin's mass
profileAgrees()
{
    awk -v kind="$1" -v R="$R" -v H="$(awk -v a="$zTop" -v b="$zBottom" 'BEGIN { print a - b }')" '
     BEGIN { pi = atan2(0, -1) }
     FNR == 1 { file++ }
     /^#/ || NF == 0 { next }
     file == 1 { atRest[$1] = $5; moving[$1] = $6; mAtRest[$1] = $12; mMoving[$1] = $13; next }
     function off(a, b) { return (a - b > 1e-9 * (a + b) || b - a > 1e-9 * (a + b)) }
     {
         n[$1] += $5; m[$1] += $6; ma[$1] += $7; mm[$1] += $8
         V = kind == "height" ? pi * R * R * ($4 - $3) : pi * ($4 * $4 - $3 * $3) * H
         if (off($9 * V, $7) || off($10 * V, $8)) { printf "t = %s, bin %s: %s, %s kg/m3 x %g m3 against %s, %s kg\n", $1, $2, $9, $10, V, $7, $8; bad = 1 }
     }
     END {
         for (t in n) {
             blocks++
             if (!(t in atRest)) { printf "profile at t = %s: no row of holdUp.dat\n", t; bad = 1; continue }
             if (n[t] != atRest[t] || m[t] != moving[t] || off(ma[t], mAtRest[t]) || off(mm[t], mMoving[t])) {
                 printf "t = %s: bins %d at rest, %d moving (%g, %g kg); holdUp.dat %d, %d (%g, %g kg)\n", t, n[t], m[t], ma[t], mm[t], atRest[t], moving[t], mAtRest[t], mMoving[t]
                 bad = 1
             }
         }
         printf "%sProfile.dat: %d blocks, each adding up to the bed of holdUp.dat, kg/m3 x volume = kg in every bin\n", kind, blocks
         exit (blocks >= 80 && !bad) ? 0 : 1
     }' "$file" "$dir/$1Profile.dat"
}
profileAgrees height || fail "the height profile does not add up to the bed's totals (see above)"
profileAgrees radial || fail "the radial profile does not add up to the bed's totals (see above)"
# the flux per m2 of the column's section: flux x pi R^2 x interval is the
# net mass down of the row, for every plane
awk -v A="$(awk -v R="$R" 'BEGIN { printf "%.17g", atan2(0, -1) * R * R }')" '
    /^#/ || NF == 0 { next }
    { for (c = 3; c + 4 <= NF; c += 5) { net = $(c + 2) - $(c + 3); x = $(c + 4) * A * $2 - net; if (x < 0) x = -x
          if (x > 1e-9 * ($(c + 2) + $(c + 3))) { printf "t = %s: flux %s x %g m2 x %s s against %g kg\n", $1, $(c + 4), A, $2, net; bad = 1 } } }
    END { if (!bad) print "planeFlux.dat: flux x section x interval = the net mass down of every row and plane"; exit bad ? 1 : 0 }' "$dir/planeFlux.dat" ||
    fail "the flux per m2 of section does not give the net mass through a plane (see above)"
# planes: zTop, middle, zBottom (the default); columns per plane k (1-3):
# down up massDown massUp flux from 3 + 5 (k - 1)
awk 'FNR == 1 { file++ }
     /^#/ || NF == 0 { next }
     file == 1 { fed = $2; above = $7; below = $8; exited = $9; if ($4 > 0) m1 = $11 / $4; next }
     { rows++; for (k = 1; k <= 3; k++) { c = 3 + 5 * (k - 1); net[k] += $c - $(c + 1); netMass[k] += $(c + 2) - $(c + 3) } }
     END {
         outOfBed = exited + below
         e = netMass[3] - outOfBed * m1; if (e < 0) e = -e
         printf "planeFlux.dat: %d rows; net down through the bottom %d (exited %d + below %d), %.10g kg (%.10g kg); through the top %d (fed %d - above %d)\n", rows, net[3], exited, below, netMass[3], outOfBed * m1, net[1], fed, above
         exit (rows >= 80 && net[3] == outOfBed && e <= 1e-9 * netMass[3] && net[1] == fed - above) ? 0 : 1
     }' "$file" "$dir/planeFlux.dat" ||
    fail "the crossings of the bed's bottom or top do not add up to the exited and fed spheres (see above)"

#--- the residence times: every exit, with its feed and exit times
exitsFile="$full/postProcessing/exits/0/exits.dat"
awk 'FNR == 1 { file++ }
     /^#/ || NF == 0 { next }
     file == 1 { exitAt[$1] = $3; exits++; next }
     file == 2 { fedAt[$2] = $1; next }
     file == 3 {
         rows++; sum += $4
         if (!($1 in exitAt) || $3 != exitAt[$1]) { printf "id %s: exited at %s, exits.dat %s\n", $1, $3, exitAt[$1]; bad = 1 }
         if (!($1 in fedAt) || $2 != fedAt[$1]) { printf "id %s: fed at %s, fed.dat %s\n", $1, $2, fedAt[$1]; bad = 1 }
         d = $4 - ($3 - $2); if (d < 0) d = -d; if (d > 1e-9) { printf "id %s: residence %s\n", $1, $4; bad = 1 }
         next
     }
     { passed = $2; unknown = $3; mean = $4 }
     END {
         m = rows > 0 ? sum / rows : 0
         d = mean - m; if (d < 0) d = -d
         printf "residenceByParticle.dat: %d rows for %d exits; residence.dat at the end: %d passed, %d unknown, mean %.6g s (the rows: %.6g s)\n", rows, exits, passed, unknown, mean, m
         exit (rows == exits && rows > 100 && passed == rows && unknown == 0 && d <= 1e-9 * m && !bad) ? 0 : 1
     }' "$exitsFile" "$dir/fed.dat" "$dir/residenceByParticle.dat" "$dir/residence.dat" ||
    fail "the residence times do not pair every exit with its feed (see above)"
boxMin=$(entry feed/region/boxMin | tr -d '()' | awk '{print $3}')
boxMax=$(entry feed/region/boxMax | tr -d '()' | awk '{print $3}')
exitZ=$(entry exit/point | tr -d '()' | awk '{print $3}')
awk -v z0="$(awk -v a="$boxMin" -v b="$boxMax" 'BEGIN { print 0.5 * (a + b) }')" -v zExit="$exitZ" \
    -v rho="$rho" -v mu="$mu" -v rhoP="$rhoP" -v d="$d" -v g="$g" '
    function drag(v,   re) { re = rho * d * v / mu; return 3 * pi * mu * d * v * (1 + 0.15 * re^0.687) }
    BEGIN { pi = atan2(0, -1) }
    !/^#/ { mean = $4 }
    END {
        V = pi * d^3 / 6; w = (rhoP - rho) * V * g; m = rhoP * V
        # the fall from rest, velocity Verlet-like midpoint steps of 1 us
        z = z0; v = 0; t = 0; h = 1e-6
        while (z > zExit) { a1 = (w - drag(v)) / m; vh = v + 0.5 * h * a1; z -= h * vh; v = vh + 0.5 * h * (w - drag(vh)) / m; t += h }
        err = (mean - t) / t
        printf "mean residence %.5f s against the fall from rest of %.4f m to the exit, %.5f s: error %+.2f%% (limit 5%%)\n", mean, z0 - zExit, t, 100 * err
        exit (err <= 0.05 && err >= -0.05) ? 0 : 1
    }' "$dir/residence.dat" ||
    fail "the mean residence time is off the fall time of a sphere from the feed to the exit (see above)"

#--- a restart continues the feed exactly
restarted="$base/restarted"
stoppedRunCopy "$full" "$restarted" 0.4
(cd "$restarted" && . "$top/etc/openfoamEnv.sh" run &&
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null) ||
    fail "cannot set startFrom latestTime in $restarted"
runSolver "$top" "$restarted"
awk '!/^#/ && $1 + 0 > 0.4 + 1e-9 { n++; if ($10 != 0) bad = 1; fed = $2 }
     END { print n, fed, bad + 0 }' "$restarted/postProcessing/holdUp/0/holdUp.dat" |
{
    read -r n fed bad
    expectFed=$(awk '!/^#/ { f = $2 } END { print f }' "$file")
    echo "restarted at 0.4 s: $n rows after the restart, fed $fed by the end (uninterrupted: $expectFed), balance 0: $([ "$bad" = 0 ] && echo yes || echo no)"
    [ "${n:-0}" -ge 40 ] && [ "$fed" = "$expectFed" ] && [ "$bad" = 0 ]
} || fail "the restarted run did not continue the feed exactly"
for f in fed.dat residenceByParticle.dat residence.dat planeFlux.dat heightProfile.dat radialProfile.dat; do
    paste -d '|' "$dir/$f" "$restarted/postProcessing/holdUp/0/$f" |
    awk -F '|' -v f="$f" '
        { n++; na = split($1, a, " "); nb = split($2, b, " ")
          if (na != nb) { printf "%s line %d: %s | %s\n", f, n, $1, $2; bad = 1; next }
          for (i = 1; i <= na; i++) if (a[i] != b[i]) {
              x = a[i] - b[i]; if (x < 0) x = -x; s = (a[i] < 0 ? -a[i] : a[i]) + (b[i] < 0 ? -b[i] : b[i])
              if (a[i] !~ /^-?[0-9.e+-]+$/ || x > 1e-9 * s) { printf "%s line %d: %s | %s\n", f, n, $1, $2; bad = 1; next }
          } }
        END { exit (n > 1 && !bad) ? 0 : 1 }' || fail "$f of the restarted run differs from the uninterrupted run's"
    [ "$(wc -l < "$dir/$f")" = "$(wc -l < "$restarted/postProcessing/holdUp/0/$f")" ] ||
        fail "$f of the restarted run has another number of lines"
done
echo "restarted at 0.4 s: fed.dat, residenceByParticle.dat, residence.dat, planeFlux.dat, heightProfile.dat and radialProfile.dat as the uninterrupted run's"

echo "PASS: fed_spheres_hold_up_rate_times_height_over_terminal_velocity ($base)"
