"""Nothing written aliases anything read: every path rotkey writes (-o, the .bin beside a .gltf,
--report, batch outputs and report) is compared, links resolved, with every path it reads (the
input, its buffers and images, the --into asset and its buffers) and with the others written. A
clash is exit 4 with both named, and no file changes; -o naming the input replaces it in place."""
import base64
import hashlib
import json
import os
import shutil
import subprocess

import pytest

from rotkey_test_support import ROTKEY, SOURCE_DIR, run, validate

SAMPLE = os.path.join(SOURCE_DIR, "samples", "wave.json")
PNG = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                    "1f15c4890000000d4944415478da63f8cfc0f01f0005000201a5f6d8bd0000000049454e44ae426082")


def make_tree(root):
    """src/model.gltf with its buffer b.bin and image skin.png, and clip.json targeting its nodes."""
    src = root / "src"
    src.mkdir()
    code, _, err = run("convert", SAMPLE, "-o", src / "model.gltf")
    assert code == 0, err
    (src / "model.bin").rename(src / "b.bin")
    document = json.loads((src / "model.gltf").read_text())
    document["buffers"][0]["uri"] = "b.bin"
    document["images"] = [{"uri": "skin.png"}]
    (src / "model.gltf").write_text(json.dumps(document))
    (src / "skin.png").write_bytes(PNG)
    shutil.copy(SAMPLE, src / "clip.json")
    return src


def snapshot(root):
    """Every file below root with the hash of its bytes (links as links)."""
    files = {}
    for folder, _, names in os.walk(root):
        for name in names:
            path = os.path.join(folder, name)
            files[os.path.relpath(path, root)] = ("link", os.readlink(path)) if os.path.islink(path) else \
                hashlib.sha256(open(path, "rb").read()).hexdigest()
    return files


# (arguments, from the src folder; the message after "rotkey: error: ")
CLASHES = [
    (["resample", "model.gltf", "-o", "out.glb", "--fps", "10", "--report", "model.gltf"],
     "cannot write model.gltf (--report model.gltf): it is the input model.gltf, which this command reads"),
    (["resample", "model.gltf", "-o", "out.glb", "--fps", "10", "--report", "b.bin"],
     "cannot write b.bin (--report b.bin): it is buffers[0] of the input model.gltf (b.bin), which this command reads"),
    (["resample", "model.gltf", "-o", "out.glb", "--fps", "10", "--report", "skin.png"],
     "cannot write skin.png (--report skin.png): it is images[0] of the input model.gltf (skin.png), which this command reads"),
    (["resample", "model.gltf", "-o", "b.gltf", "--fps", "5"],
     "cannot write b.bin (the buffer of -o b.gltf): it is buffers[0] of the input model.gltf (b.bin), which this command reads"),
    (["resample", "model.gltf", "-o", "same.json", "--fps", "5", "--report", "same.json"],
     "cannot write same.json (--report same.json): it is -o same.json too"),
    (["resample", "model.gltf", "-o", "out.gltf", "--fps", "5", "--report", "out.bin"],
     "cannot write out.bin (--report out.bin): it is the buffer of -o out.gltf too"),
    (["resample", "model.gltf", "-o", "out.glb", "--fps", "5", "--report", "link.json"],
     "cannot write link.json (--report link.json): it is the input model.gltf, which this command reads"),
    (["resample", "model.gltf", "-o", "out.glb", "--fps", "5", "--report", "./sub/../model.gltf"],
     "cannot write ./sub/../model.gltf (--report ./sub/../model.gltf): it is the input model.gltf, which this command reads"),
    (["resample", "clip.json", "-o", "link.json", "--fps", "5"],
     None),  # the input itself through a link (link.json -> clip.json here): replaced in place
    (["convert", "clip.json", "--into", "model.gltf", "-o", "b.gltf"],
     "cannot write b.bin (the buffer of -o b.gltf): it is buffers[0] of the --into asset model.gltf (b.bin), which this command reads"),
    (["convert", "clip.json", "--into", "model.gltf", "-o", "clip.gltf"],
     None),  # clip.bin is not read: no clash
    (["convert", "model.gltf", "--into", "model.gltf", "-o", "skin.gltf"],
     None),
    (["plot", "model.gltf", "-o", "link.svg"],
     "cannot write link.svg (-o link.svg): it is the input model.gltf, which this command reads"),
    (["batch", "resample", "--fps", "5", "-o", "out", "clip.json", "model.gltf", "--report", "b.bin"],
     "cannot write b.bin (--report b.bin): it is buffers[0] of the input model.gltf (b.bin), which this command reads"),
    (["batch", "convert", "--to", "gltf", "-o", ".", "model.gltf", "b.json"],
     "cannot write ./b.bin (the buffer of the output ./b.gltf): it is buffers[0] of the input model.gltf (b.bin), which this command reads"),
    (["batch", "resample", "--fps", "5", "-o", "out", "clip.json", "--report", "clip.json"],
     "cannot write clip.json (--report clip.json): it is the input clip.json, which this command reads"),
]


@pytest.mark.parametrize("args, message", CLASHES, ids=[" ".join(a) for a, _ in CLASHES])
def test_a_path_written_that_is_read_or_written_besides_is_exit_4_and_nothing_changes(tmp_path, args, message):
    src = make_tree(tmp_path)
    (src / "link.json").symlink_to("clip.json" if "-o" in args and args[args.index("-o") + 1] == "link.json" else "model.gltf")
    (src / "link.svg").symlink_to("model.gltf")  # plot writes only .svg names
    (src / "sub").mkdir()
    if "b.json" in args:
        shutil.copy(SAMPLE, src / "b.json")
    before = snapshot(tmp_path)
    result = subprocess.run([ROTKEY, *args], cwd=src, capture_output=True, timeout=120)
    err = result.stderr.decode()
    if message is None:
        assert result.returncode == 0, err
        assert os.path.islink(src / "link.json")
        return
    assert (result.returncode, err) == (4, f"rotkey: error: {message}\n")
    assert snapshot(tmp_path) == before


def test_output_on_standard_output_and_a_report_in_its_file_clash(tmp_path):
    report = tmp_path / "r.json"
    with open(report, "wb") as out:
        result = subprocess.run([ROTKEY, "resample", SAMPLE, "-o", "-", "--to", "json", "--fps", "5", "--report", report],
                                stdout=out, stderr=subprocess.PIPE, timeout=120)
    assert result.returncode == 4
    assert result.stderr.decode() == f"rotkey: error: cannot write {report} (--report {report}): it is -o - too\n"


def test_the_input_named_as_output_is_replaced_in_place_with_its_buffer(tmp_path):
    src = make_tree(tmp_path)
    (src / "model.bin").write_bytes(b"")  # not read: model.gltf names b.bin
    code, _, err = run("resample", src / "model.gltf", "-o", src / "model.gltf", "--fps", "5")
    assert code == 0, err
    document = json.loads((src / "model.gltf").read_text())
    assert document["buffers"][0]["uri"] == "model.bin"
    assert document["images"] == [{"uri": "skin.png"}]
    code, out, err = run("inspect", src / "model.gltf", "--json")
    assert code == 0, err
    # Now its buffer is named as its output's .bin: both are replaced, and it still loads.
    code, _, err = run("resample", src / "model.gltf", "-o", src / "model.gltf", "--fps", "4")
    assert code == 0, err
    assert validate(src / "model.gltf")[str(src / "model.gltf")]["errors"] == 0


def test_batch_report_is_one_document_naming_each_input(tmp_path):
    for name in ("a", "b"):
        shutil.copy(SAMPLE, tmp_path / f"{name}.json")
    for report in ("rep.json", "-"):
        result = subprocess.run([ROTKEY, "-q", "batch", "resample", "--fps", "5", "-o", "out", "a.json", "b.json", "--report", report],
                                cwd=tmp_path, capture_output=True, timeout=120)
        assert result.returncode == 0, result.stderr
        text = (tmp_path / "rep.json").read_text() if report != "-" else result.stdout.decode()
        channels = json.loads(text)["channels"]
        assert [c["input"] for c in channels] == ["a.json"] * 4 + ["b.json"] * 4
        assert [c["target"] for c in channels[:4]] == ["Hips", "Arm", "Arm", "Head"]
        code, single, _ = run("resample", SAMPLE, "-o", tmp_path / "one.json", "--fps", "5", "--report", "-")
        assert [{k: v for k, v in c.items() if k != "input"} for c in channels[4:]] == json.loads(single)["channels"]
    assert sorted(os.listdir(tmp_path)) == ["a.json", "b.json", "one.json", "out", "rep.json"]
    assert sorted(os.listdir(tmp_path / "out")) == ["a.json", "b.json"]


def test_a_gltf_written_elsewhere_reads_back_and_embed_makes_it_self_contained(tmp_path):
    src = make_tree(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    code, _, err = run("convert", src / "model.gltf", "-o", out / "o.gltf")
    assert (code, err) == (0, "")
    assert json.loads((out / "o.gltf").read_text())["images"] == [{"uri": "../src/skin.png"}]
    code, _, err = run("inspect", out / "o.gltf")  # the image passes through unread
    assert (code, err) == (0, "")
    code, _, err = run("convert", src / "model.gltf", "-o", out / "e.gltf", "--embed")
    assert (code, err) == (0, "")
    document = json.loads((out / "e.gltf").read_text())
    assert document["images"] == [{"uri": "data:image/png;base64," + base64.b64encode(PNG).decode()}]
    assert document["buffers"][0]["uri"].startswith("data:application/octet-stream;base64,")
    shutil.move(str(out / "e.gltf"), str(tmp_path / "moved.gltf"))
    code, _, err = run("convert", tmp_path / "moved.gltf", "-o", tmp_path / "again.glb")
    assert (code, err) == (0, "")
    reports = validate(out / "o.gltf", tmp_path / "moved.gltf", tmp_path / "again.glb")
    assert [r["errors"] for r in reports.values()] == [0, 0, 0]
    # Reading the image outside the input's folder, to embed it, takes --allow-outside-paths.
    code, _, err = run("convert", out / "o.gltf", "-o", out / "o.glb")
    assert code == 2
    assert err == (f"rotkey: error: {out / 'o.gltf'}: images[0].uri: URI \"../src/skin.png\" leaves the input's folder "
                   "(use --allow-outside-paths to read it)\n")
    assert sorted(os.listdir(out)) == ["o.bin", "o.gltf"]
    code, _, err = run("convert", out / "o.gltf", "-o", out / "o.glb", "--allow-outside-paths")
    assert (code, err) == (0, "")
