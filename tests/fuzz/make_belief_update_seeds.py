#!/usr/bin/env python3
"""Writes the seed corpus of belief_update_fuzz (tests/fuzz/corpus/belief_update), in the byte
layout that tests/fuzz/belief_update_fuzz.cc decodes. Each seed is a named situation of
docs/faults.md's numerical sweep, so the fuzzer starts from inputs that reach deep into the
update. Run from anywhere: python3 tests/fuzz/make_belief_update_seeds.py"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "belief_update")


def scalar(v):
    """A value v = m * 10^e as the target's Scalar() reads it (tag 24+, e, 16-bit m)."""
    if v == 0.0:
        return bytes([0])
    e = 0
    while abs(v) >= 1.0:
        v /= 10.0
        e += 1
    while abs(v) < 0.1:
        v *= 10.0
        e -= 1
    m = max(-32768, min(32767, round(v * 32768)))
    return bytes([200, e + 20]) + struct.pack(">h", m)


def raw(v):
    """A raw 8-byte double (tag 16)."""
    return bytes([16]) + struct.pack(">d", v)


def vec(*vs):
    return b"".join(scalar(v) for v in vs)


def cov2(sxx, syy):
    """A diagonal 2x2 covariance: selector 1 (G G' + diag), G = 0, d = (sxx, syy)."""
    return bytes([1]) + vec(0, 0, 0, 0) + vec(sxx, syy)


def walled(flags, means_covs, modes, steps):
    """Walled domain (flag bit 0), L components, mode probabilities, (u, z) steps."""
    out = bytes([flags | 1, len(means_covs) - 1]) + vec(*([1.0] * len(means_covs)))
    for mean, cov in means_covs:
        out += vec(*mean) + cov
    out += vec(*modes) + bytes([len(steps) - 1])
    for u, z in steps:
        out += vec(*u) + vec(*z)
    return out


SEEDS = {
    "walled_free": walled(8, [((5, 5), cov2(1, 1))], (1, 0, 0, 0),
                          [((-1, -1), (4, 4)), ((-1, -1), (3, 3))]),
    "walled_at_left_wall": walled(8, [((-1.95, 3), cov2(0.01, 2))], (0.5, 0.5, 0, 0),
                                  [((-1, -1), (-2, 2)), ((0, -1), (-2, 1))]),
    "walled_corner": walled(8, [((-1.9, -1.9), cov2(0.1, 0.1))], (1, 1, 1, 0),
                            [((-1, -1), (-2, -2))]),
    "walled_ten_sigma": walled(8, [((5, 5), cov2(1e-4, 1e-4))], (1, 0, 0, 0),
                               [((0, 0), (5 + 10 * 15 ** 0.5, 5))]),
    "walled_near_singular": walled(8, [((3, 3), cov2(1e-14, 1))], (1, 0, 0, 0),
                                   [((0.5, 0.5), (3, 3))]),
    "walled_huge_scale": walled(8, [((1e8, -1e8), cov2(1e16, 1e16))], (1, 0, 0, 0),
                                [((1e6, 1e6), (1e8, 1e8))]),
    "walled_tiny_scale": walled(0, [((1e-9, 1e-9), cov2(1e-18, 1e-18))], (1, 0, 0, 1),
                                [((1e-9, 0), (0, 0))]),
    "walled_mixture": walled(8, [((5, 5), cov2(1, 1)), ((-1.95, 0), cov2(0.01, 1)),
                                 ((0, -1.95), cov2(1, 0.01))], (1, 1, 1, 1),
                             [((-1, -1), (0, 0)), ((-1, -1), (-2, -2))]),
    "walled_prior_weights": walled(2 | 8, [((-1.95, 3), cov2(0.01, 2))], (0.5, 0.5, 0, 0),
                                   [((-1, -1), (8, 2))]),
    "walled_fixed_samples": walled(4 | 8, [((-1.8, -1.8), cov2(0.5, 0.5))], (1, 1, 1, 0),
                                   [((-0.5, -0.5), (-2, -2))]),
    "walled_nan_observation": walled(8, [((5, 5), cov2(1, 1))], (1, 0, 0, 0), [((0, 0), (0, 0))])
    [:-4] + raw(float("nan")),
    # A fuzzed 1-D model: n = m = k = 1, Q = 2 (default mode and [2, 2 + w]).
    "model_1d": bytes([0]) + bytes([0, 0, 0, 1]) + vec(1, 1, 1, 0, 0) + bytes([1]) + vec(0, 0.1)
    + bytes([1]) + vec(0, 1) + vec(0.5) + vec(1, 1, 1, 0, 0) + bytes([1]) + vec(0, 0.1)
    + bytes([1]) + vec(0, 0.01) + bytes([0]) + vec(1) + vec(2) + bytes([1]) + vec(1, 0.1)
    + vec(1, 1) + bytes([1]) + vec(0.5, 2.2),
}

os.makedirs(OUT, exist_ok=True)
for name, data in SEEDS.items():
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)
print(f"wrote {len(SEEDS)} seeds to {OUT}")
