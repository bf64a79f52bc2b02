"""Every animated asset of tests/data/gltf through rotkey convert, into .glb, .gltf and embedded
.gltf: the same playback at many times (by an independent player), everything that is not an
animation unchanged, nothing left unused, and no validator error the input did not have."""
import glob
import os

import numpy as np
import pytest

from gltf_oracle import Asset, rotation_angles, sample_many, sample_times
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, run, validate

DATA = os.path.join(SOURCE_DIR, "tests", "data", "gltf")
ASSETS = sorted(glob.glob(os.path.join(DATA, "**", "*.gltf"), recursive=True) + glob.glob(os.path.join(DATA, "**", "*.glb"), recursive=True))
UNCHANGED_SECTIONS = ["asset", "scene", "scenes", "nodes", "materials", "textures", "samplers", "cameras",
                      "extensionsUsed", "extensionsRequired", "extensions", "extras"]


def assert_same_playback(before, after, tolerance=1e-6):
    a_channels = {(c["animation"], c["node"], c["path"]): c for c in before.channels()}
    b_channels = {(c["animation"], c["node"], c["path"]): c for c in after.channels()}
    assert sorted(a_channels) == sorted(b_channels)
    for key, a in a_channels.items():
        b = b_channels[key]
        assert a["name"] == b["name"]
        ts = sample_times(a)
        va, vb = sample_many(a, ts), sample_many(b, ts)
        if a["path"] == "rotation":
            bad = rotation_angles(va, vb) >= tolerance
        else:
            bad = np.max(np.abs(va - vb), axis=1) > tolerance * (1 + np.max(np.abs(va), axis=1))
        assert not bad.any(), (key, ts[bad][:5])


def accessor_summary(asset, index):
    a = dict(asset.doc["accessors"][index])
    for key in ("bufferView", "byteOffset", "sparse"):
        a.pop(key, None)
    return a, asset.accessor(index)


def assert_same_content(before, after):
    for section in UNCHANGED_SECTIONS:
        assert before.doc.get(section) == after.doc.get(section), section
    # Meshes and skins name accessors by index, which change: compare what they hold.
    meshes_a, meshes_b = before.doc.get("meshes", []), after.doc.get("meshes", [])
    assert len(meshes_a) == len(meshes_b)
    for ma, mb in zip(meshes_a, meshes_b):
        assert {k: v for k, v in ma.items() if k != "primitives"} == {k: v for k, v in mb.items() if k != "primitives"}
        for pa, pb in zip(ma["primitives"], mb["primitives"]):
            assert {k: v for k, v in pa.items() if k not in ("attributes", "indices", "targets")} == \
                   {k: v for k, v in pb.items() if k not in ("attributes", "indices", "targets")}
            pairs = [(pa["attributes"][n], pb["attributes"][n]) for n in pa["attributes"]]
            assert sorted(pa["attributes"]) == sorted(pb["attributes"])
            if "indices" in pa:
                pairs.append((pa["indices"], pb["indices"]))
            for ta, tb in zip(pa.get("targets", []), pb.get("targets", [])):
                pairs += [(ta[n], tb[n]) for n in ta]
            for ia, ib in pairs:
                sa, sb = accessor_summary(before, ia), accessor_summary(after, ib)
                assert sa[0] == sb[0]
                assert np.array_equal(sa[1], sb[1])
    skins_a, skins_b = before.doc.get("skins", []), after.doc.get("skins", [])
    assert len(skins_a) == len(skins_b)
    for sa, sb in zip(skins_a, skins_b):
        assert {k: v for k, v in sa.items() if k != "inverseBindMatrices"} == {k: v for k, v in sb.items() if k != "inverseBindMatrices"}
        if "inverseBindMatrices" in sa:
            assert np.array_equal(before.accessor(sa["inverseBindMatrices"]), after.accessor(sb["inverseBindMatrices"]))
    images_a, images_b = before.doc.get("images", []), after.doc.get("images", [])
    assert len(images_a) == len(images_b)
    for n, (ia, ib) in enumerate(zip(images_a, images_b)):
        assert ia.get("name") == ib.get("name")
        assert before.image_bytes(n) == after.image_bytes(n)


def assert_nothing_unused(asset):
    used_accessors, used_views = set(), set()
    for mesh in asset.doc.get("meshes", []):
        for p in mesh["primitives"]:
            used_accessors.update(p["attributes"].values())
            if "indices" in p:
                used_accessors.add(p["indices"])
            for t in p.get("targets", []):
                used_accessors.update(t.values())
    for skin in asset.doc.get("skins", []):
        if "inverseBindMatrices" in skin:
            used_accessors.add(skin["inverseBindMatrices"])
    for animation in asset.doc.get("animations", []):
        for s in animation["samplers"]:
            used_accessors.update([s["input"], s["output"]])
    for n, a in enumerate(asset.doc.get("accessors", [])):
        assert n in used_accessors, f"accessor {n} is unused"
        if "bufferView" in a:
            used_views.add(a["bufferView"])
        if "sparse" in a:
            used_views.update([a["sparse"]["indices"]["bufferView"], a["sparse"]["values"]["bufferView"]])
    for image in asset.doc.get("images", []):
        if "bufferView" in image:
            used_views.add(image["bufferView"])
    for n in range(len(asset.doc.get("bufferViews", []))):
        assert n in used_views, f"bufferView {n} is unused"


@pytest.mark.parametrize("source", ASSETS, ids=[os.path.relpath(a, DATA) for a in ASSETS])
def test_round_trip(tmp_path, source):
    outputs = [tmp_path / "out.glb", tmp_path / "out.gltf", tmp_path / "embedded.gltf"]
    for out in outputs:
        extra = ["--embed"] if out.name == "embedded.gltf" else []
        code, stdout, err = run("convert", source, "-o", out, *extra)
        assert code == 0, err
        assert stdout == b""
    assert not (tmp_path / "embedded.bin").exists()
    assert (tmp_path / "out.bin").exists()
    reports = validate(source, *outputs)
    before = Asset(source)
    for out in outputs:
        assert_no_new_errors(reports[str(out)], reports[source])
        after = Asset(str(out))
        assert_same_playback(before, after)
        assert_same_content(before, after)
        assert_nothing_unused(after)
        # Rotation keys are unit and sign-continuous wherever that leaves playback alone.
        for channel in after.channels():
            if channel["path"] == "rotation" and channel["interpolation"] != "CUBICSPLINE":
                q = channel["values"][:, 0]
                assert np.allclose(np.linalg.norm(q, axis=1), 1, atol=1e-6)
                assert np.all(np.sum(q[1:] * q[:-1], axis=1) >= 0)


def test_output_is_byte_identical_run_to_run(tmp_path):
    source = os.path.join(DATA, "bevy", "Fox.glb")
    results = set()
    for n in range(3):
        out = tmp_path / f"fox{n}.glb"
        assert run("convert", source, "-o", out)[0] == 0
        results.add(out.read_bytes())
    assert len(results) == 1
