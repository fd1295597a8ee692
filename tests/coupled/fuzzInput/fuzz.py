#!/usr/bin/env python3
"""Fuzzed input of percolationFoam (tests/coupled/fuzzInput/run.sh).

Mutates constant/demProperties and constant/particles of small cases, one
mutation at a time, deterministically (--seed), and runs percolationFoam on
each: -checkOnly for demProperties, a run of two outer steps for the
particles (which -checkOnly does not read) and for a sample of the
demProperties mutations that -checkOnly accepted. Each run gets a timeout.

Outcome classes of a run:
  error     non-zero status and a FOAM FATAL (IO) ERROR that names the
            mutated file and, where the mutation was at a keyword, the
            keyword or a line
  runError  (runs) non-zero status and a FOAM FATAL ERROR of the DEM run
            after the input was read (no particles to simulate, a guard:
            particle left the domain, overlap), named by its cause
  accepted  status 0, the log ends with End, and the mutation was not
            known to be invalid
  unnamed   a FOAM FATAL error that does not name the file (or the keyword
            or a line)                                            -> failure
  known     accepted although invalid: a ';' left out inside the insertion
            list, which OpenFOAM's parse of a list of dictionaries only
            warns about (not fixed; docs/reliability.md)
  silent    accepted although the mutation made the input invalid by the
            documented rules (demProperties.example)              -> failure
  crash     killed by a signal, or a non-zero status without a FOAM FATAL
            error (abort, std::terminate, SIGSEGV, SIGFPE ...)    -> failure
  hang      still running at the timeout                          -> failure

Usage: fuzz.py --cases NAME=DIR[:run] ... --work DIR [--seed N] [--count N]
               [--runs N] [--jobs N] [--timeout S]
Each case DIR has its mesh (constant/polyMesh) already; ":run" marks the
cases that are also run for two outer steps.
"""

import argparse
import concurrent.futures
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

# --------------------------------------------------------------------------
# A lexer and parser of OpenFOAM dictionaries, enough for demProperties:
# entries with their scope ("materials.glass", "insertion[1].region"), the
# character spans of keyword, value and the whole entry


class Tok:
    __slots__ = ("kind", "text", "start", "end")

    def __init__(self, kind, text, start, end):
        self.kind, self.text, self.start, self.end = kind, text, start, end


def lex(s):
    toks, comments = [], []
    i, n = 0, len(s)
    while i < n:
        c = s[i]
        if c.isspace():
            i += 1
        elif s.startswith("//", i):
            j = s.find("\n", i)
            j = n if j < 0 else j
            comments.append((i, j))
            i = j
        elif s.startswith("/*", i):
            j = s.find("*/", i + 2)
            j = n if j < 0 else j + 2
            comments.append((i, j))
            i = j
        elif c in "{}();":
            toks.append(Tok("punct", c, i, i + 1))
            i += 1
        elif c == '"':
            j = i + 1
            while j < n and s[j] != '"':
                j += 2 if s[j] == "\\" else 1
            j = min(j + 1, n)
            toks.append(Tok("string", s[i:j], i, j))
            i = j
        else:
            j = i
            while j < n and not s[j].isspace() and s[j] not in '{}();"' and not s.startswith("//", j):
                j += 1
            toks.append(Tok("word", s[i:j], i, j))
            i = j
    return toks, comments


class Entry:
    def __init__(self, scope, keyword, start, kwTok):
        self.scope, self.keyword, self.start = scope, keyword, start
        self.kwTok = kwTok
        self.isDict = False
        self.valueToks = []     # primitive: the value tokens
        self.vstart = self.vend = None
        self.end = None         # after the ';' or the '}'
        self.semicolon = None   # offset of the terminating ';'

    def path(self):
        return (self.scope + "." if self.scope else "") + self.keyword


def parseEntries(s):
    """All entries (every level) and the offsets of the punctuation of the
    body (outside FoamFile)."""
    toks, comments = lex(s)
    entries, punct = [], []

    def parseDict(i, scope, closing):
        while i < len(toks):
            t = toks[i]
            if t.kind == "punct" and t.text == "}" and closing:
                punct.append(t.start) if scope != "FoamFile" else None
                return i + 1
            if t.kind == "punct":
                # a stray ';' etc.
                i += 1
                continue
            if t.text.startswith("#"):
                i += 2  # #include "file"
                continue
            e = Entry(scope, t.text, t.start, i)
            entries.append(e)
            i += 1
            if i < len(toks) and toks[i].kind == "punct" and toks[i].text == "{":
                if scope != "FoamFile" and t.text != "FoamFile":
                    punct.append(toks[i].start)
                e.isDict = True
                e.vstart = toks[i].start
                i = parseDict(i + 1, e.path(), True)
                e.vend = e.end = toks[i - 1].end if i - 1 < len(toks) else len(s)
                continue
            depth, k = 0, 0
            while i < len(toks):
                v = toks[i]
                if v.kind == "punct":
                    if v.text == ";" and depth == 0:
                        e.semicolon = v.start
                        if scope != "FoamFile":
                            punct.append(v.start)
                        i += 1
                        break
                    if v.text == "}" and depth == 0:
                        break  # end of the enclosing dict, no ';'
                    if v.text == "(":
                        depth += 1
                    elif v.text == ")":
                        depth -= 1
                    if scope != "FoamFile":
                        punct.append(v.start)
                    if v.text == "{" and depth >= 1:
                        sub = "%s[%d]" % (e.path(), k)
                        k += 1
                        e.valueToks.append(v)
                        i = parseDict(i + 1, sub, True)
                        e.valueToks.append(toks[i - 1])
                        continue
                e.valueToks.append(v)
                i += 1
            if e.valueToks:
                e.vstart, e.vend = e.valueToks[0].start, e.valueToks[-1].end
            else:
                e.vstart = e.vend = (e.semicolon if e.semicolon is not None else t.end)
            e.end = e.semicolon + 1 if e.semicolon is not None else e.vend
        return i

    parseDict(0, "", False)
    return entries, punct, comments


def lineOf(s, offset):
    return s.count("\n", 0, offset) + 1


# --------------------------------------------------------------------------
# What demProperties.example documents: per keyword its type, range and
# whether it is required. (scope regex, keyword) -> spec

INF = float("inf")


class Spec:
    def __init__(self, kind, lo=None, hi=None, loOpen=False, hiOpen=False, req=False,
                 finite=True, choices=None):
        self.kind, self.lo, self.hi = kind, lo, hi
        self.loOpen, self.hiOpen, self.req = loOpen, hiOpen, req
        self.finite, self.choices = finite, choices


def S(lo=None, hi=None, loOpen=False, hiOpen=False, req=False, finite=True):
    return Spec("scalar", lo, hi, loOpen, hiOpen, req, finite)


def L(lo=None, hi=None, req=False):
    return Spec("label", lo, hi, False, False, req)


def V(nonzero=False, req=False):
    return Spec("vectorNonZero" if nonzero else "vector", req=req)


def W(choices=None, req=False):
    return Spec("word", req=req, choices=choices)


B = Spec("bool")
D = Spec("dict")

SPECS = [
    ("", "gas", W(["on", "off"])),
    ("", "materials", Spec("dict", req=True)),
    ("", "groups", Spec("dict", req=True)),
    ("", "simulation", D), ("", "walls", D), ("", "exit", D), ("", "stopWhen", D),
    ("", "percolationStatistics", D), ("", "gasCoeffs", D),
    ("", "insertion", Spec("list")),
    ("", "particlesFile", Spec("file")),
    ("", "stopOnSignals", Spec("wordList", choices=["TERM", "INT", "HUP", "USR1", "USR2", "XCPU"])),
    ("simulation", "gravity", V()),
    ("simulation", "rollingModel", W(["none", "constantTorque", "epsd"])),
    ("simulation", "timeStep", S(0)),
    ("simulation", "rayleighFraction", S(0, 1, loOpen=True)),
    ("simulation", "skinFraction", S(0, loOpen=True)),
    ("simulation", "spatialSortFrom", L(0)),
    ("simulation", "parallelFrom", L(1)),
    ("simulation", "domainMin", V()), ("simulation", "domainMax", V()),
    ("simulation", "maxOverlapFraction", S(0, 1, loOpen=True)),
    ("simulation", "threads", L(0, 1024)),
    (r"materials\.\w+", "youngModulus", S(0, loOpen=True, req=True)),
    (r"materials\.\w+", "poissonRatio", S(0, 0.5, hiOpen=True)),
    (r"materials\.\w+", "density", S(0, loOpen=True)),
    (r"materials\.\w+", "slidingFriction", S(0)),
    (r"materials\.\w+", "rollingFriction", S(0)),
    (r"materials\.\w+", "dampingNormal", S(0)),
    (r"materials\.\w+", "dampingTangential", S(0)),
    (r"materials\.\w+", "rollingDamping", S(0)),
    (r"groups\.\w+", "material", W()),
    (r"groups\.\w+", "diameter", S(0, loOpen=True)),
    (r"groups\.\w+", "diameterMin", S(0, loOpen=True)),
    (r"groups\.\w+", "diameterMax", S(0, loOpen=True)),
    (r"groups\.\w+", "bodyForce", V()),
    (r"groups\.\w+", "weightFraction", S()),
    (r"groups\.\w+", "frozen", B),
    (r"walls\.\w+", "type", W(["plane", "rectangle", "cylinder", "box"])),
    (r"walls\.\w+", "material", W()),
    (r"walls\.\w+", "point", V()),
    (r"walls\.\w+", "normal", V(nonzero=True)),
    (r"walls\.\w+", "axis", V(nonzero=True)),
    (r"walls\.\w+", "axis1", V(nonzero=True)),
    (r"walls\.\w+", "radius", S(0, loOpen=True, req=True)),
    (r"walls\.\w+", "halfLength1", S(0, loOpen=True, req=True)),
    (r"walls\.\w+", "halfLength2", S(0, loOpen=True, req=True)),
    (r"walls\.\w+", "axialMin", S()), (r"walls\.\w+", "axialMax", S()),
    (r"walls\.\w+", "min", V(req=True)), (r"walls\.\w+", "max", V(req=True)),
    (r"walls\.\w+", "groups", Spec("wordList")),
    (r"walls\.\w+", "open", Spec("wordList", choices=["xMin", "xMax", "yMin", "yMax", "zMin", "zMax"])),
    # "always" by default: an infinite activity bound is not out of range
    (r"walls\.\w+", "activeFrom", S(finite=False)),
    (r"walls\.\w+", "activeUntil", S(finite=False)),
    (r"walls\.\w+", "velocity", V()),
    ("exit", "enabled", B), ("exit", "point", V()), ("exit", "normal", V(nonzero=True)),
    ("exit", "groups", Spec("wordList")),
    (r"insertion\[\d+\]", "group", W(req=True)),
    (r"insertion\[\d+\]", "count", L(1, req=True)),
    (r"insertion\[\d+\]", "region", Spec("dict", req=True)),
    (r"insertion\[\d+\]", "seed", L(0)),
    (r"insertion\[\d+\]", "velocity", V()),
    (r"insertion\[\d+\]", "maxAttemptsPerParticle", L(1)),
    (r"insertion\[\d+\]", "settle", D), (r"insertion\[\d+\]", "trim", D),
    (r"insertion\[\d+\]\.region", "shape", W(["cylinder", "box"])),
    (r"insertion\[\d+\]\.region", "centre", V(req=True)),
    (r"insertion\[\d+\]\.region", "radius", S(0, loOpen=True, req=True)),
    (r"insertion\[\d+\]\.region", "height", S(0, loOpen=True, req=True)),
    (r"insertion\[\d+\]\.region", "boxMin", V(req=True)),
    (r"insertion\[\d+\]\.region", "boxMax", V(req=True)),
    (r"insertion\[\d+\]\.region", "aboveGroup", W()),
    (r"insertion\[\d+\]\.region", "gap", S(0)),
    (r"insertion\[\d+\]\.settle", "threshold", S(0, loOpen=True, req=True)),
    (r"insertion\[\d+\]\.settle", "maxTime", S(0, loOpen=True, req=True)),
    (r"insertion\[\d+\]\.settle", "checkInterval", L(1)),
    (r"insertion\[\d+\]\.settle", "rayleighFraction", S(0, 1)),
    (r"insertion\[\d+\]\.settle", "freeze", B),
    (r"insertion\[\d+\]\.trim", "group", W()),
    (r"insertion\[\d+\]\.trim", "above", S(req=True)),
    ("stopWhen", "groupEmpty", W(req=True)),
    ("stopWhen", "noExitFor", S(0)),
    ("percolationStatistics", "group", W(req=True)),
    ("percolationStatistics", "packing", W(req=True)),
    ("percolationStatistics", "interval", S(0, loOpen=True, req=True)),
    ("percolationStatistics", "tracer", L(0)),
    ("percolationStatistics", "radialBins", L(0)),
    ("percolationStatistics", "column", W()),
    ("percolationStatistics", "bedBottom", S()),
    ("percolationStatistics", "trajectoryInterval", S(0)),
    ("gasCoeffs", "dragLaw", W(["singleSphere", "DiFelice", "Gidaspow", "Beetstra"], req=True)),
    ("gasCoeffs", "groupDragLaws", D),
    ("gasCoeffs", "density", S(0, 1e6, loOpen=True, req=True)),
    ("gasCoeffs", "viscosity", S(0, 1e6, loOpen=True, req=True)),
    ("gasCoeffs", "couplingInterval", L(0, 1000000)),
    ("gasCoeffs", "divisions", L(1, 20)),
    ("gasCoeffs", "minVoidFraction", S(0, 1, loOpen=True, hiOpen=True)),
    ("gasCoeffs", "inletPatch", W()), ("gasCoeffs", "outletPatch", W()),
    (r"gasCoeffs\.groupDragLaws", r"\w+", W(["singleSphere", "DiFelice", "Gidaspow", "Beetstra"])),
    ("", "feed", D), ("", "holdUp", D),
    ("feed", "group", W(req=True)),
    ("feed", "rate", S(0, loOpen=True, req=True)),
    ("feed", "region", Spec("dict", req=True)),
    ("feed", "from", S()), ("feed", "until", S()),
    ("feed", "seed", L(0)),
    ("feed", "velocity", V()),
    ("feed", "maxAttemptsPerParticle", L(1)),
    (r"feed\.region", "shape", W(["cylinder", "box"])),
    (r"feed\.region", "centre", V(req=True)),
    (r"feed\.region", "radius", S(0, loOpen=True, req=True)),
    (r"feed\.region", "height", S(0, loOpen=True, req=True)),
    (r"feed\.region", "boxMin", V(req=True)),
    (r"feed\.region", "boxMax", V(req=True)),
    ("holdUp", "group", W()),
    ("holdUp", "zBottom", S(req=True)), ("holdUp", "zTop", S(req=True)),
    ("holdUp", "column", W()),
    ("holdUp", "staticSpeed", S(0, loOpen=True)),
    ("holdUp", "interval", S(0, loOpen=True, req=True)),
    ("holdUp", "window", S(0)),
    ("holdUp", "tolerance", S(0, loOpen=True)),
    ("holdUp", "heightBins", L(1, 10000)),
    ("holdUp", "radialBins", L(0, 10000)),
    ("holdUp", "packing", W()),
]


def specOf(e):
    if e.keyword.startswith("_") or e.scope.startswith("FoamFile") or e.keyword == "FoamFile":
        return None
    for scope, kw, spec in SPECS:
        if re.fullmatch(scope, e.scope) and re.fullmatch(kw, e.keyword):
            return spec
    return None


def outOfRange(spec, rng):
    """Values outside the documented range of a number, or None"""
    vals = []
    if spec.kind == "scalar":
        if spec.lo is not None:
            vals += [spec.lo - max(1e-3, abs(spec.lo) * 0.5), -1e30]
            if spec.loOpen:
                vals.append(spec.lo)
        if spec.hi is not None:
            vals += [spec.hi + max(1e-3, abs(spec.hi) * 0.5), 1e30]
            if spec.hiOpen:
                vals.append(spec.hi)
    elif spec.kind == "label":
        if spec.lo is not None:
            vals += [spec.lo - 1, spec.lo - 1000, -2147483647]
        if spec.hi is not None:
            vals += [spec.hi + 1, 2147483647]
    if not vals:
        return None
    v = rng.choice(vals)
    return repr(v) if isinstance(v, float) else str(v)


# --------------------------------------------------------------------------
# Mutations. Each: (kind, description, file name, new content (bytes),
# expect 'error' | 'any', keyword or None, line or None)


class Mutation:
    def __init__(self, case, fileName, kind, what, content, expect, keyword=None, line=None, run=False):
        self.case, self.fileName, self.kind, self.what = case, fileName, kind, what
        self.content, self.expect, self.keyword, self.line = content, expect, keyword, line
        self.run = run
        self.known = False
        self.outcome = self.detail = self.log = None
        self.seconds = 0.0


def junkBytes(rng, n=None):
    n = n or rng.randint(1, 12)
    # at least one byte that is neither whitespace nor printable ASCII; none
    # that starts a comment or a string or is a separator of either file
    avoid = set(b" \t\n\r\v\f#/\";{}()")
    pool = [0, 1, 7, 8, 0x1b, 0x7f, 0x80, 0x9f, 0xc3, 0xff] + [c for c in range(256) if c not in avoid]
    b = bytes(rng.choice(pool) for _ in range(n))
    return b + bytes([rng.choice([0x00, 0x01, 0x80, 0xfe, 0xff])])


def replaceSpan(s, a, b, new):
    return s[:a] + new + s[b:]


def demPropertiesMutations(case, text, rng, n):
    entries, punct, comments = parseEntries(text)
    body = [e for e in entries if not e.scope.startswith("FoamFile") and e.keyword != "FoamFile"]
    specced = [(e, specOf(e)) for e in body]
    specced = [(e, sp) for e, sp in specced if sp is not None]
    numeric = [(e, sp) for e, sp in specced if sp.kind in ("scalar", "label")]
    ranged = [(e, sp) for e, sp in numeric if outOfRange(sp, random.Random(0)) is not None]
    scalars = [(e, sp) for e, sp in specced if sp.kind == "scalar"]
    vectors = [(e, sp) for e, sp in specced if sp.kind.startswith("vector")]
    labels = [(e, sp) for e, sp in specced if sp.kind == "label"]
    fileName = "constant/demProperties"
    out = []
    kinds = ["delete", "wrongType", "outOfRange", "nonFinite", "vectorNonFinite", "huge",
             "junk", "truncate", "punctuation", "wholeJunk"]
    for k in range(n):
        kind = kinds[k % len(kinds)] if k < len(kinds) else rng.choice(kinds)
        s = text
        if kind == "delete":
            e = rng.choice(body)
            sp = specOf(e)
            new = replaceSpan(s, e.start, e.end, "")
            req = sp is not None and sp.req
            out.append(Mutation(case, fileName, kind, "deleted %s" % e.path(), new,
                                "error" if req else "any", e.keyword, lineOf(s, e.start)))
        elif kind == "wrongType":
            e, sp = rng.choice(specced)
            if sp.kind in ("scalar", "label"):
                cands = ["banana", "(1 2 3)", '"1"', "", "1 2", "{ }", "$_noSuchVariable"]
                if sp.kind == "label":
                    cands += ["1.5", "2e3"]
            elif sp.kind.startswith("vector"):
                cands = ["1", "(1 2)", "(1 2 3 4)", "(a b c)", "banana", "((1 2 3))", ""]
            elif sp.kind == "word":
                cands = ["1", "(a b)", "banana", "{ }", ""]
            elif sp.kind == "bool":
                cands = ["maybe", "(true)", "{ }", ""]
            elif sp.kind == "dict":
                cands = ["1", "banana", "(1 2 3)"]
            elif sp.kind == "list":
                cands = ["1", "banana", "{ group x; }"]
            elif sp.kind == "wordList":
                cands = ["(1 2)", "banana2", "{ }", "((a))"]
            else:  # file
                cands = ['"constant/noSuchFile"', "(a b)", "1"]
            v = rng.choice(cands)
            if e.isDict:
                new = replaceSpan(s, e.start + len(e.keyword), e.end, " " + v + ";")
            else:
                new = replaceSpan(s, e.vstart, e.vend, v)
            out.append(Mutation(case, fileName, kind, "%s = %r (a %s is expected)" % (e.path(), v, sp.kind),
                                new, "error", e.keyword, lineOf(s, e.start)))
        elif kind == "outOfRange":
            e, sp = rng.choice(ranged)
            v = outOfRange(sp, rng)
            new = replaceSpan(s, e.vstart, e.vend, v)
            out.append(Mutation(case, fileName, kind, "%s = %s (outside its range)" % (e.path(), v),
                                new, "error", e.keyword, lineOf(s, e.start)))
        elif kind == "nonFinite":
            e, sp = rng.choice(scalars + labels)
            v = rng.choice(["nan", "inf", "-inf", "1e400", "-1e400", "NaN", "Infinity", "1e-400"])
            new = replaceSpan(s, e.vstart, e.vend, v)
            if v == "1e-400":
                expect = "any"  # underflows to 0 (or is refused)
            elif not sp.finite and v in ("inf", "1e400", "Infinity") and e.keyword == "activeUntil":
                expect = "any"
            elif not sp.finite and v in ("-inf", "-1e400") and e.keyword == "activeFrom":
                expect = "any"
            else:
                expect = "error"
            out.append(Mutation(case, fileName, kind, "%s = %s" % (e.path(), v), new, expect,
                                e.keyword, lineOf(s, e.start)))
        elif kind == "vectorNonFinite":
            if not vectors:
                continue
            e, sp = rng.choice(vectors)
            bad = rng.choice(["nan", "inf", "-inf", "1e400", "-1e400"])
            comps = ["0", "0", "1"]
            comps[rng.randrange(3)] = bad
            v = "(" + " ".join(comps) + ")"
            new = replaceSpan(s, e.vstart, e.vend, v)
            out.append(Mutation(case, fileName, kind, "%s = %s" % (e.path(), v), new, "error",
                                e.keyword, lineOf(s, e.start)))
        elif kind == "huge":
            if labels and rng.random() < 0.7:
                e, sp = rng.choice(labels)
                v = rng.choice(["2147483647", "2147483648", "99999999999999999999", "1000000000", "-2147483649"])
                # beyond a 32-bit label: refused as a wrong type; in range: any
                expect = "error" if v in ("2147483648", "99999999999999999999", "-2147483649") else "any"
                if expect == "any" and sp.hi is not None and int(v) > sp.hi:
                    expect = "error"
            else:
                e, sp = rng.choice(scalars)
                v = rng.choice(["1e300", "-1e300", "1e-300", "1.7976931348623157e308"])
                expect = "any"
                if sp.hi is not None and float(v) > sp.hi or sp.lo is not None and float(v) < sp.lo:
                    expect = "error"
            new = replaceSpan(s, e.vstart, e.vend, v)
            out.append(Mutation(case, fileName, kind, "%s = %s" % (e.path(), v), new, expect,
                                e.keyword, lineOf(s, e.start)))
        elif kind == "junk":
            # binary bytes in place of a value, or inserted after an entry
            e, sp = rng.choice(specced)
            jb = junkBytes(rng)
            raw = s.encode("latin-1")
            if rng.random() < 0.5 and not e.isDict:
                a, b = len(s[:e.vstart].encode("latin-1")), len(s[:e.vend].encode("latin-1"))
                new = raw[:a] + jb + raw[b:]
                what = "%s = binary junk %s" % (e.path(), jb.hex())
            else:
                a = len(s[:e.end].encode("latin-1"))
                new = raw[:a] + b" " + jb + b" " + raw[a:]
                what = "binary junk %s inserted after %s" % (jb.hex(), e.path())
            out.append(Mutation(case, fileName, kind, what, new, "error", None, lineOf(s, e.start)))
            continue
        elif kind == "wholeJunk":
            raw = bytes(rng.randrange(256) for _ in range(rng.choice([0, 1, 64, 4096])))
            out.append(Mutation(case, fileName, kind, "replaced by %d random bytes" % len(raw), raw,
                                "error"))
            continue
        elif kind == "truncate":
            cut = rng.randrange(0, len(s))
            rest = s[cut:]
            # only comments and space removed: may pass
            strippedRest = re.sub(r"//[^\n]*|/\*.*?\*/", "", rest, flags=re.S).strip()
            inComment = any(a <= cut < b for a, b in comments)
            expect = "any" if not strippedRest or (inComment and not re.sub(
                r"//[^\n]*|/\*.*?\*/", "", s[next(b for a, b in comments if a <= cut < b):], flags=re.S).strip()) else "error"
            out.append(Mutation(case, fileName, kind, "truncated to %d of %d bytes" % (cut, len(s)),
                                s[:cut], expect, None, None))
        elif kind == "punctuation":
            p = rng.choice(punct)
            c = s[p]
            after = re.sub(r"//[^\n]*|/\*.*?\*/", "", s[p + 1:], flags=re.S).lstrip()
            # a ';' before the dictionary's closing brace or the end of the
            # file may be left out (OpenFOAM's syntax)
            expect = "any" if c == ";" and (after.startswith("}") or after == "") else "error"
            mut = Mutation(case, fileName, kind, "removed '%s' at line %d" % (c, lineOf(s, p)),
                           replaceSpan(s, p, p + 1, " "), expect, None, lineOf(s, p))
            # Known, not fixed: a ';' left out between two entries of a
            # dictionary inside a list (the insertion stages) is only
            # warned about by OpenFOAM's parse of the list ("Too many
            # closing '}' ... was a ';' forgotten?")
            mut.known = c == ";" and any(e.keyword == "insertion" and e.scope == "" and e.vstart <= p < e.vend
                                         for e in entries)
            out.append(mut)
            continue
        else:
            continue
    for m in out:
        if isinstance(m.content, str):
            m.content = m.content.encode("latin-1")
    return out


# --------------------------------------------------------------------------
# constant/particles: id group diameter x y z vx vy vz wx wy wz


def particlesValid(text, groups):
    """The reader's rules (demPropertiesParticlesFile.C), for truncated
    files: every non-comment line has 12 columns of the right types"""
    ids = set()
    for line in text.split("\n"):
        line = line.split("#", 1)[0]
        cols = line.split()
        if not cols:
            continue
        if len(cols) != 12:
            return False
        try:
            pid = int(cols[0])
            vals = [float(c) for c in [cols[2]] + cols[3:]]
        except ValueError:
            return False
        if cols[1] not in groups or not vals[0] > 0 or pid < -1:
            return False
        if pid >= 0:
            if pid in ids:
                return False
            ids.add(pid)
    return True


def particlesMutations(case, text, groups, domain, rng, n):
    lines = text.split("\n")
    data = [i for i, l in enumerate(lines) if l.split("#", 1)[0].split()]
    fileName = "constant/particles"
    out = []
    kinds = ["duplicateId", "autoThenExplicit", "negativeId", "hugeId", "columns", "badNumber",
             "diameter", "unknownGroup", "junk", "truncate", "outsideDomain", "hugeCount",
             "fastParticle", "wholeJunk"]

    def cols(i):
        return lines[i].split("#", 1)[0].split()

    def setLine(ls, i, c):
        ls[i] = " ".join(c)

    for k in range(n):
        kind = kinds[k % len(kinds)] if k < len(kinds) else rng.choice(kinds)
        ls = list(lines)
        i = rng.choice(data)
        c = cols(i)
        line = i + 1
        expect = "error"
        if kind == "duplicateId":
            if len(data) >= 2:
                j = rng.choice([d for d in data if d != i])
                cj = cols(j)
                c[0] = cj[0]
                setLine(ls, i, c)
                what = "line %d given the id %s of line %d" % (i + 1, cj[0], j + 1)
            else:
                c2 = list(c)
                c2[5] = repr(float(c2[5]) + 0.5 * (domain[1][2] - float(c2[5])))
                ls.insert(i + 1, " ".join(c2))
                what = "line %d copied (same id, elsewhere)" % (i + 1)
        elif kind == "autoThenExplicit":
            # -1 is numbered automatically (the next free id): then an
            # explicit id equal to it
            c[0] = "-1"
            setLine(ls, data[0], c if i == data[0] else cols(data[0])[:0] + ["-1"] + cols(data[0])[1:])
            c2 = cols(data[0])
            c2[0] = str(max([int(cols(d)[0]) for d in data[1:]] + [-1]) + 1)
            c2[5] = repr(float(c2[5]) + 0.5 * (domain[1][2] - float(c2[5])))
            ls.insert(data[-1] + 1, " ".join(c2))
            setLine(ls, data[0], ["-1"] + cols(data[0])[1:])
            what = "line %d numbered automatically (-1), then a line with the id it gets (%s)" % (data[0] + 1, c2[0])
            line = None
        elif kind == "negativeId":
            c[0] = rng.choice(["-2", "-100", "-9223372036854775808"])
            setLine(ls, i, c)
            what = "id %s" % c[0]
        elif kind == "hugeId":
            v = rng.choice(["9223372036854775807", "9223372036854775808", "99999999999999999999"])
            c[0] = v
            setLine(ls, i, c)
            what = "id %s" % v
            if v == "9223372036854775807":
                # the largest id: valid on its own; the next line is
                # numbered automatically from it
                c2 = list(c)
                c2[0] = "-1"
                c2[5] = repr(float(c2[5]) + 0.5 * (domain[1][2] - float(c2[5])))
                ls.insert(i + 1, " ".join(c2))
                what += ", then a line numbered automatically (-1)"
        elif kind == "columns":
            if rng.random() < 0.5:
                del c[rng.randrange(len(c))]
                what = "a column deleted"
            else:
                c.insert(rng.randrange(len(c) + 1), rng.choice(["0", "x", "1e-3"]))
                what = "a column added"
            setLine(ls, i, c)
        elif kind == "badNumber":
            j = rng.choice([0] + list(range(2, 12)))
            v = rng.choice(["nan", "inf", "-inf", "1e400", "-1e400", "abc", "0x10", "1..2", "--1", "1e", "+-0"])
            if j == 0 and v in ("0x10",):
                v = "abc"
            c[j] = v
            setLine(ls, i, c)
            what = "column %d = %s" % (j + 1, v)
        elif kind == "diameter":
            c[2] = rng.choice(["0", "-0.01", "-0"])
            setLine(ls, i, c)
            what = "diameter %s" % c[2]
        elif kind == "unknownGroup":
            c[1] = rng.choice(["banana", "SPHERE", "sphere2", "1"])
            setLine(ls, i, c)
            what = "group %s" % c[1]
        elif kind == "junk":
            jb = junkBytes(rng)
            raw = "\n".join(ls).encode("latin-1")
            lineStart = len("\n".join(ls[:i]).encode("latin-1")) + (1 if i else 0)
            pos = lineStart + rng.randrange(len(ls[i]) + 1)
            content = raw[:pos] + jb + raw[pos:]
            out.append(Mutation(case, fileName, kind, "binary junk %s in line %d" % (jb.hex(), i + 1),
                                content, "error", None, i + 1, run=True))
            continue
        elif kind == "wholeJunk":
            raw = bytes(rng.randrange(256) for _ in range(rng.choice([1, 64, 4096])))
            # random bytes: a comment or blank would be valid (no particle)
            expect = "any" if particlesValid(raw.decode("latin-1"), groups) else "error"
            out.append(Mutation(case, fileName, kind, "replaced by %d random bytes" % len(raw), raw,
                                expect, None, None, run=True))
            continue
        elif kind == "truncate":
            cut = rng.randrange(0, len(text))
            t = text[:cut]
            expect = "any" if particlesValid(t, groups) else "error"
            out.append(Mutation(case, fileName, kind, "truncated to %d of %d bytes" % (cut, len(text)),
                                t.encode("latin-1"), expect, None, None, run=True))
            continue
        elif kind == "outsideDomain":
            a = rng.randrange(3)
            c[3 + a] = repr(rng.choice([domain[1][a] + 1.0, domain[0][a] - 1.0, 1e300]))
            setLine(ls, i, c)
            what = "position %s outside the domain" % " ".join(c[3:6])
        elif kind == "hugeCount":
            # the line repeated 20000 times at the same place
            rep = ["-1 " + " ".join(c[1:])] * 20000
            ls[i:i + 1] = rep
            what = "line %d repeated 20000 times (ids -1, all at one place)" % (i + 1)
        elif kind == "fastParticle":
            j = rng.choice([6, 7, 8, 9, 10, 11])
            c[j] = rng.choice(["1e300", "-1e300", "1e150", "1e30"])
            setLine(ls, i, c)
            what = "column %d (a %s) = %s" % (j + 1, "velocity" if j < 9 else "angular velocity", c[j])
            expect = "any"   # valid numbers: the run may stop (domain, overlap) with an error
        out.append(Mutation(case, fileName, kind, what, "\n".join(ls).encode("latin-1"), expect,
                            None, line, run=True))
    return out


# --------------------------------------------------------------------------
# Running


def classify(m, rc, log, timedOut, path):
    if timedOut:
        return "hang", "no end within the timeout"
    if rc < 0 or rc >= 128:
        sig = -rc if rc < 0 else rc - 128
        try:
            name = signal.Signals(sig).name
        except ValueError:
            name = str(sig)
        return "crash", "killed by %s (status %d)" % (name, rc)
    fatal = re.search(r"FOAM FATAL (IO )?ERROR", log)
    if rc != 0:
        if not fatal:
            return "crash", "status %d without a FOAM FATAL error: %s" % (rc, log.strip().splitlines()[-1:] or "")
        block = log[fatal.start():]
        if m.run and not fatal.group(1) and "Starting time loop" in log[:fatal.start()]:
            # an error of the DEM run itself (no particles, a guard): named
            # by its cause, not by an input file
            return "runError", ""
        if os.path.basename(path) not in block:
            return "unnamed", "the error does not name %s" % m.fileName
        if m.keyword and m.keyword not in block and not re.search(r"\bline \d+", block):
            return "unnamed", "the error names neither the keyword %s nor a line" % m.keyword
        return "error", ""
    if not re.search(r"^End\s*$", log, re.M):
        return "crash", "status 0 without End"
    if m.expect == "error":
        return ("known", "accepted (a known limitation)") if m.known else ("silent", "accepted")
    return "accepted", ""


def runOne(m, caseDirs, timeout):
    """Run mutation m in a worker's copy of its case"""
    slot = caseDirs.get()
    try:
        caseDir = slot[m.case]
        path = os.path.join(caseDir, m.fileName)
        orig = os.path.join(caseDir, m.fileName + ".orig")
        with open(path, "wb") as f:
            f.write(m.content)
        if m.fileName.endswith("particles"):
            other = os.path.join(caseDir, "constant/demProperties")
            shutil.copyfile(other + ".orig", other)
        else:
            other = os.path.join(caseDir, "constant/particles")
            if os.path.exists(other + ".orig"):
                shutil.copyfile(other + ".orig", other)
        # the case as copied: what earlier runs wrote removed (time
        # folders, 0/dem and 0/uniform of a run that failed, VTK, ...)
        for d in os.listdir(caseDir):
            if d not in slot["/files"][m.case]:
                shutil.rmtree(os.path.join(caseDir, d), ignore_errors=True)
        zero = os.path.join(caseDir, "0")
        if os.path.isdir(zero):
            for d in os.listdir(zero):
                if "0/" + d not in slot["/files"][m.case]:
                    shutil.rmtree(os.path.join(zero, d), ignore_errors=True)
        cmd = ["percolationFoam"] + ([] if m.run else ["-checkOnly"])
        t0 = time.time()
        timedOut = False
        env = dict(os.environ, PWD=caseDir)
        env.pop("FOAM_ABORT", None)
        p = subprocess.Popen(cmd, cwd=caseDir, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             start_new_session=True)
        try:
            out, _ = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            timedOut = True
            os.killpg(p.pid, signal.SIGKILL)
            out, _ = p.communicate()
        m.seconds = time.time() - t0
        log = out.decode("latin-1")
        m.outcome, m.detail = classify(m, p.returncode, log, timedOut, path)
        m.log = log
        # restore
        shutil.copyfile(path + ".orig", path)
        return m
    finally:
        caseDirs.put(slot)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", nargs="+", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=20, help="demProperties mutations per case")
    ap.add_argument("--particles", type=int, default=14, help="particles mutations per case that has them")
    ap.add_argument("--runs", type=int, default=12, help="accepted demProperties mutations run for two steps")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    args = ap.parse_args()

    import queue
    rng = random.Random(args.seed)
    cases = {}
    for c in args.cases:
        name, rest = c.split("=", 1)
        runnable = rest.endswith(":run")
        cases[name] = (rest[:-4] if runnable else rest, runnable)

    # workers' copies of the cases
    os.makedirs(args.work, exist_ok=True)
    caseDirs = queue.Queue()
    for w in range(args.jobs):
        slot = {}
        for name, (src, runnable) in cases.items():
            dst = os.path.join(args.work, "w%d" % w, name)
            shutil.rmtree(dst, ignore_errors=True)
            shutil.copytree(src, dst, symlinks=True)
            for f in ("constant/demProperties", "constant/particles"):
                if os.path.exists(os.path.join(dst, f)):
                    shutil.copyfile(os.path.join(dst, f), os.path.join(dst, f + ".orig"))
            if runnable:
                # two outer steps
                cd = os.path.join(dst, "system/controlDict")
                c = open(cd).read()
                dt = float(re.search(r"^deltaT\s+([^;\s]+);", c, re.M).group(1))
                c = re.sub(r"^endTime\s+[^;]+;", "endTime %g;" % (2 * dt), c, flags=re.M)
                open(cd, "w").write(c)
            slot[name] = dst
            files = set(os.listdir(dst))
            if os.path.isdir(os.path.join(dst, "0")):
                files |= {"0/" + f for f in os.listdir(os.path.join(dst, "0"))}
            slot.setdefault("/files", {})[name] = files
        caseDirs.put(slot)

    mutations = []
    for name, (src, runnable) in sorted(cases.items()):
        text = open(os.path.join(src, "constant/demProperties"), encoding="latin-1").read()
        mutations += demPropertiesMutations(name, text, random.Random("%d/%s/dict" % (args.seed, name)), args.count)
        pfile = os.path.join(src, "constant/particles")
        if runnable and os.path.exists(pfile):
            entries, _, _ = parseEntries(text)
            groups = [e.keyword for e in entries if e.scope == "groups" and e.isDict]
            dmin = dmax = None
            for e in entries:
                if e.scope == "simulation" and e.keyword in ("domainMin", "domainMax"):
                    v = [float(x) for x in text[e.vstart:e.vend].strip("()").split()]
                    if e.keyword == "domainMin":
                        dmin = v
                    else:
                        dmax = v
            ptext = open(pfile, encoding="latin-1").read()
            mutations += particlesMutations(name, ptext, groups, (dmin or [-1] * 3, dmax or [1] * 3),
                                            random.Random("%d/%s/particles" % (args.seed, name)), args.particles)

    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        done = list(ex.map(lambda m: runOne(m, caseDirs, args.timeout), mutations))
        # a sample of the accepted demProperties mutations of the runnable
        # cases, run for two outer steps
        acceptedRunnable = [m for m in done if not m.run and m.outcome == "accepted" and cases[m.case][1]]
        sample = random.Random(args.seed).sample(acceptedRunnable, min(args.runs, len(acceptedRunnable)))
        runs = []
        for m in sample:
            r = Mutation(m.case, m.fileName, m.kind, m.what, m.content, m.expect, m.keyword, m.line, run=True)
            runs.append(r)
        done += list(ex.map(lambda m: runOne(m, caseDirs, args.timeout), runs))
    wall = time.time() - t0

    classes = ["error", "runError", "accepted", "known", "unnamed", "silent", "crash", "hang"]
    failing = {"unnamed", "silent", "crash", "hang"}
    count = {c: 0 for c in classes}
    byKind = {}
    for m in done:
        count[m.outcome] += 1
        key = ("run  " if m.run else "check") + " " + m.fileName.split("/")[-1] + " " + m.kind
        byKind.setdefault(key, {c: 0 for c in classes})[m.outcome] += 1

    print("fuzzed input: %d mutations tried (seed %d), %d runs of -checkOnly and %d runs of two outer steps, %.0f s"
          % (len(done), args.seed, sum(not m.run for m in done), sum(m.run for m in done), wall))
    print("  " + ", ".join("%s %d" % (c, count[c]) for c in classes))
    print()
    print("  %-40s %s" % ("mutation", " ".join("%8s" % c for c in classes)))
    for key in sorted(byKind):
        print("  %-40s %s" % (key, " ".join("%8d" % byKind[key][c] for c in classes)))
    print()
    bad = [m for m in done if m.outcome in failing]
    slow = sorted(done, key=lambda m: -m.seconds)[:3]
    print("slowest: " + "; ".join("%s %s %.1f s" % (m.case, m.what[:50], m.seconds) for m in slow))
    os.makedirs(os.path.join(args.work, "failures"), exist_ok=True)
    for n, m in enumerate(bad):
        base = os.path.join(args.work, "failures", "%03d" % n)
        with open(base + ".input", "wb") as f:
            f.write(m.content)
        with open(base + ".log", "w") as f:
            f.write(m.log or "")
        print("FAIL %s: %s %s (%s%s): %s %s; input %s.input, log %s.log" %
              (m.outcome, m.case, m.fileName, m.what, ", run" if m.run else ", -checkOnly", m.detail,
               "", base, base))
    if os.environ.get("FUZZ_VERBOSE"):
        for m in done:
            if m.outcome in ("error", "runError", "accepted", "known"):
                fat = re.search(r"FOAM FATAL.*?\n\n", m.log or "", re.S)
                msg = " ".join(fat.group(0).split()[:40]) if fat else ""
                print("%-8s %-14s %s%s: %s" % (m.outcome, m.case, m.what[:90], " (run)" if m.run else "", msg[:300]))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
