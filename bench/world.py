#!/usr/bin/env python3
"""The world-space tolerance benchmark: keys, bytes, measured world error and time of
`rotkey resample --tolerance-distance D` in place, against the best uniform `--tolerance DEG`:
the largest angle (found by bisection) whose measured world error is no larger than
--tolerance-distance's own measured error; and against `gltf-transform resample` (npm
@gltf-transform/cli 4.5.1, test-only) at the largest --tolerance found the same way. Measured = tests/world_fk.py: an independent
forward kinematics at 240 Hz and every key, every node's origin and the points within its
longest child offset.

    bench/world.py [--assets fox,cesiumman,cmu,chain] [--work DIR] [--rotkey PATH]
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "tests"))
from gltf_oracle import Asset  # noqa: E402
from world_fk import deep_chain, dense_times, gltf_skeleton, rest_shells, world_errors  # noqa: E402

DATA = os.path.join(ROOT, "tests", "data")
# asset: (source, distance in its scene units)
ASSETS = {
    "fox": (os.path.join(DATA, "gltf", "bevy", "Fox.glb"), 0.05),
    "cesiumman": (os.path.join(DATA, "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb"), 0.005),
    "cmu": (os.path.join(DATA, "bvh", "assimp", "01_01.bvh"), 0.01),
    "chain": (None, 0.01),
}


def source_of(name, work, rotkey):
    path, _ = ASSETS[name]
    if name == "chain":
        return str(deep_chain(__import__("pathlib").Path(work) / "chain.gltf"))
    if path.endswith(".bvh"):
        out = os.path.join(work, "cmu.glb")
        subprocess.run([rotkey, "convert", path, "-o", out, "--scale", "0.056444"], check=True)
        return out
    return path


def measured(source, output):
    """The largest world error over every node and animation."""
    played, intended = Asset(output), Asset(source)
    worst = 0.0
    for animation in range(len(intended.doc.get("animations", []))):
        ts = dense_times(*[c["times"] for c in played.channels() + intended.channels() if c["animation"] == animation])
        reference = gltf_skeleton(source, ts, animation)
        worst = max(worst, max(world_errors(gltf_skeleton(output, ts, animation), reference, rest_shells(reference)).values()))
    return worst


def resample(rotkey, source, output, *options):
    report = output + ".json"
    start = time.perf_counter()
    subprocess.run([rotkey, "resample", source, "-o", output, "--report", report, *options], check=True)
    seconds = time.perf_counter() - start
    keys = sum(c["keys_out"] for c in json.load(open(report))["channels"])
    return keys, os.path.getsize(output), measured(source, output), seconds


GLTF_TRANSFORM = os.path.join(ROOT, "tests", "validator", "node_modules", ".bin", "gltf-transform")


def gltf_transform(source, output, tolerance):
    start = time.perf_counter()
    subprocess.run([GLTF_TRANSFORM, "resample", source, output, "--tolerance", f"{tolerance:.6g}"], check=True, capture_output=True)
    seconds = time.perf_counter() - start
    keys = sum(len(c["times"]) for c in Asset(output).channels())
    return keys, os.path.getsize(output), measured(source, output), seconds


def best_within(error, attempt, low, high):
    """The largest setting in [low, high] (bisection on a log scale) whose measured error is
    within `error`, with attempt(setting)'s result; None when even `low` is not."""
    best = None
    for _ in range(14):
        setting = float(np.sqrt(low * high))
        result = attempt(setting)
        if result[2] <= error:
            low, best = setting, (setting, result)
        else:
            high = setting
    return best


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--assets", default="fox,cesiumman,cmu,chain")
    parser.add_argument("--work", default="/tmp/rotkey-bench-world")
    parser.add_argument("--rotkey", default=os.path.join(ROOT, "build", "rotkey"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    print("| asset | D | setting | keys | bytes | measured world error | time |")
    print("|---|---|---|---|---|---|---|")
    for name in args.assets.split(","):
        source = source_of(name, args.work, args.rotkey)
        distance = ASSETS[name][1]
        out = os.path.join(args.work, name + "-distance.glb")
        keys, size, error, seconds = resample(args.rotkey, source, out, "--tolerance-distance", str(distance))
        keys_in = sum(len(c["times"]) for c in Asset(source).channels())
        print(f"| {name} | {distance:g} | input | {keys_in} | {os.path.getsize(source)} | 0 | |")
        print(f"| {name} | {distance:g} | --tolerance-distance {distance:g} | {keys} | {size} | {error:.3g} | {seconds:.2f} s |")
        uniform = os.path.join(args.work, name + "-uniform.glb")
        best = best_within(error, lambda angle: resample(args.rotkey, source, uniform, "--tolerance", f"{angle:.6g}"), 1e-4, 10.0)
        if best:
            angle, (ukeys, usize, uerror, useconds) = best
            print(f"| {name} | {distance:g} | best uniform --tolerance {angle:.3g} | {ukeys} | {usize} | {uerror:.3g} | {useconds:.2f} s |")
            print(f"| {name} | | ratio | {keys / ukeys:.2f}x | {size / usize:.2f}x | | |", flush=True)
        transformed = os.path.join(args.work, name + "-gltf-transform.glb")
        best = best_within(error, lambda tolerance: gltf_transform(source, transformed, tolerance), 1e-7, 1.0)
        if best:
            tolerance, (tkeys, tsize, terror, tseconds) = best
            print(f"| {name} | {distance:g} | gltf-transform resample --tolerance {tolerance:.3g} | {tkeys} | {tsize} | {terror:.3g} | {tseconds:.2f} s |")
            print(f"| {name} | | ratio | {keys / tkeys:.2f}x | {size / tsize:.2f}x | | |", flush=True)


if __name__ == "__main__":
    main()
