#!/usr/bin/env python3
"""The spline-output benchmark: rotation keys, animation bytes, reported error and wall time of
rotkey resample --tolerance T written LINEAR and CUBICSPLINE, for the input's own curve (slerp
between its keys) and for --method bezier, on Fox, CesiumMan, CMU 01_01 (BVH converted to GLB)
and the synthetic large file of bench/generate.py.

    bench/spline.py [--assets fox,cesiumman,cmu,large] [--tolerance 0.1] [--work DIR] [--rotkey PATH]

Animation bytes are the bufferViews animation samplers use. The errors are rotkey's reported
bounds; tests/cli/test_cubicspline.py checks them with an independent player.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from compact import ASSETS, animation_bytes, source_of  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--assets", default="fox,cesiumman,cmu,large")
    parser.add_argument("--tolerance", default="0.1")
    parser.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "rotkey-spline"))
    parser.add_argument("--rotkey", default=os.path.join(HERE, "..", "build", "rotkey"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    print("| asset | curve | output | rotation keys | animation bytes | max error deg | wall s | keys vs LINEAR | bytes vs LINEAR |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in args.assets.split(","):
        assert name in ASSETS, name
        source = source_of(name, args.work, args.rotkey)
        # The grid of the large file's 120 Hz keys at 60 fps; the others are reduced in place.
        grid = ["--fps", "60"] if name == "large" else []
        for curve in ("source", "bezier"):
            linear, linear_failed = None, False
            for interpolation in ("linear", "cubicspline"):
                out, report = os.path.join(args.work, f"{name}-{curve}-{interpolation}.glb"), os.path.join(args.work, "report.json")
                command = [args.rotkey, "resample", source, "-o", out, *grid, "--method", curve, "--tolerance", args.tolerance,
                           "--output-interpolation", interpolation, "--report", report]
                start = time.perf_counter()
                code = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
                wall = time.perf_counter() - start
                if code != 0:
                    linear_failed = True
                    print(f"| {name} | {curve} | {interpolation} | exit {code} | | | {wall:.2f} | | |", flush=True)
                    continue
                channels = json.load(open(report))["channels"]
                keys = sum(c["keys_out"] for c in channels if c["path"] == "rotation")
                worst = max(c["max_error_deg"] for c in channels if c["path"] == "rotation")
                size = animation_bytes(out)[0]
                ratios = f"{keys / linear[0]:.2f} | {size / linear[1]:.2f}" if linear else " | " if linear_failed else "1 | 1"
                linear = linear or (keys, size)
                print(f"| {name} | {curve} | {interpolation} | {keys:,} | {size:,} | {worst:.4f} | {wall:.2f} | {ratios} |", flush=True)


if __name__ == "__main__":
    main()
