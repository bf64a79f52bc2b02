"""What rotkey says and refuses before it reads anything: output names that contradict the
format, folders, BVH output, misspelled words; what it says by default and only with -v; and
what a file's bytes say against its name."""
import json
import os
import shutil
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, run, validate, write_json  # noqa: E402

SAMPLE = os.path.join(SOURCE_DIR, "samples", "wave.json")
GLB = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "gltf-transform", "colored_cube_animated.glb")
TRIANGLE = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "tutorials", "AnimatedTriangle_tutorial.gltf")


def files(folder):
    return sorted(os.listdir(folder))


@pytest.mark.parametrize("command", [["convert", SAMPLE], ["resample", SAMPLE, "--fps", "5"], ["plot", SAMPLE]])
@pytest.mark.parametrize("trailing_slash", [False, True])
def test_a_folder_as_output_is_exit_4_without_to_and_nothing_is_written(tmp_path, command, trailing_slash):
    folder = str(tmp_path / "out") + ("/" if trailing_slash else "")
    os.mkdir(tmp_path / "out")
    code, stdout, err = run(*command, "-o", folder)
    assert (code, stdout, err) == (4, b"", f"rotkey: error: cannot write {folder}: is a directory\n")
    assert files(tmp_path / "out") == []


@pytest.mark.parametrize("args, message", [
    (["convert", SAMPLE, "--to", "glb", "-o", "x.gltf"], "--to glb writes glb, but x.gltf names a .gltf file"),
    (["convert", SAMPLE, "--to", "json", "-o", "x.glb"], "--to json writes json, but x.glb names a .glb file"),
    (["resample", SAMPLE, "--fps", "5", "--to", "gltf", "-o", "x.json"], "--to gltf writes gltf, but x.json names a .json file"),
    (["plot", SAMPLE, "-o", "x.png"], "x.png: plot writes SVG; name the output .svg"),
    (["convert", "missing.bvh", "-o", "x.bvh"], "rotkey reads BVH but does not write it (use json, gltf or glb)"),
    (["resample", SAMPLE, "--fps", "5", "--to", "bvh", "-o", "-"], "rotkey reads BVH but does not write it (use json, gltf or glb)"),
    (["batch", "convert", "--to", "bvh", "-o", "out", SAMPLE], "rotkey reads BVH but does not write it (use json, gltf or glb)"),
    (["batch", "convert", "--to", "fbx", "-o", "out", SAMPLE], "rotkey reads FBX but does not write it (use json, gltf or glb)"),
    (["batch", "convert", "--to", "obj", "-o", "out", SAMPLE], "--to obj: unknown format (use json, gltf or glb)"),
])
def test_an_output_its_name_or_format_cannot_hold_is_refused_before_reading(tmp_path, args, message):
    # missing.bvh does not exist: the refusal comes before any input is opened.
    code, stdout, err = run(*[str(tmp_path / a) if a.startswith("x.") or a == "out" else a for a in args])
    expected = message.replace("x.", str(tmp_path / "x."))
    assert (code, stdout, err) == (1, b"", f"rotkey: error: {expected}\n")
    assert files(tmp_path) == []


def test_a_matching_to_and_an_unknown_extension_are_fine(tmp_path):
    for args in (["--to", "glb", "-o", tmp_path / "x.glb"], ["--to", "json", "-o", tmp_path / "x.keys"]):
        code, _, err = run("convert", SAMPLE, *args)
        assert code == 0, err
    assert files(tmp_path) == ["x.glb", "x.keys"]
    assert_no_new_errors(validate(tmp_path / "x.glb")[str(tmp_path / "x.glb")])


@pytest.mark.parametrize("args, message", [
    (["resampel", SAMPLE], "resampel is not a command; did you mean resample?"),
    (["resample", SAMPLE, "-o", "x.glb", "--fps", "5", "--rotaton", "quaternion"], "--rotaton is not an option of resample; did you mean --rotation?"),
    (["batch", "-j", "2", "resample", SAMPLE, "-o", "out", "--tolerence", "0.1"], "--tolerence is not an option of resample; did you mean --tolerance?"),
    (["batch", "convrt", SAMPLE], "convrt is not a command; did you mean convert?"),
])
def test_a_misspelled_command_or_option_gets_the_nearest_one(tmp_path, args, message):
    code, stdout, err = run(*args)
    assert (code, stdout) == (1, b"")
    assert err == f"rotkey: error: {message}\nRun 'rotkey --help' for usage.\n"


def test_a_word_near_nothing_gets_the_parser_s_own_message():
    code, _, err = run("convert", SAMPLE, "-o", "x.json", "--completely-unknown")
    assert code == 1
    assert err.startswith("rotkey: error: The following argument was not expected: --completely-unknown\n")


def test_help_names_bvh_and_batch_says_what_to_does():
    _, convert_help, _ = run("convert", "--help")
    assert "Input file (.json, .gltf, .glb, .bvh, .fbx)" in convert_help.decode()
    assert "standard input: json, gltf, glb, bvh" in convert_help.decode()
    _, batch_help, _ = run("batch", "resample", "--help")
    assert "Format of every output: json, gltf, glb" in batch_help.decode()
    assert "Output format when writing standard output" not in batch_help.decode()


def near_lock_clip(path, unit=True):
    track = {"target": "J", "rotation": "euler", "order": "XYZ", "interpolation": "slerp", "times": [0, 1, 2],
             "values": [[0, 89.9, 0], [10, 80, 0], [0, 60, 20]]}
    if unit:
        track["unit"] = "deg"
    return write_json(path, {"version": 1, "tracks": [track]})


def test_input_euler_keys_near_gimbal_lock_are_a_note_when_the_output_is_quaternions(tmp_path):
    source = near_lock_clip(tmp_path / "near.json")
    code, _, err = run("resample", source, "-o", tmp_path / "out.glb", "--fps", "4")
    assert (code, err) == (0, "")
    code, _, err = run("-v", "resample", source, "-o", tmp_path / "out.glb", "--fps", "4")
    assert code == 0
    assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")])
    assert f'rotkey: note: {source}: "J" rotation: an input key is 0.1 deg from gimbal lock in its Euler order\n' in err
    # Euler output keys near lock are what the user gets: a warning.
    code, _, err = run("resample", source, "-o", tmp_path / "out.json", "--fps", "4")
    assert (code, err) == (0, f'rotkey: warning: {source}: "J" rotation: a key is 0.1 deg from gimbal lock in this Euler order\n')


def test_degrees_without_a_unit_are_read_as_radians_with_a_warning(tmp_path):
    source = near_lock_clip(tmp_path / "degrees.json", unit=False)
    code, _, err = run("convert", source, "-o", tmp_path / "out.glb")
    assert code == 0
    assert err == (f'rotkey: warning: {source}: /tracks/0: angles reach 89.9 with no "unit" and are read as radians; '
                   'if they are degrees, say "unit": "deg"\n')
    assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")])
    radians = write_json(tmp_path / "radians.json", {"version": 1, "tracks": [
        {"target": "J", "rotation": "euler", "order": "XYZ", "times": [0, 1], "values": [[0, 1.5, 0], [6.2, 0, 0]]}]})
    assert run("convert", radians, "-o", tmp_path / "out.glb")[2] == ""


@pytest.mark.parametrize("name", ["cube.gltf", "cube.json"])
def test_a_glb_is_known_by_its_bytes_whatever_its_name(tmp_path, name):
    named = tmp_path / name
    shutil.copy(GLB, named)
    code, stdout, err = run("inspect", named, "--json")
    if name.endswith(".gltf"):
        assert (code, err) == (0, "")
        assert json.loads(stdout)["format"] == "glb"
        code, _, err = run("resample", named, "-o", tmp_path / "out.glb", "--fps", "5")
        assert (code, err) == (0, "")
        assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")], validate(GLB)[GLB])
    else:
        assert (code, err) == (2, f"rotkey: error: {named}: this is a GLB, not keyframe JSON: name it .glb or pass --from glb\n")


def pointer_asset(tmp_path):
    document = json.load(open(TRIANGLE))
    document["materials"] = [{}]
    document["meshes"][0]["primitives"][0]["material"] = 0
    animation = document["animations"][0]
    animation["name"] = "spin"
    animation["samplers"].append({"input": 2, "interpolation": "LINEAR", "output": 3})
    animation["channels"].append({"sampler": 1, "target": {"path": "pointer", "extensions": {
        "KHR_animation_pointer": {"pointer": "/materials/0/pbrMetallicRoughness/baseColorFactor"}}}})
    document["extensionsUsed"] = ["KHR_animation_pointer"]
    return write_json(tmp_path / "pointer.gltf", document)


def test_channels_json_cannot_hold_are_listed_by_inspect_and_named_when_left_out(tmp_path):
    source = pointer_asset(tmp_path)
    code, stdout, err = run("inspect", source, "--json")
    assert (code, err) == (0, "")
    assert json.loads(stdout)["kept_channels"] == [
        {"animation": 0, "animation_name": "spin", "channel": 1, "target": "/materials/0/pbrMetallicRoughness/baseColorFactor"}]
    code, stdout, err = run("inspect", source)
    assert "1 channel animating no node's rotation, translation, scale or weights" in stdout.decode()
    assert "/materials/0/pbrMetallicRoughness/baseColorFactor" in stdout.decode()
    for command in (["convert", source, "-o", tmp_path / "out.json"], ["resample", source, "-o", tmp_path / "out.json", "--fps", "5"]):
        code, _, err = run(*command)
        assert (code, err) == (0, f"rotkey: warning: {source}: JSON output leaves out 1 channel that animates no node's rotation, "
                                  "translation, scale or weights (the first: animations[0].channels[1], "
                                  "/materials/0/pbrMetallicRoughness/baseColorFactor); glTF output keeps them\n")
    code, _, err = run("convert", source, "-o", tmp_path / "out.glb")
    assert (code, err) == (0, "")
    # The pointer channel is kept as it was, and the asset stays valid.
    assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")], validate(source)[str(source)])
