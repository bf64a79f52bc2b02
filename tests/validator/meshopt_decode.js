// Test-only referee: decodes every EXT_meshopt_compression / KHR_meshopt_compression bufferView
// of a GLB with meshoptimizer's own JavaScript decoder (npm meshoptimizer) and writes the asset
// uncompressed as a .gltf with its buffers embedded: each fallback buffer filled with what its
// views decode to, the views plain, the extension no longer used.
//   node meshopt_decode.js IN.glb OUT.gltf
const fs = require("fs");
const { MeshoptDecoder } = require("meshoptimizer");

function parseGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  let bin = null;
  const next = 20 + jsonLength;
  if (next + 8 <= bytes.length) bin = bytes.subarray(next + 8, next + 8 + view.getUint32(next, true));
  return { json, bin };
}

async function main() {
  const [input, output] = process.argv.slice(2);
  await MeshoptDecoder.ready;
  const { json, bin } = parseGlb(new Uint8Array(fs.readFileSync(input)));
  const names = ["EXT_meshopt_compression", "KHR_meshopt_compression"];
  const data = json.buffers.map((buffer, n) => {
    if (buffer.uri === undefined && n === 0) return bin;
    const fallback = names.some((name) => buffer.extensions && buffer.extensions[name] && buffer.extensions[name].fallback);
    if (fallback && buffer.uri === undefined) return new Uint8Array(buffer.byteLength);
    throw new Error("buffer " + n + " is neither the BIN chunk nor a fallback");
  });
  for (const view of json.bufferViews || []) {
    const name = names.find((n) => view.extensions && view.extensions[n]);
    if (!name) continue;
    const ext = view.extensions[name];
    const source = data[ext.buffer].subarray(ext.byteOffset || 0, (ext.byteOffset || 0) + ext.byteLength);
    const target = data[view.buffer].subarray(view.byteOffset || 0, (view.byteOffset || 0) + ext.count * ext.byteStride);
    MeshoptDecoder.decodeGltfBuffer(target, ext.count, ext.byteStride, source, ext.mode, ext.filter || "NONE");
    delete view.extensions[name];
    if (Object.keys(view.extensions).length === 0) delete view.extensions;
  }
  json.buffers.forEach((buffer, n) => {
    delete buffer.extensions;
    buffer.uri = "data:application/octet-stream;base64," + Buffer.from(data[n]).toString("base64");
  });
  for (const list of ["extensionsUsed", "extensionsRequired"]) {
    if (!json[list]) continue;
    json[list] = json[list].filter((n) => !names.includes(n));
    if (json[list].length === 0) delete json[list];
  }
  fs.writeFileSync(output, JSON.stringify(json));
}

main().catch((e) => {
  console.error(e.toString());
  process.exit(1);
});
