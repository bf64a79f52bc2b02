#!/usr/bin/env python3
"""The benchmark: whole-process wall time and peak memory of rotkey, side by side with gltfpack
and glTF-Transform when they are installed, on the synthetic GLBs of bench/generate.py.

    bench/run.py [--sizes small,medium,large] [--runs 5] [--work DIR] [--rotkey PATH] [--chain]

With --chain the nodes form one chain 0.05 apart (bench/generate.py --chain), and the rows of
--tolerance-distance join the others.

Runs of the tools alternate (rotkey, gltfpack, ..., rotkey, gltfpack, ...) so that a slow
moment of the machine hurts all of them alike; the table shows medians. Peak memory is the
child's maximum resident set from wait4(). The error column is the largest angle between each
tool's output keys and the input played by float64 slerp at the output's own times.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))
from gltf_oracle import Asset  # noqa: E402
from generate import SIZES  # noqa: E402


def run_once(command, work, allowed=(0,)):
    """(wall seconds, peak RSS bytes, exit code) of one run; raises if the command exits with a
    code not in `allowed`. GNU time's %M
    is the tool's own peak; wait4's would include this Python process, which the child is
    forked from (about 30 MB), and hide the small runs."""
    gnu_time = os.path.exists("/usr/bin/time")
    peak_file = os.path.join(work, "peak.txt")
    # Every tool writes a new file: replacing the last run's output would time the file system
    # freeing it (50 ms for 80 MB here), for whichever tool happens to overwrite.
    output = command[command.index("-o") + 1] if "-o" in command else command[-1]
    if os.path.isfile(output):
        os.unlink(output)
    wrapped = ["/usr/bin/time", "-f", "%M", "-o", peak_file] + command if gnu_time else command
    start = time.perf_counter()
    process = subprocess.Popen(wrapped, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    err = process.stderr.read().decode(errors="replace")
    process.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code not in allowed:
        raise RuntimeError(f"{' '.join(command)} failed: {err.strip()}")
    peak_kb = int(open(peak_file).read().split()[-1]) if gnu_time else usage.ru_maxrss
    return wall, peak_kb * 1024, code


def max_error_rad(source_path, output_path):
    """Largest angle between the output's rotation keys and float64 slerp of the input."""
    source, output = Asset(source_path), Asset(output_path)
    names = {n: node.get("name") for n, node in enumerate(output.doc.get("nodes", []))}
    by_name = {source.doc["nodes"][c["node"]]["name"]: c for c in source.channels() if c["path"] == "rotation"}
    worst = 0.0
    for channel in output.channels():
        if channel["path"] != "rotation" or names.get(channel["node"]) not in by_name:
            continue
        reference = by_name[names[channel["node"]]]
        t_in = reference["times"].astype(np.float64)
        q_in = reference["values"][:, 0].astype(np.float64)
        q_in /= np.linalg.norm(q_in, axis=1, keepdims=True)
        t = channel["times"].astype(np.float64)
        got = channel["values"][:, 0].astype(np.float64)
        got /= np.linalg.norm(got, axis=1, keepdims=True)
        k = np.clip(np.searchsorted(t_in, t, side="right") - 1, 0, len(t_in) - 2)
        u = np.clip((t - t_in[k]) / (t_in[k + 1] - t_in[k]), 0.0, 1.0)[:, None]
        a, b = q_in[k], q_in[k + 1].copy()
        d = np.sum(a * b, axis=1)
        b[d < 0] *= -1
        theta = np.arccos(np.clip(np.abs(d), 0.0, 1.0))[:, None]
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.sin(theta)
            slerped = np.where(s > 1e-12, (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / s, a + (b - a) * u)
        slerped /= np.linalg.norm(slerped, axis=1, keepdims=True)
        flip = np.sum(slerped * got, axis=1) < 0
        got[flip] *= -1
        angle = 4 * np.arctan2(np.linalg.norm(slerped - got, axis=1), np.linalg.norm(slerped + got, axis=1))
        worst = max(worst, float(angle.max()))
    return worst


def gltf_transform_command():
    """glTF-Transform's CLI, only if installed (npx --no-install never downloads)."""
    if shutil.which("gltf-transform"):
        return ["gltf-transform"]
    if shutil.which("npx") and subprocess.run(["npx", "--no-install", "@gltf-transform/cli", "--version"],
                                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
        return ["npx", "--no-install", "@gltf-transform/cli"]
    return None


def cases(rotkey, work, size, chain):
    """(label, command, output) for every tool present."""
    source = os.path.join(work, f"{size}.glb")
    out = lambda name: os.path.join(work, f"{size}-{name}.glb")  # noqa: E731
    if chain:
        # A world-space bound over the chain (10 m long at the large size), at two distances.
        for distance in ("1", "0.1"):
            yield f"rotkey tolerance-distance {distance}", [rotkey, "resample", source, "-o", out("rotkey-distance"), "--fps", "60", "--method", "slerp",
                                                           "--tolerance-distance", distance], None
    yield "rotkey slerp", [rotkey, "resample", source, "-o", out("rotkey-slerp"), "--fps", "60", "--method", "slerp"], out("rotkey-slerp")
    yield "rotkey bezier", [rotkey, "resample", source, "-o", out("rotkey-bezier"), "--fps", "60", "--method", "bezier"], None
    yield "rotkey tolerance 0.1", [rotkey, "resample", source, "-o", out("rotkey-tol"), "--fps", "60", "--tolerance", "0.1"], None
    # Bézier is not a chain of arcs: its refinement checks several points an interval.
    yield "rotkey bezier tolerance 0.1", [rotkey, "resample", source, "-o", out("rotkey-bezier-tol"), "--fps", "60", "--method", "bezier",
                                          "--tolerance", "0.1"], None
    # CUBICSPLINE keys fitted within the same tolerance of the slerp and the Bézier curve.
    yield "rotkey cubicspline tol 0.1", [rotkey, "resample", source, "-o", out("rotkey-cubic-tol"), "--fps", "60", "--tolerance", "0.1",
                                         "--output-interpolation", "cubicspline"], None
    yield "rotkey bezier cubicspline tol 0.1", [rotkey, "resample", source, "-o", out("rotkey-bezier-cubic-tol"), "--fps", "60", "--method", "bezier",
                                                "--tolerance", "0.1", "--output-interpolation", "cubicspline"], None
    # Compressed (EXT_meshopt_compression): the same tolerance held for what a player decodes.
    yield "rotkey tolerance 0.1 --compress", [rotkey, "resample", source, "-o", out("rotkey-tol-cc"), "--fps", "60", "--tolerance", "0.1",
                                              "--compress"], None
    # At 60 fps every sample of the 120 Hz input is a key; at 50 fps most fall between keys,
    # where slerp and Bézier have to be evaluated.
    yield "rotkey slerp --fps 50", [rotkey, "resample", source, "-o", out("rotkey-slerp-50"), "--fps", "50", "--method", "slerp"], out("rotkey-slerp-50")
    yield "rotkey bezier --fps 50", [rotkey, "resample", source, "-o", out("rotkey-bezier-50"), "--fps", "50", "--method", "bezier"], None
    if shutil.which("gltfpack"):
        yield "gltfpack -noq -af 60", ["gltfpack", "-i", source, "-o", out("gltfpack"), "-noq", "-af", "60"], out("gltfpack")
        yield "gltfpack -cc", ["gltfpack", "-i", source, "-o", out("gltfpack-cc"), "-cc"], None
    transform = gltf_transform_command()
    if transform:
        yield "glTF-Transform copy", transform + ["copy", source, out("gltf-transform")], None
        yield "glTF-Transform resample", transform + ["resample", source, out("gltf-transform-resample")], None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="small,medium,large")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "rotkey-bench"))
    parser.add_argument("--rotkey", default=os.path.join(HERE, "..", "build", "rotkey"))
    parser.add_argument("--chain", action="store_true", help="the nodes form one chain; adds the --tolerance-distance rows")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)

    print(f"{'size':12} {'tool':33} {'wall s':>8} {'peak MB':>8} {'Mkeys/s':>8} {'x rotkey time':>13} {'x rotkey mem':>12} {'max error rad':>13}")
    for size in args.sizes.split(","):
        channels, keys = SIZES[size]
        name = size + ("-chain" if args.chain else "")
        source = os.path.join(args.work, f"{name}.glb")
        if not os.path.exists(source):
            subprocess.run([sys.executable, os.path.join(HERE, "generate.py"), size, source] + (["--chain"] if args.chain else []), check=True)
        todo = list(cases(args.rotkey, args.work, name, args.chain))
        walls, peaks = {c[0]: [] for c in todo}, {c[0]: [] for c in todo}
        unmet = set()  # a tolerance rotkey could not meet (exit 3): timed, and said so
        for _ in range(args.runs):
            for label, command, _ in todo:
                allowed = (0, 3) if command[0] == args.rotkey and any(o.startswith("--tolerance") for o in command) else (0,)
                wall, peak, code = run_once(command, args.work, allowed)
                walls[label].append(wall)
                peaks[label].append(peak)
                if code == 3:
                    unmet.add(label)
        base_wall = statistics.median(walls["rotkey slerp"])
        base_peak = statistics.median(peaks["rotkey slerp"])
        for label, _, output in todo:
            wall, peak = statistics.median(walls[label]), statistics.median(peaks[label])
            error = "unmet: exit 3" if label in unmet else f"{max_error_rad(source, output):.2e}" if output else ""
            print(f"{name:12} {label:33} {wall:8.3f} {peak / 2**20:8.1f} {channels * keys / wall / 1e6:8.1f} "
                  f"{wall / base_wall:13.2f} {peak / base_peak:12.2f} {error:>13}", flush=True)


if __name__ == "__main__":
    main()
