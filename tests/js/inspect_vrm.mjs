// Describe a VRM as three-vrm sees it: meta, humanoid bones with their rest world positions, and
// the rendered meshes' world bounding box and triangle count.
//
//   node tests/js/inspect_vrm.mjs MODEL.vrm
import { loadFile, vecArray, warnings, THREE } from './lib.mjs';

const gltf = await loadFile(process.argv[2]);
const vrm = gltf.userData.vrm;
vrm.scene.updateMatrixWorld(true);
const bones = {};
for (const name of Object.keys(vrm.humanoid.humanBones)) {
  bones[name] = vecArray(vrm.humanoid.getRawBoneNode(name).getWorldPosition(new THREE.Vector3()));
}
const box = new THREE.Box3();
let triangles = 0;
const meshParents = [];
vrm.scene.traverse((o) => {
  if (o.isMesh) {
    box.expandByObject(o);
    const g = o.geometry;
    triangles += (g.index ? g.index.count : g.attributes.position.count) / 3;
    meshParents.push(o.parent?.parent?.name ?? o.parent?.name);
  }
});
console.log(JSON.stringify({
  metaVersion: vrm.meta.metaVersion,
  meta: vrm.meta,
  warnings,
  bones,
  bbox: { min: vecArray(box.min), max: vecArray(box.max) },
  triangles,
  meshes: meshParents.length,
}));
