"""rotkey resample --tolerance-distance: every node and every point of its shell within the
distance of the input's motion at 240 Hz and every key, by an independent forward kinematics
(tests/world_fk.py); the report's bounds; --shell; --into; refused hierarchies."""
import json
import os
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from gltf_builder import Builder  # noqa: E402
from gltf_oracle import Asset, sample_many  # noqa: E402
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, meshopt_decoded, run, validate  # noqa: E402
from world_fk import bvh_skeleton, deep_chain, dense_times, gltf_skeleton, rest_shells, world_errors  # noqa: E402

DATA = os.path.join(SOURCE_DIR, "tests", "data")
FOX = os.path.join(DATA, "gltf", "bevy", "Fox.glb")
CESIUM_MAN = os.path.join(DATA, "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb")
CMU = os.path.join(DATA, "bvh", "assimp", "01_01.bvh")
CMU_SCALE = 0.056444  # inches to metres


def resample(source, out, *options):
    report = out.parent / (out.name + ".report.json")
    code, _, err = run("resample", source, "-o", out, "--report", report, *options)
    assert code == 0, err
    assert_no_new_errors(validate(out)[str(out)])
    return json.load(open(report)), err


def keys_of(report, path=None):
    return sum(c["keys_out"] for c in report["channels"] if path in (None, c["path"]))


def check_gltf(source, out, report, distance, shell=None):
    """Every node of every animation within the distance; the report's bounds above what is measured."""
    if "extensionsUsed" in Asset(str(out)).doc:
        out = meshopt_decoded(out, out.parent / ("decoded-" + out.name))
    played, intended = Asset(str(out)), Asset(str(source))
    worst = 0
    for animation in range(len(intended.doc.get("animations", []))):
        keys = [c["times"] for c in played.channels() + intended.channels() if c["animation"] == animation]
        ts = dense_times(*keys)
        reference = gltf_skeleton(source, ts, animation)
        shells = rest_shells(reference) if shell is None else np.full(len(reference.names), shell)
        errors = world_errors(gltf_skeleton(out, ts, animation), reference, shells)
        worst = max(worst, max(errors.values()))
    assert worst <= distance
    assert worst <= report["max_world_error"] <= distance
    return worst


@pytest.mark.parametrize("source, distance", [(FOX, 0.05), (CESIUM_MAN, 0.05)])
def test_real_assets_stay_within_the_distance_in_place_and_on_a_grid(tmp_path, source, distance):
    # Against the input's own motion: the default method (--method bezier bounds the world
    # error against the spline it makes of the input, test_resample's concern).
    for options in ([], ["--fps", "30"], ["--fps", "24", "--method", "slerp"], ["--compress"]):
        out = tmp_path / "out.glb"
        report, _ = resample(source, out, "--tolerance-distance", str(distance), *options)
        worst = check_gltf(source, out, report, distance)
        assert worst > 0
        for c in report["channels"]:
            assert c["max_world_error"] <= report["max_world_error"]
        if not options:
            assert keys_of(report) < sum(c["keys_in"] for c in report["channels"])


def test_the_deep_chain_under_a_root_scale_of_200(tmp_path):
    source = deep_chain(tmp_path / "chain.gltf")
    distance = 0.01
    out = tmp_path / "out.glb"
    report, err = resample(source, out, "--tolerance-distance", str(distance), "-v")
    check_gltf(source, out, report, distance)
    assert keys_of(report) < sum(c["keys_in"] for c in report["channels"])
    # The root's scale counts: the shells are world lengths (0.1 a bone, 1.45 for the root,
    # whose child translates), not local ones (0.0005).
    assert "from 0.1 to 1.44" in err
    # Rotations near the root carry the whole chain and get the smallest tolerances.
    by_node = {c["node"]: c for c in report["channels"] if c["path"] == "rotation"}
    assert by_node[1]["max_error_deg"] < by_node[24]["max_error_deg"]
    # With --shell, the points within it count instead.
    report, _ = resample(source, out, "--tolerance-distance", str(distance), "--shell", "0.3")
    check_gltf(source, out, report, distance, shell=0.3)


def test_cmu_mocap_with_its_end_sites(tmp_path):
    distance = 0.01
    out = tmp_path / "out.glb"
    report, _ = resample(CMU, out, "--scale", str(CMU_SCALE), "--tolerance-distance", str(distance), "--fps", "60")
    played = Asset(str(out))
    ts = dense_times(*[c["times"] for c in played.channels()])
    reference = bvh_skeleton(CMU, ts, CMU_SCALE)
    errors = world_errors(gltf_skeleton(out, ts), reference, rest_shells(reference))
    assert len(errors) == len(reference.names) and any(name.endswith("_End") for name in errors)
    assert max(errors.values()) <= report["max_world_error"] <= distance
    assert keys_of(report) < 0.6 * sum(c["keys_in"] for c in report["channels"])


def test_both_tolerances_hold(tmp_path):
    out = tmp_path / "out.glb"
    report, _ = resample(FOX, out, "--tolerance-distance", "5", "--tolerance", "0.2")
    check_gltf(FOX, out, report, 5)
    assert max(c["max_error_deg"] for c in report["channels"] if c["path"] == "rotation") <= 0.2
    alone, _ = resample(FOX, tmp_path / "alone.glb", "--tolerance-distance", "5")
    assert keys_of(alone) < keys_of(report)


def test_translations_are_reduced_and_measured(tmp_path):
    out = tmp_path / "out.glb"
    report, _ = resample(CESIUM_MAN, out, "--tolerance-distance", "0.001", "--fps", "10")
    translations = [c for c in report["channels"] if c["path"] == "translation"]
    assert translations and max(c["max_distance"] for c in translations) > 0
    assert keys_of(report, "translation") < sum(c["keys_in"] for c in translations)
    check_gltf(CESIUM_MAN, out, report, 0.001)


def test_compressed_translations_take_the_exponential_filter_within_their_share(tmp_path):
    """With --compress, a distance bounds translations and scales, so they are stored through
    meshopt's EXPONENTIAL filter at the fewest bits that keep a quarter of each channel's share:
    decoded by meshoptimizer's own JavaScript decoder, each plays within its reported distance
    of the input, densely, and the whole within the distance."""
    out = tmp_path / "out.glb"
    report, _ = resample(CESIUM_MAN, out, "--tolerance-distance", "0.01", "--compress")
    doc = Asset(str(out)).doc
    filters = {}
    for animation in doc["animations"]:
        for channel in animation["channels"]:
            view = doc["bufferViews"][doc["accessors"][animation["samplers"][channel["sampler"]]["output"]]["bufferView"]]
            filters.setdefault(channel["target"]["path"], set()).add(view["extensions"]["EXT_meshopt_compression"].get("filter", "NONE"))
    assert filters["translation"] == filters["scale"] == {"EXPONENTIAL"} and filters["rotation"] == {"QUATERNION"}
    decoded = meshopt_decoded(out, tmp_path / "decoded.glb")
    inputs = {(c["node"], c["path"]): c for c in Asset(CESIUM_MAN).channels()}
    reported = {(c["node"], c["path"]): c for c in report["channels"]}
    for c in Asset(str(decoded)).channels():
        if c["path"] == "rotation":
            continue
        reference = inputs[(c["node"], c["path"])]
        ts = dense_times(reference["times"], c["times"], rate=1000.0)
        worst = np.linalg.norm(sample_many(c, ts) - sample_many(reference, ts), axis=1).max()
        assert 0 < worst <= reported[(c["node"], c["path"])]["max_distance"] * (1 + 1e-9), (c["node"], c["path"])
    check_gltf(CESIUM_MAN, out, report, 0.01)


def test_json_tracks_into_a_model(tmp_path):
    tracks = tmp_path / "tracks.json"
    code, _, err = run("convert", CESIUM_MAN, "-o", tracks)
    assert code == 0, err
    out = tmp_path / "out.glb"
    report, _ = resample(tracks, out, "--into", CESIUM_MAN, "--tolerance-distance", "0.001")
    check_gltf(CESIUM_MAN, out, report, 0.001)
    code, _, err = run("resample", tracks, "-o", tmp_path / "x.glb", "--tolerance-distance", "0.001")
    assert code == 1 and "needs a node hierarchy" in err


def hierarchy(tmp_path, nodes, skins=None):
    b = Builder([n.get("name", f"N{i}") for i, n in enumerate(nodes)])
    for i, n in enumerate(nodes):
        b.doc["nodes"][i].update(n)
    b.doc["scenes"][0]["nodes"] = [0]
    times = b.accessor([0.0, 1.0], with_bounds=True)
    b.channel(0, "rotation", times, b.accessor(Rotation.from_rotvec([[0, 0, 0], [0, 0, 1]]).as_quat()))
    if skins:
        b.doc["skins"] = skins
    return b.finish(tmp_path / "bad.gltf")


@pytest.mark.parametrize("nodes, skins, message", [
    ([{"children": [0]}], None, "nodes[0].children: node 0 is its own child"),
    ([{}, {"children": [2]}, {"children": [1]}], None, "node 1 is its own ancestor"),
    ([{"children": [1]}, {"children": [2]}, {"children": [1]}], None, "node 1 is a child of both node 0 and node 2"),
    ([{"children": [2]}, {"children": [2]}, {}], None, "node 2 is a child of both node 0 and node 1"),
    ([{"children": [1]}, {}, {}], [{"joints": [1, 2]}], "skins[0].joints[1]: joints 1 and 2 have no common root"),
    ([{"scale": [1, "x", 1]}], None, "nodes[0].scale[1]: must be a finite number"),
    ([{"children": [7]}], None, "nodes[0].children[0]: is not a node index"),
])
def test_hierarchies_that_are_not_trees_are_refused(tmp_path, nodes, skins, message):
    source = hierarchy(tmp_path, nodes, skins)
    out = tmp_path / "out.glb"
    for command in (["resample", source, "-o", out, "--tolerance-distance", "0.01"], ["convert", source, "-o", out], ["inspect", source]):
        code, stdout, err = run(*command)
        assert code == 2, err
        assert message in err and "bad.gltf" in err
        assert not out.exists()


def test_usage(tmp_path):
    out = tmp_path / "out.glb"
    code, _, err = run("resample", FOX, "-o", out, "--shell", "0.1", "--tolerance", "1")
    assert code == 1 and "--shell is for --tolerance-distance" in err
    code, _, err = run("resample", FOX, "-o", out)
    assert code == 1 and "--tolerance-distance D" in err
    assert not out.exists()


def test_batch_reports_the_worst_node_of_every_input(tmp_path):
    report = tmp_path / "report.json"
    code, _, err = run("batch", "resample", "--tolerance-distance", "0.05", "--report", report, "--to", "glb", "-o", tmp_path / "out", FOX, CESIUM_MAN)
    assert code == 0, err
    merged = json.load(open(report))
    worlds = {c["input"]: c["max_world_error"] for c in merged["channels"]}
    assert len(worlds) == 2 and merged["max_world_error"] >= max(worlds.values()) > 0
    assert merged["max_world_error"] <= 0.05


def test_a_share_below_what_the_storage_can_meet_is_exit_3(tmp_path):
    """16-bit rotations cannot hold a share of 1e-5 scene units on the Fox; nothing is written."""
    out = tmp_path / "out.glb"
    code, _, err = run("resample", FOX, "-o", out, "--quantize", "--tolerance-distance", "1e-5")
    assert code == 3, err
    assert "its share of --tolerance-distance" in err and "cannot be met" in err
    assert not out.exists()
    code, _, err = run("resample", FOX, "-o", out, "--tolerance", "0.001", "--quantize")
    assert code == 3 and "the tolerance of 0.001 deg cannot be met" in err
    assert not out.exists()
