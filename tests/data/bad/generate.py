#!/usr/bin/env python3
"""Writes the hostile-input corpus beside this script: for each case a bad file, the valid twin
that differs from it only where it is bad, and in cases.json the message rotkey must give
(after "rotkey: error: FILE: "). tests/cli/test_bad_corpus.py runs every case through convert
and resample, and the fuzzers start from these files. Run it again after changing a case; the
output is deterministic."""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = []  # (bad path, twin path, message), paths relative to HERE


def emit(name, bad, twin, message):
    folder, _, file = name.partition("/")
    stem, ext = os.path.splitext(file)
    bad_path = f"{folder}/{file}"
    twin_path = f"{folder}/twins/{stem}{ext}"
    for rel, data in ((bad_path, bad), (twin_path, twin)):
        path = os.path.join(HERE, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
    CASES.append({"file": bad_path, "twin": twin_path, "message": message})


# --- JSON keyframes ----------------------------------------------------------------------------

def keyframes(**track):
    base = {"target": "Hips", "rotation": "quaternion", "times": [0, 0.5, 1],
            "values": [[0, 0, 0, 1], [0, 0.3826834, 0, 0.9238795], [0, 0.7071068, 0, 0.7071068]]}
    base.update(track)
    return json.dumps({"version": 1, "tracks": [base]}, allow_nan=True)


GOOD = keyframes()
emit("json/empty.json", "", GOOD, "line 1: the file is empty, expected a JSON object")
emit("json/not_json.json", "version: 1\ntracks: []\n", GOOD, "line 1, column 1: not valid JSON: syntax error while parsing value - invalid literal; last read: 'v'")
emit("json/top_level_array.json", "[" + GOOD + "]", GOOD, "/: expected a JSON object with \"version\" and \"tracks\", got an array")
emit("json/top_level_number.json", "1", GOOD, "/: expected a JSON object with \"version\" and \"tracks\", got a number")
emit("json/tracks_not_array.json", json.dumps({"version": 1, "tracks": {"target": "Hips"}}), GOOD, "/tracks: tracks must be an array, got an object")
emit("json/track_not_object.json", json.dumps({"version": 1, "tracks": [[0, 1]]}), GOOD, "/tracks/0: a track must be an object, got an array")
emit("json/times_decrease.json", keyframes(times=[0, 1, 0.5]), GOOD, "/tracks/0/times/2: times must increase strictly: 0.5 follows 1")
emit("json/time_negative.json", keyframes(times=[-1, 0.5, 1]), GOOD, "/tracks/0/times/0: time -1 is negative")
emit("json/time_nan.json", keyframes(times=[0, float("nan"), 1]), GOOD, "line 1, column 85: not valid JSON: syntax error while parsing value - invalid literal; last read: '0, N'")
emit("json/time_infinite.json", keyframes(times=[0, 0.5, float("inf")]), GOOD, "line 1, column 90: not valid JSON: syntax error while parsing value - invalid literal; last read: '0.5, I'")
emit("json/time_huge.json", keyframes(times=[0, 0.5, 1e400]).replace("Infinity", "1e400"), GOOD, "line 1, column 90: not valid JSON: number overflow parsing '1e400'")
emit("json/time_not_number.json", keyframes(times=[0, "0.5", 1]), GOOD, "/tracks/0/times/1: time must be a number, got a string")
emit("json/count_mismatch.json", keyframes(times=[0, 0.5]), GOOD, "/tracks/0/values: has 3 values for 2 times")
emit("json/zero_quaternion.json", keyframes(values=[[0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 1]]), GOOD, "/tracks/0/values/1: quaternion has zero length")
emit("json/short_quaternion.json", keyframes(values=[[0, 0, 0, 1], [0, 0, 1], [0, 0, 0, 1]]), GOOD, "/tracks/0/values/1: quaternion must have 4 numbers, got 3")
emit("json/value_not_number.json", keyframes(values=[[0, 0, 0, 1], [0, "y", 0, 1], [0, 0, 0, 1]]), GOOD, "/tracks/0/values/1/1: expected a number, got a string")
emit("json/value_null.json", keyframes(values=[[0, 0, 0, 1], None, [0, 0, 0, 1]]), GOOD, "/tracks/0/values/1: quaternion must be an array of 4 numbers, got null")
emit("json/unknown_representation.json", keyframes(rotation="spin"), GOOD, "/tracks/0/rotation: unknown rotation \"spin\" (use quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector)")
EULER = keyframes(rotation="euler", order="ZXY", unit="deg", values=[[0, 0, 0], [0, 45, 0], [0, 90, 0]])
emit("json/unknown_order.json", keyframes(rotation="euler", order="ZXQ", unit="deg", values=[[0, 0, 0], [0, 45, 0], [0, 90, 0]]), EULER, "/tracks/0/order: unknown axis order \"ZXQ\" (use one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)")
emit("json/unknown_unit.json", keyframes(rotation="euler", order="ZXY", unit="grad", values=[[0, 0, 0], [0, 45, 0], [0, 90, 0]]), EULER, "/tracks/0/unit: unknown unit \"grad\" (use deg or rad)")
IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
QUARTER_Z = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
MATRIX = keyframes(rotation="matrix", values=[IDENTITY, QUARTER_Z, IDENTITY])
emit("json/reflection_matrix.json", keyframes(rotation="matrix", values=[IDENTITY, [[0, -1, 0], [1, 0, 0], [0, 0, -1]], IDENTITY]), MATRIX, "/tracks/0/values/1: matrix has determinant -1 <= 0 (a reflection or a singular matrix), not a rotation")
emit("json/shear_matrix.json", keyframes(rotation="matrix", values=[IDENTITY, [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]], IDENTITY]), MATRIX, "/tracks/0/values/1: matrix is not orthonormal: max |MᵀM - I| is 0.5 (limit 0.01)")
emit("json/singular_matrix.json", keyframes(rotation="matrix", values=[IDENTITY, [[1, 0, 0], [0, 1, 0], [0, 0, 0]], IDENTITY]), MATRIX, "/tracks/0/values/1: matrix has determinant 0 <= 0 (a reflection or a singular matrix), not a rotation")
emit("json/matrix_wrong_shape.json", keyframes(rotation="matrix", values=[IDENTITY, [[1, 0], [0, 1]], IDENTITY]), MATRIX, "/tracks/0/values/1: matrix must have 3 or 4 rows, got 2")
AXIS_ANGLE = keyframes(rotation="axis-angle", values=[[0, 0, 1, 0], [0, 0, 1, 0.5], [0, 0, 0, 0]])
emit("json/zero_axis_nonzero_angle.json", keyframes(rotation="axis-angle", values=[[0, 0, 1, 0], [0, 0, 1, 0.5], [0, 0, 0, 0.5]]), AXIS_ANGLE, "/tracks/0/values/2: axis-angle has a zero axis with a non-zero angle")
emit("json/axis_angle_short.json", keyframes(rotation="axis-angle", values=[[0, 0, 1, 0], [0, 0, 1], [0, 0, 1, 0]]), AXIS_ANGLE, "/tracks/0/values/1: axis-angle must have 4 numbers, got 3")
emit("json/unknown_interpolation.json", keyframes(interpolation="cubic"), GOOD, "/tracks/0/interpolation: unknown interpolation \"cubic\" (use step, linear, slerp, bezier, squad, nlerp, cubicspline or euler-curves)")


def curves(segments="cubic", tangent=(0.1, 0, 0.1, 20)):
    """An euler-curves track: three angle curves with keys of their own (as FBX keys them)."""
    return json.dumps({"version": 1, "tracks": [{
        "target": "Hips", "rotation": "fixed", "order": "ZXY", "unit": "deg", "interpolation": "euler-curves",
        "curves": [{"times": [0, 0.5, 1], "values": [0, 45, 10], "segments": segments, "tangents": [list(tangent)] * 3},
                   {"times": [0.25], "values": [5], "segments": "constant"},
                   {"times": [0, 1], "values": [0, 90], "segments": ["linear", "linear"]}]}]})


CURVES = curves()
emit("json/curve_segment_unknown.json", curves(segments=["cubic", "bezier", "linear"]), CURVES, "/tracks/0/curves/0/segments/1: a segment is constant, constant-next, linear or cubic, got \"bezier\"")
emit("json/curve_tangent_backwards.json", curves(tangent=(-0.1, 0, 0.1, 20)), CURVES, "/tracks/0/curves/0/tangents/0: a tangent's time offset must be >= 0 (in dt, out dt), got -0.1")
emit("json/wrong_version.json", GOOD.replace('"version": 1', '"version": 7'), GOOD, "/version: unsupported version 7 (this reader understands version 1)")
emit("json/deep_nesting.json", '{"version": 1, "tracks": ' + "[" * 200000 + "]" * 200000 + "}", GOOD, "line 1, column 89: JSON nested deeper than 64 levels")
emit("json/duplicate_key.json", GOOD[:-1] + ', "tracks": []}', GOOD, "/tracks: the key \"tracks\" is given twice (line 1, column 16 and line 1, column 182): JSON keys must be unique")
emit("json/syntax_error.json", GOOD[:-20], GOOD, "line 1, column 161: not valid JSON: syntax error while parsing array - unexpected end of input; expected ']'")

# --- BVH ---------------------------------------------------------------------------------------

BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Chest
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 10 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.033333
0 90 0 0 0 0 0 0 0
1 91 0 10 20 30 5 0 0
"""
emit("bvh/truncated.bvh", BVH[:BVH.rindex(" 5 0 0")], BVH, "line 20: frame 1 has 6 numbers, the hierarchy has 9 channels")
emit("bvh/truncated_hierarchy.bvh", BVH[:BVH.index("  JOINT")], BVH, "line 6: unbalanced braces: joint \"Hips\" opened on line 2 is never closed")
emit("bvh/unknown_channel.bvh", BVH.replace("Zrotation Xrotation Yrotation\n    End", "Zrotation Wrotation Yrotation\n    End"), BVH, "line 9: unknown channel \"Wrotation\" (use Xposition Yposition Zposition Xrotation Yrotation Zrotation)")
emit("bvh/channel_count.bvh", BVH.replace("CHANNELS 3", "CHANNELS 4"), BVH, "line 10: unknown channel \"End\" (use Xposition Yposition Zposition Xrotation Yrotation Zrotation)")
emit("bvh/non_numeric.bvh", BVH.replace("10 20 30", "10 twenty 30"), BVH, "line 20: \"twenty\" is not a number")
emit("bvh/non_finite.bvh", BVH.replace("10 20 30", "10 1e999 30"), BVH, "line 20: \"1e999\" is not a number")
emit("bvh/negative_frames.bvh", BVH.replace("Frames: 2", "Frames: -2"), BVH, "line 17: Frames: -2 is not a frame count")
emit("bvh/zero_frame_time.bvh", BVH.replace("Frame Time: 0.033333", "Frame Time: 0"), BVH, "line 18: Frame Time must be a positive number of seconds, got \"0\"")
emit("bvh/no_motion.bvh", BVH[:BVH.index("MOTION")], BVH, "line 16: no MOTION section")
emit("bvh/unbalanced_braces.bvh", BVH.replace("  }\n}\nMOTION", "  }\nMOTION"), BVH, "line 15: unbalanced braces: MOTION inside joint \"Hips\" (opened on line 2)")
emit("bvh/extra_brace.bvh", BVH.replace("}\nMOTION", "}\n}\nMOTION"), BVH, "line 16: expected MOTION or ROOT, got \"}\"")
# A Latin-1 file from an older tool: its é is one byte, which UTF-8 never has alone.
emit("bvh/latin1_name.bvh", BVH.replace("JOINT Chest", "JOINT Ch\xe9st").encode("latin-1"), BVH,
     "line 6: joint name \"Ch\\xE9st\" is not UTF-8, which glTF and JSON need (re-encode the file, e.g. iconv -f latin1 -t utf-8)")
emit("bvh/duplicate_joint.bvh", BVH.replace("JOINT Chest", "JOINT Hips"), BVH,
     "line 6: joint name \"Hips\" is used again (first on line 2); tracks name their joint")
emit("bvh/empty.bvh", "", BVH, "line 1: expected HIERARCHY at the start of a BVH file, got the end of the file")
emit("bvh/binary.bvh", bytes(range(256)), BVH, "line 1: expected HIERARCHY at the start of a BVH file, got \"\u0000\u0001\u0002\u0003\u0004\u0005\u0006\u0007\b\"")

# --- glTF and GLB ------------------------------------------------------------------------------

def floats(values):
    return struct.pack("<%df" % len(values), *values)


TIMES = [0.0, 0.5, 1.0]
ROTATIONS = [0, 0, 0, 1, 0, 0.3826834, 0, 0.9238795, 0, 0.7071068, 0, 0.7071068]
BINARY = floats(TIMES) + floats(ROTATIONS)


def asset(uri=None):
    document = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "Hips"}],
        "buffers": [{"byteLength": len(BINARY)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 48}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0.0], "max": [1.0]},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"}],
        "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}]}]}
    if uri is not None:
        document["buffers"][0]["uri"] = uri
    return document


EMBEDDED = "data:application/octet-stream;base64," + base64.b64encode(BINARY).decode()


def gltf(change=None, uri=EMBEDDED):
    document = asset(uri)
    if change:
        change(document)
    return json.dumps(document, indent=1)


def glb(document, binary=BINARY):
    json_bytes = json.dumps(document).encode()
    json_bytes += b" " * (-len(json_bytes) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


GLTF = gltf()
sampler = lambda d: d["animations"][0]["samplers"][0]
emit("gltf/huge_count.gltf", gltf(lambda d: d["accessors"][1].update(count=4000000000)), GLTF, "animations[0].samplers[0].output: accessor 1 claims 4000000000 elements, more than rotkey reads (268435456 numbers)")
emit("gltf/huge_count_small.gltf", gltf(lambda d: d["accessors"][1].update(count=100000)), GLTF, "animations[0].samplers[0].output: accessor 1 needs 1600000 bytes of bufferView 1, which has 48")
emit("gltf/view_past_buffer.gltf", gltf(lambda d: d["bufferViews"][1].update(byteLength=4096)), GLTF, "animations[0].samplers[0].output: bufferView 1 (bytes 12 to 4108) runs past the end of buffer 0 (60 bytes)")
emit("gltf/accessor_offset_past_view.gltf", gltf(lambda d: d["accessors"][1].update(byteOffset=16)), GLTF, "animations[0].samplers[0].output: accessor 1 needs 64 bytes of bufferView 1, which has 48")
emit("gltf/wrong_component_type.gltf", gltf(lambda d: d["accessors"][0].update(componentType=5125)), GLTF, "animations[0].samplers[0].input: accessor 0 has component type UNSIGNED_INT, expected FLOAT")
emit("gltf/unknown_component_type.gltf", gltf(lambda d: d["accessors"][1].update(componentType=1234)), GLTF, "accessors[1].componentType: unknown component type 1234 (glTF has 5120 BYTE to 5126 FLOAT, without 5124)")
emit("gltf/unknown_type.gltf", gltf(lambda d: d["accessors"][1].update(type="VEC5")), GLTF, "accessors[1].type: unknown accessor type \"VEC5\" (glTF has SCALAR, VEC2-4, MAT2-4)")
emit("gltf/count_negative.gltf", gltf(lambda d: d["accessors"][0].update(count=-3)), GLTF, "accessors[0].count: must be a whole number, got -3")
emit("gltf/wrong_type.gltf", gltf(lambda d: d["accessors"][1].update(type="VEC3")), GLTF, "animations[0].samplers[0].output: accessor 1 has type VEC3, expected VEC4")
emit("gltf/missing_sampler.gltf", gltf(lambda d: d["animations"][0]["channels"][0].update(sampler=3)), GLTF, "animations[0].channels[0].sampler: sampler 3 does not exist (the animation has 1)")
emit("gltf/missing_node.gltf", gltf(lambda d: d["animations"][0]["channels"][0]["target"].update(node=4)), GLTF, "animations[0].channels[0].target.node: node 4 does not exist (the asset has 1)")
emit("gltf/missing_accessor.gltf", gltf(lambda d: sampler(d).update(input=9)), GLTF, "animations[0].samplers[0].input: accessor index 9 does not exist (the asset has 2)")
emit("gltf/missing_buffer_view.gltf", gltf(lambda d: d["accessors"][1].update(bufferView=7)), GLTF, "animations[0].samplers[0].output: accessor 1 names bufferView 7, which does not exist")
emit("gltf/missing_buffer.gltf", gltf(lambda d: d["bufferViews"][1].update(buffer=2)), GLTF, "animations[0].samplers[0].output: bufferView 1 has no valid buffer index")
emit("gltf/cubicspline_not_3x.gltf", gltf(lambda d: sampler(d).update(interpolation="CUBICSPLINE")), GLTF, "animations[0].samplers[0].output: accessor has 3 elements, input has 3 keys (CUBICSPLINE needs 3 per key)")
emit("gltf/unknown_interpolation.gltf", gltf(lambda d: sampler(d).update(interpolation="BEZIER")), GLTF, "animations[0].samplers[0].interpolation: unknown interpolation \"BEZIER\" (glTF has LINEAR, STEP and CUBICSPLINE)")
emit("gltf/bad_base64.gltf", gltf(uri="data:application/octet-stream;base64,AAAA@@@@" + EMBEDDED[45:]), GLTF, "buffers[0].uri: data: URI is not valid base64 (character 4 of the data is '@')")
emit("gltf/short_data_uri.gltf", gltf(uri=EMBEDDED[:60]), GLTF, "buffers[0].uri: holds 17 bytes, byteLength says 60")
emit("gltf/absolute_uri.gltf", gltf(uri="/etc/passwd"), gltf(uri="buffer.bin"), "buffers[0].uri: URI \"/etc/passwd\" is an absolute path, outside the input's folder (use --allow-outside-paths to read it)")
emit("gltf/escaping_uri.gltf", gltf(uri="../../../../etc/passwd"), gltf(uri="buffer.bin"), "buffers[0].uri: URI \"../../../../etc/passwd\" leaves the input's folder (use --allow-outside-paths to read it)")
emit("gltf/missing_file_uri.gltf", gltf(uri="nowhere.bin"), gltf(uri="buffer.bin"), "buffers[0].uri: cannot open \"nowhere.bin\": No such file or directory")
emit("gltf/time_nan.gltf", gltf(uri="data:application/octet-stream;base64," + base64.b64encode(floats([0.0, math.nan, 1.0]) + floats(ROTATIONS)).decode()), GLTF, "animations[0].samplers[0].input: time 1 is nan (times must be finite and >= 0)")
emit("gltf/data_uri_longer.gltf", gltf(uri="data:application/octet-stream;base64," + base64.b64encode(BINARY + bytes(8)).decode()), GLTF, "buffers[0].uri: holds 68 bytes, byteLength says 60")
emit("gltf/data_uri_not_base64.gltf", gltf(uri="data:application/octet-stream," + "A" * 80), GLTF, "buffers[0].uri: data: URI \"data:application/octet-stream,\" is not one rotkey reads (data:application/octet-stream;base64, or data:application/gltf-buffer;base64,)")
emit("gltf/byte_length_negative.gltf", gltf(lambda d: d["buffers"][0].update(byteLength=-60)), GLTF, "buffers[0].byteLength: must be a whole number of bytes, got -60")
emit("gltf/node_name_number.gltf", gltf(lambda d: d["nodes"][0].update(name=5)), GLTF, "nodes[0].name: must be a string, got 5")
emit("gltf/node_own_child.gltf", gltf(lambda d: d["nodes"][0].update(children=[0])), GLTF, "nodes[0].children: node 0 is its own child")
emit("gltf/node_scale_two_numbers.gltf", gltf(lambda d: d["nodes"][0].update(scale=[1, 1])), GLTF, "nodes[0].scale: must be an array of 3 numbers")
emit("gltf/interpolation_null.gltf", gltf(lambda d: sampler(d).update(interpolation=None)), GLTF, "animations[0].samplers[0].interpolation: must be a string, got null")
emit("gltf/not_an_object.gltf", "[]", GLTF, "/: not a glTF asset (the JSON is an array, not an object)")
emit("gltf/a_number.gltf", "42", GLTF, "/: not a glTF asset (the JSON is a number, not an object)")
# A GLB is known by its bytes, whatever its name says.
emit("gltf/glb_named_gltf.gltf", "glTF\x02\x00\x00\x00", GLTF, "GLB header: file has 8 bytes, a GLB header needs 12")
# nlohmann's parser takes a NUL for the end of the text: what follows was never read (a fuzzer
# found the duplicate-key check reading it, and throwing).
emit("json/nul_byte.json", '{"version": 1, "tracks": []}\x00{"a\\u0041": 1, "a\\u0041": 2}', '{"version": 1, "tracks": []}',
     "line 1, column 29: not valid JSON: a NUL byte (JSON text holds none; a parser would stop reading here)")
emit("json/glb_named_json.json", "glTF\x02\x00\x00\x00", GOOD, "this is a GLB, not keyframe JSON: name it .glb or pass --from glb")
emit("gltf/duplicate_key.gltf", GLTF[:-2] + ',\n "animations": []\n}', GLTF, "/animations: the key \"animations\" is given twice (line 56, column 2 and line 76, column 2): JSON keys must be unique")
with open(os.path.join(HERE, "gltf", "twins", "buffer.bin"), "wb") as f:
    f.write(BINARY)

GLB = glb(asset())
emit("glb/wrong_magic.glb", b"glTX" + GLB[4:], GLB, "GLB header: wrong magic (not a binary glTF file)")
emit("glb/lying_total_length.glb", GLB[:8] + struct.pack("<I", len(GLB) + 100) + GLB[12:], GLB, "GLB header: declares 784 bytes, the file has 684")
emit("glb/lying_chunk_length.glb", GLB[:12] + struct.pack("<I", 100000) + GLB[16:], GLB, "GLB chunk 0: declares 100000 bytes, only 664 remain")
emit("glb/truncated.glb", GLB[:len(GLB) - 20], GLB, "GLB header: declares 684 bytes, the file has 664")
emit("glb/truncated_header.glb", GLB[:10], GLB, "GLB header: file has 10 bytes, a GLB header needs 12")
emit("glb/version_1.glb", GLB[:4] + struct.pack("<I", 1) + GLB[8:], GLB, "GLB header: unsupported GLB version 1 (rotkey reads glTF 2.0)")
emit("glb/bin_shorter_than_buffer.glb", glb(dict(asset(), buffers=[{"byteLength": len(BINARY) + 64}])), GLB, "glTF: Invalid `byteLength'. Must be equal or less than binary size: `byteLength' = 124, binary size = 60")
emit("glb/no_json_chunk.glb", struct.pack("<III", 0x46546C67, 2, 20) + struct.pack("<II", 0, 0x004E4942), GLB, "GLB chunk 0: the first chunk must be JSON")

# EXT_meshopt_compression, as gltfpack -cc writes it: the three rotations with the QUATERNION
# filter at 16 bits, then the vertex codec. Made once by npm meshoptimizer 0.18.1's encoder
# (encodeFilterQuat(q, 3, 8, 16), then encodeVertexBuffer(filtered, 3, 8)).
MESHOPT_ROTATIONS = bytes.fromhex("a00000013c0000008a8b013c0000008a740000010c0000000300000000000000000000000000000000000000000000000000000000000000ff7f")
MESHOPT_BINARY = floats(TIMES) + MESHOPT_ROTATIONS


def meshopt_asset(**compression):
    document = asset()
    document["extensionsUsed"] = ["EXT_meshopt_compression"]
    document["extensionsRequired"] = ["EXT_meshopt_compression"]
    document["buffers"] = [{"byteLength": len(MESHOPT_BINARY) + (-len(MESHOPT_BINARY) % 4)},
                           {"byteLength": 24, "extensions": {"EXT_meshopt_compression": {"fallback": True}}}]
    ext = {"buffer": 0, "byteOffset": 12, "byteLength": len(MESHOPT_ROTATIONS), "byteStride": 8, "mode": "ATTRIBUTES",
           "filter": "QUATERNION", "count": 3}
    ext.update(compression)
    document["bufferViews"][1] = {"buffer": 1, "byteOffset": 0, "byteLength": 24, "byteStride": 8,
                                  "extensions": {"EXT_meshopt_compression": ext}}
    document["accessors"][1].update(componentType=5122, normalized=True)
    return document


MESHOPT_GLB = glb(meshopt_asset(), MESHOPT_BINARY)
MESHOPT_WHERE = "bufferViews[1].extensions.EXT_meshopt_compression: "
corrupt = bytearray(MESHOPT_BINARY)
corrupt[12] = 0x00  # the codec's header byte
emit("glb/meshopt_corrupt_stream.glb", glb(meshopt_asset(), bytes(corrupt)), MESHOPT_GLB, MESHOPT_WHERE + "the compressed data does not decode (meshoptimizer error -1)")
newer = bytearray(MESHOPT_BINARY)
newer[12] = 0xA1  # version 1 of the vertex codec, as gltfpack 1.x writes for KHR_meshopt_compression
emit("glb/meshopt_codec_version_1.glb", glb(meshopt_asset(), bytes(newer)), MESHOPT_GLB,
     MESHOPT_WHERE + "the data is in version 1 of meshoptimizer's vertex codec; this rotkey decodes version 0 (meshoptimizer 0.18, Debian 12's): "
     "write it with gltfpack -cc and EXT_meshopt_compression")
emit("glb/meshopt_truncated_stream.glb", glb(meshopt_asset(byteLength=30), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "the compressed data does not decode (meshoptimizer error -2)")
emit("glb/meshopt_filter_for_indices.glb", glb(meshopt_asset(mode="TRIANGLES"), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "filter QUATERNION is only for mode ATTRIBUTES")
emit("glb/meshopt_filter_stride.glb", glb(meshopt_asset(byteStride=12, count=2), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "filter QUATERNION does not allow byteStride 12")
emit("glb/meshopt_count_lie.glb", glb(meshopt_asset(count=300), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "count 300 of byteStride 8 does not fit the view's 24 bytes")
emit("glb/meshopt_past_buffer.glb", glb(meshopt_asset(byteOffset=4000), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "the compressed bytes run past the end of buffer 0")
emit("glb/meshopt_unknown_mode.glb", glb(meshopt_asset(mode="POINTS", filter="NONE"), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "unknown mode \"POINTS\" (use ATTRIBUTES, TRIANGLES or INDICES)")
emit("glb/meshopt_unknown_filter.glb", glb(meshopt_asset(filter="COLOR"), MESHOPT_BINARY), MESHOPT_GLB, MESHOPT_WHERE + "unknown filter COLOR")
emit("glb/meshopt_huge_fallback.glb", glb(dict(meshopt_asset(), buffers=[{"byteLength": 72}, {"byteLength": 2 ** 40, "extensions": {"EXT_meshopt_compression": {"fallback": True}}}]), MESHOPT_BINARY), MESHOPT_GLB,
     "buffers[1]: meshopt fallback buffers add up to more than the 4096 MiB rotkey decodes (ROTKEY_MAX_BUFFER_MIB)")

with open(os.path.join(HERE, "cases.json"), "w") as f:
    json.dump(CASES, f, indent=1)
    f.write("\n")
