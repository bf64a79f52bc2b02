"""Each validation rule of the glTF reader, by its exact message: exit 2, the file and the glTF
place named, nothing written, the input untouched."""
import base64
import json
import os
import struct
import subprocess

import numpy as np
import pytest

from gltf_builder import Builder, random_rotations
from rotkey_test_support import ROTKEY, run


def base_asset():
    """Node A rotated over 4 keys (accessors 0 times, 1 rotations), node B without a mesh."""
    b = Builder(["A", "B"])
    times = b.accessor([0.0, 0.25, 0.5, 0.75], with_bounds=True)
    b.channel(0, "rotation", times, b.accessor(random_rotations(4, seed=1)))
    return b


def write(tmp_path, b, mutate=None, name="bad.gltf"):
    path = b.finish(tmp_path / name)
    doc = json.load(open(path))
    if mutate:
        mutate(doc, b)
    path.write_text(json.dumps(doc))
    return path


def set_binary(doc, offset, raw):
    """Overwrites bytes of the embedded buffer."""
    uri = doc["buffers"][0]["uri"]
    data = bytearray(base64.b64decode(uri.split(",", 1)[1]))
    data[offset:offset + len(raw)] = raw
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()


def sampler(doc):
    return doc["animations"][0]["samplers"][0]


CASES = {
    "input_type": (lambda d, b: d["accessors"][0].update(type="VEC2", count=2),
                   "animations[0].samplers[0].input: accessor 0 has type VEC2, expected SCALAR"),
    "input_component": (lambda d, b: d["accessors"][0].update(componentType=5125),
                        "animations[0].samplers[0].input: accessor 0 has component type UNSIGNED_INT, expected FLOAT"),
    "output_type": (lambda d, b: d["accessors"][1].update(type="VEC3"),
                    "animations[0].samplers[0].output: accessor 1 has type VEC3, expected VEC4"),
    "rotation_unsigned": (lambda d, b: d["accessors"][1].update(componentType=5121, normalized=True),
                          "animations[0].samplers[0].output: accessor 1 has component type UNSIGNED_BYTE, expected FLOAT, BYTE, SHORT"),
    "count_mismatch": (lambda d, b: d["accessors"][1].update(count=3),
                       "animations[0].samplers[0].output: accessor has 3 elements, input has 4"),
    "cubic_not_3x": (lambda d, b: sampler(d).update(interpolation="CUBICSPLINE"),
                     "animations[0].samplers[0].output: accessor has 4 elements, input has 4 keys (CUBICSPLINE needs 3 per key)"),
    "unknown_interpolation": (lambda d, b: sampler(d).update(interpolation="CUBIC"),
                              'animations[0].samplers[0].interpolation: unknown interpolation "CUBIC" (glTF has LINEAR, STEP and CUBICSPLINE)'),
    "times_decrease": (lambda d, b: set_binary(d, 8, struct.pack("<f", 0.1)),
                       "animations[0].samplers[0].input: times must increase strictly: time 2 (0.10000000149011612) follows 0.25"),
    "time_nan": (lambda d, b: set_binary(d, 4, struct.pack("<f", float("nan"))),
                 "animations[0].samplers[0].input: time 1 is nan (times must be finite and >= 0)"),
    "time_negative": (lambda d, b: set_binary(d, 0, struct.pack("<f", -1.0)),
                      "animations[0].samplers[0].input: time 0 is -1 (times must be finite and >= 0)"),
    "zero_quaternion": (lambda d, b: set_binary(d, 16 + 32, struct.pack("<4f", 0, 0, 0, 0)),
                        "animations[0].samplers[0].output: key 2 is a zero or non-finite quaternion"),
    # Found by fuzz_gltf: its JSON output, one track a target, did not read back.
    "duplicate_target": (lambda d, b: d["animations"][0]["channels"].append({"sampler": 0, "target": {"node": 0, "path": "rotation"}}),
                         "animations[0].channels[1].target: node 0 rotation is the target of channels[0] already "
                         "(glTF allows one channel a target in an animation)"),
    "sampler_index": (lambda d, b: d["animations"][0]["channels"][0].update(sampler=5),
                      "animations[0].channels[0].sampler: sampler 5 does not exist (the animation has 1)"),
    "node_index": (lambda d, b: d["animations"][0]["channels"][0]["target"].update(node=9),
                   "animations[0].channels[0].target.node: node 9 does not exist (the asset has 2)"),
    "accessor_index": (lambda d, b: sampler(d).update(output=99),
                       "animations[0].samplers[0].output: accessor index 99 does not exist (the asset has 2)"),
    "accessor_past_view": (lambda d, b: d["accessors"][1].update(byteOffset=16),
                           "animations[0].samplers[0].output: accessor 1 needs 80 bytes of bufferView 1, which has 64"),
    "huge_count": (lambda d, b: d["accessors"][1].update(count=4000000000),
                   "animations[0].samplers[0].output: accessor 1 claims 4000000000 elements, more than rotkey reads (268435456 numbers)"),
    "weights_without_mesh": (lambda d, b: d["animations"][0]["channels"][0]["target"].update(path="weights"),
                             "animations[0].samplers[0].output: accessor 1 has type VEC4, expected SCALAR"),
    # Members of the wrong type, which tinygltf passes over: found by fuzzing (a node named 5).
    "node_name_number": (lambda d, b: d["nodes"][1].update(name=5), "nodes[1].name: must be a string, got 5"),
    "animation_name_array": (lambda d, b: d["animations"][0].update(name=["walk"]), "animations[0].name: must be a string, got an array"),
    "path_null": (lambda d, b: d["animations"][0]["channels"][0]["target"].update(path=None),
                  "animations[0].channels[0].target.path: must be a string, got null"),
    "target_not_object": (lambda d, b: d["animations"][0]["channels"][0].update(target="A"),
                          "animations[0].channels[0].target: must be an object, got a string"),
    "interpolation_number": (lambda d, b: sampler(d).update(interpolation=1), "animations[0].samplers[0].interpolation: must be a string, got 1"),
    "normalized_number": (lambda d, b: d["accessors"][1].update(normalized=1), "accessors[1].normalized: must be true or false, got 1"),
    "byte_offset_string": (lambda d, b: d["bufferViews"][1].update(byteOffset="16"), "bufferViews[1].byteOffset: must be a whole number, got a string"),
    "byte_offset_negative": (lambda d, b: d["bufferViews"][1].update(byteOffset=-16), "bufferViews[1].byteOffset: must be a whole number, got -16"),
    "meshes_not_array": (lambda d, b: d.update(meshes=5), "meshes: must be an array, got 5"),
    "scene_not_object": (lambda d, b: d["scenes"].append(0), "scenes[1]: must be an object, got 0"),
    # Members the schema requires, which tinygltf refuses without naming the object.
    "sampler_input_missing": (lambda d, b: sampler(d).pop("input"), "animations[0].samplers[0].input: missing (glTF requires a whole number)"),
    "channels_missing": (lambda d, b: d["animations"][0].pop("channels"), "animations[0].channels: missing (glTF requires an array)"),
    "camera_type_unknown": (lambda d, b: d.update(cameras=[{"type": "fisheye"}]),
                            'cameras[0].type: unknown camera type "fisheye" (glTF has perspective and orthographic)'),
    "camera_without_projection": (lambda d, b: d.update(cameras=[{"type": "orthographic"}]), "cameras[0].orthographic: missing (glTF requires an object)"),
    "skin_joint_name": (lambda d, b: d.update(skins=[{"joints": [0, "B"]}]), "skins[0].joints[1]: must be a whole number, got a string"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_gltf_is_refused_by_message(tmp_path, case):
    mutate, message = CASES[case]
    source = write(tmp_path, base_asset(), mutate)
    before = source.read_bytes()
    # resample reads key values channel by channel, in parallel: the same message must come.
    for command in (["convert", source, "-o", tmp_path / "out.glb"], ["convert", source, "-o", tmp_path / "out.json"],
                    ["resample", source, "-o", tmp_path / "out.glb", "--fps", "30"],
                    ["resample", source, "-o", tmp_path / "out.json", "--fps", "30", "--threads", "1"]):
        code, stdout, err = run(*command)
        assert code == 2, err
        assert err == f"rotkey: error: {source}: {message}\n"
        assert stdout == b""
    assert sorted(os.listdir(tmp_path)) == ["bad.gltf"]
    assert source.read_bytes() == before


NAN, INF = float("nan"), float("inf")
# (path, interpolation, the keys as stored, message): CUBICSPLINE tangents were read without a
# look and then written as JSON's invalid "nan" (found by fuzz_gltf reading its output back).
NON_FINITE_KEYS = {
    "rotation_out_tangent": ("rotation", "CUBICSPLINE", [[0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]] * 2 + [[0, 0, 0, 0], [0, 0, 0, 1], [0, 0, NAN, 0]],
                             "key 2 has a non-finite out-tangent"),
    "rotation_in_tangent": ("rotation", "CUBICSPLINE", [[0, INF, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]] * 3, "key 0 has a non-finite in-tangent"),
    "translation_in_tangent": ("translation", "CUBICSPLINE", [[0, 0, 0], [1, 2, 3], [0, 0, 0]] + [[0, -INF, 0], [1, 2, 3], [0, 0, 0]] * 2,
                               "key 1 has a non-finite in-tangent"),
    "translation_value": ("translation", "LINEAR", [[0, 0, 0], [1, 2, 3], [1, NAN, 3]], "key 2 has a non-finite value"),
    "scale_cubic_value": ("scale", "CUBICSPLINE", [[0, 0, 0], [1, 1, 1], [0, 0, 0]] * 2 + [[0, 0, 0], [1, 1, INF], [0, 0, 0]],
                          "key 2 has a non-finite value"),
}


@pytest.mark.parametrize("case", sorted(NON_FINITE_KEYS))
def test_a_non_finite_key_value_or_tangent_is_refused_by_message(tmp_path, case):
    path, interpolation, keys, message = NON_FINITE_KEYS[case]
    b = Builder(["A"])
    b.channel(0, path, b.accessor([0.0, 0.5, 1.0], with_bounds=True), b.accessor(keys), interpolation=interpolation)
    source = b.finish(tmp_path / "bad.gltf")
    for command in (["convert", source, "-o", tmp_path / "out.glb"], ["convert", source, "-o", tmp_path / "out.json"],
                    ["resample", source, "-o", tmp_path / "out.glb", "--fps", "30"]):
        code, stdout, err = run(*command)
        assert (code, stdout) == (2, b""), err
        assert err == f"rotkey: error: {source}: animations[0].samplers[0].output: {message}\n"
    assert sorted(os.listdir(tmp_path)) == ["bad.gltf"]

# Keys are read 1024 at a time (gltf_read.cpp's kBlock): a wrong key first in a block, last in
# one and in the last, short one is named as any other, in every command.
LONG_KEYS = 2500


def f32(x):
    """x as glTF stores it, as rotkey prints it."""
    return repr(float(np.float32(x)))


LONG_CASES = {
    "time_falls_first_in_a_block": (lambda times, rotations: times.__setitem__(1024, 1.0225),
                                    f"animations[0].samplers[0].input: times must increase strictly: time 1024 ({f32(1.0225)}) follows {f32(1.023)}"),
    "time_repeats_last_in_a_block": (lambda times, rotations: times.__setitem__(2047, times[2046]),
                                     f"animations[0].samplers[0].input: times must increase strictly: time 2047 ({f32(2.046)}) follows {f32(2.046)}"),
    "time_infinite_in_the_last_block": (lambda times, rotations: times.__setitem__(2400, float("inf")),
                                        "animations[0].samplers[0].input: time 2400 is inf (times must be finite and >= 0)"),
    "zero_key_first_in_a_block": (lambda times, rotations: rotations.__setitem__(1024, [0, 0, 0, 0]),
                                  "animations[0].samplers[0].output: key 1024 is a zero or non-finite quaternion"),
    "nan_key_in_the_last_block": (lambda times, rotations: rotations.__setitem__(2499, [0, float("nan"), 0, 1]),
                                  "animations[0].samplers[0].output: key 2499 is a zero or non-finite quaternion"),
}


@pytest.mark.parametrize("case", sorted(LONG_CASES))
def test_a_wrong_key_of_a_long_track_is_named_wherever_it_lies(tmp_path, case):
    mutate, message = LONG_CASES[case]
    times = [k / 1000 for k in range(LONG_KEYS)]
    rotations = [list(q) for q in random_rotations(LONG_KEYS, seed=3)]
    mutate(times, rotations)
    b = Builder(["A"])
    b.channel(0, "rotation", b.accessor(times), b.accessor(rotations))
    source = b.finish(tmp_path / "bad.gltf")
    for command in (["convert", source, "-o", tmp_path / "out.glb"],
                    ["resample", source, "-o", tmp_path / "out.glb", "--fps", "30"]):
        code, stdout, err = run(*command)
        assert code == 2, err
        assert err == f"rotkey: error: {source}: {message}\n"
    assert sorted(os.listdir(tmp_path)) == ["bad.gltf"]


def test_tinygltf_is_quoted_for_what_stopped_it_not_for_what_it_read_anyway(tmp_path):
    """tinygltf notes a channel without a node (KHR_animation_pointer's) and reads on; when
    something else then stops it (a light without its type), that is what the message says."""
    def mutate(d, b):
        d["animations"][0]["channels"].append({"sampler": 0, "target": {"path": "pointer"}})
        d["extensions"] = {"KHR_lights_punctual": {"lights": [{"color": [1, 1, 1]}]}}
    source = write(tmp_path, base_asset(), mutate)
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err == f"rotkey: error: {source}: glTF: 'type' property is missing\n"


def test_weights_need_a_mesh_with_morph_targets(tmp_path):
    b = Builder(["A"])
    times = b.accessor([0.0, 1.0], with_bounds=True)
    b.channel(0, "weights", times, b.accessor([0.0, 1.0]))
    source = b.finish(tmp_path / "w.gltf")
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err == f"rotkey: error: {source}: animations[0].samplers[0].output: node 0 has no mesh with morph targets for a weights channel\n"


def test_view_past_the_buffer_end(tmp_path):
    source = write(tmp_path, base_asset(), lambda d, b: d["bufferViews"][1].update(byteLength=4096))
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err.startswith(f"rotkey: error: {source}: "), err
    assert "bufferView" in err or "buffer" in err


def glb(json_bytes, bin_bytes=b""):
    json_bytes += b" " * (-len(json_bytes) % 4)
    chunks = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if bin_bytes:
        bin_bytes += b"\0" * (-len(bin_bytes) % 4)
        chunks += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


GLB_CASES = {
    "wrong_magic": (lambda g: b"glTX" + g[4:], "GLB header: wrong magic (not a binary glTF file)"),
    "lying_total_length": (lambda g: g[:8] + struct.pack("<I", len(g) + 100) + g[12:],
                           "GLB header: declares {n} bytes, the file has {m}"),
    "lying_chunk_length": (lambda g: g[:12] + struct.pack("<I", 10000) + g[16:], "GLB chunk 0: declares 10000 bytes, only {r} remain"),
    "truncated": (lambda g: g[:10], "GLB header: file has 10 bytes, a GLB header needs 12"),
    "version_1": (lambda g: g[:4] + struct.pack("<I", 1) + g[8:], "GLB header: unsupported GLB version 1 (rotkey reads glTF 2.0)"),
}


@pytest.mark.parametrize("case", sorted(GLB_CASES))
def test_bad_glb_containers(tmp_path, case):
    good = glb(json.dumps({"asset": {"version": "2.0"}}).encode())
    mutate, message = GLB_CASES[case]
    bad = mutate(good)
    source = tmp_path / "bad.glb"
    source.write_bytes(bad)
    expected = message.format(n=len(good) + 100, m=len(good), r=len(good) - 20)
    for command in (["convert", source, "-o", tmp_path / "o.json"], ["resample", source, "-o", tmp_path / "o.glb", "--fps", "30"]):
        code, _, err = run(*command)
        assert code == 2
        assert err == f"rotkey: error: {source}: {expected}\n"
    # The valid twin is accepted.
    source.write_bytes(good)
    code, _, err = run("convert", source, "-o", tmp_path / "o.json")
    assert code == 0, err


def test_glb_bin_chunk_shorter_than_its_buffer(tmp_path):
    """The BIN chunk becomes buffer 0 in place only when it holds the declared byteLength."""
    b = base_asset()
    document = json.load(open(b.finish(tmp_path / "base.gltf")))
    binary = bytes(b.data)
    document["buffers"] = [{"byteLength": len(binary)}]
    good_path = tmp_path / "good.glb"
    good_path.write_bytes(glb(json.dumps(document).encode(), binary))
    document["buffers"][0]["byteLength"] = len(binary) + 64
    source = tmp_path / "short.glb"
    source.write_bytes(glb(json.dumps(document).encode(), binary))
    for command in (["convert", source, "-o", tmp_path / "o.json"], ["resample", source, "-o", tmp_path / "o.glb", "--fps", "30"]):
        code, _, err = run(*command)
        assert code == 2
        assert err.startswith(f"rotkey: error: {source}: glTF: Invalid `byteLength'"), err
    assert not (tmp_path / "o.json").exists() and not (tmp_path / "o.glb").exists()
    # The valid twin resamples.
    code, _, err = run("resample", good_path, "-o", tmp_path / "o.glb", "--fps", "30")
    assert code == 0, err


def test_bad_base64_in_a_data_uri(tmp_path):
    source = write(tmp_path, base_asset(), lambda d, b: d["buffers"][0].update(uri="data:application/octet-stream;base64,@@@"))
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err == f"rotkey: error: {source}: buffers[0].uri: data: URI is not valid base64 (character 0 of the data is '@')\n"


def test_not_json_and_not_an_object(tmp_path):
    source = tmp_path / "bad.gltf"
    source.write_text("{\n  \"asset\": [1,\n")
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert code == 2
    assert err.startswith(f"rotkey: error: {source}: line 3, column 1: not valid glTF JSON: syntax error"), err
    source.write_text("[]")
    code, _, err = run("convert", source, "-o", tmp_path / "o.glb")
    assert err == f"rotkey: error: {source}: /: not a glTF asset (the JSON is an array, not an object)\n"


def test_buffers_beyond_the_limit_are_refused_and_the_limit_can_be_raised(tmp_path):
    b = base_asset()
    document = json.load(open(b.finish(tmp_path / "base.gltf")))
    big = bytes(b.data) + b"\0" * (3 << 20)
    (tmp_path / "big.bin").write_bytes(big)
    document["buffers"] = [{"uri": "big.bin", "byteLength": len(big)}]
    source = tmp_path / "big.gltf"
    source.write_text(json.dumps(document))

    def convert(limit):
        env = dict(os.environ, ROTKEY_MAX_BUFFER_MIB=limit)
        result = subprocess.run([ROTKEY, "convert", source, "-o", tmp_path / "o.json"], capture_output=True, env=env, timeout=60)
        return result.returncode, result.stderr.decode()

    assert convert("2") == (2, f"rotkey: error: {source}: buffers[0].uri: buffers add up to more than the 2 MiB rotkey reads "
                               "(ROTKEY_MAX_BUFFER_MIB raises the limit)\n")
    assert convert("4") == (0, "")
    assert convert("lots") == (1, "rotkey: error: ROTKEY_MAX_BUFFER_MIB=lots: must be a whole number of MiB, at least 1\n")
    # A data: URI is held to the same limit.
    document["buffers"] = [{"uri": "data:application/octet-stream;base64," + base64.b64encode(big).decode(),
                            "byteLength": len(big)}]
    source.write_text(json.dumps(document))
    assert convert("2")[0] == 2 and convert("4") == (0, "")
