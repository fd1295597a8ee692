#!/bin/bash
#------------------------------------------------------------------------------
# Part 1 of the coupling-accuracy study (sourced by Allrun): the fixed bed of
# tests/coupled/fixedBedErgun/case against Ergun, on gas cells of 1 to 4 D,
# for the divided void fraction (divisions 5) and the centre method
# (divisions 1).
#
# The test's case is copied and widened so that every cell size fits the
# mesh exactly: a square column W = 60 mm = 12 D (D = 5 mm; 12, 8, 6, 4, 3
# cells across for 1, 1.5, 2, 3, 4 D), walls 1 D outside the mesh as in the
# test (the ordered wall layer stays outside), the sieve at z = 60 mm, the
# bed trimmed at 60 mm + H, the mesh from 0 to 120 mm + H (cells cubic),
# for two bed depths H: 12 D (the test's; 3200 spheres poured) and 24 D
# (6400), so that on cells of 3-4 D the slab is also seen away from the
# cells that hold the bed's ends. The settling is DEM only (the gas starts
# after the preparation), so the same seed gives the same packing on every
# mesh. The inlet velocity steps through the test's six plateaus (0.05 to
# 1.5 m/s, 0.04 s each, fields written at the end of each).
#
# Ergun error at a plateau: the pressure gradient between the planes
# z = 60 mm + H/4 and 60 mm + 3H/4 (75 and 105 mm for H = 12 D; 90 and
# 150 mm for 24 D; the
# pressure at a plane interpolated linearly between the centres of the cell
# layers around it, the layer means over the whole cross-section, the gas
# head removed), against Ergun's law at the void fraction of that slab.
# Two void fractions:
#   eps_ref: the slab's void fraction from the divided method (divisions 5)
#            on the 1 D mesh, whose layer faces fall on 75 and 105 mm: every
#            lattice point is counted once, so it is the packing's, not the
#            mesh's (the same on the 1.5 and 3 D meshes, whose faces also
#            fall there: Allrun prints the check). The error against it is
#            "the" Ergun error of the coupled model.
#   eps_mesh: the slab's mean of the run's own voidfraction field (layers
#            cut by the planes counted by the part inside): the error
#            against it is the test's (how well the solver turns the
#            void fraction it has into a pressure drop).
#------------------------------------------------------------------------------

bedCase="$top/tests/coupled/fixedBedErgun/case"
bedCellSizes="${COUPLINGACCURACY_BED_CELLS:-1 1.5 2 3 4}"     # in D
bedDivisions="${COUPLINGACCURACY_BED_DIVISIONS:-5 1}"
bedSeeds="${COUPLINGACCURACY_BED_SEEDS:-1 2 3}"
bedD=0.005
bedW=0.06
bedDepths="${COUPLINGACCURACY_BED_DEPTHS:-12 24}"             # bed depths in D

# bedGeometry depth: the variables of a bed of depth x D (12: the test's)
bedGeometry()
{
    bedDepth="$1"
    eval "$(awk -v n="$1" -v D="$bedD" 'BEGIN {
        H = n * D
        printf "bedTrim=%.4g; bedHeight=%.4g; bedZa=%.4g; bedZb=%.4g; ", 0.06 + H, 0.12 + H, 0.06 + H / 4, 0.06 + 3 * H / 4
        printf "bedCount=%d; bedRegionTop=%.4g; bedDomainTop=%.4g\n", 3200 * n / 12, 0.0625 + 0.22 * n / 12, 0.15 + 0.2 * n / 12 }')"
}
bedGeometry 12
bedTimes="0.04 0.08 0.12 0.16 0.2 0.24"

# edit file sed-expression: apply, fail if nothing changed
edit()
{
    local file="$1" expr="$2"
    cp "$file" "$file.orig"
    sed -i -e "$expr" "$file"
    if cmp -s "$file" "$file.orig"; then
        echo "editing $file with '$expr' changed nothing" >&2
        rm -f "$file.orig"
        return 1
    fi
    rm -f "$file.orig"
}

# bedDir h divisions seed [couplingInterval]: of the bed of depth bedDepth
bedDir()
{
    local depth=""
    [ "$bedDepth" = 12 ] || depth="_H$bedDepth"
    echo "runs/bed/h$1_div$2_seed$3${4:+_ci$4}$depth"
}

# setUpBed dir h divisions seed [couplingInterval]
setUpBed()
{
    local dir="$1" h="$2" div="$3" seed="$4" ci="${5:-}"
    local n m dict="$1/constant/demProperties"
    n=$(awk -v w="$bedW" -v h="$h" -v D="$bedD" 'BEGIN { printf "%d", w / (h * D) + 0.5 }')
    m=$(awk -v z="$bedHeight" -v h="$h" -v D="$bedD" 'BEGIN { printf "%d", z / (h * D) + 0.5 }')
    rm -rf "$dir"
    mkdir -p "$dir"
    cp -r "$bedCase"/0 "$bedCase"/constant "$bedCase"/system "$dir/" || return 1
    rm -rf "$dir/constant/polyMesh"
    edit "$dir/system/blockMeshDict" "s/0\.04/$bedW/g; s/0\.12/$bedHeight/g; s/(4 4 12)/($n $n $m)/" &&
    sed -i "s/^\( *divisions  *\)[0-9]*;/\1$div;/" "$dict" &&
    grep -q "^ *divisions  *$div;" "$dict" &&
    edit "$dict" "s/^\( *count  *\)1500;/\1$bedCount;/" &&
    edit "$dict" "s/(-0.0025 -0.0025 0.0225)/(-0.0025 -0.0025 0.0625)/" &&
    edit "$dict" "s/(0.0425 0.0425 0.22)/(0.0625 0.0625 $bedRegionTop)/" &&
    edit "$dict" "s/^\( *above  *\)0.08;/\1$bedTrim;/" &&
    edit "$dict" "s/^\( *maxTime  *\)1;/\11.5;/" &&
    sed -i "0,/^\( *seed  *\)1;/s//\1$seed;/" "$dict" &&
    grep -q "^ *seed  *$seed;" "$dict" &&
    edit "$dict" "s/(0.012 0.012 0.052)/(0.012 0.012 0.092)/; s/(0.018 0.018 0.058)/(0.018 0.018 0.098)/" &&
    edit "$dict" "s/(0.05 0.05 0.25)/(0.07 0.07 $bedDomainTop)/" &&
    edit "$dict" "s/point (0.045 0 0)/point (0.065 0 0)/; s/point (0 0.045 0)/point (0 0.065 0)/" &&
    edit "$dict" "s/point (0 0 0.02)/point (0 0 0.06)/" || return 1
    if [ -n "$ci" ]; then
        sed -i "s/^\( *couplingInterval  *\)[0-9]*;/\1$ci;/" "$dict" &&
        grep -q "^ *couplingInterval  *$ci;" "$dict" || return 1
    fi
    echo "$n $m" > "$dir/meshCells"
}

# fieldValues file: the values of the internalField list, one a line
fieldValues()
{
    awk '/^internalField/ { getline; getline; inside = 1; next }
         inside && /^\)/ { exit }
         inside { print }' "$1"
}

# bedSlab dir t: "U0 eps_mesh dp/L" at the plateau ending at t
bedSlab()
{
    local dir="$1" t="$2" n m u0
    read -r n m < "$dir/meshCells"
    u0=$(awk -v t="$t" '!/^#/ && $1 + 0 > t - 1e-9 && $1 + 0 < t + 1e-9 { print $6 }' \
         "$dir/postProcessing/pressureDrop/0/pressureDrop.dat")
    paste <(fieldValues "$dir/$t/p") <(fieldValues "$dir/$t/voidfraction") |
    awk -v n="$n" -v m="$m" -v Z="$bedHeight" -v za="$bedZa" -v zb="$bedZb" -v u0="$u0" -v g=9.81 -v rho=1.2 '
        { k = int((NR - 1) / (n * n)); P[k] += $1 / (n * n); E[k] += $2 / (n * n); c++ }
        # pAt(z): linear between the layer centres around z
        function pAt(z,   x, k) {
            x = z / h - 0.5; k = int(x)
            return P[k] + (x - k) * (P[k + 1] - P[k])
        }
        END {
            if (c != n * n * m) { print "expected " n * n * m " cells, got " c > "/dev/stderr"; exit 1 }
            h = Z / m
            # the slab mean of the piecewise constant layer void fraction
            s = 0
            for (k = 0; k < m; k++) {
                lo = k * h; hi = lo + h
                if (lo < za) lo = za
                if (hi > zb) hi = zb
                if (hi > lo) s += E[k] * (hi - lo)
            }
            L = zb - za
            printf "%s %.6f %.6g\n", u0, s / L, rho * ((pAt(za) - pAt(zb)) - g * L) / L
        }'
}

runBed()
{
    local todo=() h div seed dir depth
    for depth in $bedDepths; do
        bedGeometry "$depth"
        for seed in $bedSeeds; do
            for h in $bedCellSizes; do
                for div in $bedDivisions; do
                    dir=$(bedDir "$h" "$div" "$seed")
                    ended "$dir" && { echo "$dir: already run"; continue; }
                    setUpBed "$dir" "$h" "$div" "$seed" || return 1
                    todo+=("$dir")
                done
            done
        done
    done
    bedGeometry 12
    # couplingInterval on the 2 D mesh (the bed is frozen: it should not matter)
    for ci in 50 100; do
        dir=$(bedDir 2 5 1 "$ci")
        ended "$dir" && { echo "$dir: already run"; continue; }
        setUpBed "$dir" 2 5 1 "$ci" || return 1
        todo+=("$dir")
    done
    [ "${#todo[@]}" -eq 0 ] || runAll "${todo[@]}"
}

# tableBed: postProcessing/bed/table.dat, one row per run and plateau
tableBed()
{
    local out=postProcessing/bed h div seed dir ref t epsRef depth
    mkdir -p "$out"
    {
        echo "# Fixed bed against Ergun (cases/couplingAccuracy, fixedBed.sh): pressure gradient"
        echo "# between z = 0.06 m + H/4 and 0.06 m + 3H/4 (H the bed depth) against Ergun at the slab's"
        echo "# void fraction; eps_ref from the divided method on the 1 D mesh of the same seed and"
        echo "# depth, eps_mesh the run's own"
        echo "# 1:h[D] 2:divisions 3:seed 4:U0[m/s] 5:eps_ref 6:eps_mesh 7:dpL[Pa/m] 8:ergunRef[Pa/m] 9:errRef[%] 10:errMesh[%] 11:wallTime[s] 12:cpuTime[s] 13:depth[D]"
        for depth in $bedDepths; do
            bedGeometry "$depth"
            for seed in $bedSeeds; do
                ref=$(bedDir 1 5 "$seed")
                for h in $bedCellSizes; do
                    for div in $bedDivisions; do
                        dir=$(bedDir "$h" "$div" "$seed")
                        ended "$dir" || continue
                        for t in $bedTimes; do
                            epsRef=nan
                            ended "$ref" && epsRef=$(bedSlab "$ref" "$t" | awk '{ print $2 }')
                            bedSlab "$dir" "$t" | awk -v h="$h" -v div="$div" -v seed="$seed" -v depth="$depth" \
                                -v er="$epsRef" -v D="$bedD" -v w="$(cat "$dir/wallTime") $(awk '/^ExecutionTime/ { t = $3 } END { print t }' "$dir/log.percolationFoam")" '
                                function ergun(e, u) {
                                    return 150 * 1.8e-5 * (1 - e)^2 * u / (e^3 * D^2) + 1.75 * 1.2 * (1 - e) * u^2 / (e^3 * D)
                                }
                                {
                                    if (er == "nan") er = $2
                                    r = ergun(er, $1); q = ergun($2, $1)
                                    printf "%s %s %s %s %.5f %.5f %.2f %.2f %+.2f %+.2f %s %s\n", h, div, seed, $1, er, $2, $3, r,
                                        100 * ($3 - r) / r, 100 * ($3 - q) / q, w, depth
                                }'
                        done
                    done
                done
            done
        done
    } > "$out/table.dat"
    bedGeometry 12
    # over the seeds: mean and sample sd, per cell size, method and U0
    awk '
        /^#/ { next }
        { k = $13 " " $1 " " $2 " " $4; if (!(k in n)) order[++m] = k
          n[k]++; a[k] += $9; aa[k] += $9^2; b[k] += $10; bb[k] += $10^2; e[k] += $6; w[k] += $12 }
        function sd(s, ss, n) { return (n > 1) ? sqrt((ss - s^2 / n) / (n - 1) > 0 ? (ss - s^2 / n) / (n - 1) : 0) : 0 }
        END {
            print "# Fixed bed against Ergun, over the packings (seeds): mean and sample sd"
            print "# 1:depth[D] 2:h[D] 3:divisions 4:U0[m/s] 5:nSeeds 6:errRef[%] 7:errRef_sd 8:errMesh[%] 9:errMesh_sd 10:eps_mesh 11:cpuTime[s]"
            for (i = 1; i <= m; i++) { k = order[i]
                printf "%s %d %+.2f %.2f %+.2f %.2f %.4f %.1f\n", k, n[k], a[k] / n[k], sd(a[k], aa[k], n[k]),
                    b[k] / n[k], sd(b[k], bb[k], n[k]), e[k] / n[k], w[k] / n[k] }
        }' "$out/table.dat" > "$out/summary.dat"
    # the frozen bed and the coupling interval: the pressure drops of the
    # runs with 20 (the default of the test), 50 and 100 DEM steps per gas step (below 19 the DEM step, deltaT/N, exceeds the settling step 0.2 t_R = 5.4e-5 s and the settling takes it: another packing; N = 1 overlaps and stops)
    {
        echo "# Fixed bed, 2 D cells, divisions 5, seed 1: largest |difference| of the pressure"
        echo "# drop (postProcessing/pressureDrop, column 4) from couplingInterval 20, over all gas steps"
        echo "# couplingInterval maxAbsDiff[Pa] wallTime[s]"
        for ci in 50 100; do
            dir=$(bedDir 2 5 1 "$ci")
            ended "$dir" && ended "$(bedDir 2 5 1)" || continue
            paste <(grep -v '^#' "$(bedDir 2 5 1)/postProcessing/pressureDrop/0/pressureDrop.dat") \
                  <(grep -v '^#' "$dir/postProcessing/pressureDrop/0/pressureDrop.dat") |
            awk -v ci="$ci" -v w="$(cat "$dir/wallTime")" -v nc="$(awk '!/^#/' "$dir/postProcessing/pressureDrop/0/pressureDrop.dat" | head -1 | wc -w)" '
                { d = $4 - $(nc + 4); if (d < 0) d = -d; if (d > m) m = d }
                END { printf "%s %.3g %s\n", ci, m, w }'
        done
    } > "$out/couplingInterval.dat"
    # the check that eps_ref is the packing's: the divided slab eps on the
    # meshes whose faces fall on the planes
    echo "divided eps of the slab on the 1, 1.5, 3 D meshes (must agree):"
    awk '!/^#/ && $2 == 5 && $4 == 0.05 && ($1 == 1 || $1 == 1.5 || $1 == 3) { print "  depth " $13 " D, h " $1 " D, seed " $3 ": " $6 }' "$out/table.dat"
    column -t "$out/summary.dat" | sed 's/^/  /'
    cat "$out/couplingInterval.dat"
}
