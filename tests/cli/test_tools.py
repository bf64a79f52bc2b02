"""inspect, sample, diff, plot and batch from the command line: happy paths, error paths by
message and exit code, pipes, batch determinism, the plot screenshot, and the build step."""
import json
import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotkey_test_support import SOURCE_DIR, ROTKEY, run, validate, write_json

DATA = os.path.join(SOURCE_DIR, "tests", "data")
WAVE = os.path.join(SOURCE_DIR, "samples", "wave.json")
FOX = os.path.join(DATA, "gltf", "bevy", "Fox.glb")
ROBOT = os.path.join(DATA, "gltf", "raylib", "robot.glb")


def test_inspect_table_and_json():
    code, out, err = run("inspect", FOX)
    assert code == 0, err
    text = out.decode()
    assert text.startswith(f"{FOX} (glb): 3 animations\n")
    assert 'animation "Survey": 21 channels, 0 to 3.4166' in text
    assert "VEC4 FLOAT" in text
    code, out, _ = run("inspect", FOX, "--json")
    document = json.loads(out)
    assert [a["name"] for a in document["animations"]] == ["Survey", "Walk", "Run"]
    channel = document["animations"][0]["channels"][0]
    assert set(channel) >= {"target", "node", "path", "interpolation", "keys", "start", "end", "storage", "sign_flips", "half_turns", "non_unit_keys"}
    assert run("inspect", FOX, "--json")[1] == out  # stable


def test_inspect_reports_sign_flips_half_turns_and_gimbal_lock(tmp_path):
    code, out, _ = run("inspect", ROBOT, "--json")
    flips = sum(c.get("sign_flips", 0) for a in json.loads(out)["animations"] for c in a["channels"])
    assert flips > 0
    cube = os.path.join(DATA, "gltf", "khronos-sample-models-2018", "AnimatedCube", "glTF", "AnimatedCube.gltf")
    code, out, _ = run("inspect", cube, "--json")
    assert json.loads(out)["animations"][0]["channels"][0]["half_turns"] == 2
    code, out, _ = run("inspect", WAVE, "--json")
    hips = json.loads(out)["animations"][0]["channels"][0]
    assert hips["min_gimbal_distance_deg"] == 0 and hips["storage"] == "JSON euler ZXY"
    code, out, _ = run("inspect", WAVE)
    assert "0 deg from gimbal lock" in out.decode()


def test_inspect_from_stdin_and_bad_input():
    with open(WAVE, "rb") as f:
        code, out, _ = run("inspect", "-", "--from", "json", stdin=f.read())
    assert code == 0 and out.startswith(b"standard input (json)")
    code, _, err = run("inspect", "-", "--from", "json", stdin=b"{")
    assert code == 2 and err.startswith("rotkey: error: standard input: line 1, column 2: not valid JSON")


def test_sample_json_matches_the_contract_and_an_independent_player():
    code, out, err = run("sample", WAVE, "--at", "0,0.125,0.5", "--json", "--node", "Hips")
    assert code == 0, err
    tracks = json.loads(out)["tracks"]
    assert [(t["target"], t["path"]) for t in tracks] == [("Hips", "rotation")]
    assert tracks[0]["times"] == [0, 0.125, 0.5]
    # Per-angle linear ZXY from (0,0,0) to (0,30,0) at 0.125: (0,15,0).
    expected = Rotation.from_euler("ZXY", [0, 15, 0], degrees=True).as_quat()
    got = np.array(tracks[0]["values"][1])
    assert min(np.linalg.norm(got - expected), np.linalg.norm(got + expected)) < 1e-12
    code, out, _ = run("sample", WAVE, "--at", "0.5", "--json", "--node", "Arm", "--rotation", "fixed", "--order", "XYZ", "--unit", "deg")
    tracks = json.loads(out)["tracks"]
    assert tracks[0]["rotation"] == "fixed" and np.allclose(tracks[0]["values"][0], [90, 20, 30])
    assert tracks[1]["path"] == "translation" and np.allclose(tracks[1]["values"][0], [0, 1.2, 0])


def test_sample_errors():
    code, _, err = run("sample", WAVE, "--at", "1,0")
    assert code == 1 and err.startswith("rotkey: error: --at must increase strictly: 0 follows 1")
    code, _, err = run("sample", WAVE, "--at", "0", "--node", "Nobody")
    assert code == 2 and err == f'rotkey: error: {WAVE}: no channel of node "Nobody"\n'


def test_diff_passes_fails_and_lists_missing_channels(tmp_path):
    out = tmp_path / "fox.glb"
    assert run("resample", FOX, "-o", out, "--fps", "30", "--tolerance", "0.1")[0] == 0
    code, stdout, _ = run("diff", FOX, out, "--max-error", "0.11", "--json")
    assert code == 0
    report = json.loads(stdout)
    assert not report["exceeded"] and report["only_in_a"] == [] and len(report["channels"]) == 63
    assert all(c["max_error_deg"] <= 0.11 for c in report["channels"] if "max_error_deg" in c)
    code, stdout, _ = run("diff", FOX, out, "--max-error", "0.01")
    assert code == 3 and b"EXCEEDED" in stdout
    clip = write_json(tmp_path / "one.json", {"version": 1, "tracks": [
        {"target": "Hips", "animation": "Wave", "rotation": "quaternion", "times": [0], "values": [[0, 0, 0, 1]]}]})
    code, stdout, _ = run("diff", WAVE, clip)
    assert code == 3 and f'only in {WAVE}: "Arm" rotation in "Wave"'.encode() in stdout
    code, _, err = run("diff", WAVE, tmp_path / "missing.json")
    assert code == 2 and "missing.json: cannot open: No such file or directory" in err


def test_diff_of_a_file_with_itself_is_zero():
    code, stdout, _ = run("diff", ROBOT, ROBOT, "--max-error", "1e-9", "--max-distance", "1e-9", "--json")
    assert code == 0
    assert all(c.get("max_error_deg", c.get("max_distance")) == 0 for c in json.loads(stdout)["channels"])


def test_plot_writes_an_svg_that_renders(tmp_path):
    svg = tmp_path / "wave.svg"
    code, _, err = run("plot", WAVE, "-o", svg, "--rotation", "euler", "--order", "ZXY")
    assert code == 0, err
    root = ET.parse(svg).getroot()
    ns = {"s": "http://www.w3.org/2000/svg"}
    panels = root.findall("s:g[@class='channel']", ns)
    assert len(panels) == 3  # three rotation channels in wave.json
    assert len(panels[0].findall("s:circle[@class='key']", ns)) == 5 * 3
    texts = [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert "time (s)" in texts and "deg/s" in texts and "Z (1st)" in texts
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    assert chromium, "Chromium is a test dependency (scripts/install-deps.sh --test)"
    png = tmp_path / "wave.png"
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync",
                    f"--user-data-dir={tmp_path / 'profile'}", "--hide-scrollbars", "--window-size=960,1006",
                    f"--screenshot={png}", svg.as_uri()], capture_output=True, timeout=120)
    from PIL import Image
    image = np.asarray(Image.open(png).convert("RGB")).astype(int)
    assert image.shape[0] >= 900 and image.shape[1] >= 900
    colors = {tuple(c) for c in image.reshape(-1, 3)[::7]}
    assert len(colors) > 50  # not blank: curves, grid, text
    red = np.sum((image[:, :, 0] > 180) & (image[:, :, 1] < 90) & (image[:, :, 2] < 90))
    assert red > 500  # the first curve is drawn


def test_plot_quaternions_of_a_glb_on_stdout():
    code, out, err = run("plot", FOX, "-o", "-", "--node", "b_Head_05")
    assert code == 0, err
    root = ET.fromstring(out)
    assert len(root.findall("{http://www.w3.org/2000/svg}g")) == 3  # the head in three animations
    code, _, err = run("plot", WAVE, "-o", "-", "--rotation", "axis-angle")
    assert code == 1 and err.startswith("rotkey: error: plot draws quaternions or Euler/fixed angles")


def test_batch_is_byte_identical_to_one_by_one_runs_at_any_j(tmp_path):
    inputs = [WAVE, os.path.join(DATA, "bvh", "bvh2gltf2", "Example1.bvh"), os.path.join(DATA, "bvh", "bvh-python", "test_freebvh.bvh"), FOX]
    options = ["--fps", "30", "--tolerance", "0.1", "--to", "glb"]
    for j in ("1", "3"):
        code, _, err = run("batch", "resample", "-j", j, *options, "-o", tmp_path / f"j{j}", *inputs)
        assert code == 0, err
        assert err.endswith("rotkey: batch resample: 4 inputs, 4 written (exit 0)\n")
    for source in inputs:
        stem = os.path.splitext(os.path.basename(source))[0]
        single = tmp_path / f"single_{stem}.glb"
        assert run("resample", source, "-o", single, *options)[0] == 0
        assert (tmp_path / "j1" / f"{stem}.glb").read_bytes() == single.read_bytes() == (tmp_path / "j3" / f"{stem}.glb").read_bytes()
    reports = validate(*sorted((tmp_path / "j3").iterdir()))
    assert all(r["errors"] == 0 for r in reports.values())


def test_batch_exit_code_is_the_worst_and_messages_come_in_order(tmp_path):
    bad = write_json(tmp_path / "bad.json", {"version": 1, "tracks": [{"target": "J", "rotation": "spin", "times": [0], "values": [[0]]}]})
    code, _, err = run("batch", "convert", "-o", tmp_path / "out", WAVE, bad)
    assert code == 2
    lines = err.splitlines()
    assert lines[-2] == f'rotkey: error: {bad}: /tracks/0/rotation: unknown rotation "spin" (use quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector)'
    assert lines[-1] == "rotkey: batch convert: 2 inputs, 1 written, 1 failed (exit 2)"
    assert (tmp_path / "out" / "wave.json").exists() and not (tmp_path / "out" / "bad.json").exists()
    code, _, err = run("batch", "convert", "-o", tmp_path / "o2", WAVE, WAVE)
    assert code == 1 and "would both write" in err


def test_build_step_makefile(tmp_path):
    result = subprocess.run(["make", "-s", "-C", os.path.join(SOURCE_DIR, "samples", "build-step"), f"ROTKEY={ROTKEY}", f"OUT={tmp_path}", "-j2"],
                            capture_output=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assets = sorted(p.name for p in tmp_path.glob("*.glb"))
    assert assets == ["example1.glb", "wave.glb"]
    assert all(r["errors"] == 0 for r in validate(*sorted(tmp_path.glob("*.glb"))).values())


@pytest.mark.parametrize("command", ["convert", "resample", "inspect", "sample", "diff", "plot", "batch"])
def test_every_subcommand_has_help_with_examples_and_formats(command):
    """Two or more examples, each of this command and with only options --help lists, and what
    it reads."""
    code, out, _ = run(command, "--help")
    text = out.decode()
    assert code == 0 and "\nExamples:\n" in text
    examples = re.findall(r"^  (rotkey .*)$", text.split("\nExamples:\n")[1], re.M)
    assert len(examples) >= 2
    helps = [text] + ([run("batch", sub, "--help")[1].decode() for sub in ("convert", "resample")] if command == "batch" else [])
    listed = {o for h in helps for o in re.findall(r"(?<![\w-])(--?[a-z][\w-]*)", h.split("\nExamples:\n")[0])}
    for example in examples:
        line = example.split("|")[-1].strip()  # the rotkey of a pipeline
        assert line.startswith("rotkey " + command), example
        for option in re.findall(r"(?<=\s)(--?[a-z][\w-]*)", line):
            assert option in listed, (example, option)
    assert "Reads keyframe JSON (.json), glTF (.gltf, .glb" in text
