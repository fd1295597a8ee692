# awk -v arrays="drag externalForce" -v limit=1e-5 -f sameVectors.awk a.vtp b.vtp:
# the vector arrays named (3 components a particle) of two .vtp files
# (ASCII, as percolationFoam writes them), matched by particle id; prints,
# for each array, the particles with a nonzero vector in b, the largest
# |a - b| and that over the largest |b| of the array. Fails (status 1) when
# the sets of ids differ, an array is missing or zero everywhere in b, or a
# largest difference is over limit times the largest |b|.
function load(file, V, names,    line, mode, a, i, k, n, ids, val) {
    mode = ""; n = 0
    while ((getline line < file) > 0) {
        if (line ~ /<DataArray/) {
            mode = ""
            if (line ~ /Name="id"/) mode = "id"
            for (k in names) if (line ~ ("Name=\"" names[k] "\"")) mode = names[k]
            continue
        }
        if (line ~ /<\/DataArray>/) { mode = ""; continue }
        if (mode == "") continue
        split(line, a, " ")
        for (i = 1; i in a; ++i) val[mode, cnt[mode]++] = a[i]
    }
    close(file)
    n = cnt["id"]
    for (i = 0; i < n; ++i) ids[i] = val["id", i]
    for (k in names) {
        if (cnt[names[k]] != 3 * n) { printf "%s: %d values for %d particles in %s\n", names[k], cnt[names[k]], n, file; exit 1 }
        for (i = 0; i < n; ++i)
            for (c = 0; c < 3; ++c) V[names[k], ids[i], c] = val[names[k], 3 * i + c]
    }
    for (i = 0; i < n; ++i) present[file, ids[i]] = 1
    delete cnt
    return n
}
BEGIN {
    split(arrays, names, " ")
    na = load(ARGV[1], A, names)
    nb = load(ARGV[2], B, names)
    if (na == 0 || na != nb) { printf "%d particles against %d\n", na, nb; exit 1 }
    for (key in present) {
        split(key, kk, SUBSEP)
        if (kk[1] == ARGV[1] && !((ARGV[2], kk[2]) in present)) { printf "particle %s missing\n", kk[2]; exit 1 }
    }
    for (k in names) {
        name = names[k]; worst = 0; big = 0; nonzero = 0
        for (key in present) {
            split(key, kk, SUBSEP)
            if (kk[1] != ARGV[2]) continue
            id = kk[2]; d2 = 0; b2 = 0
            for (c = 0; c < 3; ++c) {
                d = A[name, id, c] - B[name, id, c]; d2 += d * d
                b2 += B[name, id, c] * B[name, id, c]
            }
            if (b2 > 0) nonzero++
            if (sqrt(d2) > worst) worst = sqrt(d2)
            if (sqrt(b2) > big) big = sqrt(b2)
        }
        rel = big > 0 ? worst / big : 0
        printf "%s: %d particles, %d nonzero, largest difference %.3g N, %.3g of the largest (%.3g N; limit %g)\n", name, na, nonzero, worst, rel, big, limit
        if (nonzero == 0 || rel > limit) bad = 1
    }
    exit bad
}
