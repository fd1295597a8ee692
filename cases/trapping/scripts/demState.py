"""Reader of a demLib checkpoint (<time>/dem/state.bin, System::writeCheckpoint,
magic DEMLIBC4) and the contacts of a state, for the scripts of this case.

The checkpoint holds the particles (in memory order), the neighbour list
(a half list in CSR form: the entries of particle i are start[i] ..
start[i+1]-1, partner nbr[k]) with the contact history of each pair (the
tangential spring delta_t of i relative to nbr[k], the EPSD rolling torque)
and the wall histories ([wall][particle]). From the positions, radii and
springs, the elastic part of every contact force follows from the law of
demLib/include/demLib/ContactLaw.hpp (Hertz normal force, Zhu-Yu Mindlin
tangential spring with the Coulomb limit mu_s |Fcn|); the damping parts,
which need the velocities, are left out (they vanish for fines at rest).
Pure python (struct), no numpy.
"""
import math
import re
import struct

MAGIC = b"DEMLIBC4"


class Checkpoint:
    pass


def _vec(buf, off, n, fmt, size):
    vals = struct.unpack_from("<%d%s" % (n, fmt), buf, off)
    return vals, off + n * size


def readCheckpoint(path):
    buf = open(path, "rb").read()
    if buf[:8] != MAGIC:
        raise ValueError(f"{path}: not a demLib checkpoint ({buf[:8]!r})")
    off = 8
    nm, ng, nw = struct.unpack_from("<3Q", buf, off)
    off += 24

    def name():
        nonlocal off
        (n,) = struct.unpack_from("<Q", buf, off)
        off += 8
        s = buf[off:off + n].decode()
        off += n
        return s

    c = Checkpoint()
    c.materials = [name() for _ in range(nm)]
    c.groups = []
    c.groupFrozen = []
    for _ in range(ng):
        c.groups.append(name())
        c.groupFrozen.append(buf[off] != 0)
        off += 1
    c.walls = [name() for _ in range(nw)]
    c.time, c.step, c.dt, c.skin, c.nextId = struct.unpack_from("<dqddq", buf, off)
    off += 40 + 2

    def vector(fmt, size, comps=1):
        nonlocal off
        (n,) = struct.unpack_from("<Q", buf, off)
        off += 8
        vals, off = _vec(buf, off, n * comps, fmt, size)
        if comps == 1:
            return list(vals)
        return [vals[comps * i:comps * i + comps] for i in range(n)]

    c.id = vector("q", 8)
    c.group = vector("i", 4)
    c.radius = vector("d", 8)
    c.mass = vector("d", 8)
    c.invMass = vector("d", 8)
    c.invInertia = vector("d", 8)
    c.x = vector("d", 8, 3)
    c.v = vector("d", 8, 3)
    c.omega = vector("d", 8, 3)
    c.force = vector("d", 8, 3)
    c.torque = vector("d", 8, 3)
    c.contactForce = vector("d", 8, 3)
    c.externalForce = vector("d", 8, 3)
    c.xAtBuild = vector("d", 8, 3)
    c.frozen = vector("b", 1)
    c.start = vector("Q", 8)
    c.nbr = vector("i", 4)
    c.hist = vector("d", 8, 6)      # tangential (3), rolling (3)
    c.wallHist = [vector("d", 8, 6) for _ in range(nw)]
    return c


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def scale(s, a):
    return (s * a[0], s * a[1], s * a[2])


def tangentialSpringForce(h, n, overlap, fcn, muS, ratio):
    """The elastic tangential force on i from its spring h (ContactLaw.hpp:
    the history turned into the tangent plane of n, keeping its length;
    |Ft| = mu_s |Fcn| (1 - (1 - dt/dtmax)^1.5), or mu_s |Fcn| at the limit)."""
    hn = dot(h, n)
    p = sub(h, scale(hn, n))
    pl = norm(p)
    hl = norm(h)
    if pl == 0.0 or hl == 0.0:
        return (0.0, 0.0, 0.0), 0.0
    d = scale(1.0 / pl, p)     # direction of the spring in the tangent plane
    dtMax = muS * ratio * overlap
    if dtMax <= 0.0:
        return (0.0, 0.0, 0.0), 0.0
    if hl >= dtMax:
        f = muS * fcn
    else:
        s = 1.0 - hl / dtMax
        f = muS * fcn * (1.0 - s * math.sqrt(s))
    return scale(-f, d), hl / dtMax


def runParameter(runDir, name, default):
    """A helper of constant/runPoint (e.g. _muS), else the template's default."""
    for f in ("constant/runPoint", "constant/demProperties"):
        try:
            text = open(f"{runDir}/{f}").read()
        except OSError:
            continue
        m = re.search(r"^\s*%s\s+([^;\s]+)\s*;" % re.escape(name), text, re.M)
        if m:
            return m.group(1)
    return default
