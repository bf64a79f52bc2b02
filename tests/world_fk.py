"""Forward kinematics in numpy and scipy, for the tests of --tolerance-distance: where every
node of a glTF asset (played by gltf_oracle) or of a BVH file (parsed here, Euler angles by
scipy) is at given times, and how far two clips put each node and the points around it apart.
Shares no code with rotkey."""
import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from gltf_builder import Builder
from gltf_oracle import Asset, sample_many


class Skeleton:
    """Names, parents and each node's local 4×4 transforms over the sample times."""

    def __init__(self, names, parents, local):
        self.names, self.parents, self.local = names, parents, local

    def world(self):
        """(nodes, times, 4, 4) world transforms."""
        world = [None] * len(self.names)

        def of(n):
            if world[n] is None:
                p = self.parents[n]
                world[n] = self.local[n] if p < 0 else of(p) @ self.local[n]
            return world[n]

        return np.stack([of(n) for n in range(len(self.names))])


def trs(t, q_xyzw, s):
    """(times, 4, 4) from translations, unit quaternions and scales, each (times, 3|4)."""
    m = np.zeros((len(t), 4, 4))
    m[:, :3, :3] = Rotation.from_quat(q_xyzw).as_matrix() * s[:, None, :]
    m[:, :3, 3] = t
    m[:, 3, 3] = 1
    return m


def gltf_skeleton(path, ts, animation=0):
    """The asset's nodes at times ts, playing `animation` (nodes it does not animate at rest)."""
    asset = Asset(str(path))
    nodes = asset.doc["nodes"]
    parents = [-1] * len(nodes)
    for p, node in enumerate(nodes):
        for c in node.get("children", []):
            parents[c] = p
    values = {}
    for c in asset.channels():
        if c["animation"] == animation and c["path"] != "weights":
            values[(c["node"], c["path"])] = sample_many(c, ts)
    local = []
    for n, node in enumerate(nodes):
        if "matrix" in node:
            local.append(np.repeat(np.array(node["matrix"], float).reshape(4, 4).T[None], len(ts), axis=0))
            continue
        rest = {"translation": node.get("translation", [0, 0, 0]), "rotation": node.get("rotation", [0, 0, 0, 1]), "scale": node.get("scale", [1, 1, 1])}
        t, r, s = (values.get((n, p), np.repeat(np.array(rest[p], float)[None], len(ts), axis=0)) for p in ("translation", "rotation", "scale"))
        local.append(trs(t, r / np.linalg.norm(r, axis=1)[:, None], s))
    return Skeleton([node.get("name", "") for node in nodes], parents, local)


def parse_bvh(path, scale=1.0):
    """A plain BVH reader: joints (name, parent, offset, channels) with End Sites as joints
    without channels named PARENT_End, the frame time, and the motion rows: every row after
    Frame Time, whatever Frames says (as rotkey reads them without --strict)."""
    words = open(path).read().split()
    joints, stack, at = [], [], 0
    while words[at] != "MOTION":
        word = words[at]
        if word in ("ROOT", "JOINT") or (word == "End" and words[at + 1] == "Site"):
            name = words[at + 1] if word != "End" else joints[stack[-1]]["name"] + "_End"
            joints.append({"name": name, "parent": stack[-1] if stack else -1, "offset": None, "channels": []})
            at += 2
        elif word == "{":
            stack.append(len(joints) - 1)
            at += 1
        elif word == "}":
            stack.pop()
            at += 1
        elif word == "OFFSET":
            joints[stack[-1]]["offset"] = np.array(words[at + 1:at + 4], float) * scale
            at += 4
        elif word == "CHANNELS":
            count = int(words[at + 1])
            joints[stack[-1]]["channels"] = words[at + 2:at + 2 + count]
            at += 2 + count
        else:
            at += 1
    frame_time = float(words[words.index("Time:", at) + 1])
    lines = open(path).read().splitlines()
    start = [n for n, line in enumerate(lines) if line.strip().startswith("Frame Time")][0] + 1
    motion = np.array([line.split() for line in lines[start:] if line.strip()], float)
    return joints, frame_time, motion


def bvh_skeleton(path, ts, scale=1.0):
    """The BVH clip at times ts: positions linear between frames, rotations (intrinsic, in the
    order of the channels) slerped between frames, as glTF plays them."""
    joints, frame_time, motion = parse_bvh(path, scale)
    frame_times = np.arange(len(motion)) * frame_time
    column, local = 0, []
    for joint in joints:
        t = np.repeat(joint["offset"][None], len(ts), axis=0)
        q = np.repeat(np.array([[0, 0, 0, 1.0]]), len(ts), axis=0)
        rotations, positions = [], {}
        for name in joint["channels"]:
            if name.endswith("rotation"):
                rotations.append((name[0].upper(), motion[:, column]))
            else:
                positions["XYZ".index(name[0].upper())] = motion[:, column] * scale
            column += 1
        for axis, values in positions.items():
            t[:, axis] = np.interp(ts, frame_times, values)
        if rotations:
            order = "".join(a for a, _ in rotations)
            keys = Rotation.from_euler(order, np.stack([v for _, v in rotations], axis=1), degrees=True)
            q = Slerp(frame_times, keys)(np.clip(ts, frame_times[0], frame_times[-1])).as_quat()
        local.append(trs(t, q, np.ones((len(ts), 3))))
    return Skeleton([j["name"] for j in joints], [j["parent"] for j in joints], local)


def world_errors(played, intended, shells):
    """Per node name: the largest distance over the times between where the two skeletons put
    the node's origin or any point within shells[n] (world units, in the intended clip) of it:
    |dT| + shell × ||dL · L^-1|| (spectral norm), never below the largest over the ball."""
    index = {name: n for n, name in enumerate(played.names)}
    a, b = played.world(), intended.world()
    out = {}
    for n, name in enumerate(intended.names):
        if name not in index:
            continue
        p, i = a[index[name]], b[n]
        moved = np.linalg.norm(p[:, :3, 3] - i[:, :3, 3], axis=1)
        if shells[n] > 0:
            spread = (p[:, :3, :3] - i[:, :3, :3]) @ np.linalg.inv(i[:, :3, :3])
            moved = moved + shells[n] * np.linalg.norm(spread, ord=2, axis=(1, 2))
        out[name] = float(moved.max())
    return out


def rest_shells(skeleton):
    """Each node's longest child offset in world units at the first sample (a leaf's own
    offset): no larger than the default rotkey documents, which takes the largest over the clip."""
    world = skeleton.world()[:, 0]
    shells = np.zeros(len(skeleton.names))
    for n, p in enumerate(skeleton.parents):
        if p >= 0:
            length = np.linalg.norm(world[n, :3, 3] - world[p, :3, 3])
            shells[p] = max(shells[p], length)
    for n, p in enumerate(skeleton.parents):
        if p >= 0 and n not in skeleton.parents:
            shells[n] = np.linalg.norm(world[n, :3, 3] - world[p, :3, 3])
    return shells


def dense_times(*key_lists, rate=240.0):
    """`rate` Hz over the span of every list, and every key of each."""
    keys = np.concatenate([np.asarray(k, float) for k in key_lists])
    t0, t1 = keys.min(), keys.max()
    return np.unique(np.concatenate([np.linspace(t0, t1, int((t1 - t0) * rate) + 2), keys]))


def deep_chain(path, joints=24, root_scale=200.0, seed=3):
    """A chain of `joints` nodes 0.0005 apart (0.1 world units each under a root scale of 200),
    each rotating smoothly, the first also translating: errors accumulate down the chain."""
    b = Builder(["Root"] + [f"J{j}" for j in range(joints)])
    b.doc["nodes"][0]["scale"] = [root_scale] * 3
    b.doc["nodes"][0]["children"] = [1]
    for j in range(1, joints):
        b.doc["nodes"][j]["children"] = [j + 1]
        b.doc["nodes"][j + 1]["translation"] = [0, 0.1 / root_scale, 0]
    b.doc["scenes"][0]["nodes"] = [0]
    rng = np.random.default_rng(seed)
    times = np.arange(121) / 60.0
    time_accessor = b.accessor(times, with_bounds=True)
    for j in range(1, joints + 1):
        phases = rng.uniform(0, 2 * np.pi, 3)
        angles = 0.3 * np.sin(2 * np.pi * times[:, None] * rng.uniform(0.1, 0.4, 3) + phases)
        b.channel(j, "rotation", time_accessor, b.accessor(Rotation.from_rotvec(angles).as_quat()))
    shift = np.stack([np.sin(times), 0.2 * times, np.cos(2 * times)], axis=1) / root_scale
    b.channel(1, "translation", time_accessor, b.accessor(shift))
    return b.finish(path)
