// Test-only referee: plays every animation of a GLB with three.js (GLTFLoader, with npm
// meshoptimizer's MeshoptDecoder for EXT_meshopt_compression, and AnimationMixer) in node, and
// prints each animated node's quaternion (x, y, z, w) at the given times as JSON:
//   node three_play.mjs IN.glb T0,T1,...  ->  {"ANIMATION": {"NODE": [[x, y, z, w], ...]}}
// Images are left out before loading (node has no image decoder); nothing animated depends on them.
import fs from "fs";
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import meshopt from "meshoptimizer";

const [input, at] = process.argv.slice(2);
const times = at.split(",").map(Number);
const bytes = new Uint8Array(fs.readFileSync(input));
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
const jsonLength = view.getUint32(12, true);
const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
for (const key of ["images", "textures", "samplers"]) delete json[key];
for (const material of json.materials || []) {
  for (const slot of ["normalTexture", "occlusionTexture", "emissiveTexture"]) delete material[slot];
  if (material.pbrMetallicRoughness) {
    delete material.pbrMetallicRoughness.baseColorTexture;
    delete material.pbrMetallicRoughness.metallicRoughnessTexture;
  }
}
// The GLB again, with the edited JSON chunk (padded with spaces) and the same BIN chunk.
const text = new TextEncoder().encode(JSON.stringify(json));
const padded = new Uint8Array((text.length + 3) & ~3).fill(0x20);
padded.set(text);
const rest = bytes.subarray(20 + jsonLength);
const glb = new Uint8Array(20 + padded.length + rest.length);
const out = new DataView(glb.buffer);
glb.set(bytes.subarray(0, 12));
out.setUint32(8, glb.length, true);
out.setUint32(12, padded.length, true);
out.setUint32(16, 0x4e4f534a, true);
glb.set(padded, 20);
glb.set(rest, 20 + padded.length);

await meshopt.MeshoptDecoder.ready;
const loader = new GLTFLoader();
loader.setMeshoptDecoder(meshopt.MeshoptDecoder);
loader.parse(glb.buffer, "", (gltf) => {
  const result = {};
  gltf.animations.forEach((clip, a) => {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    // Played once and held at its end, as glTF holds the last key.
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce);
    action.clampWhenFinished = true;
    action.play();
    const nodes = {};
    for (const track of clip.tracks) {
      if (track.name.endsWith(".quaternion")) nodes[track.name.slice(0, -".quaternion".length)] = [];
    }
    for (const t of times) {
      mixer.setTime(t);
      for (const name of Object.keys(nodes)) {
        const q = gltf.scene.getObjectByName(name).quaternion;
        nodes[name].push([q.x, q.y, q.z, q.w]);
      }
    }
    result[clip.name || `animation_${a}`] = nodes;
  });
  process.stdout.write(JSON.stringify(result));
}, (error) => {
  process.stderr.write(String(error && error.stack ? error.stack : error) + "\n");
  process.exit(1);
});
