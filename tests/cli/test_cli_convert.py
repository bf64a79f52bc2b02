"""rotkey convert from the command line: happy paths, pipes, and every error by its message."""
import json
import os
import re

import pytest

from rotkey_test_support import SOURCE_DIR, run, validate, write_json

SAMPLE = os.path.join(SOURCE_DIR, "samples", "wave.json")


def track(**fields):
    base = {"target": "J", "rotation": "quaternion", "times": [0, 1], "values": [[0, 0, 0, 1], [0, 0, 1, 0]]}
    base.update(fields)
    return {"version": 1, "tracks": [base]}


def test_converts_the_sample_to_quaternions(tmp_path):
    out = tmp_path / "q.json"
    code, stdout, err = run("convert", SAMPLE, "-o", out, "--rotation", "quaternion")
    assert code == 0, err
    assert stdout == b""
    document = json.loads(out.read_text())
    assert document["version"] == 1
    names = [(t["target"], t.get("path", "rotation")) for t in document["tracks"]]
    assert names == [("Hips", "rotation"), ("Arm", "rotation"), ("Arm", "translation"), ("Head", "rotation")]
    assert all(t["rotation"] == "quaternion" for t in document["tracks"] if "rotation" in t)


def test_pipe_form_reads_stdin_and_writes_stdout():
    with open(SAMPLE, "rb") as f:
        code, stdout, err = run("convert", "-", "--from", "json", "-o", "-", "--to", "json",
                                "--rotation", "euler", "--order", "XYZ", "--unit", "deg", stdin=f.read())
    assert code == 0, err
    document = json.loads(stdout)
    assert document["tracks"][0]["unit"] == "deg"
    assert document["tracks"][0]["order"] == "XYZ"


def test_same_input_gives_byte_identical_output():
    outputs = {run("convert", SAMPLE, "-o", "-", "--to", "json", "--rotation", "heading-pitch-roll")[1] for _ in range(3)}
    assert len(outputs) == 1


def test_inserted_keys_are_reported_with_v_only(tmp_path):
    code, _, err = run("-v", "convert", SAMPLE, "-o", tmp_path / "o.json", "--rotation", "quaternion")
    assert code == 0
    assert 'rotkey: note: "Hips" rotation in "Wave": linear keys cannot be carried into this representation;' in err
    # Without -v a note is not printed: rotkey says nothing when all went as asked.
    code, _, err = run("convert", SAMPLE, "-o", tmp_path / "o.json", "--rotation", "quaternion")
    assert (code, err) == (0, "")


def test_gimbal_lock_proximity_is_a_warning_and_quiet_silences_it(tmp_path):
    source = write_json(tmp_path / "g.json", track(values=[[0, 0, 0, 1], [0.7071067811865476, 0, 0, 0.7071067811865476]]))
    code, _, err = run("convert", source, "-o", tmp_path / "o.json", "--rotation", "euler", "--order", "ZXY")
    assert code == 0
    assert err == f'rotkey: warning: {source}: "J" rotation: a key is 0 deg from gimbal lock in this Euler order\n'
    code, _, err = run("-q", "convert", source, "-o", tmp_path / "o.json", "--rotation", "euler", "--order", "ZXY")
    assert code == 0 and err == ""


BAD_INPUTS = [
    (track(values=[[0, 0, 0, 1], [0, 0, 0, 0]]), "/tracks/0/values/1: quaternion has zero length"),
    (track(times=[0, 0]), "/tracks/0/times/1: times must increase strictly: 0 follows 0"),
    (track(rotation="euler", order="XYQ", values=[[0, 0, 0], [0, 0, 0]]),
     '/tracks/0/order: unknown axis order "XYQ" (use one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)'),
    (track(rotation="matrix", values=[[[1, 0, 0], [0, 1, 0], [0, 0, -1]]] * 2),
     "/tracks/0/values/0: matrix has determinant -1 <= 0 (a reflection or a singular matrix), not a rotation"),
]


@pytest.mark.parametrize("document,message", BAD_INPUTS)
def test_bad_input_exits_2_naming_file_and_place_and_writes_nothing(tmp_path, document, message):
    source = write_json(tmp_path / "bad.json", document)
    before = source.read_bytes()
    out = tmp_path / "out.json"
    code, stdout, err = run("convert", source, "-o", out, "--rotation", "euler", "--order", "XYZ")
    assert code == 2
    assert err == f"rotkey: error: {source}: {message}\n"
    assert stdout == b""
    assert not out.exists()
    assert source.read_bytes() == before
    assert os.listdir(tmp_path) == ["bad.json"]  # no temporary file left behind


PAST_FLOAT32 = [
    ({"target": "J", "path": "translation", "times": [0, 1], "values": [[0, 0, 0], [1e39, 0, 0]]},
     '"J" translation: key 1 (at 1 s) has a value of 1e+39, past the largest number glTF\'s float32 holds (3.40282e+38)'),
    ({"target": "J", "path": "scale", "times": [0, 2], "values": [[1, 1, 1], [1, -4e38, 1]]},
     '"J" scale: key 1 (at 2 s) has a value of -4e+38, past the largest number glTF\'s float32 holds (3.40282e+38)'),
    ({"target": "J", "rotation": "quaternion", "times": [0, 3.5e38], "values": [[0, 0, 0, 1], [0, 0, 1, 0]]},
     '"J" rotation: key 1 is at 3.5e+38 s, past the largest number glTF\'s float32 holds (3.40282e+38)'),
    ({"target": "J", "path": "translation", "interpolation": "cubicspline", "times": [0, 1], "values": [[0, 0, 0], [1, 0, 0]],
      "in_tangents": [[0, 0, 0], [0, 1e39, 0]], "out_tangents": [[0, 0, 0], [0, 0, 0]]},
     '"J" translation: key 1 (at 1 s) has an in-tangent of 1e+39, past the largest number glTF\'s float32 holds (3.40282e+38)'),
    ({"target": "J", "rotation": "quaternion", "interpolation": "cubicspline", "times": [0, 1], "values": [[0, 0, 0, 1], [0, 0, 1, 0]],
      "in_tangents": [[0, 0, 0, 0], [0, 0, 0, 0]], "out_tangents": [[0, 0, 0, 0], [0, -1e39, 0, 0]]},
     '"J" rotation: key 1 (at 1 s) has an out-tangent of -1e+39, past the largest number glTF\'s float32 holds (3.40282e+38)'),
]


@pytest.mark.parametrize("fields,message", PAST_FLOAT32)
@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_numbers_past_float32_are_refused_for_gltf_not_stored_as_infinity(tmp_path, fields, message, suffix):
    """glTF stores float32: 1e39 would become Infinity, which no accessor may hold (it once
    did, in a file the validator refuses). JSON output keeps doubles, and takes them."""
    source = write_json(tmp_path / "big.json", {"version": 1, "tracks": [fields]})
    out = tmp_path / ("out" + suffix)
    code, stdout, err = run("convert", source, "-o", out)
    assert (code, stdout) == (2, b"")
    assert err == f"rotkey: error: {source}: {message}\n"
    assert os.listdir(tmp_path) == ["big.json"]
    code, _, err = run("convert", source, "-o", tmp_path / "out.json")
    assert code == 0, err


def test_bad_json_syntax_names_line_and_column(tmp_path):
    source = tmp_path / "broken.json"
    source.write_text('{"version": 1,\n "tracks": [}\n')
    code, _, err = run("convert", source, "-o", tmp_path / "o.json")
    assert code == 2
    assert err.startswith(f"rotkey: error: {source}: line 2, column 13: not valid JSON: syntax error")


def test_an_existing_output_is_left_unchanged_on_error(tmp_path):
    source = write_json(tmp_path / "bad.json", track(times=[1, 0]))
    out = tmp_path / "out.json"
    out.write_text("precious")
    code, _, _ = run("convert", source, "-o", out)
    assert code == 2
    assert out.read_text() == "precious"


def test_missing_input_is_exit_2(tmp_path):
    code, _, err = run("convert", tmp_path / "nope.json", "-o", tmp_path / "o.json")
    assert code == 2
    assert err == f"rotkey: error: {tmp_path / 'nope.json'}: cannot open: No such file or directory\n"


def test_stdin_errors_name_standard_input():
    code, _, err = run("convert", "-", "--from", "json", "-o", "-", "--to", "json", stdin=b"[]")
    assert code == 2
    assert err == 'rotkey: error: standard input: /: expected a JSON object with "version" and "tracks", got an array\n'


def test_unwritable_output_is_exit_4(tmp_path):
    code, _, err = run("convert", SAMPLE, "-o", tmp_path / "no" / "such" / "dir" / "o.json")
    assert code == 4
    assert err == f"rotkey: error: cannot write {tmp_path / 'no' / 'such' / 'dir' / 'o.json'}: No such file or directory\n"


@pytest.mark.parametrize("args,message", [
    (["convert", SAMPLE], "rotkey: error: --output is required"),
    (["convert", SAMPLE, "-o", "x.json", "--bogus"], "rotkey: error: The following argument was not expected: --bogus"),
    (["convert", SAMPLE, "-o", "x.json", "--rotation", "spin"],
     "rotkey: error: --rotation spin: use quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector"),
    (["convert", SAMPLE, "-o", "x.json", "--rotation", "euler"],
     "rotkey: error: --rotation euler needs --order (one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)"),
    (["convert", SAMPLE, "-o", "x.json", "--unit", "grad"], "rotkey: error: --unit grad: use deg or rad"),
    (["convert", SAMPLE, "-o", "x.json", "--tolerance", "-1"], "rotkey: error: --tolerance: must be a positive number, got -1"),
    (["convert", "-", "-o", "x.json"], "rotkey: error: '-' needs --from json|gltf|glb|bvh|fbx to say the format"),
    (["convert", SAMPLE, "-o", "x.txt"], "rotkey: error: x.txt: cannot tell the format from the extension"),
    ([], "rotkey: error: A subcommand is required"),
])
def test_usage_errors_exit_1(args, message):
    code, stdout, err = run(*args)
    assert code == 1, err
    assert err.startswith(message), err
    assert stdout == b""


def test_help_and_version():
    code, stdout, _ = run("--help")
    assert code == 0 and b"convert" in stdout
    code, stdout, _ = run("convert", "--help")
    assert code == 0 and b"Examples:\n  rotkey convert" in stdout
    code, stdout, _ = run("--version")
    assert code == 0 and re.fullmatch(rb"rotkey \d+\.\d+\.\d+ \(git ([0-9a-f]{12}(-dirty)?|unknown)\)\n", stdout)


def test_a_clip_without_tracks_makes_a_valid_asset_that_reads_back(tmp_path):
    source = write_json(tmp_path / "empty.json", {"version": 1, "tracks": []})
    for name, command in (("e.glb", ["convert"]), ("e.gltf", ["convert"]), ("r.glb", ["resample", "--fps", "10"])):
        code, _, err = run(command[0], source, "-o", tmp_path / name, *command[1:])
        assert (code, err) == (0, "")
        assert validate(tmp_path / name)[str(tmp_path / name)]["errors"] == 0  # no EMPTY_ENTITY scene or nodes
        code, out, err = run("convert", tmp_path / name, "-o", "-", "--to", "json")
        assert (code, err) == (0, "")
        assert json.loads(out) == {"version": 1, "tracks": []}
