"""Shared helpers for the command-line and oracle tests: run rotkey, compare rotations."""
import json
import os
import subprocess

import numpy as np

from gltf_oracle import Asset, rotation_angles, sample_many

ROTKEY = os.environ.get("ROTKEY", os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build", "rotkey"))
SOURCE_DIR = os.environ.get("ROTKEY_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(*args, stdin=None):
    """Runs rotkey; returns (exit code, stdout bytes, stderr text)."""
    result = subprocess.run([ROTKEY, *map(str, args)], input=stdin, capture_output=True, timeout=120)
    return result.returncode, result.stdout, result.stderr.decode()


def write_json(path, document):
    with open(path, "w") as f:
        json.dump(document, f)
    return path


def angle_between(a, b):
    """Rotation angle between quaternion arrays (..., 4), modulo sign: 4·atan2(|a - b|, |a + b|)
    with b's sign matched to a, accurate near zero where 2·acos|a·b| is not."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    b = b * np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    return 4 * np.arctan2(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))


VALIDATOR_SCRIPT = os.path.join(SOURCE_DIR, "tests", "validator", "validate.js")


def validate(*paths):
    """The Khronos glTF-Validator's report for each path: {path: {errors, warnings, error_codes, messages}}."""
    result = subprocess.run(["node", VALIDATOR_SCRIPT, *map(str, paths)], capture_output=True, timeout=600)
    assert result.returncode == 0, result.stderr.decode()
    reports = [json.loads(line) for line in result.stdout.decode().splitlines()]
    return {str(p): r for p, r in zip(paths, reports)}


def assert_no_new_errors(output_report, input_report=None):
    """No validator error that the input did not already have (by code and count)."""
    allowed = (input_report or {}).get("error_codes", {})
    for code, count in output_report["error_codes"].items():
        assert count <= allowed.get(code, 0), (code, output_report["messages"])


MESHOPT_DECODER = os.path.join(SOURCE_DIR, "tests", "validator", "meshopt_decode.js")


def meshopt_decoded(source, output):
    """`source` with every compressed view decoded by meshoptimizer's JavaScript decoder (npm
    meshoptimizer, tests/validator/meshopt_decode.js), written uncompressed to `output`."""
    result = subprocess.run(["node", MESHOPT_DECODER, str(source), str(output)], capture_output=True, timeout=300)
    assert result.returncode == 0, result.stderr.decode()
    return output


def largest_differences(a, b):
    """rotkey diff's max column of every channel, as numbers."""
    code, out, err = run("diff", a, b)
    assert code == 0, err
    rows = [line.split() for line in out.decode().splitlines()[1:] if line.strip()]
    assert rows
    return [float(row[-4] if row[-3] == "deg" else row[-3]) for row in rows]


def played_errors(output, source):
    """Per output rotation channel: the largest angle (rad) between the output's playback and
    the input's, at 240 Hz and at every key of either."""
    inputs = {(c["animation"], c["node"]): c for c in Asset(str(source)).channels() if c["path"] == "rotation"}
    errors = []
    for c in Asset(str(output)).channels():
        if c["path"] != "rotation":
            continue
        reference = inputs[(c["animation"], c["node"])]
        t0, t1 = reference["times"][0], reference["times"][-1]
        ts = np.unique(np.concatenate([np.linspace(t0, t1, int((t1 - t0) * 240) + 2), reference["times"], c["times"]]))
        errors.append(((c["animation"], c["node"]), rotation_angles(sample_many(c, ts), sample_many(reference, ts)).max()))
    return errors
