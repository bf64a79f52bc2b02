"""An independent glTF 2.0 animation player in numpy, written from the specification (§3.6
accessors, §3.11 animations, Appendix C interpolation), to check what rotkey writes against
what it read. Shares no code with rotkey."""
import base64
import json
import os
import struct
import urllib.parse

import numpy as np

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}


class Asset:
    def __init__(self, path):
        self.path = path
        self.folder = os.path.dirname(path)
        data = open(path, "rb").read()
        bin_chunk = None
        if data[:4] == b"glTF":
            length = struct.unpack_from("<I", data, 12)[0]
            self.doc = json.loads(data[20:20 + length])
            at = 20 + length
            if at < len(data):
                bin_length = struct.unpack_from("<I", data, at)[0]
                bin_chunk = data[at + 8:at + 8 + bin_length]
        else:
            self.doc = json.loads(data)
        self.buffers = []
        for buffer in self.doc.get("buffers", []):
            uri = buffer.get("uri")
            if uri is None:
                self.buffers.append(bin_chunk)
            elif uri.startswith("data:"):
                self.buffers.append(base64.b64decode(uri.split(",", 1)[1]))
            else:
                self.buffers.append(open(os.path.join(self.folder, urllib.parse.unquote(uri)), "rb").read())

    def view_bytes(self, index):
        view = self.doc["bufferViews"][index]
        start = view.get("byteOffset", 0)
        return self.buffers[view["buffer"]][start:start + view["byteLength"]], view.get("byteStride")

    def _read(self, view_index, offset, component_type, components, count, stride=None):
        data, view_stride = self.view_bytes(view_index)
        dtype = np.dtype(DTYPES[component_type]).newbyteorder("<")
        element = dtype.itemsize * components
        stride = stride or view_stride or element
        if stride == element:  # tightly packed: one read
            return np.frombuffer(data, dtype=dtype, count=count * components, offset=offset).reshape(count, components)
        out = np.empty((count, components), dtype=dtype)
        for k in range(count):
            out[k] = np.frombuffer(data, dtype=dtype, count=components, offset=offset + k * stride)
        return out

    def accessor(self, index):
        """(count, components) float64, normalised integers decoded, sparse applied."""
        a = self.doc["accessors"][index]
        components = COMPONENTS[a["type"]]
        if "bufferView" in a:
            raw = self._read(a["bufferView"], a.get("byteOffset", 0), a["componentType"], components, a["count"])
        else:
            raw = np.zeros((a["count"], components), dtype=DTYPES[a["componentType"]])
        if "sparse" in a:
            s = a["sparse"]
            indices = self._read(s["indices"]["bufferView"], s["indices"].get("byteOffset", 0), s["indices"]["componentType"], 1, s["count"])[:, 0]
            values = self._read(s["values"]["bufferView"], s["values"].get("byteOffset", 0), a["componentType"], components, s["count"])
            raw = raw.copy()
            raw[indices.astype(np.int64)] = values
        values = raw.astype(np.float64)
        if a.get("normalized"):
            ct = a["componentType"]
            scale = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}[ct]
            values = values / scale
            if ct in (5120, 5122):
                values = np.maximum(values, -1.0)
        return values

    def image_bytes(self, index):
        image = self.doc["images"][index]
        if "bufferView" in image:
            return bytes(self.view_bytes(image["bufferView"])[0])
        uri = image["uri"]
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        path = os.path.join(self.folder, urllib.parse.unquote(uri))
        return open(path, "rb").read() if os.path.exists(path) else None

    def channels(self):
        """Every channel with a node target: dict(animation, node, path, interpolation, times, values)."""
        out = []
        for a, animation in enumerate(self.doc.get("animations", [])):
            for channel in animation["channels"]:
                target = channel["target"]
                if "node" not in target or target.get("path") not in ("rotation", "translation", "scale", "weights"):
                    continue
                sampler = animation["samplers"][channel["sampler"]]
                times = self.accessor(sampler["input"])[:, 0]
                values = self.accessor(sampler["output"])
                interpolation = sampler.get("interpolation", "LINEAR")
                width = values.shape[1] if target["path"] != "weights" else values.shape[0] // len(times) // (3 if interpolation == "CUBICSPLINE" else 1)
                values = values.reshape(len(times), -1, width)
                out.append(dict(animation=a, name=animation.get("name", ""), node=target["node"], path=target["path"],
                                interpolation=interpolation, times=times, values=values))
        return out


def slerp(a, b, u):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    if d > 1 - 1e-12:
        q = a + (b - a) * u
        return q / np.linalg.norm(q)
    theta = np.arccos(min(1.0, d))
    return (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / np.sin(theta)


def sample(channel, t):
    """The value a glTF player shows at time t (Appendix C)."""
    times, values = channel["times"], channel["values"]
    cubic = channel["interpolation"] == "CUBICSPLINE"
    value_at = (lambda k: values[k, 1]) if cubic else (lambda k: values[k, 0])
    rotation = channel["path"] == "rotation"
    if t <= times[0]:
        v = value_at(0)
    elif t >= times[-1]:
        v = value_at(len(times) - 1)
    else:
        k = int(np.searchsorted(times, t, side="right")) - 1
        dt = times[k + 1] - times[k]
        u = (t - times[k]) / dt
        if channel["interpolation"] == "STEP":
            v = value_at(k)
        elif cubic:
            p0, m0 = values[k, 1], values[k, 2] * dt
            p1, m1 = values[k + 1, 1], values[k + 1, 0] * dt
            v = (2 * u**3 - 3 * u**2 + 1) * p0 + (u**3 - 2 * u**2 + u) * m0 + (-2 * u**3 + 3 * u**2) * p1 + (u**3 - u**2) * m1
        elif rotation:
            v = slerp(value_at(k) / np.linalg.norm(value_at(k)), value_at(k + 1) / np.linalg.norm(value_at(k + 1)), u)
        else:
            v = value_at(k) + (value_at(k + 1) - value_at(k)) * u
    if rotation:
        v = v / np.linalg.norm(v)
    return v


def sample_many(channel, ts):
    """sample() at each of the times ts, as rows: the same formulas on arrays."""
    times, values = channel["times"], channel["values"]
    cubic = channel["interpolation"] == "CUBICSPLINE"
    at = values[:, 1] if cubic else values[:, 0]
    rotation = channel["path"] == "rotation"
    ts = np.asarray(ts, float)
    if len(times) == 1:
        v = np.repeat(at[:1], len(ts), axis=0)
    else:
        k = np.clip(np.searchsorted(times, ts, side="right") - 1, 0, len(times) - 2)
        dt = (times[k + 1] - times[k])[:, None]
        u = (ts[:, None] - times[k][:, None]) / dt
        if channel["interpolation"] == "STEP":
            v = at[k]
        elif cubic:
            p0, m0, p1, m1 = values[k, 1], values[k, 2] * dt, values[k + 1, 1], values[k + 1, 0] * dt
            v = (2 * u**3 - 3 * u**2 + 1) * p0 + (u**3 - 2 * u**2 + u) * m0 + (-2 * u**3 + 3 * u**2) * p1 + (u**3 - u**2) * m1
        elif rotation:
            v = slerp_rows(at[k] / np.linalg.norm(at[k], axis=1)[:, None], at[k + 1] / np.linalg.norm(at[k + 1], axis=1)[:, None], u)
        else:
            v = at[k] + (at[k + 1] - at[k]) * u
        v = np.where((ts <= times[0])[:, None], at[0], np.where((ts >= times[-1])[:, None], at[-1], v))
    if rotation:
        v = v / np.linalg.norm(v, axis=1)[:, None]
    return v


def slerp_rows(a, b, u):
    """slerp() row by row: a and b arrays of unit quaternions, u a column of weights."""
    d = np.sum(a * b, axis=1)
    b = np.where((d < 0)[:, None], -b, b)
    d = np.abs(d)
    near = a + (b - a) * u
    near = near / np.linalg.norm(near, axis=1)[:, None]
    theta = np.arccos(np.minimum(1.0, d))[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        far = (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / np.sin(theta)
    return np.where((d > 1 - 1e-12)[:, None], near, far)


def rotation_angles(a, b):
    """rotation_angle() row by row."""
    a = a / np.linalg.norm(a, axis=1)[:, None]
    b = b / np.linalg.norm(b, axis=1)[:, None]
    b = np.where((np.sum(a * b, axis=1) < 0)[:, None], -b, b)
    return 4 * np.arctan2(np.linalg.norm(a - b, axis=1), np.linalg.norm(a + b, axis=1))


def sample_times(channel, extra=32, seed=0):
    """Key times, midpoints, and random times in and around the key range."""
    times = channel["times"]
    rng = np.random.default_rng(seed)
    inside = rng.uniform(times[0], times[-1], size=extra) if len(times) > 1 else []
    return np.concatenate([times, (times[1:] + times[:-1]) / 2, inside, [times[0] - 1, times[-1] + 1]])


def rotation_angle(a, b):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    if np.dot(a, b) < 0:
        b = -b
    return 4 * np.arctan2(np.linalg.norm(a - b), np.linalg.norm(a + b))
