"""rotkey resample --output-interpolation cubicspline: the specification's playback (Hermite per
component, then normalised for rotations) by an independent numpy player, densely, against the
intended curve; three.js plays it as rotkey sample says; fewer keys than LINEAR on smooth
motion; signs and tangents agree; bad options."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from curve_references import NaiveBezier  # noqa: E402
from gltf_oracle import Asset, rotation_angles, sample_many  # noqa: E402
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, meshopt_decoded, run, validate, write_json  # noqa: E402

FOX = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "bevy", "Fox.glb")
CESIUM_MAN = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb")
CMU = os.path.join(SOURCE_DIR, "tests", "data", "bvh", "assimp", "01_01.bvh")
THREE_PLAYER = os.path.join(SOURCE_DIR, "tests", "validator", "three_play.mjs")


def source_of(name, tmp_path):
    if name == "Fox":
        return FOX
    if name == "CesiumMan":
        return CESIUM_MAN
    source = tmp_path / "clip.glb"
    code, _, err = run("convert", CMU, "-o", source, "--scale", "0.01")
    assert code == 0, err
    return str(source)


def validated(out, source):
    """The validator finds no error in `out` that the (glTF) input did not have."""
    source = str(source)
    before = validate(source)[source] if source.endswith((".glb", ".gltf")) else None
    assert_no_new_errors(validate(out)[str(out)], before)


def resample(tmp_path, source, *options):
    tmp_path.mkdir(exist_ok=True)
    out, report = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", source, "-o", out, "--report", report, *options)
    assert code == 0, err
    validated(out, source)
    return out, {(c["animation"], c.get("node", c["target"]), c["path"]): c for c in json.load(open(report))["channels"]}


def dense_times(*key_lists, rate=1000.0):
    t0, t1 = min(k[0] for k in key_lists), max(k[-1] for k in key_lists)
    return np.unique(np.concatenate([np.linspace(t0, t1, int((t1 - t0) * rate) + 2), *key_lists]))


def animation_bytes(path):
    """The bytes of the bufferViews the animations' accessors use."""
    doc = Asset(str(path)).doc
    views = {doc["accessors"][s[k]]["bufferView"] for a in doc.get("animations", []) for s in a["samplers"] for k in ("input", "output")}
    return sum(doc["bufferViews"][v]["byteLength"] for v in views)


@pytest.mark.parametrize("name", ["Fox", "CesiumMan", "CMU 01_01"])
@pytest.mark.parametrize("options", [["--fps", "30"], ["--tolerance", "0.1"], ["--fps", "24", "--tolerance", "0.05", "--tolerance-distance", "0.002"]])
def test_cubicspline_plays_within_what_the_report_says_of_the_input(tmp_path, name, options):
    """Against the input's own motion (its LINEAR keys), at 1000 Hz and every key: each
    rotation within its reported error, and that within the tolerance; translations and scales
    within their reported distance."""
    source = source_of(name, tmp_path)
    out, report = resample(tmp_path, source, "--output-interpolation", "cubicspline", *options)
    inputs = {(c["name"], c["node"], c["path"]): c for c in Asset(source).channels()}
    channels = Asset(str(out)).channels()
    assert len(channels) == len(inputs)
    for c in channels:
        key = (c["name"], c["node"], c["path"])
        reference = inputs[key]
        # Translations and scales are fitted under --tolerance-distance; without it they stay as sampled.
        cubic = c["path"] == "rotation" or "--tolerance-distance" in options
        assert c["interpolation"] == ("STEP" if reference["interpolation"] == "STEP" else "CUBICSPLINE" if cubic else "LINEAR"), key
        ts = dense_times(reference["times"], c["times"])
        played, intended = sample_many(c, ts), sample_many(reference, ts)
        if c["path"] == "rotation":
            worst = np.degrees(rotation_angles(played, intended).max())
            assert worst <= report[key]["max_error_deg"] + 1e-7, key
            if "--tolerance" in options:
                assert report[key]["max_error_deg"] <= float(options[options.index("--tolerance") + 1]), key
        else:
            worst = np.linalg.norm(played - intended, axis=1).max()
            assert worst <= report[key]["max_distance"] * (1 + 1e-6) + 1e-9, key


def test_the_synthetic_benchmark_plays_within_the_tolerance(tmp_path):
    """bench/generate.py's medium file (40 channels of 12,000 keys at 120 Hz, holds and 5% of
    keys sign-flipped) on a 60 fps grid: every rotation within 0.1° of the input at 1000 Hz,
    and under half of LINEAR's keys."""
    source = tmp_path / "medium.glb"
    subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "bench", "generate.py"), "medium", str(source)], check=True)
    out, report = resample(tmp_path, str(source), "--fps", "60", "--tolerance", "0.1", "--output-interpolation", "cubicspline")
    _, linear = resample(tmp_path / "linear", str(source), "--fps", "60", "--tolerance", "0.1")
    inputs = {c["node"]: c for c in Asset(str(source)).channels()}
    for c in Asset(str(out)).channels():
        reference = inputs[c["node"]]
        ts = dense_times(reference["times"], c["times"])
        worst = np.degrees(rotation_angles(sample_many(c, ts), sample_many(reference, ts)).max())
        assert worst <= report[(c["name"], c["node"], "rotation")]["max_error_deg"] + 1e-7 <= 0.1 + 1e-7, c["node"]
    keys = lambda r: sum(c["keys_out"] for c in r.values())  # noqa: E731
    assert keys(report) < 0.5 * keys(linear), (keys(report), keys(linear))


@pytest.mark.parametrize("name", ["Fox", "CesiumMan"])
def test_bezier_as_cubicspline_keeps_under_two_fifths_of_the_linear_keys_in_fewer_bytes(tmp_path, name):
    """The same smooth curve (Bézier through the input keys) within the same 0.1°: written as
    CUBICSPLINE it needs at most 0.4 times the rotation keys of LINEAR, and no more animation
    bytes though each key stores three values. The playback is checked against an
    independent Bézier on every rotation channel."""
    source = source_of(name, tmp_path)
    counts, sizes = {}, {}
    for interpolation in ("linear", "cubicspline"):
        folder = tmp_path / interpolation
        folder.mkdir()
        out, report = resample(folder, source, "--fps", "30", "--method", "bezier", "--tolerance", "0.1", "--output-interpolation", interpolation)
        counts[interpolation] = sum(c["keys_out"] for c in report.values() if c["path"] == "rotation")
        sizes[interpolation] = animation_bytes(out)
    assert counts["cubicspline"] <= 0.4 * counts["linear"], counts
    assert sizes["cubicspline"] <= sizes["linear"], sizes
    inputs = {(c["name"], c["node"]): c for c in Asset(source).channels() if c["path"] == "rotation"}
    for c in Asset(str(out)).channels():
        if c["path"] != "rotation":
            continue
        key = (c["name"], c["node"])
        reference = inputs[key]
        ts = dense_times(reference["times"], c["times"], rate=600.0)
        intended = NaiveBezier(reference["times"], reference["values"][:, 0])(ts)
        worst = np.degrees(rotation_angles(sample_many(c, ts), intended).max())
        assert worst <= report[(c["name"], c["node"], "rotation")]["max_error_deg"] + 1e-6 <= 0.1 + 1e-6, key


def test_tangents_flip_with_their_keys(tmp_path):
    """A clip whose keys alternate in sign (q, −q: the same rotations) plays smoothly: the keys
    are made sign-continuous and each key's tangents are its curve's at that sign."""
    times = np.arange(61) / 30
    angles = np.sin(times * 2) * 1.2
    quats = np.stack([np.sin(angles / 2) * 0.6, np.sin(angles / 2) * 0.8, 0 * angles, np.cos(angles / 2)], axis=1)
    quats[1::2] *= -1
    source = tmp_path / "flips.json"
    write_json(source, {"version": 1, "tracks": [{"target": "J", "rotation": "quaternion", "times": times.tolist(), "values": quats.tolist()}]})
    out, report = resample(tmp_path, source, "--fps", "30", "--tolerance", "0.1", "--output-interpolation", "cubicspline")
    (c,) = Asset(str(out)).channels()
    keys = c["values"][:, 1]
    assert np.all(np.sum(keys[1:] * keys[:-1], axis=1) > 0)
    ts = dense_times(times, c["times"], rate=3000.0)
    # Slerp between keys this close is lerp to 1e-6°: the intended curve, with every key's sign
    # made the first's.
    continuous = quats * np.where(np.arange(61) % 2 == 1, -1, 1)[:, None]
    reference = np.array([np.interp(ts, times, continuous[:, k]) for k in range(4)]).T
    worst = np.degrees(rotation_angles(sample_many(c, ts), reference).max())
    assert worst <= 0.1 + 1e-4
    assert list(report.values())[0]["keys_out"] < 61 / 2


def test_three_js_plays_cubicspline_as_rotkey_sample_says(tmp_path):
    source = source_of("CMU 01_01", tmp_path)
    out, _ = resample(tmp_path, source, "--fps", "30", "--method", "bezier", "--tolerance", "0.1", "--output-interpolation", "cubicspline")
    doc = Asset(str(out)).doc
    (animation,) = doc["animations"]
    rotations = [animation["samplers"][c["sampler"]] for c in animation["channels"] if c["target"]["path"] == "rotation"]
    assert {s["interpolation"] for s in rotations} == {"CUBICSPLINE"}
    end = max(doc["accessors"][s["input"]]["max"][0] for s in animation["samplers"])
    at = ",".join(repr(float(t)) for t in np.round(np.linspace(0, end + 0.1, 211), 6))
    played = subprocess.run(["node", THREE_PLAYER, str(out), at], capture_output=True, timeout=300)
    assert played.returncode == 0, played.stderr.decode()
    three = json.loads(played.stdout)[animation.get("name") or "animation_0"]
    code, sampled, err = run("sample", out, "--at", at, "--json")
    assert code == 0, err
    tracks = [t for t in json.loads(sampled)["tracks"] if t["path"] == "rotation"]
    assert len(tracks) == len(three) > 0
    worst = max(np.degrees(rotation_angles(np.array(three[t["target"]]), np.array(t["values"]))).max() for t in tracks)
    assert worst <= 1e-4, worst


def test_without_a_tolerance_every_grid_time_is_a_key(tmp_path):
    linear, _ = resample(tmp_path / "linear", CESIUM_MAN, "--fps", "30")
    grid = Asset(str(linear)).channels()[0]["times"]
    out, _ = resample(tmp_path, CESIUM_MAN, "--fps", "30", "--output-interpolation", "cubicspline")
    for c in Asset(str(out)).channels():
        assert np.array_equal(c["times"], grid)
        assert c["interpolation"] == ("CUBICSPLINE" if c["path"] == "rotation" else "LINEAR")
        assert c["values"].shape[1] == (3 if c["path"] == "rotation" else 1)  # in-tangent, value, out-tangent


def test_json_output_keeps_quaternion_tangents(tmp_path):
    """JSON cubicspline tracks (schema version 1) carry keys and tangents as quaternions, and
    rotkey sample of them (read back) stays within the tolerance of the input, densely."""
    out = tmp_path / "out.json"
    code, _, err = run("resample", CESIUM_MAN, "-o", out, "--fps", "30", "--tolerance", "0.1", "--output-interpolation", "cubicspline",
                       "--rotation", "quaternion")
    assert code == 0, err
    tracks = [t for t in json.load(open(out))["tracks"] if "rotation" in t]
    assert tracks and {t["interpolation"] for t in tracks} == {"cubicspline"}
    asset = Asset(CESIUM_MAN)
    inputs = {asset.doc["nodes"][c["node"]]["name"]: c for c in asset.channels() if c["path"] == "rotation"}
    ts = np.linspace(0, 2, 1201)
    code, sampled, err = run("sample", out, "--at", ",".join(repr(float(t)) for t in ts), "--json")
    assert code == 0, err
    played = {t["target"]: np.array(t["values"]) for t in json.loads(sampled)["tracks"] if t["path"] == "rotation"}
    assert played.keys() == inputs.keys()
    worst = max(np.degrees(rotation_angles(played[k], sample_many(inputs[k], ts))).max() for k in played)
    assert worst <= 0.1 + 1e-6


def test_compressed_cubicspline_keeps_float32_rotations(tmp_path):
    """--compress with CUBICSPLINE: rotations (tangents per second, beyond normalised integers)
    stay float32 through meshopt's lossless codec, and play within the tolerance as decoded by
    meshoptimizer's own JavaScript decoder."""
    out, report = resample(tmp_path, FOX, "--tolerance", "0.1", "--output-interpolation", "cubicspline", "--compress")
    doc = Asset(str(out)).doc
    for animation in doc["animations"]:
        for channel in animation["channels"]:
            if channel["target"]["path"] != "rotation":
                continue
            sampler = animation["samplers"][channel["sampler"]]
            accessor = doc["accessors"][sampler["output"]]
            assert sampler["interpolation"] == "CUBICSPLINE" and accessor["componentType"] == 5126
            assert doc["bufferViews"][accessor["bufferView"]]["extensions"]["EXT_meshopt_compression"].get("filter", "NONE") == "NONE"
    decoded = meshopt_decoded(out, tmp_path / "decoded.glb")
    inputs = {(c["name"], c["node"]): c for c in Asset(FOX).channels() if c["path"] == "rotation"}
    for c in Asset(str(decoded)).channels():
        if c["path"] == "rotation":
            reference = inputs[(c["name"], c["node"])]
            ts = dense_times(reference["times"], c["times"])
            worst = np.degrees(rotation_angles(sample_many(c, ts), sample_many(reference, ts)).max())
            assert worst <= report[(c["name"], c["node"], "rotation")]["max_error_deg"] + 1e-7 <= 0.1 + 1e-7


def test_step_stays_step(tmp_path):
    out, _ = resample(tmp_path, CESIUM_MAN, "--fps", "30", "--method", "step", "--output-interpolation", "cubicspline")
    assert {c["interpolation"] for c in Asset(str(out)).channels() if c["path"] == "rotation"} == {"STEP"}


@pytest.mark.parametrize("options, message", [
    (["--output-interpolation", "bezier"], "rotkey: error: --output-interpolation bezier: use linear or cubicspline"),
])
def test_bad_options_are_usage_errors(tmp_path, options, message):
    out = tmp_path / ("out.json" if "--rotation" in options or "json" in message.lower() else "out.glb")
    code, _, err = run("resample", FOX, "-o", out, "--fps", "30", *options)
    assert code == 1 and err.strip() == message
    assert not out.exists()


@pytest.mark.parametrize("method, compress, advised", [("source", False, True), ("bezier", False, False), ("bezier", True, True)])
def test_verbose_says_where_cubicspline_does_not_pay(tmp_path, method, compress, advised):
    """Fox's own curve is slerp between its keys, corners at every key: CUBICSPLINE keeps more
    than a third of them and -v says LINEAR likely stores less. Bézier through the same keys is
    smooth, and it pays, but not against --compress's 16-bit LINEAR keys."""
    out = tmp_path / "out.glb"
    code, _, err = run("-v", "resample", FOX, "-o", out, "--tolerance", "0.1", "--method", method, "--output-interpolation", "cubicspline",
                       *(["--compress"] if compress else []))
    assert code == 0, err
    validated(out, FOX)
    (line,) = [line for line in err.splitlines() if "CUBICSPLINE keeps" in line]
    assert ("LINEAR likely stores less here" in line) == advised, line


def test_diff_and_inspect_agree_with_the_fit(tmp_path):
    """rotkey's own players of CUBICSPLINE (diff, inspect) see what the fit says: diff of the
    output against the input at 1000 Hz within each channel's reported error, inspect the keys."""
    out, report = resample(tmp_path, CESIUM_MAN, "--tolerance", "0.1", "--output-interpolation", "cubicspline")
    code, listing, err = run("diff", CESIUM_MAN, out, "--fps", "1000", "--max-error", "0.1", "--json")
    assert code == 0, err
    names = {n.get("name"): i for i, n in enumerate(Asset(CESIUM_MAN).doc["nodes"])}
    rows = [c for c in json.loads(listing)["channels"] if c["path"] == "rotation"]
    assert len(rows) == 19
    for row in rows:
        assert row["max_error_deg"] <= report[("", names[row["target"]], "rotation")]["max_error_deg"] + 1e-7, row
    code, text, err = run("inspect", out, "--json")
    assert code == 0, err
    channels = [c for c in json.loads(text)["animations"][0]["channels"] if c["path"] == "rotation"]
    assert {c["interpolation"] for c in channels} == {"cubicspline"}
    assert sum(c["keys"] for c in channels) == sum(c["keys_out"] for k, c in report.items() if k[2] == "rotation")
