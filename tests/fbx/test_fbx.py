"""FBX in: generated ASCII FBX files with known curves (every rotation order, cubic keys with
user and weighted tangents beside linear and constant ones, pre- and post-rotations, pivots and
offsets, inch units, Z-up axes) convert to validator-clean glTF whose nodes are where the FBX
transform formula, computed here independently, puts them at dense times; Debian's Blender
exports agree with assimp at their keys; bad input is refused with nothing written."""
import json
import os
import resource
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fbx_files import CONSTANT, CUBIC, LINEAR, ORDERS, Key, Node, Scene, frame_time, local_rotations  # noqa: E402
from gltf_oracle import rotation_angles  # noqa: E402
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, run, validate  # noqa: E402
from world_fk import gltf_skeleton  # noqa: E402

ASSIMP_MODELS = "/usr/share/assimp/models/FBX"
THREE_PLAYER = os.path.join(SOURCE_DIR, "tests", "validator", "three_play.mjs")


def arm(order="XYZ", pre=(0, 0, 0), post=(0, 0, 0), **kw):
    """A three-joint arm in centimetres: a root that moves on a cubic, a shoulder keyed per angle
    at different times (cubic, linear, weighted), an elbow with a constant hold."""
    scene = Scene(**kw)
    root = scene.add(Node("Root", order="XYZ", translation=(0, 100, 0)))
    root.curves[("translation", 0)] = [Key(0, 0, CUBIC, 40, 40), Key(frame_time(15), 20, CUBIC, -10, 30), Key(frame_time(30), 0, LINEAR)]
    root.curves[("rotation", 1)] = [Key(0, 0, LINEAR), Key(frame_time(30), 90, LINEAR)]
    shoulder = scene.add(Node("Shoulder", root, order=order, translation=(10, 40, 0), pre=pre, post=post))
    shoulder.curves[("rotation", 0)] = [Key(0, 0, CUBIC, 0, 200), Key(frame_time(12), 60, CUBIC, 150, 0, right_weight=0.6, next_left_weight=0.15),
                                        Key(frame_time(30), -30, LINEAR)]
    shoulder.curves[("rotation", 1)] = [Key(0, 10, LINEAR), Key(frame_time(20), 70, LINEAR), Key(frame_time(30), 20, LINEAR)]
    shoulder.curves[("rotation", 2)] = [Key(frame_time(5), -20, CUBIC, 100, -50), Key(frame_time(25), 45, CUBIC, 0, 0)]
    elbow = scene.add(Node("Elbow", shoulder, order=order, translation=(30, 0, 0), rotation=(0, 0, 15)))
    elbow.curves[("rotation", 2)] = [Key(0, 15, CONSTANT), Key(frame_time(10), 15, CUBIC, 0, 0), Key(frame_time(30), 80, LINEAR)]
    scene.add(Node("Hand", elbow, translation=(25, 0, 0), kind="Null"))
    return scene


def convert(tmp_path, scene, *args, name="arm"):
    src = tmp_path / f"{name}.fbx"
    src.write_text(scene.text())
    out = tmp_path / f"{name}.glb"
    code, _, err = run("convert", src, "-o", out, *args)
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    return out, err


def check_world(scene, out, scale, tolerance_deg, times=None):
    """Every node's origin and a point 10 cm along each of its axes, as the glTF plays them
    (gltf_oracle) and as the FBX formula puts them (converted: glTF axes, metres)."""
    times = np.linspace(0, 1, 241) if times is None else times
    skeleton = gltf_skeleton(out, times)
    world = skeleton.world()
    m = scene.gltf_axes()
    worst_position = worst_angle = 0.0
    reach = 0.0
    for i, t in enumerate(times):
        fbx = scene.world(t)
        for n, node in enumerate(scene.nodes):
            g = world[skeleton.names.index(node.name), i]
            f = fbx[node.name]
            expected_position = scale * (m @ f[:3, 3])
            worst_position = max(worst_position, np.linalg.norm(g[:3, 3] - expected_position))
            expected_basis = m @ f[:3, :3]  # the roots turn; the nodes keep their own frames
            r = Rotation.from_matrix(g[:3, :3] / np.linalg.norm(g[:3, :3], axis=0)) * Rotation.from_matrix(expected_basis / np.linalg.norm(expected_basis, axis=0)).inv()
            worst_angle = max(worst_angle, np.degrees(r.magnitude()))
            reach = max(reach, np.linalg.norm(expected_position))
    # Each joint within the tolerance, so a node's frame is within the sum over its ancestors.
    assert worst_angle <= 4 * tolerance_deg + 1e-6, worst_angle
    assert worst_position <= reach * np.radians(4 * tolerance_deg) + 1e-5, worst_position
    return worst_angle, worst_position


@pytest.mark.parametrize("order", ORDERS)
def test_every_rotation_order_plays_the_fbx_formula(tmp_path, order):
    scene = arm(order, pre=(10, -20, 30), post=(5, 0, -15))
    out, _ = convert(tmp_path, scene, "--tolerance", "0.01")
    check_world(scene, out, 0.01, 0.01)


def test_binary_files_play_the_same(tmp_path):
    scene = arm("ZXY", pre=(10, -20, 30), post=(5, 0, -15), up=(2, 1), front=(1, -1), coord=(0, 1))
    src = tmp_path / "arm.fbx"
    src.write_bytes(scene.binary())
    out = tmp_path / "arm.glb"
    code, _, err = run("convert", src, "-o", out, "--tolerance", "0.01")
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    check_world(scene, out, 0.01, 0.01)


def test_z_up_inches_turn_into_y_up_metres(tmp_path):
    scene = arm("ZXY", up=(2, 1), front=(1, -1), coord=(0, 1), unit_cm=2.54)
    out, err = convert(tmp_path, scene, "--tolerance", "0.01", "-v")
    assert "lengths × 0.0254" in err and "turned to glTF's" in err
    check_world(scene, out, 0.0254, 0.01)


def test_keep_axes_and_scale_override(tmp_path):
    scene = arm("YZX", up=(2, 1), front=(1, -1), coord=(0, 1))
    out, _ = convert(tmp_path, scene, "--keep-axes", "--scale", "1", "--tolerance", "0.01")
    scene.up, scene.front, scene.coord = (1, 1), (2, 1), (0, 1)  # kept: the file's own axes
    check_world(scene, out, 1.0, 0.01)


def test_pivots_and_offsets_fold_into_translations(tmp_path):
    scene = arm("XZY")
    shoulder = scene.nodes[1]
    shoulder.props.update(rotation_offset=(1, 2, 3), rotation_pivot=(4, -2, 1), scaling_pivot=(2, 0, 1), scaling_offset=(0, 1, 0))
    out, _ = convert(tmp_path, scene, "--tolerance", "0.01")
    check_world(scene, out, 0.01, 0.01)
    doc = json.loads(subprocess.run([os.environ["ROTKEY"], "inspect", str(out), "--json"], capture_output=True, text=True).stdout)
    paths = {(c["target"], c["path"]) for a in doc["animations"] for c in a["channels"]}
    assert ("Shoulder", "translation") in paths  # the rotating lever moves its origin


def test_constant_keys_become_step_keys(tmp_path):
    scene = Scene()
    node = scene.add(Node("Bone", order="YXZ", translation=(0, 10, 0)))
    for a, values in enumerate([(0, 30, -10), (5, 80, 0), (20, -40, 60)]):
        node.curves[("rotation", a)] = [Key(frame_time(10 * f), v, CONSTANT) for f, v in enumerate(values)]
    node.curves[("translation", 1)] = [Key(frame_time(10 * f), v, CONSTANT) for f, v in enumerate((10, 20, 5))]
    out, _ = convert(tmp_path, scene)
    code, text, _ = run("inspect", out, "--json")
    assert {c["interpolation"] for c in json.loads(text)["animations"][0]["channels"]} == {"step"}
    times = np.array([t for t in np.linspace(0, 1, 241) if min(abs(t - k) for k in (1 / 3, 2 / 3)) > 1e-6])
    check_world(scene, out, 0.01, 1e-5, times)  # float32 keys


def test_linear_euler_keys_stay_linear_euler_in_json(tmp_path):
    scene = Scene()
    node = scene.add(Node("Bone", order="ZXY"))
    for a, values in enumerate([(0, 30, -10), (5, 80, 0), (20, -40, 60)]):
        node.curves[("rotation", a)] = [Key(frame_time(10 * f), v, LINEAR) for f, v in enumerate(values)]
    src = tmp_path / "linear.fbx"
    src.write_text(scene.text())
    out = tmp_path / "linear.json"
    code, _, err = run("convert", src, "-o", out, "--rotation", "euler", "--order", "ZXY", "--frame", "extrinsic")
    assert code == 0, err
    doc = json.loads(out.read_text())
    track = doc["tracks"][0]
    assert len(track["times"]) == 3 and track["interpolation"] == "linear" and track["order"] == "ZXY"
    code, inspect, _ = run("inspect", src)
    assert "linear" in inspect.decode() and "FBX Lcl Rotation ZXY" in inspect.decode()


def sampled(path, times):
    """`rotkey sample` of every rotation track, by target (xyzw rows)."""
    code, text, err = run("sample", path, "--at", ",".join(repr(float(t)) for t in times), "--json")
    assert code == 0, err
    return {t["target"]: np.array(t["values"]) for t in json.loads(text)["tracks"] if t["path"] == "rotation"}


@pytest.mark.parametrize("unit", ["rad", "deg"])
def test_cubic_euler_curves_stay_curves_in_json(tmp_path, unit):
    import jsonschema
    scene = arm("ZXY", pre=(10, -20, 30), post=(5, 0, -15))
    src = tmp_path / "arm.fbx"
    src.write_text(scene.text())
    out = tmp_path / "arm.json"
    code, _, err = run("convert", src, "-o", out, "--unit", unit)
    assert code == 0, err
    doc = json.loads(out.read_text())
    jsonschema.Draft202012Validator(json.load(open(os.path.join(SOURCE_DIR, "docs", "keyframes.schema.json")))).validate(doc)
    tracks = {t["target"]: t for t in doc["tracks"] if t.get("path", "rotation") == "rotation"}
    shoulder = tracks["Shoulder"]
    assert shoulder["interpolation"] == "euler-curves" and shoulder["rotation"] == "fixed" and shoulder["order"] == "ZXY"
    assert "pre_rotation" in shoulder and "post_rotation" in shoulder and "times" not in shoulder
    # The curves as the file keys them: the X angle's keys, cubic then linear, its weighted tangent.
    x = shoulder["curves"]["ZXY".index("X")]
    assert x["times"] == [0, frame_time(12), frame_time(30)] and x["segments"] == ["cubic", "cubic", "linear"]
    assert np.isclose(x["tangents"][1][2], 0.6 * (frame_time(30) - frame_time(12)))
    assert tracks["Elbow"]["interpolation"] == "euler-curves" and tracks["Root"]["interpolation"] == "linear"
    # Between keys the JSON plays the FBX formula, as the FBX does.
    times = np.linspace(0, 1, 241)
    from_json, from_fbx = sampled(out, times), sampled(src, times)
    for node in scene.nodes[1:3]:
        expected = local_rotations(node, times).as_quat()
        assert np.degrees(rotation_angles(from_json[node.name], expected)).max() <= 1e-4  # the file's float32 keys
        assert np.degrees(rotation_angles(from_json[node.name], from_fbx[node.name])).max() <= 1e-9
    # And it converts to the same glTF keys as the FBX itself.
    glb_json, glb_fbx = tmp_path / "from-json.glb", tmp_path / "from-fbx.glb"
    for source, target in ((out, glb_json), (src, glb_fbx)):
        code, _, err = run("convert", source, "-o", target)
        assert code == 0, err
        assert_no_new_errors(validate(target)[str(target)])
    a, b = sampled(glb_json, times), sampled(glb_fbx, times)
    for name in ("Shoulder", "Elbow"):
        assert np.degrees(rotation_angles(a[name], b[name])).max() <= 1e-9
    # Another convention cannot carry per-angle curves: slerp keys within the tolerance, said with -v.
    other = tmp_path / "xyz.json"
    code, _, err = run("convert", src, "-o", other, "--rotation", "fixed", "--order", "XYZ", "-v")
    assert code == 0 and "euler-curves keys cannot be carried" in err, err
    written = [t for t in json.loads(other.read_text())["tracks"] if t["target"] == "Shoulder" and t.get("path", "rotation") == "rotation"]
    assert written[0]["interpolation"] == "slerp"


def test_standard_input_and_the_commands_that_read(tmp_path):
    scene = arm("YXZ")
    src = tmp_path / "arm.fbx"
    src.write_text(scene.text())
    out = tmp_path / "stdin.glb"
    done = subprocess.run([os.environ["ROTKEY"], "convert", "-", "--from", "fbx", "-o", str(out)], input=src.read_bytes(), capture_output=True)
    assert done.returncode == 0, done.stderr
    assert_no_new_errors(validate(out)[str(out)])
    code, text, err = run("sample", src, "--at", "0.5", "--json")
    assert code == 0, err
    assert json.loads(text)
    code, _, err = run("diff", src, out, "--max-error", "0.011")
    assert code == 0, err
    resampled = tmp_path / "resampled.glb"
    code, _, err = run("resample", src, "-o", resampled, "--fps", "30", "--tolerance", "0.1")
    assert code == 0, err
    assert_no_new_errors(validate(resampled)[str(resampled)])
    check_world(scene, resampled, 0.01, 0.1)
    cubic = tmp_path / "cubic.glb"
    code, _, err = run("resample", src, "-o", cubic, "--tolerance", "0.05", "--output-interpolation", "cubicspline")
    assert code == 0, err
    assert_no_new_errors(validate(cubic)[str(cubic)])
    check_world(scene, cubic, 0.01, 0.05)
    folder = tmp_path / "batch"
    code, _, err = run("batch", "convert", "-o", folder, src)
    assert code == 0, err
    assert (folder / "arm.glb").exists()
    assert_no_new_errors(validate(folder / "arm.glb")[str(folder / "arm.glb")])
    code, _, err = run("convert", src, "-o", tmp_path / "x.fbx")
    assert code == 1 and "does not write it" in err


def test_three_js_plays_the_output_as_rotkey_sample_says(tmp_path):
    out, _ = convert(tmp_path, arm("ZYX", pre=(0, 30, 0), up=(2, 1), front=(1, -1), coord=(0, 1)))
    at = ",".join(repr(float(t)) for t in np.round(np.linspace(0, 1, 101), 6))  # past its end three.js shows the rest pose
    played = subprocess.run(["node", THREE_PLAYER, str(out), at], capture_output=True, timeout=300)
    assert played.returncode == 0, played.stderr.decode()
    three = json.loads(played.stdout)["Take 001"]
    code, sampled, err = run("sample", out, "--at", at, "--json")
    assert code == 0, err
    tracks = [t for t in json.loads(sampled)["tracks"] if t["path"] == "rotation"]
    assert len(tracks) == len(three) == 3
    worst = max(np.degrees(rotation_angles(np.array(three[t["target"]]), np.array(t["values"]))).max() for t in tracks)
    assert worst <= 1e-4, worst


@pytest.mark.parametrize("name", ["huesitos", "animation_with_skeleton"])
def test_blender_exports_agree_with_assimp_at_keys(tmp_path, name):
    """assimp's FBX importer (no pre/post-rotations in these files) is the referee at key times."""
    src = os.path.join(ASSIMP_MODELS, f"{name}.fbx")
    assert os.path.exists(src), "Debian's assimp-testmodels is a test dependency (scripts/install-deps.sh --test)"
    out = tmp_path / f"{name}.glb"
    code, _, err = run("convert", src, "-o", out, "--keep-axes", "--scale", "1")
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    reference = tmp_path / "assimp.json"
    done = subprocess.run(["assimp", "export", src, str(reference), "-fassjson"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    doc = json.loads(reference.read_text())
    animation = doc["animations"][0]
    ticks = animation.get("tickspersecond") or 25.0
    code, text, err = run("inspect", out, "--json")
    names = {c["target"] for a in json.loads(text)["animations"] for c in a["channels"]}
    compared = 0
    for channel in animation["channels"]:
        if channel["name"] not in names:
            continue
        keys = channel["rotationkeys"][:: max(1, len(channel["rotationkeys"]) // 8)]
        at = ",".join(repr(time / ticks) for time, _ in keys)
        code, text, err = run("sample", out, "--at", at, "--node", channel["name"], "--json")
        assert code == 0, err
        sampled = [t for t in json.loads(text)["tracks"] if t["path"] == "rotation"][0]["values"]
        for (time, wxyz), xyzw in zip(keys, sampled):
            a = Rotation.from_quat([wxyz[1], wxyz[2], wxyz[3], wxyz[0]])
            assert np.degrees((a * Rotation.from_quat(xyzw).inv()).magnitude()) < 1e-3, (channel["name"], time)
            compared += 1
    assert compared > 10


@pytest.mark.parametrize("name", sorted(n for n in os.listdir(ASSIMP_MODELS) if n.lower().endswith(".fbx")) if os.path.isdir(ASSIMP_MODELS) else [])
def test_every_debian_fbx_model_converts_or_is_refused_cleanly(tmp_path, name):
    """Binary 7.4, ASCII 7.5 and 7.7, compressed and plain arrays, pivots, mirroring: every
    file converts to a valid glTF; transparentTest.fbx, whose bytes were mangled into text
    (its NULs turned to spaces), is exit 2 with nothing written."""
    src = os.path.join(ASSIMP_MODELS, name)
    out = tmp_path / "out.glb"
    code, _, err = run("convert", src, "-o", out)
    if name == "transparentTest.fbx":
        assert code == 2 and "not a readable FBX file" in err and not out.exists(), err
        return
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])


@pytest.mark.parametrize("content", [b"", b"Kaydara FBX Binary  \x00\x1a\x00" + b"\xff" * 40, b"; FBX 7.4.0 project file\nObjects:  {\n\tModel: 1, \"Model::a\", \"Null\" {\n",
                                     b"garbage that is no FBX at all\n" * 20])
def test_bad_files_are_refused_with_nothing_written(tmp_path, content):
    src = tmp_path / "bad.fbx"
    src.write_bytes(content)
    out = tmp_path / "out.glb"
    code, _, err = run("convert", src, "-o", out)
    assert code == 2, err
    assert "bad.fbx" in err and "error" in err
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["bad.fbx"]


def test_truncated_generated_files_are_refused(tmp_path):
    text = arm().text().encode()
    for cut in (len(text) // 3, len(text) // 2, len(text) - 40):
        src = tmp_path / "cut.fbx"
        src.write_bytes(text[:cut])
        code, _, err = run("convert", src, "-o", tmp_path / "out.glb")
        assert code in (0, 2), err
        if code == 0:  # ufbx reads what is there; a truncated tail may only lose connections
            assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")])
            (tmp_path / "out.glb").unlink()


def test_a_lying_array_count_stays_within_the_memory_limit(tmp_path):
    if b"__asan_init" in open(os.environ["ROTKEY"], "rb").read():
        pytest.skip("AddressSanitizer reserves terabytes of address space")
    text = arm().text().replace("KeyTime: *3 {", "KeyTime: *4000000000 {", 1)
    src = tmp_path / "huge.fbx"
    src.write_text(text)
    limit = lambda: resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))  # noqa: E731
    done = subprocess.run([os.environ["ROTKEY"], "convert", str(src), "-o", str(tmp_path / "o.glb")], capture_output=True, text=True,
                          preexec_fn=limit)
    assert done.returncode in (0, 2), done.stderr  # ufbx reads the values present, not the count
    if done.returncode == 2:
        assert not (tmp_path / "o.glb").exists()
    else:
        assert_no_new_errors(validate(tmp_path / "o.glb")[str(tmp_path / "o.glb")])


def test_a_stack_that_moves_no_transform_is_left_out_with_a_warning(tmp_path):
    src = os.path.join(ASSIMP_MODELS, "cubes_with_mirroring_and_pivot.fbx")
    code, text, err = run("inspect", src)
    assert code == 0, err
    assert 'animation stack "Take 001" animates no node' in err and "0 animations" in text.decode()


def test_left_handed_axes_need_keep_axes(tmp_path):
    scene = arm(up=(1, 1), front=(2, -1), coord=(0, 1))  # +X right, +Y up, -Z front: left-handed
    src = tmp_path / "left.fbx"
    src.write_text(scene.text())
    code, _, err = run("convert", src, "-o", tmp_path / "out.glb")
    assert code == 2 and "left-handed" in err and "--keep-axes" in err
    code, _, err = run("convert", src, "-o", tmp_path / "out.glb", "--keep-axes")
    assert code == 0, err
    assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")])


def test_deep_cyclic_and_non_utf8_hierarchies(tmp_path):
    deep = Scene()
    parent = None
    for i in range(1100):  # past the depth limit of 1024
        parent = deep.add(Node(f"j{i}", parent, translation=(0, 1, 0)))
    parent.curves[("rotation", 0)] = [Key(0, 0), Key(1, 90)]
    cyclic = Scene()
    a = cyclic.add(Node("A"))
    cyclic.add(Node("B", a)).curves[("rotation", 0)] = [Key(0, 0), Key(1, 90)]
    for name, text, message in (("deep", deep.text(), "depth limit"),
                                ("cycle", cyclic.text().replace('C: "OO", 1000, 0', 'C: "OO", 1000, 1001'), "Cyclic")):
        src = tmp_path / f"{name}.fbx"
        src.write_text(text)
        code, _, err = run("convert", src, "-o", tmp_path / "out.glb")
        assert code == 2 and message in err, err
        assert not (tmp_path / "out.glb").exists()
    latin = Scene()
    latin.add(Node("Bone")).curves[("rotation", 0)] = [Key(0, 0), Key(1, 90)]
    src = tmp_path / "latin1.fbx"
    src.write_bytes(latin.text().replace("Model::Bone", "Model::B\udcffne").encode("utf-8", "surrogateescape"))
    out, _ = convert(tmp_path, latin, name="unused")  # the same scene, valid names
    code, _, err = run("convert", src, "-o", out)
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    assert json.loads(run("inspect", out, "--json")[1])["animations"][0]["channels"][0]["target"] == "B\ufffdne"
