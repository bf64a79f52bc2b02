#!/usr/bin/env python3
"""The compact-output benchmark: animation bytes and true error of rotkey --compress against
gltfpack 1.3 (npm, test-only) on Fox, CesiumMan, CMU 01_01 (BVH converted to GLB) and the
synthetic large file of bench/generate.py.

    bench/compact.py [--assets fox,cesiumman,cmu,large] [--work DIR] [--rotkey PATH]

gltfpack -cc -af 0 keeps every input time and its only error is its 12-bit quaternions; E is that
error, measured. rotkey then reduces in place with --compress --tolerance E, and with 0.1.
gltfpack's default -cc (resampled to 30 fps) is shown too. Animation bytes are the bufferViews
that animation samplers use (compressed where compressed), also gzip -9'ed. The true max error
is that of an independent player (tests/gltf_oracle.py: decode, normalise, slerp) at 240 Hz and
at every key of either, over each output decoded by meshoptimizer's own JavaScript decoder,
against the input; a channel an output leaves out plays its node's rest rotation.
"""
import argparse
import gzip
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "tests"))
from gltf_oracle import Asset, rotation_angles, sample_many  # noqa: E402

NODE_MODULES = os.path.join(ROOT, "tests", "validator", "node_modules")
DATA = os.path.join(ROOT, "tests", "data")
ASSETS = {
    "fox": os.path.join(DATA, "gltf", "bevy", "Fox.glb"),
    "cesiumman": os.path.join(DATA, "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb"),
    "cmu": os.path.join(DATA, "bvh", "assimp", "01_01.bvh"),
    "large": None,
}


def source_of(name, work, rotkey):
    """The asset as a GLB in `work`."""
    path = os.path.join(work, f"{name}.glb")
    if os.path.exists(path):
        return path
    if name == "large":
        subprocess.run([sys.executable, os.path.join(HERE, "generate.py"), "large", path], check=True)
    elif name == "cmu":
        # BVH lengths are centimetres; gltfpack and rotkey read the GLB in metres alike.
        subprocess.run([rotkey, "convert", ASSETS[name], "-o", path, "--scale", "0.01"], check=True)
    else:
        with open(ASSETS[name], "rb") as f, open(path, "wb") as out:
            out.write(f.read())
    return path


def animation_bytes(path):
    """(stored bytes, gzip -9 of them) of the bufferViews animation samplers use."""
    asset = Asset(path)
    doc = asset.doc
    views = sorted({doc["accessors"][s[k]]["bufferView"] for a in doc.get("animations", []) for s in a["samplers"] for k in ("input", "output")})
    stored = b""
    for v in views:
        view = doc["bufferViews"][v]
        compressed = view.get("extensions", {}).get("EXT_meshopt_compression")
        place = compressed or view
        start = place.get("byteOffset", 0)
        stored += bytes(asset.buffers[place["buffer"]][start:start + place["byteLength"]])
    return len(stored), len(gzip.compress(stored, 9))


def decoded(path, work):
    """The file as meshoptimizer's JavaScript decoder reads it, uncompressed."""
    if "EXT_meshopt_compression" not in Asset(path).doc.get("extensionsUsed", []):
        return path
    out = os.path.join(work, os.path.basename(path) + ".decoded.gltf")
    subprocess.run(["node", os.path.join(ROOT, "tests", "validator", "meshopt_decode.js"), path, out], check=True)
    return out


def true_max_error_deg(source, output):
    """Largest rotation angle between the output's playback and the input's, matched by
    animation and node names, at 240 Hz and every key of either."""
    def by_name(asset):
        nodes = asset.doc.get("nodes", [])
        return {(c["name"], nodes[c["node"]].get("name", str(c["node"]))): c for c in asset.channels() if c["path"] == "rotation"}
    reference, played = Asset(source), Asset(output)
    rest = {node.get("name"): np.array(node.get("rotation", [0, 0, 0, 1]), float) for node in played.doc.get("nodes", [])}
    got = by_name(played)
    worst = 0.0
    for key, channel in by_name(reference).items():
        t0, t1 = channel["times"][0], channel["times"][-1]
        ts = np.linspace(t0, t1, int((t1 - t0) * 240) + 2)
        mine = got.get(key)
        keys = [channel["times"]] + ([mine["times"]] if mine else [])
        ts = np.unique(np.concatenate([ts] + keys))
        shown = sample_many(mine, ts) if mine else np.repeat(rest[key[1]][None, :], len(ts), axis=0)
        worst = max(worst, float(rotation_angles(shown, sample_many(channel, ts)).max()))
    return np.degrees(worst)


def run(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--assets", default="fox,cesiumman,cmu,large")
    parser.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "rotkey-compact"))
    parser.add_argument("--rotkey", default=os.path.join(ROOT, "build", "rotkey"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    gltfpack = ["node", os.path.join(NODE_MODULES, "gltfpack", "cli.js")]
    print(f"{'asset':10} {'tool':34} {'anim bytes':>10} {'gzip':>9} {'x gltfpack':>10} {'max err deg':>11} {'wall s':>7}")
    for name in args.assets.split(","):
        source = source_of(name, args.work, args.rotkey)
        out = lambda tag: os.path.join(args.work, f"{name}-{tag}.glb")  # noqa: E731
        rows = []
        wall = run(gltfpack + ["-i", source, "-o", out("gltfpack-af0"), "-cc", "-af", "0"])
        reference_error = true_max_error_deg(source, decoded(out("gltfpack-af0"), args.work))
        rows.append(("gltfpack 1.3 -cc -af 0", out("gltfpack-af0"), wall))
        wall = run(gltfpack + ["-i", source, "-o", out("gltfpack-cc"), "-cc"])
        rows.append(("gltfpack 1.3 -cc (30 fps)", out("gltfpack-cc"), wall))
        # E rounded up to the 4 digits a user would type: rotkey is held to a little more.
        tolerance = f"{np.ceil(reference_error * 1e4) / 1e4:.4f}"
        for label, deg in ((f"rotkey --compress --tolerance {tolerance}", tolerance), ("rotkey --compress --tolerance 0.1", "0.1")):
            tag = f"rotkey-{deg}"
            wall = run([args.rotkey, "resample", source, "-o", out(tag), "--compress", "--tolerance", deg])
            rows.append((label, out(tag), wall))
        base = animation_bytes(out("gltfpack-af0"))[0]
        for label, path, wall in rows:
            stored, zipped = animation_bytes(path)
            error = reference_error if path == out("gltfpack-af0") else true_max_error_deg(source, decoded(path, args.work))
            print(f"{name:10} {label:34} {stored:10d} {zipped:9d} {stored / base:10.2f} {error:11.4f} {wall:7.2f}", flush=True)


if __name__ == "__main__":
    main()
