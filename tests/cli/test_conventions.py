"""docs/conventions.md, row by row: a key in each package's own terms, converted with the row's
`rotation`, `order` and `values`, is the rotation the package's documentation or source gives
(three.js itself, Unreal's FRotator::Quaternion, Godot's Basis YXZ matrix, the documented
sequences of the others, a BVH file). Every row of the table has a referee here."""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from rotkey_test_support import SOURCE_DIR, angle_between, run, write_json  # noqa: E402

CONVENTIONS = os.path.join(SOURCE_DIR, "docs", "conventions.md")
THREE_EULER = os.path.join(SOURCE_DIR, "tests", "validator", "three_euler.mjs")


def table():
    """{package: (rotation, order, values expression)} from the Markdown table."""
    rows = {}
    for line in open(CONVENTIONS, encoding="utf-8"):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 6 and cells[2].startswith("`") and cells[0] != "package":
            rotation, order = cells[2].strip("`").split()
            rows[cells[0]] = (rotation, order, cells[3].strip("`"))
    return rows


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def quaternion(m):
    """[x, y, z, w] of a rotation matrix (any of the two signs), by the largest component."""
    w = math.sqrt(max(0.0, 1 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    x = math.sqrt(max(0.0, 1 + m[0, 0] - m[1, 1] - m[2, 2])) / 2
    y = math.sqrt(max(0.0, 1 - m[0, 0] + m[1, 1] - m[2, 2])) / 2
    z = math.sqrt(max(0.0, 1 - m[0, 0] - m[1, 1] + m[2, 2])) / 2
    biggest = max(w, x, y, z)
    if biggest == w:
        return [(m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w), (m[1, 0] - m[0, 1]) / (4 * w), w]
    if biggest == x:
        return [x, (m[0, 1] + m[1, 0]) / (4 * x), (m[0, 2] + m[2, 0]) / (4 * x), (m[2, 1] - m[1, 2]) / (4 * x)]
    if biggest == y:
        return [(m[0, 1] + m[1, 0]) / (4 * y), y, (m[1, 2] + m[2, 1]) / (4 * y), (m[0, 2] - m[2, 0]) / (4 * y)]
    return [(m[0, 2] + m[2, 0]) / (4 * z), (m[1, 2] + m[2, 1]) / (4 * z), z, (m[1, 0] - m[0, 1]) / (4 * z)]


def x_first_then_y_then_z(k):
    """Blender mode XYZ, Maya rotateOrder xyz, 3ds Max Euler XYZ, MotionBuilder and FBX
    RotationOrder XYZ, Houdini "Rx Ry Rz": each documents X first, then Y, then Z about the
    parent's axes: R = Rz·Ry·Rx."""
    return quaternion(rz(k["z"]) @ ry(k["y"]) @ rx(k["x"]))


def unity(k):
    """Quaternion.Euler: 'rotates z degrees around the z axis, x degrees around the x axis, and
    y degrees around the y axis; applied in that order'."""
    return quaternion(ry(k["y"]) @ rx(k["x"]) @ rz(k["z"]))


def unreal(k):
    """FRotator::Quaternion, as Unreal's Rotator source computes it (half angles)."""
    sp, cp = math.sin(k["pitch"] / 2), math.cos(k["pitch"] / 2)
    sy, cy = math.sin(k["yaw"] / 2), math.cos(k["yaw"] / 2)
    sr, cr = math.sin(k["roll"] / 2), math.cos(k["roll"] / 2)
    return [cr * sp * sy - sr * cp * cy, -cr * sp * cy - sr * cp * sy, cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy]


def godot(k):
    """Basis for EULER_ORDER_YXZ, the matrix Godot's source writes out for it."""
    cx, sx, cy, sy, cz, sz = math.cos(k["x"]), math.sin(k["x"]), math.cos(k["y"]), math.sin(k["y"]), math.cos(k["z"]), math.sin(k["z"])
    return quaternion(np.array([[cy * cz + sy * sx * sz, cz * sy * sx - cy * sz, cx * sy],
                                [cx * sz, cx * cz, -sx],
                                [cy * sx * sz - cz * sy, cy * cz * sx + sy * sz, cy * cx]]))


def three(k):
    """three.js itself: new Quaternion().setFromEuler(new Euler(x, y, z, 'XYZ'))."""
    out = subprocess.run(["node", THREE_EULER, json.dumps([[k["x"], k["y"], k["z"], "XYZ"]])], capture_output=True, timeout=120, check=True)
    return json.loads(out.stdout)[0]


def bvh(k):
    """BVH channels 'Zrotation Xrotation Yrotation': R = Rz·Rx·Ry, in the order listed."""
    return quaternion(rz(k["z"]) @ rx(k["x"]) @ ry(k["y"]))


# Each package's key, in its own terms (degrees), and its referee.
KEY = {"x": 30.0, "y": -50.0, "z": 70.0}
ROTATOR = {"pitch": 25.0, "yaw": 120.0, "roll": -40.0}
REFEREES = {
    "Blender": (KEY, x_first_then_y_then_z),
    "Maya": (KEY, x_first_then_y_then_z),
    "3ds Max": (KEY, x_first_then_y_then_z),
    "MotionBuilder": (KEY, x_first_then_y_then_z),
    "Houdini": (KEY, x_first_then_y_then_z),
    "FBX": (KEY, x_first_then_y_then_z),
    "Unity": (KEY, unity),
    "Unreal": (ROTATOR, unreal),
    "Godot": (KEY, godot),
    "three.js": (KEY, three),
    "BVH": (KEY, bvh),
}


def values_of(expression, key):
    """'[-roll, -pitch, yaw]' with the key's angles, in degrees."""
    out = []
    for term in expression.strip("[]").split(","):
        term = term.strip()
        out.append(-key[term[1:]] if term.startswith("-") else key[term])
    return out


def test_every_row_has_a_referee():
    assert set(table()) == set(REFEREES)


@pytest.mark.parametrize("package", sorted(REFEREES))
def test_the_row_plays_what_the_package_shows(tmp_path, package):
    rotation, order, expression = table()[package]
    key, referee = REFEREES[package]
    expected = referee({name: math.radians(v) for name, v in key.items()})
    keys = write_json(tmp_path / "keys.json", {"version": 1, "tracks": [{
        "target": "Bone", "rotation": rotation, "order": order, "unit": "deg", "times": [0, 1],
        "values": [values_of(expression, key)] * 2}]})
    code, out, err = run("sample", keys, "--at", "0.5", "--json")
    assert code == 0, err
    played = json.loads(out)["tracks"][0]["values"][0]
    assert math.degrees(angle_between(played, expected)) < 1e-9
    # And back: a glTF of that rotation written as the row's angles gives the package's key
    # (the same rotation; the angles may be another of its two Euler triples).
    glb = tmp_path / "keys.glb"
    assert run("convert", keys, "-o", glb)[0] == 0
    angles = tmp_path / "angles.json"
    flags = ["--rotation", rotation, "--order", order, "--unit", "deg"]
    code, _, err = run("convert", glb, "-o", angles, *flags)
    assert code == 0, err
    back = json.load(open(angles))["tracks"][0]
    assert back["rotation"] == rotation and back["order"] == order
    code, out, err = run("sample", angles, "--at", "0.5", "--json")
    assert code == 0, err
    # glTF keeps float32: a millionth of a degree
    assert math.degrees(angle_between(json.loads(out)["tracks"][0]["values"][0], expected)) < 1e-5


def test_a_bvh_file_plays_as_its_row_says(tmp_path):
    """rotkey reads the CHANNELS order itself; the row's JSON is what it amounts to."""
    z, x, y = KEY["z"], KEY["x"], KEY["y"]
    source = tmp_path / "clip.bvh"
    source.write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n"
                      f"0 0 0 {z} {x} {y}\n0 0 0 {z} {x} {y}\n")
    code, out, err = run("sample", source, "--at", "0.25", "--json", "--node", "Hips")
    assert code == 0, err
    played = [t for t in json.loads(out)["tracks"] if t["path"] == "rotation"][0]["values"][0]
    assert math.degrees(angle_between(played, bvh({n: math.radians(v) for n, v in KEY.items()}))) < 1e-9


def test_three_js_agrees_in_every_order():
    """The pattern for other orders: three.js's Euler(x, y, z, ORDER) is `euler ORDER` with the
    angles in the order's letters."""
    k = {"x": 0.3, "y": -0.9, "z": 1.2}
    orders = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
    out = subprocess.run(["node", THREE_EULER, json.dumps([[k["x"], k["y"], k["z"], o] for o in orders])], capture_output=True, timeout=120, check=True)
    for order, expected in zip(orders, json.loads(out.stdout)):
        tracks = {"version": 1, "tracks": [{"target": "B", "rotation": "euler", "order": order, "times": [0, 1],
                                            "values": [[k[c.lower()] for c in order]] * 2}]}
        code, played, err = run("sample", "-", "--from", "json", "--at", "0", "--json", stdin=json.dumps(tracks).encode())
        assert code == 0, err
        assert math.degrees(angle_between(json.loads(played)["tracks"][0]["values"][0], expected)) < 1e-9, order


def test_convert_help_points_at_the_conventions():
    code, out, _ = run("convert", "--help")
    assert code == 0 and b"docs/conventions.md" in out and re.search(rb"Blender, Maya", out)


def test_rotkey_help_gives_each_row_of_the_guide():
    """rotkey help prints the same table (built in from docs/conventions.md): the short list,
    and each package's whole row by its name, spelt loosely."""
    rows = table()
    code, out, err = run("help", "conventions")
    assert code == 0, err
    for package, (rotation, order, values) in rows.items():
        assert f"{package}: {rotation} {order}, values {values}\n" in out.decode()
        code, one, err = run("help", package.lower().replace(" ", ""))
        assert code == 0, err
        text = one.decode()
        assert text.startswith(f"package: {package}\n") and f"rotation order: {rotation} {order}\n" in text and f"values: {values}\n" in text
    code, _, err = run("help", "maya2024")
    assert code == 1 and err.strip() == "rotkey: error: help maya2024: use conventions or one of " + ", ".join(rows)
