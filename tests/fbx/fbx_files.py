"""FBX 7.4 files (ASCII and binary) with known curves, and their transforms computed analytically from the
FBX transform formula (FBX SDK, "Computing transformation matrices"), for the FBX tests.
Shares no code with rotkey or ufbx.

  local = T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ · Soff · Sp · S · Sp⁻¹
  R: Lcl Rotation in the node's order ("XYZ" applies X first: Rz·Ry·Rx); Rpre, Rpost in XYZ.
Curves: each key's interpolation reaches the next key; cubic segments are the Bézier through
(t0, v0), (t0 + w0·h, v0 + w0·h·s0), (t1 − w1·h, v1 − w1·h·s1), (t1, v1), weights 1/3 unless
weighted (FBX keeps them to 4 decimals)."""
import struct

import numpy as np
from scipy.spatial.transform import Rotation

TICKS = 46186158000  # FBX time units per second
ORDERS = ["XYZ", "XZY", "YZX", "YXZ", "ZXY", "ZYX"]  # RotationOrder 0..5
DEFAULT_WEIGHT = 0.333333  # what the FBX SDK and its readers take for an unweighted tangent

CONSTANT, LINEAR, CUBIC = "constant", "linear", "cubic"


class Key:
    def __init__(self, time, value, kind=LINEAR, right_slope=0.0, next_left_slope=0.0, right_weight=None, next_left_weight=None):
        self.time, self.value, self.kind = time, value, kind
        self.right_slope, self.next_left_slope = right_slope, next_left_slope
        self.right_weight, self.next_left_weight = right_weight, next_left_weight


def frame_time(frame, fps=30):
    """An exact FBX time: integer ticks."""
    return frame * (TICKS // fps) / TICKS


def curve_value(keys, t):
    """The curve at t (end values held outside the keys)."""
    if t <= keys[0].time:
        return keys[0].value
    if t >= keys[-1].time:
        return keys[-1].value
    for a, b in zip(keys, keys[1:]):
        if a.time <= t < b.time:
            break
    h = b.time - a.time
    u = (t - a.time) / h
    if a.kind == CONSTANT:
        return a.value
    if a.kind == LINEAR:
        return a.value + (b.value - a.value) * u
    w0 = DEFAULT_WEIGHT if a.right_weight is None else round(a.right_weight, 4)
    w1 = DEFAULT_WEIGHT if a.next_left_weight is None else round(a.next_left_weight, 4)
    x1, x2 = w0, 1 - w1
    y0, y1, y2, y3 = a.value, a.value + w0 * h * np.float32(a.right_slope), b.value - w1 * h * np.float32(a.next_left_slope), b.value
    lo, hi = 0.0, 1.0  # x(s) = u by bisection: x is monotonic for weights in [0, 1]
    for _ in range(200):
        s = 0.5 * (lo + hi)
        x = 3 * (1 - s) ** 2 * s * x1 + 3 * (1 - s) * s * s * x2 + s ** 3
        lo, hi = (s, hi) if x < u else (lo, s)
    s = 0.5 * (lo + hi)
    return (1 - s) ** 3 * y0 + 3 * (1 - s) ** 2 * s * y1 + 3 * (1 - s) * s * s * y2 + s ** 3 * y3


class Node:
    def __init__(self, name, parent=None, order="XYZ", translation=(0, 0, 0), rotation=(0, 0, 0), scaling=(1, 1, 1),
                 pre=(0, 0, 0), post=(0, 0, 0), rotation_offset=(0, 0, 0), rotation_pivot=(0, 0, 0),
                 scaling_offset=(0, 0, 0), scaling_pivot=(0, 0, 0), kind="LimbNode"):
        self.name, self.parent, self.order, self.kind = name, parent, order, kind
        self.props = {"translation": translation, "rotation": rotation, "scaling": scaling, "pre": pre, "post": post,
                      "rotation_offset": rotation_offset, "rotation_pivot": rotation_pivot,
                      "scaling_offset": scaling_offset, "scaling_pivot": scaling_pivot}
        self.curves = {}  # ("translation"|"rotation"|"scaling", axis 0..2) -> [Key]

    def value(self, what, t):
        return np.array([curve_value(self.curves[(what, a)], t) if (what, a) in self.curves else self.props[what][a] for a in range(3)], float)

    def local(self, t):
        def translate(v):
            m = np.eye(4)
            m[:3, 3] = v
            return m

        def rotate(r):
            m = np.eye(4)
            m[:3, :3] = r.as_matrix()
            return m

        p = {k: np.array(v, float) for k, v in self.props.items()}
        angles = self.value("rotation", t)
        order = self.order.lower()
        r = Rotation.from_euler(order, [angles["xyz".index(c)] for c in order], degrees=True)  # extrinsic
        pre = Rotation.from_euler("xyz", p["pre"], degrees=True)
        post = Rotation.from_euler("xyz", p["post"], degrees=True)
        s = np.diag(list(self.value("scaling", t)) + [1.0])
        return (translate(self.value("translation", t)) @ translate(p["rotation_offset"]) @ translate(p["rotation_pivot"]) @
                rotate(pre) @ rotate(r) @ rotate(post.inv()) @ translate(-p["rotation_pivot"]) @ translate(p["scaling_offset"]) @
                translate(p["scaling_pivot"]) @ s @ translate(-p["scaling_pivot"]))


class Scene:
    """Nodes, one animation stack, the axes (up axis, front axis, coord axis with signs) and unit."""

    def __init__(self, up=(1, 1), front=(2, 1), coord=(0, 1), unit_cm=1.0, stack="Take 001"):
        self.nodes, self.up, self.front, self.coord, self.unit_cm, self.stack = [], up, front, coord, unit_cm, stack

    def add(self, node):
        self.nodes.append(node)
        return node

    def world(self, t):
        """Each node's world 4×4 at time t, in the file's own axes and units."""
        out = {}
        for n in self.nodes:  # parents first
            local = n.local(t)
            out[n.name] = local if n.parent is None else out[n.parent.name] @ local
        return out

    def gltf_axes(self):
        """The 3×3 that turns file coordinates into glTF's (+Y up, +Z front, +X right)."""
        m = np.zeros((3, 3))
        m[1, self.up[0]] = self.up[1]
        m[2, self.front[0]] = self.front[1]
        m[0, self.coord[0]] = self.coord[1]
        return m

    def tree(self):
        """The file as FBX nodes: (name, [typed property], [child]); a property is (type code,
        value) with FBX's codes: S string, I int32, L int64, D double, and arrays i, l, f, d."""
        ids = {n.name: 1000 + i for i, n in enumerate(self.nodes)}

        def P(name, kind, label, flags, *values):  # noqa: N802 (FBX's own node name)
            return ("P", [("S", name), ("S", kind), ("S", label), ("S", flags), *values], [])

        def vec(v):
            return [("D", float(x)) for x in v]

        settings = [P(name, "int", "Integer", "", ("I", value)) for name, value in (
            ("UpAxis", self.up[0]), ("UpAxisSign", self.up[1]), ("FrontAxis", self.front[0]),
            ("FrontAxisSign", self.front[1]), ("CoordAxis", self.coord[0]), ("CoordAxisSign", self.coord[1]))]
        settings.append(P("UnitScaleFactor", "double", "Number", "", ("D", float(self.unit_cm))))
        settings += [P("TimeMode", "enum", "", "", ("I", 6)), P("CustomFrameRate", "double", "Number", "", ("D", 30.0)),
                     P("TimeSpanStart", "KTime", "Time", "", ("L", 0)),
                     P("TimeSpanStop", "KTime", "Time", "", ("L", round(self.end() * TICKS)))]
        objects = []
        for n in self.nodes:
            props = [P("RotationOrder", "enum", "", "", ("I", ORDERS.index(n.order))), P("RotationActive", "bool", "", "", ("I", 1))]
            for prop, name in (("pre", "PreRotation"), ("post", "PostRotation"), ("rotation_offset", "RotationOffset"),
                               ("rotation_pivot", "RotationPivot"), ("scaling_offset", "ScalingOffset"), ("scaling_pivot", "ScalingPivot")):
                props.append(P(name, "Vector3D", "Vector", "", *vec(n.props[prop])))
            for prop, name in (("translation", "Lcl Translation"), ("rotation", "Lcl Rotation"), ("scaling", "Lcl Scaling")):
                props.append(P(name, name, "", "A", *vec(n.props[prop])))
            objects.append(("Model", [("L", ids[n.name]), ("S", ("Model", n.name)), ("S", n.kind)],
                            [("Version", [("I", 232)], []), ("Properties70", [], props)]))
        stop = round(self.end() * TICKS)
        objects.append(("AnimationStack", [("L", 9000), ("S", ("AnimStack", self.stack)), ("S", "")],
                        [("Properties70", [], [P("LocalStop", "KTime", "Time", "", ("L", stop)), P("ReferenceStop", "KTime", "Time", "", ("L", stop))])]))
        objects.append(("AnimationLayer", [("L", 9001), ("S", ("AnimLayer", "BaseLayer")), ("S", "")], []))
        connections = [("C", [("S", "OO"), ("L", ids[n.name]), ("L", ids[n.parent.name] if n.parent else 0)], []) for n in self.nodes]
        connections.append(("C", [("S", "OO"), ("L", 9001), ("L", 9000)], []))
        next_id = 10000
        for n in self.nodes:
            for what, letter, prop in (("translation", "T", "Lcl Translation"), ("rotation", "R", "Lcl Rotation"), ("scaling", "S", "Lcl Scaling")):
                axes = [a for a in range(3) if (what, a) in n.curves]
                if not axes:
                    continue
                node_id, next_id = next_id, next_id + 1
                objects.append(("AnimationCurveNode", [("L", node_id), ("S", ("AnimCurveNode", letter)), ("S", "")],
                                [("Properties70", [], [P(f"d|{'XYZ'[a]}", "Number", "", "A", ("D", float(n.props[what][a]))) for a in range(3)])]))
                connections += [("C", [("S", "OO"), ("L", node_id), ("L", 9001)], []),
                                ("C", [("S", "OP"), ("L", node_id), ("L", ids[n.name]), ("S", prop)], [])]
                for a in axes:
                    curve_id, next_id = next_id, next_id + 1
                    objects.append(self.curve_node(curve_id, n.curves[(what, a)]))
                    connections.append(("C", [("S", "OP"), ("L", curve_id), ("L", node_id), ("S", f"d|{'XYZ'[a]}")], []))
        header = ("FBXHeaderExtension", [], [("FBXHeaderVersion", [("I", 1003)], []), ("FBXVersion", [("I", 7400)], []),
                                             ("Creator", [("S", "rotkey tests")], [])])
        return [header, ("GlobalSettings", [], [("Version", [("I", 1000)], []), ("Properties70", [], settings)]),
                ("Objects", [], objects), ("Connections", [], connections)]

    def end(self):
        return max([k.time for n in self.nodes for keys in n.curves.values() for k in keys] or [0.0])

    @staticmethod
    def curve_node(curve_id, keys):
        flags, data = [], []
        for k in keys:
            if k.kind == CONSTANT:
                f = 0x2
            elif k.kind == LINEAR:
                f = 0x4
            else:
                f = 0x8 | 0x400 | 0x800  # cubic, user tangents, broken
            weights = 0
            if k.right_weight is not None:
                f |= 0x1000000
                weights |= int(round(k.right_weight * 10000))
            if k.next_left_weight is not None:
                f |= 0x2000000
                weights |= int(round(k.next_left_weight * 10000)) << 16
            flags.append(f)
            # Four float32 a key: slopes, the packed weights (an integer's bits), velocities.
            data += [struct.unpack("<i", struct.pack("<f", k.right_slope))[0], struct.unpack("<i", struct.pack("<f", k.next_left_slope))[0],
                     weights, 0]
        return ("AnimationCurve", [("L", curve_id), ("S", ("AnimCurve", "")), ("S", "")],
                [("Default", [("D", 0.0)], []), ("KeyVer", [("I", 4009)], []),
                 ("KeyTime", [("l", [round(k.time * TICKS) for k in keys])], []),
                 ("KeyValueFloat", [("f", [k.value for k in keys])], []),
                 ("KeyAttrFlags", [("i", flags)], []),
                 ("KeyAttrDataFloat", [("f-bits", data)], []),
                 ("KeyAttrRefCount", [("i", [1] * len(keys))], [])])

    def text(self):
        """ASCII FBX 7.4 (key attribute data as the integer bits of its floats, as 7.2+ writes it)."""
        def value(code, v):
            if code == "S":
                return '"' + (f"{v[0]}::{v[1]}" if isinstance(v, tuple) else v) + '"'
            if code == "D":
                return repr(float(v))
            return str(v)

        def node(name, props, children, depth):
            tab = "\t" * depth
            arrays = [(c, v) for c, v in props if c in ("i", "l", "f", "d", "f-bits")]
            if arrays:
                code, values = arrays[0]
                shown = [repr(float(np.float32(x))) for x in values] if code in ("f", "d") else [str(x) for x in values]
                return [f"{tab}{name}: *{len(values)} {{", f"{tab}\ta: {','.join(shown)}", f"{tab}}}"]
            line = f"{tab}{name}: " + ", ".join(value(c, v) for c, v in props)
            if name == "P":
                line = f"{tab}P: " + ", ".join(value(c, v) for c, v in props[:4]) + "," + ",".join(value(c, v) for c, v in props[4:])
            if not children:
                return [line] if props or name not in ("AnimationLayer",) else [line + " {", tab + "}"]
            out = [line + " {" if props else f"{tab}{name}:  {{"]
            for child in children:
                out += node(*child, depth + 1)
            return out + [tab + "}"]

        lines = ["; FBX 7.4.0 project file"]
        for top in self.tree():
            lines += node(*top, 0)
        return "\n".join(lines) + "\n"

    def binary(self):
        """Binary FBX 7.4: node records with 32-bit offsets, arrays uncompressed."""
        def prop(code, v):
            if code == "S":
                raw = (v[1] + "\x00\x01" + v[0]) if isinstance(v, tuple) else v
                raw = raw.encode("utf-8", "surrogateescape")
                return b"S" + struct.pack("<I", len(raw)) + raw
            if code in ("I", "L", "D"):
                return code.encode() + struct.pack({"I": "<i", "L": "<q", "D": "<d"}[code], v)
            if code == "f-bits":
                payload = struct.pack(f"<{len(v)}i", *v)
                return b"f" + struct.pack("<III", len(v), 0, len(payload)) + payload
            fmt = {"i": "i", "l": "q", "f": "f", "d": "d"}[code]
            payload = struct.pack(f"<{len(v)}{fmt}", *v)
            return code.encode() + struct.pack("<III", len(v), 0, len(payload)) + payload

        def record(name, props, children, offset):
            body = b"".join(prop(c, v) for c, v in props)
            head_len = 13 + len(name)
            nested = b""
            if children or not props:
                at = offset + head_len + len(body)
                for child in children:
                    piece = record(*child, at)
                    nested += piece
                    at += len(piece)
                nested += b"\x00" * 13
            end = offset + head_len + len(body) + len(nested)
            return struct.pack("<IIIB", end, len(props), len(body), len(name)) + name.encode() + body + nested

        out = b"Kaydara FBX Binary  \x00\x1a\x00" + struct.pack("<I", 7400)
        for top in self.tree():
            out += record(*top, len(out))
        out += b"\x00" * 13
        # The footer as the SDK writes it (readers check little of it): an id, padding to 16
        # bytes, the version, 120 zeros and a fixed magic.
        out += bytes.fromhex("fabcab09d0c8d466b176fb831cf7267e") + b"\x00" * 4
        out += b"\x00" * ((16 - len(out) % 16) % 16)
        return out + struct.pack("<I", 7400) + b"\x00" * 120 + bytes.fromhex("f85a8c6adef5d97eece90ce3758f290b")


def curve_values(keys, ts):
    """curve_value at each of the times ts (arrays, the same formulas)."""
    ts = np.asarray(ts, float)
    times = np.array([k.time for k in keys])
    values = np.array([k.value for k in keys])
    out = np.empty(len(ts))
    before, after = ts <= times[0], ts >= times[-1]
    out[before], out[after] = values[0], values[-1]
    inside = ~(before | after)
    t = ts[inside]
    i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(keys) - 2)
    h = times[i + 1] - times[i]
    u = (t - times[i]) / h
    kind = np.array([k.kind for k in keys])[i]
    w0 = np.array([DEFAULT_WEIGHT if k.right_weight is None else round(k.right_weight, 4) for k in keys])[i]
    w1 = np.array([DEFAULT_WEIGHT if k.next_left_weight is None else round(k.next_left_weight, 4) for k in keys])[i]
    s0 = np.array([np.float32(k.right_slope) for k in keys], float)[i]
    s1 = np.array([np.float32(k.next_left_slope) for k in keys], float)[i]
    y0, y3 = values[i], values[i + 1]
    y1, y2 = y0 + w0 * h * s0, y3 - w1 * h * s1
    x1, x2 = w0, 1 - w1
    lo, hi = np.zeros_like(u), np.ones_like(u)
    for _ in range(60):
        s = 0.5 * (lo + hi)
        x = 3 * (1 - s) ** 2 * s * x1 + 3 * (1 - s) * s * s * x2 + s ** 3
        lo, hi = np.where(x < u, s, lo), np.where(x < u, hi, s)
    s = 0.5 * (lo + hi)
    cubic = (1 - s) ** 3 * y0 + 3 * (1 - s) ** 2 * s * y1 + 3 * (1 - s) * s * s * y2 + s ** 3 * y3
    out[inside] = np.where(kind == CONSTANT, y0, np.where(kind == LINEAR, y0 + (y3 - y0) * u, cubic))
    return out


def local_rotations(node, ts):
    """The node's Rpre · R · Rpost⁻¹ at each of the times ts (scipy Rotations)."""
    angles = np.stack([curve_values(node.curves[("rotation", a)], ts) if ("rotation", a) in node.curves
                       else np.full(len(ts), float(node.props["rotation"][a])) for a in range(3)], axis=1)
    order = node.order.lower()
    r = Rotation.from_euler(order, angles[:, ["xyz".index(c) for c in order]], degrees=True)
    pre = Rotation.from_euler("xyz", node.props["pre"], degrees=True)
    post = Rotation.from_euler("xyz", node.props["post"], degrees=True)
    return pre * r * post.inv()
