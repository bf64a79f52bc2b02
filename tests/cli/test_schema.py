"""docs/keyframes.schema.json and the reader agree: every sample and every file rotkey writes
validates, each enum in the schema is exactly what the reader accepts, and documents the
schema rejects for its structure the reader rejects too."""
import copy
import glob
import json
import os

import jsonschema
import pytest

from rotkey_test_support import SOURCE_DIR, run, write_json

SCHEMA = json.load(open(os.path.join(SOURCE_DIR, "docs", "keyframes.schema.json")))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
TRACK = SCHEMA["$defs"]["track"]["properties"]


# A track of three angle curves (interpolation "euler-curves"), as FBX keys them.
CURVES_TRACK = {"target": "J", "rotation": "fixed", "order": "ZXY", "unit": "deg", "interpolation": "euler-curves",
                "pre_rotation": [0, 0.3826834323650898, 0, 0.9238795325112867],
                "curves": [{"times": [0, 0.5, 1], "values": [0, 45, 10], "segments": ["cubic", "linear", "linear"],
                            "tangents": [[0, 0, 0.1667, 30], [0.1, 5, 0.1667, 0], [0.1667, 0, 0, 0]]},
                           {"times": [0.25], "values": [5], "segments": "constant"},
                           {"times": [0, 1], "values": [0, 90], "segments": "constant-next"}]}


def reader_accepts(tmp_path, document):
    path = write_json(tmp_path / "doc.json", document)
    code, _, err = run("convert", path, "-o", tmp_path / "out.json")
    return code == 0, err


def values_for(rotation):
    return {"quaternion": [[0, 0, 0, 1]], "matrix": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]],
            "axis-angle": [[1, 0, 0, 0]]}.get(rotation, [[0, 0, 0]])


@pytest.mark.parametrize("sample", sorted(glob.glob(os.path.join(SOURCE_DIR, "samples", "*.json"))))
def test_samples_validate(sample):
    VALIDATOR.validate(json.load(open(sample)))


@pytest.mark.parametrize("rotation", ["quaternion", "matrix", "euler", "fixed", "heading-pitch-roll", "axis-angle", "rotation-vector"])
def test_written_files_validate(tmp_path, rotation):
    sample = os.path.join(SOURCE_DIR, "samples", "wave.json")
    args = ["--order", "ZYX"] if rotation in ("euler", "fixed") else []
    code, out, err = run("convert", sample, "-o", "-", "--to", "json", "--rotation", rotation, *args, "--unit", "deg")
    assert code == 0, err
    VALIDATOR.validate(json.loads(out))


def test_rotation_enum_is_what_the_reader_accepts(tmp_path):
    for rotation in TRACK["rotation"]["enum"]:
        track = {"target": "J", "rotation": rotation, "times": [0], "values": values_for(rotation)}
        if rotation in ("euler", "fixed"):
            track["order"] = "XYZ"
        document = {"version": 1, "tracks": [track]}
        VALIDATOR.validate(document)
        ok, err = reader_accepts(tmp_path, document)
        assert ok, err
    bad = {"version": 1, "tracks": [{"target": "J", "rotation": "spin", "times": [0], "values": [[0, 0, 0]]}]}
    assert not VALIDATOR.is_valid(bad)
    assert not reader_accepts(tmp_path, bad)[0]


@pytest.mark.parametrize("key", ["path", "unit", "frame", "layout", "interpolation"])
def test_other_enums_are_what_the_reader_accepts(tmp_path, key):
    for value in TRACK[key]["enum"] + ["nonsense"]:
        track = {"target": "J", "rotation": "euler", "order": "XYZ", "times": [0, 1], "values": [[0, 0, 0], [0, 0, 1]]}
        if key == "path":
            track = {"target": "J", "path": value, "times": [0, 1], "values": [[0, 0, 0], [0, 0, 1]]}
            if value == "rotation":
                track.update(rotation="euler", order="XYZ")
        elif key == "layout":
            track.update(rotation="matrix", values=[[1, 0, 0, 0, 1, 0, 0, 0, 1]] * 2, layout=value)
            del track["order"]
        elif key == "interpolation" and value == "euler-curves":
            track = copy.deepcopy(CURVES_TRACK)
        elif key == "interpolation" and value == "cubicspline":
            track.update(rotation="quaternion", values=[[0, 0, 0, 1]] * 2, in_tangents=[[0, 0, 0, 0]] * 2, out_tangents=[[0, 0, 0, 0]] * 2, interpolation=value)
            del track["order"]
        else:
            track[key] = value
        document = {"version": 1, "tracks": [track]}
        assert VALIDATOR.is_valid(document) == reader_accepts(tmp_path, document)[0], (key, value)


def test_structural_rules_agree(tmp_path):
    good = {"version": 1, "tracks": [{"target": "J", "rotation": "euler", "order": "XYZ", "times": [0], "values": [[0, 0, 0]]}]}
    variants = []
    for mutate in [
        lambda d: d.update(version=2),
        lambda d: d.update(extra=1),
        lambda d: d["tracks"][0].update(fps=30),                 # both times and fps
        lambda d: d["tracks"][0].pop("order"),                   # Euler without order
        lambda d: d["tracks"][0].update(order="XXY"),
        lambda d: d["tracks"][0].update(frame="extrinsic", rotation="fixed"),
        lambda d: d["tracks"][0].update(target=""),
        lambda d: d["tracks"][0].update(target=-1),
        lambda d: d["tracks"][0].update(values=[[0, 0]]),
        lambda d: d["tracks"][0].update(times=[-1]),
        lambda d: d["tracks"][0].update(bogus=1),
        lambda d: d["tracks"][0].pop("values"),
        lambda d: d["tracks"][0].update(in_tangents=[[0, 0, 0, 0]]),
    ]:
        document = copy.deepcopy(good)
        mutate(document)
        variants.append(document)
    curves = {"version": 1, "tracks": [CURVES_TRACK]}
    for mutate in [
        lambda t: t.update(rotation="quaternion"),
        lambda t: t.update(times=[0]),
        lambda t: t.update(values=[[0, 0, 0]]),
        lambda t: t.update(curves=t["curves"][:2]),
        lambda t: t.update(pre_rotation=[0, 0, 1]),
        lambda t: t.pop("curves"),
        lambda t: t["curves"][0].pop("segments"),
        lambda t: t["curves"][0].update(segments="bezier"),
        lambda t: t["curves"][0].update(extra=1),
        lambda t: t["curves"][0].update(times=[]),
        lambda t: t["curves"][0]["tangents"][1].__setitem__(0, -0.1),
        lambda t: t["curves"][1].update(values=["5"]),
    ]:
        document = copy.deepcopy(curves)
        mutate(document["tracks"][0])
        variants.append(document)
    on_slerp = copy.deepcopy(good)
    on_slerp["tracks"][0]["curves"] = CURVES_TRACK["curves"]
    variants.append(on_slerp)
    assert VALIDATOR.is_valid(good) and reader_accepts(tmp_path, good)[0]
    assert VALIDATOR.is_valid(curves) and reader_accepts(tmp_path, curves)[0]
    for document in variants:
        assert not VALIDATOR.is_valid(document), document
        assert not reader_accepts(tmp_path, document)[0], document


@pytest.mark.parametrize("mutate, where", [
    (lambda t: t["curves"][0].update(segments=["cubic", "linear"]), "/tracks/0/curves/0/segments"),
    (lambda t: t["curves"][0]["segments"].__setitem__(2, 7), "/tracks/0/curves/0/segments/2"),
    (lambda t: t["curves"][0].pop("tangents"), "/tracks/0/curves/0"),
    (lambda t: t["curves"][0]["tangents"].pop(), "/tracks/0/curves/0/tangents"),
    (lambda t: t["curves"][2].update(times=[0, 0]), "/tracks/0/curves/2/times/1"),
    (lambda t: t["curves"][2].update(values=[0, None]), "/tracks/0/curves/2/values/1"),
    (lambda t: t.update(pre_rotation=[0, 0, 0, 0]), "/tracks/0/pre_rotation"),
])
def test_curve_rules_the_schema_cannot_say_name_the_place(tmp_path, mutate, where):
    document = {"version": 1, "tracks": [copy.deepcopy(CURVES_TRACK)]}
    mutate(document["tracks"][0])
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(document))
    out = tmp_path / "out.glb"
    code, _, err = run("convert", path, "-o", out)
    assert code == 2 and where in err, err
    assert not out.exists()


def drop(key):
    return lambda t: t.pop(key)


@pytest.mark.parametrize("mutate, message", [
    (lambda t: t.update(rotation="quaternion", order="xyzw"), "/tracks/0/interpolation: euler-curves are angle curves: the track's rotation must be euler or fixed"),
    (lambda t: t.update(times=[0]), "/tracks/0/times: times is not used by interpolation \"euler-curves\": each curve has its own keys"),
    (drop("curves"), "/tracks/0: missing \"curves\" (three angle curves, in the order of the axes) for interpolation \"euler-curves\""),
    (lambda t: t.update(curves=t["curves"][:2]), "/tracks/0/curves: curves must be an array of three angle curves, in the order of the axes, got 2 items"),
    (lambda t: t["curves"].__setitem__(1, 5), "/tracks/0/curves/1: an angle curve must be an object with times, values and segments, got a number"),
    (lambda t: t["curves"][1].update(speed=1), "/tracks/0/curves/1/speed: unknown key \"speed\" (an angle curve has times, values, segments and tangents)"),
    (lambda t: t["curves"][1].pop("values"), "/tracks/0/curves/1: missing \"values\" in an angle curve"),
    (lambda t: t["curves"][1].update(values=[5, 6]), "/tracks/0/curves/1/values: values (one angle per time) must have 1 numbers, got 2"),
    (lambda t: t["curves"][0].update(segments=["cubic", "linear"]), "/tracks/0/curves/0/segments: segments must be a name or an array with one name per key (3)"),
    (lambda t: t["curves"][0]["segments"].__setitem__(2, 7), "/tracks/0/curves/0/segments/2: a segment is constant, constant-next, linear or cubic, got a number"),
    (lambda t: t["curves"][0].pop("tangents"), "/tracks/0/curves/0: missing \"tangents\" ([in dt, in angle, out dt, out angle] per key) for cubic segments"),
    (lambda t: t["curves"][0]["tangents"].pop(), "/tracks/0/curves/0/tangents: tangents must be an array with one [in dt, in angle, out dt, out angle] per key (3)"),
    (lambda t: t["curves"][0]["tangents"].__setitem__(1, [0, 1]), "/tracks/0/curves/0/tangents/1: tangent must have 4 numbers, got 2"),
    (lambda t: t.update(pre_rotation=[0, 0, 0, 0]), "/tracks/0/pre_rotation: pre_rotation has zero length"),
])
def test_every_curve_error_says_where_and_why(tmp_path, mutate, message):
    document = {"version": 1, "tracks": [copy.deepcopy(CURVES_TRACK)]}
    mutate(document["tracks"][0])
    path = write_json(tmp_path / "doc.json", document)
    code, _, err = run("convert", path, "-o", tmp_path / "out.glb")
    assert code == 2 and message in err, err


def test_curves_on_another_interpolation_say_so(tmp_path):
    track = {"target": "J", "rotation": "euler", "order": "XYZ", "times": [0], "values": [[0, 0, 0]], "curves": CURVES_TRACK["curves"]}
    path = write_json(tmp_path / "doc.json", {"version": 1, "tracks": [track]})
    code, _, err = run("convert", path, "-o", tmp_path / "out.glb")
    assert code == 2 and "/tracks/0/curves: curves is only for interpolation \"euler-curves\"" in err, err
