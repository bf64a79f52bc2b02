"""Inputs compressed with EXT_meshopt_compression, as gltfpack writes them: every variant reads;
what rotkey decodes is what meshoptimizer's own JavaScript decoder (npm meshoptimizer) decodes;
compression alone changes nothing that plays; and rewriting such an asset keeps its mesh data
compressed, byte for byte as it decodes, with the extension declared exactly while it is used;
and three.js (GLTFLoader with meshoptimizer's decoder, AnimationMixer) plays what rotkey
compresses as `rotkey sample` says."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

from gltf_oracle import Asset, rotation_angles
from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, largest_differences, meshopt_decoded, run, validate

DATA = os.path.join(SOURCE_DIR, "tests", "data")
ASSETS = {
    "Fox": os.path.join(DATA, "gltf", "bevy", "Fox.glb"),
    "CesiumMan": os.path.join(DATA, "gltf", "khronos-sample-assets-2024", "CesiumMan", "CesiumMan.glb"),
}
EXTENSION = "EXT_meshopt_compression"


GLTFPACK_1_3 = ["node", os.path.join(SOURCE_DIR, "tests", "validator", "node_modules", "gltfpack", "cli.js")]


def gltfpack(source, output, *flags, tool=("gltfpack",)):
    """Debian's gltfpack 0.18, or with tool=GLTFPACK_1_3 npm's 1.3 (both installed by install-deps --test)."""
    assert shutil.which(tool[0]), "gltfpack is a test referee: scripts/install-deps.sh --test installs it"
    result = subprocess.run([*tool, "-i", str(source), "-o", str(output), *flags], capture_output=True, timeout=300)
    assert result.returncode == 0, result.stderr.decode()
    return output


def compressed_views(asset):
    return [n for n, view in enumerate(asset.doc.get("bufferViews", []))
            if any(name in view.get("extensions", {}) for name in (EXTENSION, "KHR_meshopt_compression"))]


def mesh_accessors(asset):
    """The accessors the meshes use (attributes, indices, morph targets), in order."""
    found = []
    for mesh in asset.doc.get("meshes", []):
        for primitive in mesh["primitives"]:
            found += list(primitive["attributes"].values())
            if "indices" in primitive:
                found.append(primitive["indices"])
            for target in primitive.get("targets", []):
                found += list(target.values())
    return found


@pytest.mark.parametrize("name", sorted(ASSETS))
@pytest.mark.parametrize("flags", [["-cc"], ["-cc", "-kn", "-km"], ["-c"], ["-c", "-noq"], ["1.3", "-cc", "-af", "0"], ["1.3", "-c", "-kn", "-km"]],
                         ids=" ".join)
def test_what_rotkey_decodes_is_what_meshoptimizers_decoder_decodes(tmp_path, name, flags):
    tool = GLTFPACK_1_3 if flags[0] == "1.3" else ("gltfpack",)
    packed = gltfpack(ASSETS[name], tmp_path / "packed.glb", *[f for f in flags if f != "1.3"], tool=tool)
    assert compressed_views(Asset(str(packed)))
    code, out, err = run("inspect", packed)
    assert code == 0, err
    assert all(d == 0 for d in largest_differences(packed, meshopt_decoded(packed, tmp_path / "decoded.gltf")))


@pytest.mark.parametrize("flags", [["-cc", "-ce", "khr"], ["-cz"]], ids=" ".join)
def test_a_stream_in_a_newer_codec_version_is_refused_saying_what_reads(tmp_path, flags):
    # gltfpack 1.3 writes version 1 of meshoptimizer's vertex codec for KHR_meshopt_compression
    # and -cz; Debian 12's meshoptimizer (0.18) decodes version 0 only.
    packed = gltfpack(ASSETS["Fox"], tmp_path / "packed.glb", *flags, tool=GLTFPACK_1_3)
    before = sorted(os.listdir(tmp_path))
    for command in (["inspect", packed], ["convert", packed, "-o", tmp_path / "out.glb"]):
        code, _, err = run(*command)
        assert code == 2, err
        assert "_meshopt_compression: the data is in version 1 of meshoptimizer's vertex codec" in err and "gltfpack -cc" in err, err
    assert sorted(os.listdir(tmp_path)) == before


@pytest.mark.parametrize("name", sorted(ASSETS))
def test_lossless_compression_changes_nothing_that_plays(tmp_path, name):
    plain = gltfpack(ASSETS[name], tmp_path / "plain.glb")
    compressed = gltfpack(ASSETS[name], tmp_path / "compressed.glb", "-c")
    assert all(d == 0 for d in largest_differences(compressed, plain))


@pytest.mark.parametrize("name", sorted(ASSETS))
def test_rewriting_keeps_the_mesh_data_compressed_and_as_it_decodes(tmp_path, name):
    packed = gltfpack(ASSETS[name], tmp_path / "packed.glb", "-cc")
    for command in (["resample", packed, "-o", tmp_path / "out.glb", "--fps", "30"], ["convert", packed, "-o", tmp_path / "out.glb"],
                    ["resample", packed, "-o", tmp_path / "out.gltf", "--fps", "30", "--tolerance", "0.5"]):
        code, _, err = run(*command)
        assert code == 0, (command, err)
        output = command[3]
        reports = validate(packed, output)
        assert_no_new_errors(reports[str(output)], reports[str(packed)])
        written = Asset(str(output))
        assert EXTENSION in written.doc["extensionsUsed"] and EXTENSION in written.doc["extensionsRequired"]
        assert len(compressed_views(written)) > 0
        fallbacks = [b for b in written.doc["buffers"] if b.get("extensions", {}).get(EXTENSION, {}).get("fallback")]
        assert len(fallbacks) == 1 and "uri" not in fallbacks[0]
        # The meshes decode to what they decoded to before, accessor for accessor.
        before = Asset(str(meshopt_decoded(packed, tmp_path / "before.gltf")))
        after = Asset(str(meshopt_decoded(output, tmp_path / "after.gltf"))) if str(output).endswith(".glb") else None
        if after is not None:
            for a, b in zip(mesh_accessors(before), mesh_accessors(after)):
                np.testing.assert_array_equal(before.accessor(a), after.accessor(b))
        # And what plays is the output's own resampling of what the input plays.
        assert max(largest_differences(output, packed)) < 0.6


def test_an_asset_whose_animation_alone_was_compressed_no_longer_declares_the_extension(tmp_path):
    clip = tmp_path / "clip.glb"  # CMU 01_01: a skeleton and its motion, no mesh
    code, _, err = run("convert", os.path.join(DATA, "bvh", "assimp", "01_01.bvh"), "-o", clip, "--scale", "0.056444")
    assert code == 0, err
    packed = gltfpack(clip, tmp_path / "packed.glb", "-cc")
    assert EXTENSION in Asset(str(packed)).doc["extensionsRequired"]
    out = tmp_path / "out.glb"
    code, _, err = run("resample", packed, "-o", out, "--fps", "30")
    assert code == 0, err
    written = Asset(str(out))
    assert EXTENSION not in written.doc.get("extensionsUsed", []) and EXTENSION not in written.doc.get("extensionsRequired", [])
    assert len(written.doc["buffers"]) == 1
    assert validate(out)[str(out)]["errors"] == 0


THREE_PLAYER = os.path.join(SOURCE_DIR, "tests", "validator", "three_play.mjs")


@pytest.mark.parametrize("name", ["Fox", "CMU 01_01"])
def test_three_js_plays_compressed_output_as_rotkey_sample_says(tmp_path, name):
    # three.js interpolates the stored quaternions without normalising them between keys (slerp
    # of non-unit keys as they decode), hence 1e-2 degrees, not rotkey's own 1e-6.
    if name == "Fox":
        source = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "bevy", "Fox.glb")
    else:
        source = tmp_path / "clip.glb"
        assert run("convert", os.path.join(SOURCE_DIR, "tests", "data", "bvh", "assimp", "01_01.bvh"), "-o", source, "--scale", "0.01")[0] == 0
    out = tmp_path / "out.glb"
    code, _, err = run("resample", source, "-o", out, "--compress", "--tolerance", "0.1")
    assert code == 0, err
    assert validate(out)[str(out)]["errors"] == 0
    doc = Asset(str(out)).doc
    for a, animation in enumerate(doc["animations"]):
        ends = [doc["accessors"][s["input"]]["max"][0] for s in animation["samplers"]]
        times = np.round(np.linspace(0, max(ends) + 0.1, 97), 6)
        at = ",".join(repr(float(t)) for t in times)
        played = subprocess.run(["node", THREE_PLAYER, str(out), at], capture_output=True, timeout=300)
        assert played.returncode == 0, played.stderr.decode()
        three = json.loads(played.stdout)[animation.get("name") or f"animation_{a}"]
        options = ["--animation", animation["name"]] if animation.get("name") else []
        code, sampled, err = run("sample", out, "--at", at, "--json", *options)
        assert code == 0, err
        tracks = [t for t in json.loads(sampled)["tracks"] if t["path"] == "rotation"]
        assert len(tracks) == len(three) > 0
        worst = max(np.degrees(rotation_angles(np.array(three[t["target"]]), np.array(t["values"]))).max() for t in tracks)
        assert worst <= 1e-2, (animation.get("name"), worst)
