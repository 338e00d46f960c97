#!/usr/bin/env python3
"""Writes golden model blobs from docs/model-blob.md alone (standard library only), with a JSON
file of the same content, so that the C++ reader and writer are checked against an independent
implementation of the format.

    make_model_blob.py OUT_DIR       writes model_v1_d3, model_v1_d2 (position models, format
                                     1.0) and model_v2_pose (a pose model, format 2.0), each as
                                     .birp and .json
"""
import json
import os
import struct
import sys
import zlib

MAGIC = b"BIRPMODL"
HEADER_SIZE = 96
KINDS = {"start": 0, "end": 1, "object": 2, "relative": 3, "relative_start": 4, "relative_end": 5}


class Lcg:
    """A tiny deterministic generator, so the golden content does not depend on Python's."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self, lo, hi):
        self.state = (6364136223846793005 * self.state + 1442695040888963407) % 2**64
        return lo + (hi - lo) * (self.state >> 11) / 2**53


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def spd(rng, n):
    a = [[rng.uniform(-0.3, 0.3) for _ in range(n)] for _ in range(n)]
    return [[f32(sum(a[i][k] * a[j][k] for k in range(n)) + (0.1 if i == j else 0.0))
             for j in range(n)] for i in range(n)]


def unit_quaternion(rng):
    q = [rng.uniform(-1, 1) for _ in range(4)]
    norm = sum(x * x for x in q) ** 0.5
    return [f32(x / norm) for x in q]


def section(rng, d, frames, components, poses=False):
    priors = [rng.uniform(0.5, 1.5) for _ in range(components)]
    total = sum(priors)
    comps = []
    for k in range(components):
        comps.append({
            "prior": f32(priors[k] / total),
            "phase_mean": f32((k + 0.5) / components),
            "phase_variance": f32(rng.uniform(0.005, 0.02)),
            "in_frame": [{
                "offset": [f32(rng.uniform(-1, 1)) for _ in range(2 * d)],
                "slope": [f32(rng.uniform(-2, 2)) for _ in range(2 * d)],
                "covariance": spd(rng, 2 * d),
                **({"base": unit_quaternion(rng)} if poses else {}),
            } for _ in frames],
        })
    return {"frames": [{"kind": kind, "object": obj, "weight": f32(w)} for kind, obj, w in frames],
            "components": comps}


def model(d, seed, poses=False):
    """A position model of dimension d, or (poses) a pose model: D = 3, its arm sections over the
    12 tangent coordinates [p; u; v; w] (a chart of dimension 6) with a base quaternion per
    component and frame, its relative-motion section over positions."""
    rng = Lcg(seed)
    duration = 4.0
    samples = 101
    arm = 6 if poses else d
    return {
        "dimension": d,
        "state": "poses" if poses else "positions",
        "label": "golden pose" if poses else f"golden d{d}",
        "duration": f32(duration),
        "time_step": f32(duration / (samples - 1)),
        "phase_samples": samples,
        "control_cost": f32(0.01),
        "sigma_ctrl": f32(10.0),
        "min_precision": f32(0.01),
        "max_precision": f32(1e6),
        "sections": [
            section(rng, arm, [("start", 0, 1.0), ("end", 0, 1.0), ("relative", 0, 5.0)], 2, poses),
            section(rng, arm, [("start", 0, 1.0), ("object", 1, 1.0)], 3, poses),
            section(rng, d, [("relative_start", 0, 1.0), ("relative_end", 0, 1.0)], 1),
        ],
    }


def encode(m):
    poses = m["state"] == "poses"
    body = b""
    for role, s in enumerate(m["sections"]):
        d = 6 if poses and role < 2 else m["dimension"]
        body += struct.pack("<BBBB", role, len(s["components"]), len(s["frames"]), 0)
        for f in s["frames"]:
            body += struct.pack("<BBHf", KINDS[f["kind"]], f["object"], 0, f["weight"])
        for c in s["components"]:
            body += struct.pack("<fff", c["prior"], c["phase_mean"], c["phase_variance"])
            for cf in c["in_frame"]:
                body += struct.pack(f"<{2 * d}f", *cf["offset"])
                body += struct.pack(f"<{2 * d}f", *cf["slope"])
                cov = cf["covariance"]
                body += struct.pack(f"<{d * (2 * d + 1)}f",
                                    *[cov[r][c] for r in range(2 * d) for c in range(r, 2 * d)])
                if "base" in cf:
                    body += struct.pack("<4f", *cf["base"])
    total = HEADER_SIZE + len(body) + 4
    label = m["label"].encode("ascii").ljust(40, b"\0")
    header = (MAGIC + struct.pack("<HHII", 2 if poses else 1, 0, 0x01020304, total)
              + struct.pack("<BBBB", m["dimension"], len(m["sections"]), 4, 1 if poses else 0)
              + struct.pack("<ffHH", m["duration"], m["time_step"], m["phase_samples"], 0)
              + struct.pack("<ffff", m["control_cost"], m["sigma_ctrl"], m["min_precision"],
                            m["max_precision"])
              + label + struct.pack("<I", 0))
    assert len(header) == HEADER_SIZE
    blob = header + body
    return blob + struct.pack("<I", zlib.crc32(blob) & 0xFFFFFFFF)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for stem, m in (("model_v1_d3", model(3, 3)), ("model_v1_d2", model(2, 2)),
                    ("model_v2_pose", model(3, 6, poses=True))):
        with open(os.path.join(out, stem + ".birp"), "wb") as f:
            f.write(encode(m))
        with open(os.path.join(out, stem + ".json"), "w") as f:
            json.dump(m, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
