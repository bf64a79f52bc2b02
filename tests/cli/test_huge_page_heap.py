"""For a big input rotkey starts itself again, once, with glibc's huge page tunable added
(huge_page_heap.hpp): the restarted run must be the run, byte for byte and message for message,
and the restart must happen exactly when it should. The dynamic loader's LD_DEBUG=libs says how
many times the program was started."""
import json
import os
import struct
import subprocess

from rotkey_test_support import ROTKEY, validate

BIG = 64 << 20  # kHugePageHeapInputBytes


def big_glb(path, size=BIG):
    """A valid GLB of `size` bytes: one rotation channel with 3 keys at the start of its BIN
    chunk, the rest of the chunk zeros (a sparse file: nothing is written for them)."""
    keys = struct.pack("<3f", 0, 0.5, 1) + struct.pack("<12f", 0, 0, 0, 1, 0, 0.38268343, 0, 0.92387953, 0, 0.70710678, 0, 0.70710678)
    document = {"asset": {"version": "2.0"}, "nodes": [{"name": "joint"}], "scenes": [{"nodes": [0]}], "scene": 0,
                "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
                                "samplers": [{"input": 0, "output": 1}]}],
                "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [1]},
                              {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"}],
                "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 48}]}
    bin_length = 0
    while True:  # the JSON's length depends on the byteLength it holds
        document["buffers"] = [{"byteLength": bin_length}]
        text = json.dumps(document).encode()
        text += b" " * (-len(text) % 4)
        if bin_length == size - 12 - 8 - len(text) - 8:
            break
        bin_length = size - 12 - 8 - len(text) - 8
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, size) + struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", bin_length, b"BIN\0") + keys)
        f.truncate(size)
    return path


def run_counting_starts(args, tunables=None):
    """(exit code, stdout, stderr without the loader's lines, how many times rotkey started)."""
    env = dict(os.environ, LD_DEBUG="libs")
    env.pop("GLIBC_TUNABLES", None)
    if tunables is not None:
        env["GLIBC_TUNABLES"] = tunables
    result = subprocess.run([ROTKEY, *map(str, args)], capture_output=True, env=env, timeout=120)
    lines = result.stderr.decode().splitlines()
    starts = sum("initialize program: " in line and "rotkey" in line for line in lines)
    own = "\n".join(line for line in lines if not line.lstrip().split(":")[0].strip().isdigit())
    return result.returncode, result.stdout, own, starts


def test_a_big_input_restarts_once_and_gives_what_the_run_without_it_gives(tmp_path):
    source = big_glb(tmp_path / "big.glb")
    restarted = run_counting_starts(["resample", source, "-o", tmp_path / "a.glb", "--fps", "4"])
    plain = run_counting_starts(["resample", source, "-o", tmp_path / "b.glb", "--fps", "4"], tunables="glibc.malloc.hugetlb=0")
    assert restarted[3] == 2 and plain[3] == 1
    assert restarted[:3] == plain[:3] and restarted[0] == 0
    assert (tmp_path / "a.glb").read_bytes() == (tmp_path / "b.glb").read_bytes()
    report = validate(tmp_path / "a.glb")[str(tmp_path / "a.glb")]
    assert report["errors"] == 0, report["messages"]
    # Other tunables are kept: the restart still happens, once.
    assert run_counting_starts(["resample", source, "-o", tmp_path / "c.glb", "--fps", "4"], tunables="glibc.malloc.arena_max=8")[3] == 2
    assert (tmp_path / "c.glb").read_bytes() == (tmp_path / "b.glb").read_bytes()


def test_an_error_after_the_restart_is_the_same_error(tmp_path):
    broken = tmp_path / "broken.glb"
    with open(broken, "wb") as f:
        f.write(b"glTF" + b"\xff" * 16)
        f.truncate(BIG)
    restarted = run_counting_starts(["inspect", broken])
    plain = run_counting_starts(["inspect", broken], tunables="glibc.malloc.hugetlb=0")
    assert restarted[3] == 2 and plain[3] == 1
    assert restarted[:3] == plain[:3] and restarted[0] == 2 and "broken.glb" in restarted[2]


def test_small_inputs_and_arguments_that_are_not_files_do_not_restart(tmp_path):
    small = big_glb(tmp_path / "small.glb", size=BIG - 4)
    assert run_counting_starts(["inspect", small])[3] == 1
    folder = tmp_path / "folder"
    folder.mkdir()
    assert run_counting_starts(["inspect", folder])[3] == 1
    assert run_counting_starts(["inspect", tmp_path / "missing.glb"])[3] == 1
