"""The hostile-input corpus of tests/data/bad (written by its generate.py): every bad file is
refused by convert and by resample with exit 2 and its exact message, writes nothing and is left
as it was; every valid twin, which differs from its bad file only where that one is bad, is
accepted by both."""
import json
import os

import pytest

from rotkey_test_support import SOURCE_DIR, assert_no_new_errors, run, validate

CORPUS = os.path.join(SOURCE_DIR, "tests", "data", "bad")
CASES = json.load(open(os.path.join(CORPUS, "cases.json")))


def commands(source, out_folder):
    yield ["convert", source, "-o", out_folder / "out.glb"]
    yield ["convert", source, "-o", out_folder / "out.json"]
    yield ["resample", source, "-o", out_folder / "out.glb", "--fps", "30"]
    yield ["resample", source, "-o", out_folder / "out.json", "--fps", "30", "--threads", "1"]
    # In place: each channel's times are read before the workers start, with the same messages.
    yield ["resample", source, "-o", out_folder / "out.glb", "--tolerance", "0.5"]


@pytest.mark.parametrize("case", CASES, ids=[c["file"] for c in CASES])
def test_bad_file_is_refused_by_message_and_nothing_is_written(tmp_path, case):
    source = os.path.join(CORPUS, case["file"])
    before = open(source, "rb").read()
    folder_before = sorted(os.listdir(os.path.dirname(source)))
    for command in commands(source, tmp_path):
        code, stdout, err = run("-q", *command)
        assert code == 2, (command, err)
        assert err == f"rotkey: error: {source}: {case['message']}\n", command
        assert stdout == b""
        assert os.listdir(tmp_path) == []
    assert open(source, "rb").read() == before
    assert sorted(os.listdir(os.path.dirname(source))) == folder_before


@pytest.mark.parametrize("case", CASES, ids=[c["twin"] for c in CASES])
def test_valid_twin_is_accepted(tmp_path, case):
    twin = os.path.join(CORPUS, case["twin"])
    for command in commands(twin, tmp_path):
        code, _, err = run("-q", *command)
        assert (code, err) == (0, ""), command


def test_what_the_twins_become_passes_the_validator(tmp_path):
    """Every GLB written from a twin, by convert and by resample, checked in one validator run
    (errors a glTF twin itself has are allowed, none new)."""
    outputs, inputs = {}, {}
    for n, case in enumerate(CASES):
        twin = os.path.join(CORPUS, case["twin"])
        for command in ("convert", "resample"):
            out = tmp_path / f"{n}-{command}.glb"
            extra = ["--fps", "30"] if command == "resample" else []
            code, _, err = run("-q", command, twin, "-o", out, *extra)
            assert (code, err) == (0, ""), (twin, command)
            outputs[str(out)] = twin
        if twin.endswith((".gltf", ".glb")):
            inputs[twin] = True
    reports = validate(*outputs, *inputs)
    for out, twin in outputs.items():
        assert_no_new_errors(reports[out], reports.get(twin))
