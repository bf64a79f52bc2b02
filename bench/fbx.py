#!/usr/bin/env python3
"""FBX in, against the usual chain: rotkey reads the FBX curves and resamples them within
--tolerance 0.1; the chain bakes every frame at 30 fps (here by rotkey's exact evaluation, which
is what a baker such as FBX2glTF writes, and faster than one) and then runs `gltf-transform
resample` (npm @gltf-transform/cli, test-only) at the largest --tolerance whose true error stays
within 0.1°. True error: every rotation channel's local rotation against the FBX curves
evaluated independently (tests/fbx/fbx_files.py) at 1 kHz, every key and every output segment's middle.

    bench/fbx.py [--joints 40] [--seconds 60] [--work DIR] [--rotkey PATH]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, os.path.join(ROOT, "tests", "fbx"))
from fbx_files import CUBIC, LINEAR, ORDERS, Key, Node, Scene, frame_time, local_rotations  # noqa: E402
from gltf_oracle import Asset, sample_many  # noqa: E402
from world_fk import gltf_skeleton  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

GLTF_TRANSFORM = os.path.join(ROOT, "tests", "validator", "node_modules", ".bin", "gltf-transform")


def character(joints, seconds, seed=7):
    """A tree of `joints` joints keyed as an animator keys them: every angle its own cubic keys
    every 4 to 12 frames at 30 fps with near-auto tangents (a tenth weighted, a twentieth of the
    segments linear), all six rotation orders, pre-rotations on half the joints."""
    rng = np.random.default_rng(seed)
    scene = Scene()
    nodes = []
    for j in range(joints):
        parent = nodes[(j - 1) // 2] if j else None
        node = scene.add(Node(f"joint{j}", parent, order=ORDERS[j % 6], translation=(0, 10.0 if j else 100.0, 0),
                              pre=tuple(rng.uniform(-40, 40, 3)) if j % 2 else (0, 0, 0)))
        nodes.append(node)
        for a in range(3):
            frames = [0]
            while frames[-1] < seconds * 30:
                frames.append(min(seconds * 30, frames[-1] + int(rng.integers(4, 13))))
            values = np.cumsum(rng.uniform(-8, 8, len(frames))) + rng.uniform(-30, 30)
            times = [frame_time(f) for f in frames]
            keys = []
            for i, (t, v) in enumerate(zip(times, values)):
                # Auto-like tangents: the central difference, as an animator's package sets them,
                # broken or weighted on some keys.
                lo, hi = max(0, i - 1), min(len(times) - 1, i + 1)
                slope = (values[hi] - values[lo]) / (times[hi] - times[lo])
                right, left = slope * rng.uniform(0.9, 1.1), slope * rng.uniform(0.9, 1.1)
                weighted = rng.random() < 0.1
                kind = LINEAR if rng.random() < 0.05 else CUBIC
                keys.append(Key(t, v, kind, right, left if i + 1 < len(times) else 0,
                                right_weight=rng.uniform(0.25, 0.4) if weighted else None,
                                next_left_weight=rng.uniform(0.25, 0.4) if weighted else None))
            # next_left_slope belongs to the next key's left side: shift them by one.
            for i in range(len(keys) - 1):
                keys[i].next_left_slope = (values[min(len(keys) - 1, i + 2)] - values[i]) / (times[min(len(keys) - 1, i + 2)] - times[i]) * rng.uniform(0.9, 1.1)
            node.curves[("rotation", a)] = keys
    return scene


def true_error(scene, output):
    """The largest angle between a rotation channel and its FBX curves (degrees)."""
    asset = Asset(output)
    worst = 0.0
    by_name = {n.name: n for n in scene.nodes}
    names = [n.get("name") for n in asset.doc["nodes"]]
    for c in asset.channels():
        if c["path"] != "rotation":
            continue
        node = by_name[names[c["node"]]]
        key_times = sorted({k.time for a in range(3) for k in node.curves.get(("rotation", a), [])})
        # 1 kHz, every FBX key, every output key and the middle of every output segment.
        ts = np.unique(np.concatenate([np.arange(0, key_times[-1], 1 / 1000), key_times, c["times"], (c["times"][1:] + c["times"][:-1]) / 2]))
        played = Rotation.from_quat(sample_many(c, ts))
        worst = max(worst, np.degrees((played * local_rotations(node, ts).inv()).magnitude()).max())
    return worst


def world_error(scene, output, rate=120):
    """The largest distance between a joint's origin as the output plays it and as the FBX
    formula puts it (metres: the file is in centimetres), at about `rate` Hz; outputs that begin
    after 0 (Blender starts at frame 1) are compared from their first key on."""
    first = min(c["times"][0] for c in Asset(output).channels())
    ts = np.arange(first + 0.37 / rate, scene.end(), 0.999 / rate)  # off every bake's grid
    world = gltf_skeleton(output, ts)
    positions = world.world()
    worst = 0.0
    for i, t in enumerate(ts):
        fbx = scene.world(t)
        for node in scene.nodes:
            if node.name in world.names:  # Blender leaves some leaf joints out of its glTF
                worst = max(worst, np.linalg.norm(positions[world.names.index(node.name), i][:3, 3] - 0.01 * fbx[node.name][:3, 3]))
    return worst


def keys_of(output):
    return sum(len(c["times"]) for c in Asset(output).channels() if c["path"] == "rotation")


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--joints", type=int, default=40)
    parser.add_argument("--seconds", type=int, default=60)
    parser.add_argument("--work", default="/tmp/rotkey-bench-fbx")
    parser.add_argument("--rotkey", default=os.path.join(ROOT, "build", "rotkey"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    scene = character(args.joints, args.seconds)
    source = os.path.join(args.work, "character.fbx")
    with open(source, "w") as f:
        f.write(scene.text())
    fbx_keys = sum(len(k) for n in scene.nodes for k in n.curves.values())

    out = os.path.join(args.work, "rotkey.glb")
    seconds = min(timed([args.rotkey, "resample", source, "-o", out, "--tolerance", "0.1"]) for _ in range(3))
    rows = [("rotkey resample --tolerance 0.1", keys_of(out), os.path.getsize(out), true_error(scene, out), seconds, world_error(scene, out))]

    # The chain: bake at 30 fps (what the usual converters do), and where that cannot reach 0.1°,
    # at the lowest of 60, 120, 240 fps that can; then gltf-transform's largest tolerance within it.
    for fps in (30, 60, 120, 240):
        baked = os.path.join(args.work, f"baked-{fps}.glb")
        bake = min(timed([args.rotkey, "resample", source, "-o", baked, "--fps", str(fps)]) for _ in range(3))
        bake_error = true_error(scene, baked)
        rows.append((f"baked at {fps} fps", keys_of(baked), os.path.getsize(baked), bake_error, bake, world_error(scene, baked)))
        if bake_error > 0.1:
            continue
        low, high, best = 1e-6, 1.0, None
        for _ in range(12):
            tolerance = float(np.sqrt(low * high))
            chained = os.path.join(args.work, f"gltf-transform-{fps}.glb")
            spent = timed([GLTF_TRANSFORM, "resample", baked, chained, "--tolerance", f"{tolerance:.6g}"])
            error = true_error(scene, chained)
            if error <= 0.1:
                kept = os.path.join(args.work, f"gltf-transform-{fps}-best.glb")
                os.replace(chained, kept)
                low, best = tolerance, (f"baked at {fps} fps, then gltf-transform resample --tolerance {tolerance:.3g}",
                                        keys_of(kept), os.path.getsize(kept), error, bake + spent, kept)
            else:
                high = tolerance
        if best:
            rows.append(best[:5] + (world_error(scene, best[5]),))
        break
    # The usual chain for real: Blender 3.4 (Debian) imports the FBX and bakes it into glTF at
    # 30 fps, then gltf-transform resample at its default tolerance. Blender's bones have frames
    # of their own, so only world positions compare.
    if shutil.which("blender"):
        binary = os.path.join(args.work, "character-binary.fbx")  # Blender reads binary FBX only
        with open(binary, "wb") as f:
            f.write(scene.binary())
        blended = os.path.join(args.work, "blender.glb")
        script = os.path.join(args.work, "bake.py")
        with open(script, "w") as f:
            f.write(BLENDER_BAKE)
        if os.path.exists(blended):
            os.remove(blended)
        # Blender's Python is Debian's: its numpy is in dist-packages, not this interpreter's path.
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
        env["PYTHONPATH"] = "/usr/lib/python3/dist-packages"
        start = time.perf_counter()
        subprocess.run(["blender", "-b", "--factory-startup", "--python", script, "--", binary, blended], check=True, capture_output=True, env=env)
        spent = time.perf_counter() - start
        if not os.path.exists(blended):
            sys.exit("bench/fbx.py: Blender wrote no glTF (python3-numpy is what its glTF exporter needs)")
        rows.append(("Blender 3.4 import, glTF export baked at 30 fps", keys_of(blended), os.path.getsize(blended), None, spent,
                     world_error(scene, blended)))
        chained = os.path.join(args.work, "blender-gltf-transform.glb")
        more = timed([GLTF_TRANSFORM, "resample", blended, chained])
        rows.append(("... then gltf-transform resample (default tolerance)", keys_of(chained), os.path.getsize(chained), None,
                     spent + more, world_error(scene, chained)))
    print(f"{args.joints} joints, {args.seconds} s, {fbx_keys} FBX keys ({os.path.getsize(source)} bytes of ASCII FBX)\n")
    print("| chain | rotation keys | bytes | true max error (rotation) | max joint position error | time |")
    print("|---|---|---|---|---|---|")
    for name, keys, size, error, spent, distance in rows:
        shown = "—" if error is None else f"{error:.3g}°"
        print(f"| {name} | {keys:,} | {size:,} | {shown} | {distance * 1000:.3g} mm | {spent:.2f} s |")


BLENDER_BAKE = """import bpy, sys
source, output = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.fbx(filepath=source)
bpy.context.scene.render.fps = 30
bpy.ops.export_scene.gltf(filepath=output, export_format="GLB", export_animations=True, export_force_sampling=True, export_frame_step=1)
"""


if __name__ == "__main__":
    main()
