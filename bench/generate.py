#!/usr/bin/env python3
"""Synthetic animated GLBs for the benchmark: CHANNELS rotation channels of KEYS LINEAR keys at
120 Hz, each channel with its own time accessor (as most exporters write them), smooth random
motion with holds, and 5% of the keys stored with the opposite quaternion sign (as real
exporters do). The large size is the issue's 10M-key, 200 MB file.

    bench/generate.py small|medium|large OUT.glb [--chain]

With --chain the nodes form one chain, each 0.05 from its parent (the hierarchy that
--tolerance-distance is measured on).
"""
import json
import struct
import sys

import numpy as np

SIZES = {"small": (4, 600), "medium": (40, 12000), "large": (200, 50000)}
RATE = 120.0


def smooth_rotations(rng, keys):
    """Unit quaternions (keys, 4) xyzw: integrated smoothed angular velocity, with holds."""
    velocity = rng.normal(size=(keys // 60 + 2, 3)) * 2.0
    t = np.arange(keys) / 60.0
    base = np.arange(len(velocity))
    omega = np.stack([np.interp(t, base, velocity[:, c]) for c in range(3)], axis=1)
    hold = (np.sin(np.arange(keys) / 500.0 * 2 * np.pi + rng.uniform(0, 6)) > 0.7)
    omega[hold] = 0.0
    dt = 1.0 / RATE
    q = np.empty((keys, 4))
    current = np.array([0.0, 0.0, 0.0, 1.0])
    # Exact composition of small steps: q_{k+1} = q_k · exp(ω dt / 2)
    angles = np.linalg.norm(omega, axis=1) * dt
    axes = np.divide(omega, np.linalg.norm(omega, axis=1, keepdims=True), out=np.zeros_like(omega), where=np.linalg.norm(omega, axis=1, keepdims=True) > 0)
    steps = np.column_stack([axes * np.sin(angles / 2)[:, None], np.cos(angles / 2)])
    for k in range(keys):
        q[k] = current
        x1, y1, z1, w1 = current
        x2, y2, z2, w2 = steps[k]
        current = np.array([w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2])
        current /= np.linalg.norm(current)
    flips = rng.random(keys) < 0.05
    q[flips] *= -1
    return q


def main():
    size, path = sys.argv[1], sys.argv[2]
    channels, keys = SIZES[size]
    rng = np.random.default_rng(7)
    times = (np.arange(keys) / RATE).astype(np.float32).tobytes()
    chunks, accessors, views, offset = [], [], [], 0

    def add(data, accessor):
        nonlocal offset
        chunks.append(data)
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        accessors.append(dict(accessor, bufferView=len(views) - 1, componentType=5126, count=keys))
        offset += len(data)

    first = smooth_rotations(rng, keys)
    for c in range(channels):
        # Channels are time shifts of one motion (with the flips moving along), which keeps
        # generation fast for the large size without making channels identical.
        shift = int(rng.integers(0, keys))
        add(times, {"type": "SCALAR", "min": [0.0], "max": [float(np.float32((keys - 1) / RATE))]})
        add(np.roll(first, shift, axis=0).astype(np.float32).tobytes(), {"type": "VEC4"})
    chain = sys.argv[3:] == ["--chain"]
    nodes = [{"name": f"joint{c}"} for c in range(channels)]
    if chain:
        for c in range(channels - 1):
            nodes[c]["children"] = [c + 1]
            nodes[c + 1]["translation"] = [0.0, 0.05, 0.0]
    doc = {
        "asset": {"version": "2.0", "generator": "rotkey bench/generate.py"},
        "scene": 0, "scenes": [{"nodes": [0] if chain else list(range(channels))}],
        "nodes": nodes,
        "animations": [{"name": "bench", "channels": [{"sampler": c, "target": {"node": c, "path": "rotation"}} for c in range(channels)],
                        "samplers": [{"input": 2 * c, "output": 2 * c + 1, "interpolation": "LINEAR"} for c in range(channels)]}],
        "accessors": accessors, "bufferViews": views, "buffers": [{"byteLength": offset}],
    }
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary = b"".join(chunks)
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, total))
        f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        f.write(struct.pack("<II", len(binary), 0x004E4942) + binary)


if __name__ == "__main__":
    main()
