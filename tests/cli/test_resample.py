"""rotkey resample: the grid, every method against an independent reference, the 180° cases,
the reduction bound, the report, and bad options."""
import json
import os
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from gltf_oracle import Asset, rotation_angle, rotation_angles, sample, sample_many  # noqa: E402
from curve_references import NaiveBezier  # noqa: E402
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, played_errors, run, validate, write_json  # noqa: E402

DATA = os.path.join(SOURCE_DIR, "tests", "data", "gltf")


def quaternion_track(times, quats, **fields):
    return dict({"target": "J", "rotation": "quaternion", "times": list(map(float, times)), "values": np.asarray(quats).tolist()}, **fields)


def resample_json(tmp_path, tracks, *options):
    source = write_json(tmp_path / "in.json", {"version": 1, "tracks": tracks})
    out = tmp_path / "out.glb"
    report = tmp_path / "report.json"
    code, stdout, err = run("resample", source, "-o", out, "--report", report, *options)
    assert code == 0, err
    assert stdout == b""
    assert_no_new_errors(validate(out)[str(out)])
    return Asset(str(out)), json.load(open(report))["channels"], err


def channel(asset, node=0):
    return [c for c in asset.channels() if c["node"] == node and c["path"] == "rotation"][0]


def random_keys(count, seed, spread=1.0):
    rng = np.random.default_rng(seed)
    rotations = [Rotation.random(random_state=seed)]
    for _ in range(count - 1):
        rotations.append(Rotation.from_rotvec(rng.normal(scale=spread, size=3)) * rotations[-1])
    quats = Rotation.concatenate(rotations).as_quat()
    quats[rng.random(count) < 0.3] *= -1  # sign flips in the input
    return quats


def test_uniform_grid_comes_from_the_integer_index_and_keeps_the_last_key(tmp_path):
    times = [0.25, 1.0, 2.3]
    asset, report, _ = resample_json(tmp_path, [quaternion_track(times, random_keys(3, 1, 0.3))], "--fps", "3")
    grid = channel(asset)["times"]
    expected = np.float32([0.25 + k / 3 for k in range(7)] + [2.3])
    assert np.array_equal(grid, expected)
    assert report[0]["keys_out"] == 8


def test_float32_keys_resampled_at_their_own_rate_keep_every_key(tmp_path):
    # Keys k/120 stored as float32, the last one a float32 step from the grid's k/120 in double:
    # the grid at 120 fps ends on that key instead of holding two times glTF cannot tell apart.
    times = np.float32(np.arange(12000) / 120.0).astype(np.float64)
    quats = Rotation.from_euler("z", np.radians(0.05 * np.arange(12000))[:, None]).as_quat()
    asset, report, _ = resample_json(tmp_path, [quaternion_track(times, quats)], "--fps", "120")
    grid = channel(asset)["times"]
    assert len(grid) == 12000 and grid[-1] == np.float32(times[-1])
    assert report[0]["keys_out"] == 12000


def test_explicit_times_that_float32_merges_are_refused_and_nothing_is_written(tmp_path):
    # A uniform grid's last two times may merge (above); times the user lists may not.
    source = write_json(tmp_path / "in.json", {"version": 1, "tracks": [quaternion_track([0, 1, 2], random_keys(3, 2, 0.2))]})
    out = tmp_path / "out.glb"
    code, _, err = run("resample", source, "-o", out, "--times", "0,1,1.00000001,2")
    assert code == 2
    assert err.strip() == f"rotkey: error: {source}: the clip: times 1 and 1 are the same in glTF's float32"
    assert not out.exists()


def test_a_cubic_overshoot_past_float32_is_refused_for_gltf_and_kept_in_json(tmp_path):
    """Float32 keys near its largest number whose CUBICSPLINE tangents carry the curve past it:
    the samples between them would be stored as Infinity."""
    from gltf_builder import Builder
    b = Builder(["A"])
    top = 3.0e38
    keys = [[0, 0, 0], [top, 0, 0], [top, 0, 0], [-top, 0, 0], [top, 0, 0], [0, 0, 0]]  # in-tangent, value, out-tangent
    b.channel(0, "translation", b.accessor([0.0, 1.0], with_bounds=True), b.accessor(keys), interpolation="CUBICSPLINE")
    source = b.finish(tmp_path / "in.gltf")
    code, _, err = run("resample", source, "-o", tmp_path / "out.glb", "--fps", "4")
    assert code == 2
    assert err == (f'rotkey: error: {source}: "A" translation: key 1 (at 0.25 s) has a value of 3.562500006528585e+38, '
                   "past the largest number glTF's float32 holds (3.40282e+38)\n")
    assert sorted(os.listdir(tmp_path)) == ["in.gltf"]
    code, stdout, err = run("resample", source, "-o", "-", "--fps", "4", "--to", "json")
    assert code == 0, err
    assert json.loads(stdout)["tracks"][0]["values"][2][0] == pytest.approx(1.25 * top)


def test_slerp_matches_scipy_on_non_uniform_keys_with_sign_flips_and_wide_steps(tmp_path):
    times = np.cumsum(np.random.default_rng(2).uniform(0.05, 0.7, size=12))
    quats = random_keys(12, 3, spread=1.2)
    at = np.linspace(times[0], times[-1], 157)
    asset, report, _ = resample_json(tmp_path, [quaternion_track(times, quats)], "--times", ",".join(repr(float(t)) for t in at), "--method", "slerp")
    out = channel(asset)
    # glTF stores the times as float32: the values must be the curve's at those times.
    played_at = np.clip(np.float32(at).astype(np.float64), times[0], times[-1])  # ends clamp
    reference = Slerp(times, Rotation.from_quat(quats))(played_at).as_quat()
    got = out["values"][:, 0]
    for n in range(len(at)):
        assert rotation_angle(got[n], reference[n]) < 3e-7, n  # float32 storage
    assert report[0]["sign_flips_fixed"] > 0
    assert np.all(np.sum(got[1:] * got[:-1], axis=1) >= 0)


@pytest.mark.parametrize("method", ["slerp", "nlerp", "bezier", "squad", "step", "source"])
def test_each_method_reports_what_glTF_will_play(tmp_path, method):
    times = np.arange(10) * 0.4
    asset, report, _ = resample_json(tmp_path, [quaternion_track(times, random_keys(10, 4, 0.5))], "--fps", "20", "--method", method)
    assert report[0]["keys_in"] == 10 and report[0]["keys_out"] == len(channel(asset)["times"])
    assert channel(asset)["interpolation"] == ("STEP" if method == "step" else "LINEAR")
    if method in ("slerp", "source", "step"):
        # Keys on the 20 fps grid include every input key, at float32 times: what remains is the
        # curve's turn within a float32 step of the keys' double times.
        assert report[0]["max_error_deg"] < 1e-4
    else:
        assert 0 < report[0]["max_error_deg"] < 5


def test_keys_exactly_180_degrees_apart_are_split_and_warned_about(tmp_path):
    quats = [[0, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]]  # identity, 180° about z, identity
    asset, report, err = resample_json(tmp_path, [quaternion_track([0, 1, 2], quats)], "--times", "0,1,2", "--method", "slerp")
    out = channel(asset)
    assert report[0]["segments_split"] == 2
    assert "are 180 deg apart: the direction of the short path between them is undefined" in err
    angles = [rotation_angle(a, b) for a, b in zip(out["values"][:-1, 0], out["values"][1:, 0])]
    assert max(angles) < np.radians(179)


def test_euler_source_keys_from_0_to_270_degrees_keep_their_long_way_round(tmp_path):
    track = {"target": "J", "rotation": "euler", "order": "XYZ", "unit": "deg", "interpolation": "linear",
             "times": [0, 1], "values": [[0, 0, 0], [270, 0, 0]]}
    asset, report, _ = resample_json(tmp_path, [track], "--times", "0,1", "--tolerance", "0.01")
    out = channel(asset)
    assert report[0]["segments_split"] == 1
    for t in np.linspace(0, 1, 101):
        expected = Rotation.from_euler("x", 270 * t, degrees=True).as_quat()
        assert rotation_angle(sample(out, t), expected) < np.radians(0.01) * 1.001 + 1e-6, t


def test_animated_cube_half_turns_are_split_so_players_cannot_disagree(tmp_path):
    source = os.path.join(DATA, "khronos-sample-models-2018/AnimatedCube/glTF/AnimatedCube.gltf")
    out = tmp_path / "cube.glb"
    code, _, err = run("resample", source, "-o", out, "--times", "0,1,2", "--report", tmp_path / "r.json")
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)], validate(source)[source])
    for c in Asset(str(out)).channels():
        q = c["values"][:, 0]
        assert max(rotation_angle(a, b) for a, b in zip(q[:-1], q[1:])) < np.radians(179)
    report = json.load(open(tmp_path / "r.json"))["channels"]
    assert report[0]["segments_split"] > 0


def dense_error(out, reference_at, t0, t1, per_second=2000):
    """The largest angle between the output as played and reference_at(times), an array of
    quaternions for an array of times, on a grid of per_second times a second."""
    ts = np.linspace(t0, t1, int((t1 - t0) * per_second) + 2)
    return max(rotation_angle(sample(out, t), r) for t, r in zip(ts, reference_at(ts)))


@pytest.mark.parametrize("kind", ["long_smooth", "holds", "swing_270"])
def test_reduction_bound_holds(tmp_path, kind):
    if kind == "long_smooth":
        times = np.arange(300) / 30
        quats = Rotation.from_rotvec(np.stack([np.sin(times * 0.7), np.cos(times * 1.3) * 0.5, np.sin(times * 0.2) * 2], axis=1)).as_quat()
    elif kind == "holds":
        times = np.arange(120) / 30
        angle = np.clip(np.floor(times) + np.clip((times % 1) * 4 - 1.5, 0, 1), 0, 5) * 0.6
        quats = Rotation.from_rotvec(np.outer(angle, [0.3, 1, 0]) / np.linalg.norm([0.3, 1, 0])).as_quat()
    else:
        times = np.arange(91) / 30
        quats = Rotation.from_euler("y", np.linspace(0, 270, 91)[:, None], degrees=True).as_quat()
    tolerance = 0.1
    asset, report, _ = resample_json(tmp_path, [quaternion_track(times, quats)], "--fps", "30", "--method", "slerp", "--tolerance", str(tolerance))
    out = channel(asset)
    reference = Slerp(times, Rotation.from_quat(quats))
    worst = dense_error(out, lambda ts: reference(np.clip(ts, times[0], times[-1])).as_quat(), times[0], times[-1])
    assert worst <= np.radians(tolerance) * 1.001 + 1e-6
    assert report[0]["max_error_deg"] <= tolerance
    assert report[0]["keys_out"] < report[0]["keys_in"] / 2


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("method", ["slerp", "bezier"])
def test_reduction_bound_property_over_random_clips(tmp_path, seed, method):
    rng = np.random.default_rng(seed)
    count = int(rng.integers(5, 40))
    times = np.cumsum(rng.uniform(0.02, 0.3, size=count))
    quats = random_keys(count, 100 + seed, spread=float(rng.uniform(0.05, 1.5)))
    tolerance = float(rng.choice([0.05, 0.5, 2.0]))
    track = quaternion_track(times, quats, interpolation=method)
    asset, report, _ = resample_json(tmp_path, [track], "--fps", "30", "--tolerance", str(tolerance))
    out = channel(asset)
    # The intended curve from an independent implementation (scipy slerp, and the documented
    # Bézier construction written on scipy's rotations).
    if method == "slerp":
        reference = Slerp(times, Rotation.from_quat(quats))
        ref = lambda ts: reference(np.clip(ts, times[0], times[-1])).as_quat()  # noqa: E731
    else:
        ref = NaiveBezier(times, quats)
    worst = dense_error(out, ref, times[0], times[-1], per_second=1500)
    assert worst <= np.radians(tolerance) * 1.001 + 1e-6
    assert report[0]["max_error_deg"] <= tolerance


def test_resampled_glTF_keeps_its_asset_and_the_report_names_channels(tmp_path):
    source = os.path.join(DATA, "bevy/Fox.glb")
    out = tmp_path / "fox.gltf"
    code, stdout, err = run("resample", source, "-o", out, "--fps", "30", "--method", "bezier", "--tolerance", "0.1", "--report", "-")
    assert code == 0, err
    report = json.loads(stdout)["channels"]
    assert_no_new_errors(validate(out)[str(out)])
    after = Asset(str(out))
    assert len(report) == len(after.channels()) == len(Asset(source).channels())
    common = {"target", "node", "animation", "path", "keys_in", "keys_out", "sign_flips_fixed", "segments_split", "warnings"}
    for c in report:
        errors = {"max_error_deg", "rms_error_deg"} if c["path"] == "rotation" else {"max_distance", "rms_distance"}
        assert set(c) == common | errors
    assert report[0]["animation"] == "Survey"
    assert {c["path"] for c in report} == {"rotation", "translation"}
    assert all(c["max_error_deg"] <= 0.1 for c in report if c["path"] == "rotation")


def test_pipeline_json_to_glb(tmp_path):
    with open(os.path.join(SOURCE_DIR, "samples", "wave.json"), "rb") as f:
        code, stdout, err = run("resample", "-", "--from", "json", "--fps", "30", "-o", "-", "--to", "glb", stdin=f.read())
    assert code == 0, err
    (tmp_path / "clip.glb").write_bytes(stdout)
    assert_no_new_errors(validate(tmp_path / "clip.glb")[str(tmp_path / "clip.glb")])


@pytest.mark.parametrize("args,message", [
    (["--fps", "0"], "rotkey: error: --fps: must be a positive number, got 0"),
    (["--fps", "30", "--tolerance", "-1"], "rotkey: error: --tolerance: must be a positive number, got -1"),
    (["--times", "0,1,0.5"], "rotkey: error: --times must increase strictly: 0.5 follows 1"),
    (["--times", "0,x"], 'rotkey: error: --times: "x" is not a number'),
    ([], "rotkey: error: resample needs --fps N, --times T0,T1,... or, to reduce keys in place, --tolerance DEG"),
        (["--quantize"], "rotkey: error: resample needs --fps N, --times T0,T1,... or, to reduce keys in place, --tolerance DEG"),
    (["--fps", "30", "--method", "cubic"], "rotkey: error: --method cubic: use step, slerp, nlerp, bezier, squad or source"),
    (["--fps", "30", "--times", "0,1"], "rotkey: error: --fps excludes --times"),
])
def test_bad_options_are_usage_errors(tmp_path, args, message):
    code, stdout, err = run("resample", os.path.join(SOURCE_DIR, "samples", "wave.json"), "-o", tmp_path / "o.glb", *args)
    assert code == 1, err
    assert err.startswith(message), err
    assert not (tmp_path / "o.glb").exists()


def test_a_grid_too_large_to_hold_is_refused_before_any_allocation(tmp_path):
    """Two keys 10^9 s apart at 60 fps would be 6·10^10 output keys: exit 3, not a crash."""
    source = write_json(tmp_path / "long.json", {"version": 1, "tracks": [
        {"target": "A", "rotation": "quaternion", "times": [0, 1e9], "values": [[0, 0, 0, 1], [0, 0.6, 0, 0.8]]}]})
    code, stdout, err = run("resample", source, "-o", tmp_path / "o.glb", "--fps", "60")
    assert code == 3
    assert err == (f"rotkey: error: {source}: the clip from 0 to 1e+09 s at 60 fps is 6e+10 times, "
                   "more than the 67108864 rotkey samples (lower --fps)\n")
    assert stdout == b"" and os.listdir(tmp_path) == ["long.json"]
    code, _, err = run("diff", source, source, "--fps", "60")
    assert code == 3
    assert err == ('rotkey: error: "A" rotation: comparing from 0 to 1e+09 s at 60 fps is more than the '
                   "67108864 times rotkey samples (lower --fps)\n")
    code, _, err = run("-q", "resample", source, "-o", tmp_path / "o.glb", "--fps", "0.00001")
    assert (code, err) == (0, "")
    assert_no_new_errors(validate(tmp_path / "o.glb")[str(tmp_path / "o.glb")])


def test_a_glb_from_a_named_pipe_or_standard_input_resamples_as_the_file_does(tmp_path):
    # Regular files are mapped; a named pipe must be read once, as it is, and standard input too.
    import threading
    source = os.path.join(DATA, "bevy", "Fox.glb")
    from_file = tmp_path / "file.glb"
    code, _, err = run("resample", source, "-o", from_file, "--fps", "30")
    assert code == 0, err
    fifo = tmp_path / "in.glb"
    os.mkfifo(fifo)
    feeder = threading.Thread(target=lambda: open(fifo, "wb").write(open(source, "rb").read()))
    feeder.start()
    from_pipe = tmp_path / "pipe.glb"
    code, _, err = run("resample", fifo, "-o", from_pipe, "--fps", "30")
    feeder.join(timeout=60)
    assert code == 0, err
    from_stdin = tmp_path / "stdin.glb"
    code, _, err = run("resample", "-", "--from", "glb", "-o", from_stdin, "--fps", "30", stdin=open(source, "rb").read())
    assert code == 0, err
    assert from_pipe.read_bytes() == from_file.read_bytes() == from_stdin.read_bytes()
    validate(from_file)


def test_a_fast_turn_late_in_a_clip_meets_the_tolerance(tmp_path):
    # At 400 s float32 times are 3e-5 s apart: a refinement that halved the output interval
    # would put its key that far from the corner of a 40° turn made within 1/128 s, 0.15° off.
    # The keys' own times (exact in float32 here, as in any glTF input) are where it cuts.
    times = 400 + np.arange(41) / 128
    angles = np.radians(np.where(np.arange(41) > 20, 40.0, 0.0) + 0.1 * np.arange(41))
    quats = Rotation.from_euler("z", angles[:, None]).as_quat()
    asset, report, err = resample_json(tmp_path, [quaternion_track(times, quats)], "--fps", "60", "--tolerance", "0.1")
    assert report[0]["warnings"] == [] and "not met" not in err
    assert report[0]["max_error_deg"] <= 0.1
    played = channel(asset)
    reference = Slerp(times, Rotation.from_quat(quats))
    worst = max(rotation_angle(sample(played, t), reference(t).as_quat()) for t in np.linspace(times[0], times[-1], 2001))
    assert np.degrees(worst) <= 0.1 + 1e-4  # float32 storage of the keys


def test_a_split_next_to_a_key_checks_the_key_it_will_hold(tmp_path):
    """A cut made by the refinement one float32 step before an input key samples that key (its
    snap), at 59.55 s from the benchmark's synthetic clip: the chord was checked from the curve
    at the cut instead, 0.006° away, and the Bézier tolerance of 0.1° was refused as unmet
    (0.101° at a point) where it can be met."""
    times = np.float32([0.0] + [59.5 + k / 120 for k in range(1, 13)]).astype(np.float64)
    quats = np.array([
        [0.1445883959531784, 0.6508913040161133, -0.721997082233429, -0.18481065332889557],
        [0.1445883959531784, 0.6508913040161133, -0.721997082233429, -0.18481065332889557],
        [0.14958584308624268, 0.6593231558799744, -0.7127547860145569, -0.18680927157402039],
        [0.15469808876514435, 0.6677374839782715, -0.7032768130302429, -0.18867139518260956],
        [0.15992458164691925, 0.6761269569396973, -0.6935601830482483, -0.1903962939977646],
        [0.16526466608047485, 0.6844841241836548, -0.6836018562316895, -0.19198328256607056],
        [0.0, 0.0, 0.0, 1.0],
        [1.0251258572679944e-05, 0.0024895414244383574, -0.002284477697685361, 0.9999942779541016],
        [-0.00010384796769358218, 0.004874697886407375, -0.004668275360018015, 0.9999772310256958],
        [-0.0003427813935559243, 0.007155728526413441, -0.007151056546717882, 0.9999487400054932],
        [-0.0007070298306643963, 0.00933289248496294, -0.009732482023537159, 0.9999088048934937],
        [-0.0011970711639150977, 0.01140645146369934, -0.012412209063768387, 0.9998571872711182],
        [-0.0018133800476789474, 0.013376668095588684, -0.015189890749752522, 0.999793529510498]])
    assert times[6] == np.float32(59.55)
    asset, report, err = resample_json(tmp_path, [quaternion_track(times, quats)], "--fps", "50", "--method", "bezier", "--tolerance", "0.1")
    assert report[0]["max_error_deg"] <= 0.1
    at = np.linspace(59.45, times[-1], 40001)
    worst = np.degrees(rotation_angles(sample_many(channel(asset), at), NaiveBezier(times, quats)(at)).max())
    assert worst <= 0.1 + 1e-4, worst  # float32 storage of the keys


def test_a_report_changes_nothing_written_and_an_unmet_tolerance_fails_with_or_without_one(tmp_path):
    # Without --report the reduction skips what only the report needs; the keys are the same.
    # Where the tolerance cannot be met (a turn in two axes within 15 µs, shorter than the
    # refinement splits) the run fails with exit 3 either way, saying what was reached, and
    # writes neither the output nor the report.
    fox = os.path.join(DATA, "bevy/Fox.glb")
    for options in (["--fps", "30", "--tolerance", "0.1"], ["--fps", "24", "--method", "bezier", "--tolerance", "0.5"]):
        plain, reported = tmp_path / "plain.glb", tmp_path / "reported.glb"
        code, _, err = run("resample", fox, "-o", plain, *options)
        assert code == 0, err
        code, _, err_reported = run("resample", fox, "-o", reported, *options, "--report", tmp_path / "report.json")
        assert code == 0, err_reported
        assert plain.read_bytes() == reported.read_bytes()
        assert err == err_reported
        assert_no_new_errors(validate(plain)[str(plain)])
    euler = {"target": "J", "rotation": "euler", "order": "XYZ", "unit": "deg", "interpolation": "linear",
             "times": [0, 1, 1 + 1.5e-5, 2], "values": [[0, 0, 0], [10, 5, 0], [170, 60, 0], [175, 62, 0]]}
    clip = write_json(tmp_path / "turn.json", {"version": 1, "tracks": [euler]})
    messages = []
    for extra in ([], ["--report", tmp_path / "unmet.json"]):
        out = tmp_path / "unmet.glb"
        code, stdout, err = run("resample", clip, "-o", out, "--fps", "30", "--tolerance", "0.1", *extra)
        assert code == 3, err
        assert not out.exists() and not (tmp_path / "unmet.json").exists()
        messages.append(err)
    assert messages[0] == messages[1]
    assert messages[0].startswith("rotkey: error: " + str(clip) + ': "J" rotation: the tolerance of 0.1 deg cannot be met: the error reaches ')
    assert messages[0].rstrip().endswith("deg with keys 10 us apart")
    assert float(messages[0].split("reaches ")[1].split(" deg")[0]) > 1
    # 600 s into a clip, float32 times are 61 us apart: the message says so, not 10 us.
    late = dict(euler, times=[t + 600 for t in euler["times"]])
    late["times"][2] = 601 + 1.5e-4
    code, _, err = run("resample", write_json(tmp_path / "late.json", {"version": 1, "tracks": [late]}), "-o", tmp_path / "late.glb",
                       "--fps", "30", "--tolerance", "0.1")
    assert code == 3, err
    assert err.rstrip().endswith("deg with keys 61.0352 us apart (float32 times are no closer at 602 s)"), err


def test_step_channels_get_a_key_at_each_transition_and_meet_the_tolerance(tmp_path):
    # A step rotation resampled onto a grid alone held each value until the next grid time,
    # 45° off for up to a frame. With a tolerance every transition is a key.
    source = os.path.join(DATA, "ozz-animation", "interpolation_test.gltf")
    out = tmp_path / "out.glb"
    code, stdout, err = run("resample", source, "-o", out, "--fps", "60", "--tolerance", "0.05", "--report", "-")
    assert code == 0, err
    report = {c["animation"]: c for c in json.loads(stdout)["channels"]}
    assert all(c["max_error_deg"] <= 0.05 for c in report.values() if c["path"] == "rotation")
    before = [c for c in Asset(source).channels() if c["name"] == "Step Rotation"][0]
    after = [c for c in Asset(str(out)).channels() if c["name"] == "Step Rotation"][0]
    assert after["interpolation"] == "STEP"
    assert set(before["times"]) <= set(after["times"])
    ts = np.concatenate([np.linspace(before["times"][0] - 0.5, before["times"][-1] + 0.5, 4001), before["times"], after["times"]])
    worst = np.degrees(rotation_angles(sample_many(after, ts), sample_many(before, ts)).max())
    assert worst <= 0.05 + 1e-4  # float32 storage of the keys


@pytest.mark.parametrize("source, fps", [("bevy/Fox.glb", "10"), ("ozz-animation/interpolation_test.gltf", "60"),
                                         ("assimp/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", "7")])
def test_translation_scale_and_weights_report_the_distance_a_player_sees(tmp_path, source, fps):
    # Each channel's max_distance against an independent player: never below what it plays, and
    # for linear and step pieces (whose differences peak at times of one of the two key lists,
    # all sampled here) the same; a cubic piece's bound may be above.
    source = os.path.join(DATA, source)
    out = tmp_path / "out.glb"
    code, stdout, err = run("resample", source, "-o", out, "--fps", fps, "--report", "-")
    assert code == 0, err
    report = [c for c in json.loads(stdout)["channels"] if c["path"] != "rotation"]
    assert report
    before, after = Asset(source).channels(), Asset(str(out)).channels()
    checked = 0
    for c in report:
        assert "max_error_deg" not in c
        a = [x for x in after if x["name"] == c["animation"] and x["node"] == c["node"] and x["path"] == c["path"]][0]
        b = [x for x in before if x["name"] == c["animation"] and x["node"] == c["node"] and x["path"] == c["path"]][0]
        keys = np.union1d(a["times"], b["times"])
        ts = np.concatenate([keys, (keys[1:] + keys[:-1]) / 2, np.linspace(keys[0], keys[-1], 20001)])
        distance = np.linalg.norm(sample_many(a, ts).reshape(len(ts), -1) - sample_many(b, ts).reshape(len(ts), -1), axis=1)
        truth = distance.max()
        assert c["max_distance"] >= truth * (1 - 1e-9) - 1e-12, c
        if "CUBICSPLINE" in (a["interpolation"], b["interpolation"]):
            assert c["max_distance"] <= truth * 1.8 + 1e-6, c  # each component's extremum, at most √3 apart
        else:
            assert c["max_distance"] <= truth * (1 + 1e-6) + 1e-9, c
        assert 0 <= c["rms_distance"] <= c["max_distance"]
        checked += 1
    assert checked == len(report)
    if "Fox" in source:
        assert max(c["max_distance"] for c in report) > 0.001  # 24 fps to 10 moves the root
    if "interpolation_test" in source:
        assert {c["animation"]: c["max_distance"] for c in report}["Step Translation"] == pytest.approx(4, abs=1e-6)


def shoemake_squad(times, quats, at):
    """Shoemake's squad written out in numpy, wxyz internally: keys made sign-continuous, then
    s_i = q_i exp(-(log(q_i* q_i+1) + log(q_i* q_i-1)) / 4) and slerp(slerp(q_i, q_i+1, u),
    slerp(s_i, s_i+1, u), 2u(1-u)), every slerp the plain great-circle formula."""
    def mul(a, b):
        return np.array([a[0] * b[0] - a[1:] @ b[1:], *(a[0] * b[1:] + b[0] * a[1:] + np.cross(a[1:], b[1:]))])

    def conj(a):
        return np.array([a[0], *-a[1:]])

    def log(a):
        s = np.linalg.norm(a[1:])
        return a[1:] * (np.arctan2(s, a[0]) / s) if s > 0 else np.zeros(3)

    def exp(v):
        t = np.linalg.norm(v)
        return np.array([np.cos(t), *(v * (np.sin(t) / t if t > 0 else 1.0))])

    def plain_slerp(p, q, u):
        omega = np.arccos(np.clip(p @ q, -1, 1))
        if omega < 1e-12:
            return p
        return (np.sin((1 - u) * omega) * p + np.sin(u * omega) * q) / np.sin(omega)

    q = [np.array([w, x, y, z]) for x, y, z, w in quats]
    for i in range(1, len(q)):
        if q[i] @ q[i - 1] < 0:
            q[i] = -q[i]
    s = [mul(q[i], exp(-(log(mul(conj(q[i]), q[min(i + 1, len(q) - 1)])) + log(mul(conj(q[i]), q[max(i - 1, 0)]))) / 4))
         for i in range(len(q))]
    out = []
    for t in at:
        i = min(np.searchsorted(times, t, side="right") - 1, len(q) - 2)
        u = (t - times[i]) / (times[i + 1] - times[i])
        w = plain_slerp(plain_slerp(q[i], q[i + 1], u), plain_slerp(s[i], s[i + 1], u), 2 * u * (1 - u))
        w /= np.linalg.norm(w)
        out.append([w[1], w[2], w[3], w[0]])
    return np.array(out)


def test_squad_over_wide_turns_is_shoemakes_and_never_jumps(tmp_path):
    """Keys 124° apart and more: squad's inner points fall more than a quarter turn apart on the
    4-sphere, where a slerp taking the short path on its own flipped one and the curve turned
    180° between two samples 6 µs apart (90° from Shoemake's squad)."""
    rotations = Rotation.from_euler("xyz", [[0, 0, 0], [0, 0, 124], [100, 0, 124], [100, 120, 10], [0, 10, 0]], degrees=True)
    times = np.arange(5.0)
    source = write_json(tmp_path / "wide.json", {"version": 1, "tracks": [quaternion_track(times, rotations.as_quat())]})
    out = tmp_path / "out.json"
    code, _, err = run("resample", source, "-o", out, "--fps", "2000", "--method", "squad", "--rotation", "quaternion")
    assert code == 0, err
    track = json.load(open(out))["tracks"][0]
    got, at = np.array(track["values"]), np.array(track["times"])
    reference = shoemake_squad(times, rotations.as_quat(), at)
    errors = [rotation_angle(a, b) for a, b in zip(got, reference)]
    assert max(errors) < np.radians(1e-6)
    # The curve's own speed: at most 0.5° in 1/2000 s (its fastest turn is below 1000°/s).
    steps = [rotation_angle(a, b) for a, b in zip(got[:-1], got[1:])]
    assert max(steps) < np.radians(0.5)


@pytest.mark.parametrize("method,tolerance,fps", [(m, t, "30") for m in ["bezier", "squad", "euler lerp"] for t in [None, 0.1]] + [("bezier", 0.1, None)])
def test_a_smooth_curve_never_strays_further_than_reported_between_check_points(tmp_path, method, tolerance, fps):
    """CMU 01_01's toes and forearms jitter at 120 fps: between two check points 2 ms apart
    Bézier and squad left the chord by 5% more than at them, 0.1017° played where the report
    said 0.0970° and the tolerance was 0.1°. The report is a bound and the tolerance holds. Euler
    lerp turns a corner at every key (its first key is the rest pose, 150° from the second).
    Reduced in place, every interval is one input segment: with three points in each (not
    seven), LeftToeBase played 0.1034° where the report said 0.0990°."""
    source = tmp_path / "walk.json"
    rotation = ["--rotation", "quaternion"] if method != "euler lerp" else []
    code, _, err = run("convert", os.path.join(SOURCE_DIR, "tests", "data", "bvh", "assimp", "01_01.bvh"), "-o", source, *rotation)
    assert code == 0, err
    clip = json.load(open(source))
    if method == "euler lerp":
        for track in clip["tracks"]:
            track["interpolation"] = "linear" if "rotation" in track else track["interpolation"]
        write_json(source, clip)
    options = (["--fps", fps] if fps else []) + (["--method", method] if method != "euler lerp" else []) + (["--tolerance", str(tolerance)] if tolerance else [])
    out, report_path = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", source, "-o", out, "--report", report_path, *options)
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    asset, report = Asset(str(out)), json.load(open(report_path))["channels"]
    names = [n.get("name") for n in asset.doc["nodes"]]
    tracks = {t["target"]: t for t in clip["tracks"] if "rotation" in t}
    # The joints that strayed; squad's referee is a loop, so it looks where they strayed most.
    window = (0, 1e9) if method != "squad" else (17.5, 19.5)
    for joint in ["RightToeBase", "LeftToeBase", "LeftForeArm"]:
        times, values = np.array(tracks[joint]["times"]), np.array(tracks[joint]["values"])
        at = np.linspace(max(times[0], window[0]), min(times[-1], window[1]), 8000 if method == "squad" else 100000)
        if method == "bezier":
            reference = NaiveBezier(times, values)(at)
        elif method == "squad":
            reference = shoemake_squad(times, values, at)
        else:
            k = np.minimum(np.searchsorted(times, at, side="right") - 1, len(times) - 2)
            u = ((at - times[k]) / (times[k + 1] - times[k]))[:, None]
            reference = Rotation.from_euler(tracks[joint]["order"], values[k] * (1 - u) + values[k + 1] * u).as_quat()
        played = [c for c in asset.channels() if c["node"] == names.index(joint) and c["path"] == "rotation"][0]
        worst = np.degrees(rotation_angles(sample_many(played, at), reference).max())
        reported = [c for c in report if c["target"] == joint and c["path"] == "rotation"][0]["max_error_deg"]
        assert worst <= reported + 1e-7, joint
        if tolerance:
            assert reported <= tolerance


def test_without_a_grid_a_tolerance_reduces_each_channel_in_place(tmp_path):
    # Fox's three animations have key rates of their own (24 and 20.7 Hz): each channel keeps a
    # subset of its own key times, translations every key as it was, rotations within 0.05°.
    source = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "bevy", "Fox.glb")
    out, report = tmp_path / "out.glb", tmp_path / "report.json"
    code, _, err = run("resample", source, "-o", out, "--tolerance", "0.05", "--report", report)
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    inputs = {(c["animation"], c["node"], c["path"]): c for c in Asset(source).channels()}
    outputs = Asset(str(out)).channels()
    assert len(outputs) == len(inputs)
    kept = 0
    for c in outputs:
        own = inputs[(c["animation"], c["node"], c["path"])]
        assert set(c["times"]) <= set(own["times"]) and c["times"][0] == own["times"][0] and c["times"][-1] == own["times"][-1]
        if c["path"] == "rotation":
            kept += len(c["times"])
        else:
            assert np.array_equal(c["times"], own["times"]) and np.array_equal(c["values"], own["values"])
    assert kept < 0.7 * sum(len(c["times"]) for c in inputs.values() if c["path"] == "rotation")
    worst = max(e for _, e in played_errors(out, source))
    reported = max(c["max_error_deg"] for c in json.load(open(report))["channels"] if c["path"] == "rotation")
    assert np.degrees(worst) <= reported + 1e-6 and reported <= 0.05


def test_in_place_without_a_distance_keeps_cubicspline_vectors(tmp_path):
    """No grid and no --tolerance-distance: a CUBICSPLINE scale stays the curve it was (it was
    once written as LINEAR keys at the same times), as the spec player shows densely."""
    src = os.path.join(DATA, "ozz-animation", "interpolation_test.gltf")
    out = tmp_path / "out.glb"
    code, _, err = run("resample", src, "-o", out, "--tolerance", "0.1")
    assert code == 0, err
    before = {(c["animation"], c["node"], c["path"]): c for c in Asset(src).channels()}
    after = {(c["animation"], c["node"], c["path"]): c for c in Asset(str(out)).channels()}
    scales = [k for k, c in before.items() if c["path"] == "scale" and c["interpolation"] == "CUBICSPLINE"]
    assert scales
    for k in scales:
        assert after[k]["interpolation"] == "CUBICSPLINE"
        ts = np.linspace(before[k]["times"][0], before[k]["times"][-1], 400)
        assert np.abs(sample_many(before[k], ts) - sample_many(after[k], ts)).max() < 1e-6
