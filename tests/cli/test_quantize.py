"""--quantize and --compress: rotations stored as normalised SHORT (through meshoptimizer's
QUATERNION filter and codec with --compress), and the tolerance and the report hold for what a
player decodes from them. The referees are meshoptimizer's own JavaScript decoder and an
independent numpy player (gltf_oracle: decode, normalise, slerp) run at 240 Hz plus every key
against the input's own playback."""
import json
import os

import numpy as np
import pytest

from gltf_oracle import Asset, sample_many
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, largest_differences, meshopt_decoded, played_errors, run, validate

DATA = os.path.join(SOURCE_DIR, "tests", "data")
SOURCES = {
    "Fox": os.path.join(DATA, "gltf", "bevy", "Fox.glb"),
    "CesiumMan": os.path.join(DATA, "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb"),
}


def glb_of(tmp_path, name):
    if name != "CMU 01_01":
        return SOURCES[name]
    clip = tmp_path / "clip.glb"
    code, _, err = run("convert", os.path.join(DATA, "bvh", "assimp", "01_01.bvh"), "-o", clip, "--scale", "0.056444")
    assert code == 0, err
    return clip


def decoded(path, tmp_path):
    """The output as meshoptimizer's JavaScript decoder reads it, uncompressed."""
    return meshopt_decoded(path, tmp_path / "decoded.gltf")


@pytest.mark.parametrize("storage", ["--quantize", "--compress"])
@pytest.mark.parametrize("name", ["Fox", "CesiumMan", "CMU 01_01"])
@pytest.mark.parametrize("options", [["--fps", "30", "--tolerance", "0.1"], ["--fps", "60", "--tolerance", "0.02"], ["--fps", "24"],
                                     ["--tolerance", "0.04"]], ids=" ".join)
def test_stored_rotations_play_within_the_tolerance_and_the_report(tmp_path, name, options, storage):
    source = glb_of(tmp_path, name)
    out, report = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", source, "-o", out, storage, "--report", report, *options)
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    if storage == "--compress":
        doc = Asset(str(out)).doc
        assert "EXT_meshopt_compression" in doc["extensionsRequired"]
        assert all("EXT_meshopt_compression" in doc["bufferViews"][doc["accessors"][s["output"]]["bufferView"]].get("extensions", {})
                   for a in doc["animations"] for s in a["samplers"])
        # One compressed view for each kind: times, rotations, other values of one width.
        views = {doc["accessors"][s[k]]["bufferView"] for a in doc["animations"] for s in a["samplers"] for k in ("input", "output")}
        assert len(views) <= 4, views
        out = decoded(out, tmp_path)
    written = Asset(str(out))
    rotation_outputs = {s["output"] for a in written.doc["animations"] for ch in a["channels"] if ch["target"]["path"] == "rotation"
                        for s in [a["samplers"][ch["sampler"]]]}
    assert rotation_outputs and all(written.doc["accessors"][i]["componentType"] == 5122 and written.doc["accessors"][i]["normalized"]
                                    for i in rotation_outputs)
    channels = json.load(open(report))
    channels = channels["channels"] if isinstance(channels, dict) else channels
    worst_report = max(c["max_error_deg"] for c in channels if c.get("path") == "rotation")
    worst_played = np.degrees(max(e for _, e in played_errors(out, source)))
    # The report is a bound: never below what a player shows, but for 1e-6 deg (2e-8 rad, the
    # order of rotkey's series slerp and of float32 times against numpy's double player).
    assert worst_played <= worst_report + 1e-6
    if "--tolerance" in options:
        assert worst_report <= float(options[options.index("--tolerance") + 1])


def test_without_a_tolerance_the_report_includes_the_rounding(tmp_path):
    # Resampled at its own key times, the Fox's rotations are its keys: all the error is storage.
    source = SOURCES["Fox"]
    times = ",".join(repr(float(t)) for t in Asset(str(source)).channels()[0]["times"])
    report = tmp_path / "report.json"
    code, _, err = run("resample", source, "-o", tmp_path / "out.glb", "--quantize", "--times", times, "--report", report)
    assert code == 0, err
    assert validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")]["errors"] == 0
    channels = json.load(open(report))
    channels = channels["channels"] if isinstance(channels, dict) else channels
    first = [c for c in channels if c.get("path") == "rotation" and c["animation"] == channels[0]["animation"]]
    assert 0 < max(c["max_error_deg"] for c in first) <= np.degrees(4 / 32767)


@pytest.mark.parametrize("flag", ["--quantize", "--compress"])
def test_storage_flags_are_refused_for_json_output(tmp_path, flag):
    code, _, err = run("resample", SOURCES["Fox"], "-o", tmp_path / "out.json", "--fps", "30", flag)
    assert code == 1 and f"{flag} is for glTF output" in err
    code, _, err = run("convert", SOURCES["Fox"], "-o", tmp_path / "out.json", flag)
    assert code == 1 and f"{flag} is for glTF output" in err
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("name", ["Fox", "CesiumMan"])
def test_compressed_animation_is_smaller_and_converts_losslessly_beyond_the_rounding(tmp_path, name):
    source = SOURCES[name]
    sizes = {}
    for flag in ("--quantize", "--compress"):
        out = tmp_path / f"out{flag}.glb"
        code, _, err = run("-v", "resample", source, "-o", out, "--fps", "30", "--tolerance", "0.1", flag)
        assert code == 0, err
        said = [line for line in err.splitlines() if "animation data compressed from" in line]
        doc = Asset(str(out)).doc
        views = {doc["accessors"][s[k]]["bufferView"] for a in doc["animations"] for s in a["samplers"] for k in ("input", "output")}
        sizes[flag] = sum(doc["bufferViews"][v].get("extensions", {}).get("EXT_meshopt_compression", doc["bufferViews"][v])["byteLength"] for v in views)
        # -v says what was saved: the stored bytes are the compressed views'.
        if flag == "--compress":
            assert len(said) == 1 and f" to {sizes[flag]} bytes (" in said[0], said
        else:
            assert said == []
    # Fox's 107 short channels too: they share one compressed view a kind (a view each: 0.89).
    assert sizes["--compress"] < 0.65 * sizes["--quantize"], sizes
    # convert --compress: the vertex codec alone, lossless over --quantize's integers.
    code, _, err = run("convert", source, "-o", tmp_path / "q.glb", "--quantize")
    assert code == 0, err
    code, _, err = run("convert", source, "-o", tmp_path / "c.glb", "--compress")
    assert code == 0, err
    written = [tmp_path / "out--quantize.glb", tmp_path / "out--compress.glb", tmp_path / "q.glb", tmp_path / "c.glb"]
    assert all(report["errors"] == 0 for report in validate(*written).values())
    assert all(d == 0 for d in largest_differences(decoded(tmp_path / "c.glb", tmp_path), tmp_path / "q.glb"))


def test_a_big_quantized_output_is_the_same_written_ahead_or_to_a_stream(tmp_path):
    # 60 channels of 4,000 keys: a binary over 1 MiB, written while the channels are resampled.
    times = (np.arange(4000) / 30.0).tolist()
    tracks = []
    for n in range(60):
        angle = np.sin(np.arange(4000) * (0.01 + 0.001 * n))
        quats = np.stack([np.sin(angle / 2) * 0.6, np.sin(angle / 2) * 0.8, np.zeros(4000), np.cos(angle / 2)], axis=1)
        tracks.append({"target": f"J{n}", "rotation": "quaternion", "times": times, "values": quats.tolist()})
    clip = tmp_path / "clip.json"
    clip.write_text(json.dumps({"version": 1, "tracks": tracks}))
    code, _, err = run("-v", "resample", clip, "-o", tmp_path / "file.glb", "--fps", "30", "--quantize")
    assert code == 0 and "written while the channels were resampled" in err, err
    code, streamed, err = run("resample", clip, "-o", "-", "--to", "glb", "--fps", "30", "--quantize")
    assert code == 0, err
    assert streamed == (tmp_path / "file.glb").read_bytes()
    report = validate(tmp_path / "file.glb")[str(tmp_path / "file.glb")]
    assert_no_new_errors(report)


def test_a_turn_past_half_a_revolution_plays_as_reported_through_the_quaternion_filter(tmp_path):
    # About z from 100 to 600 degrees: w and z take turns being the largest component, and
    # meshopt's QUATERNION filter negates the keys where that one is negative.
    t = np.arange(200) / 30.0
    angle = np.radians(100 + 500 * t / t[-1])
    q = np.stack([np.zeros_like(angle), np.zeros_like(angle), np.sin(angle / 2), np.cos(angle / 2)], axis=1)
    clip = tmp_path / "spin.json"
    clip.write_text(json.dumps({"version": 1, "tracks": [{"target": "A", "rotation": "quaternion", "times": t.tolist(), "values": q.tolist()}]}))
    reference, out, report = tmp_path / "reference.glb", tmp_path / "out.glb", tmp_path / "report.json"
    assert run("convert", clip, "-o", reference)[0] == 0
    code, _, err = run("resample", clip, "-o", out, "--fps", "30", "--method", "slerp", "--tolerance", "0.05", "--compress", "--report", report)
    assert code == 0, err
    assert all(r["errors"] == 0 for r in validate(reference, out).values())
    reported = json.load(open(report))["channels"][0]["max_error_deg"]
    played = np.degrees(max(e for _, e in played_errors(decoded(out, tmp_path), reference)))
    assert played <= reported + 1e-6 and reported <= 0.05


@pytest.mark.parametrize("storage", ["--quantize", "--compress"])
def test_a_channel_that_holds_still_keeps_its_two_ends(tmp_path, storage):
    t = (np.arange(91) / 30.0).tolist()
    angle = np.radians(np.linspace(0, 90, 91))
    turn = np.stack([np.zeros(91), np.sin(angle / 2), np.zeros(91), np.cos(angle / 2)], axis=1).tolist()
    clip = tmp_path / "clip.json"
    clip.write_text(json.dumps({"version": 1, "tracks": [
        {"target": "A", "rotation": "quaternion", "times": t, "values": turn},
        {"target": "A", "path": "translation", "times": t, "values": [[0.5, 1.25, -2.0]] * 91},
        {"target": "A", "path": "scale", "times": t, "values": [[1, 1, 1]] * 90 + [[1, 1, 1.001]]}]}))
    out, report = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", clip, "-o", out, "--fps", "30", storage, "--report", report)
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    if storage == "--compress":
        out = decoded(out, tmp_path)
    by_path = {c["path"]: c for c in Asset(str(out)).channels()}
    assert np.array_equal(by_path["translation"]["times"], np.float32([0, 3]))
    assert np.array_equal(np.reshape(by_path["translation"]["values"], (-1, 3)), [[0.5, 1.25, -2.0]] * 2)
    assert len(by_path["scale"]["times"]) == 91 and len(by_path["rotation"]["times"]) == 91
    keys = {c["path"]: c["keys_out"] for c in json.load(open(report))["channels"]}
    assert keys == {"rotation": 91, "translation": 2, "scale": 91}


MORPH_CUBE = os.path.join(DATA, "gltf", "khronos-sample-models-2018", "AnimatedMorphCube", "glTF-Binary", "AnimatedMorphCube.glb")


@pytest.mark.parametrize("storage", ["--quantize", "--compress"])
def test_weights_in_the_unit_range_are_stored_as_shorts_and_reported(tmp_path, storage):
    # In place, the weights keep every key: all their error is the rounding to 1/32767.
    out, report = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", MORPH_CUBE, "-o", out, "--tolerance", "0.1", storage, "--report", report)
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    played = Asset(str(decoded(out, tmp_path) if storage == "--compress" else out))
    [output] = [played.doc["accessors"][a["samplers"][c["sampler"]]["output"]] for a in played.doc["animations"] for c in a["channels"]]
    assert output["componentType"] == 5122 and output["normalized"]
    [reported] = [c["max_distance"] for c in json.load(open(report))["channels"]]
    # A distance over the cube's two weights: each rounded by at most 0.5/32767.
    assert 0 < reported <= np.sqrt(2) * 0.5 / 32767 * (1 + 1e-9)
    [mine], [theirs] = played.channels(), Asset(MORPH_CUBE).channels()
    ts = np.unique(np.concatenate([np.linspace(0, theirs["times"][-1], 1000), theirs["times"]]))
    worst = np.abs(sample_many(mine, ts) - sample_many(theirs, ts)).max()
    assert worst <= reported + 1e-9


def test_weights_beyond_the_unit_range_stay_float(tmp_path):
    clip = tmp_path / "clip.json"
    clip.write_text(json.dumps({"version": 1, "tracks": [
        {"target": "AnimatedMorphCube", "path": "weights", "times": [0, 1, 2], "values": [[0, 0], [1.5, 0.5], [0, 1]]}]}))
    out = tmp_path / "out.glb"
    code, _, err = run("convert", clip, "-o", out, "--into", MORPH_CUBE, "--compress")
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    played = Asset(str(decoded(out, tmp_path)))
    outputs = [played.doc["accessors"][a["samplers"][c["sampler"]]["output"]] for a in played.doc["animations"] for c in a["channels"]]
    [mine] = [c for c in played.channels() if len(c["times"]) == 3]
    assert np.array_equal(mine["values"].reshape(-1), [0, 0, 1.5, 0.5, 0, 1])
    assert [o["componentType"] for o in outputs if o["count"] == 6] == [5126]
