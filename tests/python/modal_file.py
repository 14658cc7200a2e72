"""A reader of the meat modal file (`resources/meat.modes` in the plant FMU), written from its documented byte
layout (docs/replay.md, crates/meat/src/modal_file.rs) and nothing else: what any FMI tool needs to rebuild
the deformed meat from the plant's `meat.A.q[i]`, `meat.B.q[i]` outputs."""
import struct
import zipfile
import zlib

import numpy as np


class _Reader:
    def __init__(self, body):
        self.b, self.at = body, 0

    def take(self, n):
        s = self.b[self.at:self.at + n]
        assert len(s) == n, "the MODE section ends early"
        self.at += n
        return s

    def u64(self):
        return struct.unpack("<Q", self.take(8))[0]

    def f64(self):
        return struct.unpack("<d", self.take(8))[0]

    def vec(self, fmt, size):
        n = self.u64()
        return np.frombuffer(self.take(n * size), dtype=fmt).copy()

    def pairs(self):
        n = self.u64()
        rec = np.frombuffer(self.take(12 * n), dtype=np.dtype([("node", "<u4"), ("w", "<f8")]))
        return rec["node"].astype(int), rec["w"].copy()

    def muscle(self):
        m = {"mass": self.f64(), "omega": self.vec("<f8", 8)}
        m["kind"] = self.vec("u1", 1)
        m["modal_mass"] = self.vec("<f8", 8)
        m["zeta"] = self.vec("<f8", 8)
        m["node_ids"] = self.vec("<u4", 4)
        nn, nm = len(m["node_ids"]), len(m["omega"])
        m["positions"] = self.vec("<f8", 8).reshape(nn, 3)
        m["shapes"] = self.vec("<f8", 8).reshape(nn, 3, nm)
        m["quads"] = self.vec("<u4", 4).reshape(-1, 4).astype(int)
        return m


def parse(data):
    """The muscles A and B (positions, shapes[node, component, mode], quads) and the links' ends."""
    magic, version, crc, length = struct.unpack("<8sIIQ", data[:24])
    assert magic == b"MEATMODL" and version == 2, (magic, version)
    payload = data[24:]
    assert len(payload) == length and zlib.crc32(payload) == crc
    at, body = 0, None
    while at < len(payload):
        tag, n = struct.unpack("<4sQ", payload[at:at + 12])
        if tag == b"MODE":
            body = payload[at + 12:at + 12 + n]
        at += 12 + n
    r = _Reader(body)
    r.vec("<f8", 8)  # the physical parameters
    out = {"A": r.muscle(), "B": r.muscle()}
    out["links"] = [(r.pairs(), r.pairs()) for _ in range(r.u64())]
    return out


def from_fmu(fmu):
    with zipfile.ZipFile(fmu) as z:
        return parse(z.read("resources/meat.modes"))


def deformed(muscle, q):
    """Every kept node's position, rest + shapes · q (m)."""
    return muscle["positions"] + muscle["shapes"] @ np.asarray(q)


def link_midpoints(modes, qa, qb):
    """Each link's midpoint, from its two ends' weighted kept nodes on the deformed A and B."""
    pa, pb = deformed(modes["A"], qa), deformed(modes["B"], qb)
    return np.array([0.5 * (w_a @ pa[n_a] + w_b @ pb[n_b]) for (n_a, w_a), (n_b, w_b) in modes["links"]])
