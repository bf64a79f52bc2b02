"""Reference curves written from their definitions in numpy and scipy, sharing no code with
rotkey: what the resampling tests compare rotkey's playback with."""
import numpy as np
from scipy.spatial.transform import Rotation


def rotation_slerp(a, b, u):
    """a·(a⁻¹b)^u on scipy rotations (short path by construction), any u."""
    return a * Rotation.from_rotvec(u * (a.inv() * b).as_rotvec())


class NaiveBezier:
    """The quaternion Bézier spline as rotkey documents it (interpolate.hpp), from scratch."""

    def __init__(self, times, quats):
        self.times = np.asarray(times, float)
        q = [Rotation.from_quat(x) for x in quats]
        n = len(q)
        a, b = list(q), list(q)
        for i in range(1, n - 1):
            before, after = self.times[i] - self.times[i - 1], self.times[i + 1] - self.times[i]
            doubled = rotation_slerp(q[i - 1], q[i], 1 + after / before)
            bisected = rotation_slerp(doubled, q[i + 1], 0.5)
            a[i] = rotation_slerp(q[i], bisected, 1 / 3)
            b[i] = rotation_slerp(q[i], a[i], -before / after)
        a[0] = rotation_slerp(q[0], q[1], 1 / 3)
        b[n - 1] = rotation_slerp(q[n - 1], q[n - 2], 1 / 3)
        self.q, self.a, self.b = (Rotation.concatenate(r) for r in (q, a, b))

    def __call__(self, ts):
        """The spline at each of the times `ts`, as quaternions (de Casteljau on all at once)."""
        ts = np.clip(np.asarray(ts, float), self.times[0], self.times[-1])
        i = np.minimum(np.searchsorted(self.times, ts, side="right") - 1, len(self.times) - 2)
        u = ((ts - self.times[i]) / (self.times[i + 1] - self.times[i]))[:, None]
        p = [self.q[i], self.a[i], self.b[i + 1], self.q[i + 1]]
        while len(p) > 1:
            p = [rotation_slerp(p[k], p[k + 1], u) for k in range(len(p) - 1)]
        return p[0].as_quat()
