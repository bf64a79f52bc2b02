"""Where outputs go and what may not happen to them: files are replaced atomically (through
symlinks), streams and devices are written in place, a full disk or a folder rotkey may not write
is exit 4 with nothing left behind, and standard output that is the input is refused."""
import base64
import json
import os
import shutil
import subprocess
import tempfile

import numpy as np
import pytest

from rotkey_test_support import ROTKEY, SOURCE_DIR, assert_no_new_errors, run, validate

SAMPLE = os.path.join(SOURCE_DIR, "samples", "wave.json")
NOBODY = 65534


def run_redirected(args, stdout_path, mode):
    """Runs rotkey with standard output opened on stdout_path ("ab" appends, "r+b" writes in place)."""
    with open(stdout_path, mode) as out:
        result = subprocess.run([ROTKEY, *map(str, args)], stdout=out, stderr=subprocess.PIPE, timeout=120)
    return result.returncode, result.stderr.decode()


def test_a_folder_rotkey_may_not_write_is_exit_4_and_nothing_is_created():
    # chmod does not stop root, so as root rotkey runs as nobody for this test.
    if os.geteuid() == 0 and not hasattr(os, "setuid"):
        pytest.skip("cannot drop root here")
    base = tempfile.mkdtemp(prefix="rotkey-readonly-")
    try:
        os.chmod(base, 0o755)
        source = os.path.join(base, "wave.json")
        shutil.copy(SAMPLE, source)
        os.chmod(source, 0o644)
        folder = os.path.join(base, "read-only")
        os.mkdir(folder, 0o555)
        os.chmod(folder, 0o555)
        drop = (lambda: os.setuid(NOBODY)) if os.geteuid() == 0 else None
        for args in (["convert", source, "-o", os.path.join(folder, "o.glb")],
                     ["resample", source, "-o", os.path.join(folder, "o.json"), "--fps", "10"],
                     ["plot", source, "-o", os.path.join(folder, "o.svg")]):
            result = subprocess.run([ROTKEY, "-q", *args], capture_output=True, timeout=120, preexec_fn=drop)
            assert result.returncode == 4, result.stderr
            assert result.stderr.decode() == f"rotkey: error: cannot write {args[3]}: Permission denied\n"
            assert os.listdir(folder) == []
        assert open(source, "rb").read() == open(SAMPLE, "rb").read()
    finally:
        shutil.rmtree(base)


def test_a_full_disk_is_exit_4():
    code, _, err = run("-q", "convert", SAMPLE, "-o", "/dev/full", "--to", "glb")
    assert code == 4
    assert err == "rotkey: error: cannot write /dev/full: No space left on device\n"
    code, err = run_redirected(["-q", "convert", SAMPLE, "-o", "-", "--to", "json"], "/dev/full", "wb")
    assert code == 4
    assert err == "rotkey: error: cannot write standard output: No space left on device\n"


def test_devices_and_pipes_are_written_in_place():
    code, _, err = run("convert", SAMPLE, "-o", "/dev/null", "--to", "json")
    assert (code, err) == (0, "")
    _, through_stdout, _ = run("convert", SAMPLE, "-o", "-", "--to", "json")
    code, through_device, err = run("convert", SAMPLE, "-o", "/dev/stdout", "--to", "json")
    assert (code, err) == (0, "")
    assert through_device == through_stdout and through_stdout.startswith(b"{")
    assert not [name for name in os.listdir("/dev") if ".rotkey-" in name]


def test_a_folder_as_output_is_exit_4(tmp_path):
    code, _, err = run("convert", SAMPLE, "-o", tmp_path, "--to", "json")
    assert code == 4
    assert err == f"rotkey: error: cannot write {tmp_path}: is a directory\n"


def test_standard_output_that_is_the_input_is_refused(tmp_path):
    source = tmp_path / "wave.json"
    shutil.copy(SAMPLE, source)
    before = source.read_bytes()
    message = (f"rotkey: error: cannot write standard output: it is the input {source}, which writing in place would "
               "destroy (give -o FILE instead: files are replaced atomically)\n")
    for args in (["convert", source, "-o", "-", "--to", "json"],
                 ["resample", source, "-o", tmp_path / "o.json", "--fps", "10", "--report", "-"],
                 ["plot", source, "-o", "-"]):
        for mode in ("ab", "r+b"):
            code, err = run_redirected(args, source, mode)
            assert (code, err) == (4, message)
            assert source.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["wave.json"]
    # The same file read from standard input.
    with open(source, "rb") as stdin, open(source, "ab") as stdout:
        result = subprocess.run([ROTKEY, "convert", "-", "--from", "json", "-o", "-", "--to", "json"],
                                stdin=stdin, stdout=stdout, stderr=subprocess.PIPE, timeout=120)
    assert result.returncode == 4
    assert "it is the input (standard input)" in result.stderr.decode()
    assert source.read_bytes() == before


def test_writing_over_the_input_by_name_replaces_it_atomically(tmp_path):
    source = tmp_path / "wave.json"
    shutil.copy(SAMPLE, source)
    code, _, err = run("convert", source, "-o", tmp_path / "elsewhere.json", "--rotation", "quaternion")
    assert code == 0, err
    code, _, err = run("convert", source, "-o", source, "--rotation", "quaternion")
    assert code == 0, err
    assert source.read_bytes() == (tmp_path / "elsewhere.json").read_bytes()
    assert sorted(os.listdir(tmp_path)) == ["elsewhere.json", "wave.json"]


def test_an_output_symlink_is_kept_and_its_target_replaced(tmp_path):
    target = tmp_path / "real.json"
    target.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(target.name)
    code, _, err = run("convert", SAMPLE, "-o", link, "--rotation", "quaternion")
    assert code == 0, err
    assert link.is_symlink()
    assert target.read_text().startswith("{")


def test_resample_writes_neither_output_nor_report_when_one_fails(tmp_path):
    code, _, err = run("-q", "resample", SAMPLE, "-o", tmp_path / "o.glb", "--fps", "10",
                       "--report", tmp_path / "missing" / "report.json")
    assert code == 4
    assert err == f"rotkey: error: cannot write {tmp_path / 'missing' / 'report.json'}: No such file or directory\n"
    assert os.listdir(tmp_path) == []


def clip_with_half_turns(path, half_turns, keys=20001, rate=1000.0):
    """A glTF of one node per entry of half_turns, each turning about z over `keys` keys at
    `rate` Hz, and by 179.5° between the two middle keys where its entry is True: resampling at
    `rate` fps splits that interval, so the channel gets more keys than the grid. Node 0 also
    moves. The default makes an output of over 1 MiB, which is written while it is resampled."""
    from gltf_builder import Builder
    builder = Builder([f"n{n}" for n in range(len(half_turns))])
    k = np.arange(keys)
    times = builder.accessor(k / rate, with_bounds=True)
    for node, half_turn in enumerate(half_turns):
        angles = k * 0.05 + node + np.where(k > keys // 2, np.radians(179.5) - 0.05 if half_turn else 0.0, 0.0)
        rotations = np.column_stack([np.zeros(keys), np.zeros(keys), np.sin(angles / 2), np.cos(angles / 2)])
        builder.channel(node, "rotation", times, builder.accessor(rotations))
    builder.channel(0, "translation", times, builder.accessor(np.column_stack([k * 1.0, np.zeros(keys), np.ones(keys)])))
    return builder.finish(path)


def json_chunk(glb):
    length = int.from_bytes(glb[12:16], "little")
    return glb[20:20 + length]


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("half_turns, method", [((False, False, False), ["--method", "slerp"]),
                                                ((False, True, False), ["--method", "slerp"]),
                                                ((True, False, True), ["--method", "slerp"]),
                                                ((False, True, False), ["--method", "bezier"]),
                                                ((True, False, True), ["--tolerance", "0.5"])])
def test_a_file_written_while_its_channels_are_resampled_is_what_standard_output_gets(tmp_path, half_turns, method, threads):
    # A big file is written as its channels are done, each where the channels before it put
    # it, whatever their counts (split intervals, a tolerance); a GLB's JSON, written last,
    # fills a reserve before the binary, padded with spaces. Standard output is written after
    # the work, with the same reserve. Both must give the same bytes.
    source = clip_with_half_turns(tmp_path / "in.gltf", half_turns)
    args = ["resample", source, "--fps", "1000", *method, "--threads", threads]
    code, streamed, err = run(*args, "-o", "-", "--to", "glb")
    assert code == 0, err
    code, _, err = run("-v", *args, "-o", tmp_path / "out.glb", "--report", tmp_path / "report.json")
    assert code == 0, err
    assert f"{tmp_path / 'out.glb'}: written while the channels were resampled" in err
    assert open(tmp_path / "out.glb", "rb").read() == streamed
    chunk = json_chunk(streamed)
    assert len(chunk) - len(chunk.rstrip(b" ")) > 3 * 384  # the reserve left for four tracks, in part
    splits = [c["segments_split"] for c in json.load(open(tmp_path / "report.json"))["channels"] if c["path"] == "rotation"]
    assert splits == [1 if h else 0 for h in half_turns]
    # A .gltf with its .bin beside it: the same document, the binary in the .bin, written as
    # the GLB's was (no reserve: the JSON is a file of its own).
    code, embedded, err = run(*args, "-o", "-", "--to", "gltf")
    assert code == 0, err
    code, _, err = run("-v", *args, "-o", tmp_path / "out.gltf")
    assert code == 0, err
    assert f"{tmp_path / 'out.gltf'}: written while the channels were resampled" in err
    document, expected = json.load(open(tmp_path / "out.gltf")), json.loads(embedded)
    assert document["buffers"][0].pop("uri") == "out.bin"
    binary = base64.b64decode(expected["buffers"][0].pop("uri").split(",", 1)[1])
    assert document == expected
    assert open(tmp_path / "out.bin", "rb").read() == binary
    assert sorted(os.listdir(tmp_path)) == ["in.gltf", "out.bin", "out.glb", "out.gltf", "report.json"]
    reports = validate(tmp_path / "out.glb", tmp_path / "out.gltf")
    for report in reports.values():
        assert_no_new_errors(report)


@pytest.mark.parametrize("method", [["--method", "slerp"], ["--tolerance", "0.01"]])
def test_a_file_written_while_resampled_keeps_the_assets_other_data_and_animations(tmp_path, method):
    # Fox: three animations, a mesh, a skin and a texture in the binary before the channels.
    fox = os.path.join(SOURCE_DIR, "tests", "data", "gltf", "bevy", "Fox.glb")
    args = ["resample", fox, "--fps", "3000", *method]
    code, streamed, err = run(*args, "-o", "-", "--to", "glb")
    assert code == 0, err
    code, _, err = run("-v", *args, "-o", tmp_path / "fox.glb")
    assert code == 0, err
    assert f"{tmp_path / 'fox.glb'}: written while the channels were resampled" in err
    assert open(tmp_path / "fox.glb", "rb").read() == streamed
    reports = validate(fox, tmp_path / "fox.glb")
    assert_no_new_errors(reports[str(tmp_path / "fox.glb")], reports[fox])


def test_a_small_output_is_written_after_the_work_without_a_reserve(tmp_path):
    source = clip_with_half_turns(tmp_path / "in.gltf", (False, True), keys=41, rate=10.0)
    code, _, err = run("-v", "resample", source, "--fps", "10", "-o", tmp_path / "out.glb")
    assert code == 0, err
    assert "written while" not in err
    chunk = json_chunk(open(tmp_path / "out.glb", "rb").read())
    assert len(chunk) - len(chunk.rstrip(b" ")) <= 3
    assert_no_new_errors(validate(tmp_path / "out.glb")[str(tmp_path / "out.glb")])
