"""glTF inputs made for each reading path (normalised integers, sparse, interleaved,
CUBICSPLINE, external and embedded buffers), export to JSON and back, --into, and what a new
asset from JSON looks like."""
import json
import os

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from gltf_builder import Builder, random_rotations
from gltf_oracle import Asset, rotation_angle, rotation_angles, sample, sample_many, sample_times
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, run, validate, write_json

DATA = os.path.join(SOURCE_DIR, "tests", "data", "gltf")


def playback_error(before, after):
    """Largest rotation angle and vector difference between two assets' channels."""
    a = {(c["animation"], c["node"], c["path"]): c for c in before.channels()}
    b = {(c["animation"], c["node"], c["path"]): c for c in after.channels()}
    assert sorted(a) == sorted(b)
    worst = 0.0
    for key, ca in a.items():
        ts = sample_times(ca, extra=40)
        va, vb = sample_many(ca, ts), sample_many(b[key], ts)
        worst = max(worst, float(np.max(rotation_angles(va, vb) if ca["path"] == "rotation" else np.abs(va - vb))))
    return worst


def convert_and_check(source, out, *options):
    code, _, err = run("convert", source, "-o", out, *options)
    assert code == 0, err
    reports = validate(out)
    assert_no_new_errors(reports[str(out)])
    return Asset(str(out))


@pytest.mark.parametrize("component_type,scale", [(5120, 127), (5122, 32767)])
def test_normalised_integer_rotations(tmp_path, component_type, scale):
    b = Builder()
    times = b.accessor(np.arange(6) / 4.0, with_bounds=True)
    q = random_rotations(6, seed=component_type)
    b.channel(0, "rotation", times, b.accessor(q * scale, component_type=component_type, normalized=True))
    source = b.finish(tmp_path / "normalised.gltf")
    after = convert_and_check(source, tmp_path / "out.glb")
    assert after.doc["accessors"][after.doc["animations"][0]["samplers"][0]["output"]]["componentType"] == 5126
    assert playback_error(Asset(str(source)), after) < 1e-6


def test_sparse_and_interleaved_accessors(tmp_path):
    b = Builder(["A", "B"])
    times = b.accessor(np.arange(8) / 10.0, with_bounds=True)
    q = random_rotations(8, seed=3)
    translation = np.arange(24, dtype=float).reshape(8, 3) / 7
    rotation_accessor, translation_accessor = b.interleaved(q, translation)
    b.channel(0, "rotation", times, rotation_accessor)
    b.channel(0, "translation", times, translation_accessor)
    base = np.tile([0.0, 0.0, 0.0, 1.0], (8, 1))
    sparse = b.sparse(base, [2, 5], random_rotations(2, seed=4, flip_signs=False))
    b.channel(1, "rotation", times, sparse)
    source = b.finish(tmp_path / "layout.gltf", external_bin="layout.bin")
    after = convert_and_check(source, tmp_path / "out.gltf")
    before = Asset(str(source))
    assert playback_error(before, after) < 1e-6
    channel = [c for c in after.channels() if c["node"] == 1][0]
    assert rotation_angle(channel["values"][5, 0], before.accessor(sparse)[5]) < 1e-7


def cubic_asset(tmp_path):
    b = Builder()
    times = b.accessor([0.0, 0.5, 1.25, 2.0], with_bounds=True)
    q = random_rotations(4, seed=9, flip_signs=False)
    q[1:] *= np.sign(np.sum(q[1:] * q[:-1], axis=1))[:, None]
    tangents = np.random.default_rng(1).normal(scale=0.3, size=(4, 2, 4))
    rotation = np.stack([tangents[:, 0], q, tangents[:, 1]], axis=1).reshape(-1, 4)
    b.channel(0, "rotation", times, b.accessor(rotation), "CUBICSPLINE")
    translation = np.random.default_rng(2).normal(size=(12, 3))
    b.channel(0, "translation", times, b.accessor(translation), "CUBICSPLINE")
    return b.finish(tmp_path / "cubic.gltf")


def test_cubicspline_round_trips_exactly_and_through_quaternion_json(tmp_path):
    source = cubic_asset(tmp_path)
    before = Asset(str(source))
    assert playback_error(before, convert_and_check(source, tmp_path / "out.glb")) < 1e-6
    code, _, err = run("convert", source, "-o", tmp_path / "cubic.json")
    assert code == 0, err
    clip = json.load(open(tmp_path / "cubic.json"))
    rotation = [t for t in clip["tracks"] if t.get("rotation") == "quaternion"][0]
    assert rotation["interpolation"] == "cubicspline" and len(rotation["in_tangents"]) == 4
    after = convert_and_check(tmp_path / "cubic.json", tmp_path / "back.glb", "--into", source)
    assert playback_error(before, after) < 1e-6


def test_cubicspline_into_euler_json_is_sampled_within_tolerance(tmp_path):
    source = cubic_asset(tmp_path)
    code, _, err = run("-v", "convert", source, "-o", tmp_path / "euler.json", "--rotation", "euler", "--order", "ZXY", "--tolerance", "0.05")
    assert code == 0, err
    assert "cubicspline keys cannot be carried into this representation" in err
    after = convert_and_check(tmp_path / "euler.json", tmp_path / "back.glb", "--into", source)
    rotation = lambda asset: [c for c in asset.channels() if c["path"] == "rotation"][0]
    a, b = rotation(Asset(str(source))), rotation(after)
    worst = max(rotation_angle(sample(a, t), sample(b, t)) for t in np.linspace(0, 2, 2001))
    assert worst < np.radians(0.05) * 1.02


@pytest.mark.parametrize("asset", ["bevy/Fox.glb", "raylib/robot.glb", "khronos-sample-models-2018/BoxAnimated/glTF-Binary/BoxAnimated.glb"])
@pytest.mark.parametrize("rotation,order", [("euler", "XYZ"), ("fixed", "ZXZ"), ("axis-angle", None), ("matrix", None)])
def test_export_to_any_representation_and_back_keeps_playback(tmp_path, asset, rotation, order):
    source = os.path.join(DATA, asset)
    args = ["--rotation", rotation, "--unit", "deg"] + (["--order", order] if order else [])
    code, _, err = run("convert", source, "-o", tmp_path / "clip.json", *args)
    assert code == 0, err
    clip = json.load(open(tmp_path / "clip.json"))
    assert all(t.get("animation") is not None or len(Asset(source).doc["animations"]) == 1 for t in clip["tracks"])
    after = convert_and_check(tmp_path / "clip.json", tmp_path / "back.glb", "--into", source)
    assert playback_error(Asset(source), after) < 2e-6
    # Continuous over time: no key jumps by more than 180° in any angle.
    for track in clip["tracks"]:
        if track.get("rotation") in ("euler", "fixed"):
            values = np.array(track["values"])
            assert np.all(np.abs(np.diff(values, axis=0)) < 180), track["target"]


def test_json_clip_becomes_a_minimal_valid_asset(tmp_path):
    angles = np.array([[0, 0, 0], [0, 90, 0], [10, 180, 0], [0, 270, 30]], float)
    clip = {"version": 1, "tracks": [
        {"target": "Hips", "animation": "Walk", "rotation": "euler", "order": "ZXY", "unit": "deg", "interpolation": "linear",
         "times": [0, 0.5, 1, 1.5], "values": angles.tolist()},
        {"target": "Hips", "animation": "Walk", "path": "translation", "times": [0, 1.5], "values": [[0, 1, 0], [0, 1, 2]]},
        {"target": "Head", "animation": "Nod", "rotation": "quaternion", "times": [0, 1], "values": [[0, 0, 0, 1], [0.5, 0, 0, 0.8660254037844386]]},
    ]}
    source = write_json(tmp_path / "clip.json", clip)
    after = convert_and_check(source, tmp_path / "clip.glb", "--tolerance", "0.01")
    assert [n["name"] for n in after.doc["nodes"]] == ["Hips", "Head"]
    assert [a["name"] for a in after.doc["animations"]] == ["Walk", "Nod"]
    assert after.doc["scenes"][0]["nodes"] == [0, 1]
    # Per-angle linear Euler playback, computed independently with scipy, vs what glTF plays.
    hips = [c for c in after.channels() if c["node"] == 0 and c["path"] == "rotation"][0]
    for t in np.linspace(0, 1.5, 601):
        k = min(int(t / 0.5), 2)
        u = (t - 0.5 * k) / 0.5
        expected = Rotation.from_euler("ZXY", angles[k] + (angles[k + 1] - angles[k]) * u, degrees=True).as_quat()
        assert rotation_angle(sample(hips, t), expected) < np.radians(0.01) * 1.02 + 1e-6
    head = [c for c in after.channels() if c["node"] == 1][0]
    assert len(head["times"]) == 2  # slerp keys carry over without insertion


def test_into_applies_tracks_by_node_name_and_replaces_channels(tmp_path):
    model = os.path.join(DATA, "bevy/Fox.glb")
    fox = Asset(model)
    walk = [n for n, a in enumerate(fox.doc["animations"]) if a.get("name") == "Walk"][0]
    node = [c["node"] for c in fox.channels() if c["animation"] == walk and c["path"] == "rotation"][0]
    joint = fox.doc["nodes"][node]["name"]
    track = {"target": joint, "rotation": "euler", "order": "XYZ", "unit": "deg", "times": [0, 1], "values": [[0, 0, 0], [0, 0, 45]]}
    source = write_json(tmp_path / "bend.json", {"version": 1, "tracks": [dict(track, animation="Bend")]})
    out = tmp_path / "bent.glb"
    code, _, err = run("convert", source, "--into", model, "-o", out)
    assert code == 0, err
    after = Asset(str(out))
    assert_no_new_errors(validate(out)[str(out)])
    assert [a.get("name") for a in after.doc["animations"]] == ["Survey", "Walk", "Run", "Bend"]
    bend = [c for c in after.channels() if c["animation"] == 3]
    assert [(c["node"], c["path"]) for c in bend] == [(node, "rotation")]
    assert rotation_angle(sample(bend[0], 1.0), Rotation.from_euler("XYZ", [0, 0, 45], degrees=True).as_quat()) < 1e-6
    # The same node and path in an animation the asset has: that channel is replaced, with a note.
    write_json(source, {"version": 1, "tracks": [dict(track, animation="Walk")]})
    code, _, err = run("convert", source, "--into", model, "-o", out)
    assert (code, err) == (0, "")  # notes only with -v
    code, _, err = run("-v", "convert", source, "--into", model, "-o", out)
    assert code == 0, err
    assert err == f'rotkey: note: {model}: the rotation channel of node "{joint}" in "Walk" is replaced\nrotkey: wrote {out}\n'
    after = Asset(str(out))
    replaced = [c for c in after.channels() if c["animation"] == walk and c["node"] == node and c["path"] == "rotation"]
    assert len(replaced) == 1 and len(replaced[0]["times"]) == 2
    assert len(after.channels()) == len(fox.channels())
    assert_no_new_errors(validate(out)[str(out)])


def test_into_unknown_targets_are_listed_and_nothing_is_written(tmp_path):
    model = os.path.join(DATA, "bevy/Fox.glb")
    clip = {"version": 1, "tracks": [
        {"target": "NoSuchBone", "rotation": "quaternion", "times": [0], "values": [[0, 0, 0, 1]]},
        {"target": "Other", "rotation": "quaternion", "times": [0], "values": [[0, 0, 0, 1]]}]}
    source = write_json(tmp_path / "c.json", clip)
    code, _, err = run("convert", source, "--into", model, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err == f'rotkey: error: {model}: no node named "NoSuchBone", "Other" in the asset\n'
    assert not (tmp_path / "o.glb").exists()


def test_pipe_json_to_glb_on_stdout(tmp_path):
    with open(os.path.join(SOURCE_DIR, "samples", "wave.json"), "rb") as f:
        code, stdout, err = run("convert", "-", "--from", "json", "-o", "-", "--to", "glb", stdin=f.read())
    assert code == 0, err
    (tmp_path / "piped.glb").write_bytes(stdout)
    assert_no_new_errors(validate(tmp_path / "piped.glb")[str(tmp_path / "piped.glb")])
    code, stdout, err = run("convert", os.path.join(DATA, "bevy/Fox.glb"), "-o", "-", "--to", "gltf")
    assert code == 0, err
    assert json.loads(stdout)["buffers"][0]["uri"].startswith("data:application/octet-stream;base64,")


def test_buffers_outside_the_input_folder_are_refused(tmp_path):
    (tmp_path / "inner").mkdir()
    b = Builder()
    b.channel(0, "rotation", b.accessor([0.0, 1.0], with_bounds=True), b.accessor(random_rotations(2)))
    b.finish(tmp_path / "inner" / "asset.gltf", external_bin="../outside.bin")
    source = tmp_path / "inner" / "asset.gltf"
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err == f'rotkey: error: {source}: buffers[0].uri: URI "../outside.bin" leaves the input\'s folder (use --allow-outside-paths to read it)\n'
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb", "--allow-outside-paths")
    assert code == 0, err
    doc = json.load(open(source))
    doc["buffers"][0]["uri"] = str(tmp_path / "outside.bin")
    write_json(source, doc)
    code, _, err = run("convert", source, "-o", tmp_path / "o2.glb")
    assert code == 2
    assert "is an absolute path, outside the input's folder" in err
