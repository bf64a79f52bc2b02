// Test-only referee: three.js's own Euler -> quaternion (Quaternion.setFromEuler), in node:
//   node three_euler.mjs '[[x, y, z, "XYZ"], ...]'  ->  [[qx, qy, qz, qw], ...]   (radians)
import * as THREE from "three";

const eulers = JSON.parse(process.argv[2]);
const out = eulers.map(([x, y, z, order]) => {
  const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
  return [q.x, q.y, q.z, q.w];
});
console.log(JSON.stringify(out));
