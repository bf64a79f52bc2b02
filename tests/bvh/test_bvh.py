"""BVH in: every clip of tests/data/bvh becomes a validator-clean glTF whose joints are where an
independent forward-kinematics reference (scipy) puts them, plus orders, position channels on
non-root joints, short clips, frame-count mismatches and bad input by message."""
import glob
import json
import os
import resource
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from gltf_oracle import Asset, sample  # noqa: E402
from rotkey_test_support import ROTKEY, SOURCE_DIR, assert_no_new_errors, run, validate  # noqa: E402
from world_fk import parse_bvh  # noqa: E402

CLIPS = sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "data", "bvh", "**", "*.bvh"), recursive=True))


def reference_positions(joints, row, scale=1.0):
    """World positions by forward kinematics: translation = position channels where present
    (else OFFSET), rotation = intrinsic Euler in channel order, degrees."""
    column, rotations, positions = 0, [], []
    for joint in joints:
        translation = joint["offset"].copy()
        order, angles = "", []
        for c in joint["channels"]:
            if c.endswith("position"):
                translation["XYZ".index(c[0])] = row[column]
            else:
                order += c[0]
                angles.append(row[column])
            column += 1
        rotation = Rotation.from_euler(order, angles, degrees=True) if order else Rotation.identity()
        translation = translation * scale
        if joint["parent"] < 0:
            rotations.append(rotation)
            positions.append(translation)
        else:
            p = joint["parent"]
            rotations.append(rotations[p] * rotation)
            positions.append(positions[p] + rotations[p].apply(translation))
    return np.array(positions)


def gltf_positions(asset, t):
    """World positions of every node of the glTF at time t, playing its animation 0."""
    nodes = asset.doc["nodes"]
    local = {}
    for n, node in enumerate(nodes):
        local[n] = [np.array(node.get("translation", [0, 0, 0]), float), np.array(node.get("rotation", [0, 0, 0, 1]), float)]
    for c in asset.channels():
        if c["animation"] == 0 and c["path"] in ("translation", "rotation"):
            local[c["node"]][0 if c["path"] == "translation" else 1] = sample(c, t)
    parent = {child: n for n, node in enumerate(nodes) for child in node.get("children", [])}
    world = {}

    def resolve(n):
        if n not in world:
            translation, rotation = local[n][0], Rotation.from_quat(local[n][1])
            if n in parent:
                p_rot, p_pos = resolve(parent[n])
                world[n] = (p_rot * rotation, p_pos + p_rot.apply(translation))
            else:
                world[n] = (rotation, translation)
        return world[n]

    return np.array([resolve(n)[1] for n in range(len(nodes))])


@pytest.mark.parametrize("clip", CLIPS, ids=[os.path.basename(c) for c in CLIPS])
def test_every_clip_moves_as_forward_kinematics_says(tmp_path, clip):
    out = tmp_path / "clip.glb"
    code, _, err = run("convert", clip, "-o", out, "--scale", "0.01")
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    report = validate(out)[str(out)]
    assert report["errors"] == 0 and report["warnings"] == 0, report["messages"]
    asset = Asset(str(out))
    joints, frame_time, motion = parse_bvh(clip)
    assert [n["name"] for n in asset.doc["nodes"]] == [j["name"] for j in joints]
    size = max(np.ptp(reference_positions(joints, motion[0], 0.01), axis=0))
    for frame in sorted({0, 1, len(motion) // 2, len(motion) - 1}):
        expected = reference_positions(joints, motion[frame], 0.01)
        got = gltf_positions(asset, frame * frame_time)
        assert np.max(np.abs(got - expected)) < 1e-6 * size, (frame, np.max(np.abs(got - expected)) / size)


def test_json_output_keeps_each_joints_own_order_and_the_values_as_written(tmp_path):
    clip = os.path.join(SOURCE_DIR, "tests", "data", "bvh", "bvh2gltf2", "Example1.bvh")
    code, out, err = run("convert", clip, "-o", "-", "--to", "json", "--unit", "deg")
    assert code == 0, err
    document = json.loads(out)
    joints, frame_time, motion = parse_bvh(clip)
    hips = [t for t in document["tracks"] if t["target"] == "Hips" and t.get("path", "rotation") == "rotation"][0]
    assert hips["rotation"] == "euler" and hips["order"] == "ZXY" and hips["unit"] == "deg"
    assert np.allclose(np.array(hips["values"]), motion[:, 3:6], atol=1e-10)
    assert hips["times"] == [0, frame_time]
    translation = [t for t in document["tracks"] if t.get("path") == "translation"][0]
    assert np.allclose(np.array(translation["values"]), motion[:, 0:3])


MIXED = """HIERARCHY
ROOT Root
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 6 Zrotation Yrotation Xrotation Xposition Yposition Zposition
    JOINT Arm
    {
      OFFSET 5 0 0
      CHANNELS 2 Yrotation Zrotation
      End Site
      {
        OFFSET 4 0 0
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
1 2 3 10 20 30 45 -30 60 0 11 0 90 -45
4 5 6 -170 80 175 170 85 -170 1 9 -1 -90 135
"""


def test_mixed_orders_position_channels_on_a_child_and_a_two_frame_clip(tmp_path):
    clip = tmp_path / "mixed.bvh"
    clip.write_text(MIXED.replace("\n", "\r\n"))  # Windows line endings too
    out = tmp_path / "mixed.glb"
    code, _, err = run("convert", clip, "-o", out)
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    asset = Asset(str(out))
    joints, frame_time, motion = parse_bvh(clip)
    for frame in range(2):
        assert np.max(np.abs(gltf_positions(asset, frame * 0.5) - reference_positions(joints, motion[frame]))) < 1e-5


def test_a_frame_count_that_disagrees_is_a_warning_or_with_strict_an_error(tmp_path):
    clip = tmp_path / "more.bvh"
    clip.write_text(MIXED.replace("Frames: 2", "Frames: 1"))
    code, _, err = run("convert", clip, "-o", tmp_path / "o.glb")
    assert code == 0
    assert err == f"rotkey: warning: {clip}: line 22: the header says Frames: 1 but the file has 2 frame lines; using the 2 present\n"
    code, _, err = run("convert", clip, "-o", tmp_path / "o.glb", "--strict")
    assert code == 2
    assert err == f"rotkey: error: {clip}: line 22: the header says Frames: 1 but the file has 2 frame lines\n"
    boxing = os.path.join(SOURCE_DIR, "tests", "data", "bvh", "assimp", "Boxing_Toes.bvh")
    code, _, err = run("convert", boxing, "-o", tmp_path / "b.glb")
    assert code == 0 and "the header says Frames: 3069 but the file has 3070 frame lines" in err


def test_a_frame_count_past_any_integer_is_quoted_as_written(tmp_path):
    """Frames: 1e70 is a whole number no size_t holds: it was converted to one for the
    comparison and the message (undefined behaviour, found by fuzz_bvh)."""
    clip = tmp_path / "huge.bvh"
    clip.write_text(MIXED.replace("Frames: 2", "Frames: 1e70"))
    code, _, err = run("convert", clip, "-o", tmp_path / "o.glb")
    assert code == 0, err
    assert err == f"rotkey: warning: {clip}: line 22: the header says Frames: 1e70 but the file has 2 frame lines; using the 2 present\n"
    assert_no_new_errors(validate(tmp_path / "o.glb")[str(tmp_path / "o.glb")])
    code, _, err = run("convert", clip, "-o", tmp_path / "s.glb", "--strict")
    assert code == 2
    assert err == f"rotkey: error: {clip}: line 22: the header says Frames: 1e70 but the file has 2 frame lines\n"
    assert not (tmp_path / "s.glb").exists()


BAD = {
    "unknown_channel": (MIXED.replace("Yrotation Zrotation\n      End", "Yrotation Wrotation\n      End"),
                        'line 13: unknown channel "Wrotation" (use Xposition Yposition Zposition Xrotation Yrotation Zrotation)'),
    "missing_motion": (MIXED[:MIXED.index("MOTION")], "line 21: no MOTION section"),
    "non_numeric": (MIXED.replace("4 5 6", "4 five 6"), 'line 25: "five" is not a number'),
    "negative_frames": (MIXED.replace("Frames: 2", "Frames: -3"), "line 22: Frames: -3 is not a frame count"),
    "zero_frame_time": (MIXED.replace("Frame Time: 0.5", "Frame Time: 0"), 'line 23: Frame Time must be a positive number of seconds, got "0"'),
    "truncated": (MIXED[:MIXED.rindex(" 135")], "line 25: frame 1 has 13 numbers, the hierarchy has 14 channels"),
    "unbalanced": (MIXED.replace("}\n}\nMOTION", "}\nMOTION"), 'line 20: unbalanced braces: MOTION inside joint "Root" (opened on line 2)'),
    "no_hierarchy": ("MOTION\n", 'line 1: expected HIERARCHY at the start of a BVH file, got "MOTION"'),
    "empty": ("", "line 1: expected HIERARCHY at the start of a BVH file, got the end of the file"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_bvh_by_message(tmp_path, case):
    text, message = BAD[case]
    clip = tmp_path / "bad.bvh"
    clip.write_text(text)
    for command in ("convert", "resample"):
        extra = ["--fps", "30"] if command == "resample" else []
        code, stdout, err = run(command, clip, "-o", tmp_path / "o.glb", *extra)
        assert code == 2, err
        assert err == f"rotkey: error: {clip}: {message}\n"
    assert sorted(os.listdir(tmp_path)) == ["bad.bvh"]


def test_mocap_resamples_and_reduces(tmp_path):
    clip = os.path.join(SOURCE_DIR, "tests", "data", "bvh", "pymo", "AV_8Walk_Meredith_HVHA_Rep1.bvh")
    out = tmp_path / "walk.glb"
    code, stdout, err = run("resample", clip, "-o", out, "--fps", "30", "--tolerance", "0.5", "--scale", "0.01", "--report", "-")
    assert code == 0, err
    report = json.loads(stdout)["channels"]
    assert_no_new_errors(validate(out)[str(out)])
    rotations = [c for c in report if c["path"] == "rotation"]
    assert all(c["max_error_deg"] <= 0.5 for c in rotations)
    assert sum(c["keys_out"] for c in rotations) < sum(c["keys_in"] for c in rotations) / 4


def test_a_lying_frame_count_allocates_nothing_for_it(tmp_path):
    """Frames: 300,000,000 over one frame line: what is reserved is bounded by the text, so
    rotkey runs within 1 GiB of address space (it once reserved 7 GB for the claim)."""
    if b"__asan_init" in open(ROTKEY, "rb").read():
        pytest.skip("AddressSanitizer reserves terabytes of address space")
    clip = tmp_path / "lying.bvh"
    clip.write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                    "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 300000000\nFrame Time: 0.01\n0 10 0\n")
    limit = lambda: resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
    result = subprocess.run([ROTKEY, "convert", clip, "-o", tmp_path / "o.glb"], capture_output=True, timeout=60, preexec_fn=limit)
    assert result.returncode == 0, result.stderr
    assert b"the header says Frames: 300000000 but the file has 1 frame lines" in result.stderr
    assert_no_new_errors(validate(tmp_path / "o.glb")[str(tmp_path / "o.glb")])


def test_an_end_site_never_takes_a_joints_name_and_the_json_goes_into_the_glb(tmp_path):
    """Arm's End Site would be Arm_End, the name of a real joint beside it: it becomes Arm_End2,
    so that the glTF nodes' names are unique and the clip's JSON can go --into its GLB."""
    clip = tmp_path / "clash.bvh"
    clip.write_text(MIXED.replace("    JOINT Arm\n", "    JOINT Arm_End\n    {\n      OFFSET 0 1 0\n      CHANNELS 1 Xrotation\n"
                                  "      End Site\n      {\n        OFFSET 1 0 0\n      }\n    }\n    JOINT Arm\n", 1)
                    .replace("\n1 2 3 10 20 30 45 -30 60 0 11 0 90 -45", "\n1 2 3 10 20 30 45 -30 60 0 11 0 5 90 -45")
                    .replace("\n4 5 6 -170 80 175 170 85 -170 1 9 -1 -90 135", "\n4 5 6 -170 80 175 170 85 -170 1 9 -1 6 -90 135"))
    glb, clip_json = tmp_path / "c.glb", tmp_path / "c.json"
    for out in (glb, clip_json):
        code, _, err = run("convert", clip, "-o", out)
        assert (code, err) == (0, "")
    names = [n["name"] for n in Asset(str(glb)).doc["nodes"]]
    assert sorted(names) == sorted(["Root", "Spine", "Arm_End", "Arm_End_End", "Arm", "Arm_End2"])
    code, _, err = run("convert", clip_json, "--into", glb, "-o", tmp_path / "back.glb")
    assert (code, err) == (0, "")


def test_a_byte_order_mark_is_read_past(tmp_path):
    clip = tmp_path / "bom.bvh"
    clip.write_bytes(b"\xef\xbb\xbf" + MIXED.encode())
    plain = tmp_path / "plain.bvh"
    plain.write_text(MIXED)
    outputs = []
    for source in (clip, plain):
        code, out, err = run("convert", source, "-o", "-", "--to", "json")
        assert (code, err) == (0, "")
        outputs.append(out)
    assert outputs[0] == outputs[1]
