// Load a .vrm with a baked animation in three-vrm, play that animation on the raw bone nodes and
// read the normalized bone rotations back.
//
//   node tests/js/sample_baked.mjs BAKED.vrm --times '[0, 0.5, ...]' [--animation posebridge]
//
// normalized = P · raw · R⁻¹ · P⁻¹ with P = the raw node's parent's rest world rotation and R its
// rest local rotation, both read from three's scene graph before playing: the inverse of three-vrm's
// VRMHumanoidRig.update(). Rotations and positions are in the model's own glTF space (VRM 0.x: −Z
// facing). Prints JSON: {metaVersion, warnings, animations, bones: {name: [[x,y,z,w]...]},
// hipsWorld: [[x,y,z]...], morphs: {mesh name: [[influence per morph target] per time]},
// colors: {glTF material index: {baseColor: [[r,g,b,opacity]...], emissive: [[r,g,b] | null...],
// map: [[repeat u, v, offset u, v] | null...] (the base color texture's transform)}}}.
// KHR_animation_pointer channels (material colors) play through Needle's plugin (lib.mjs).
import { loadFile, parseArgs, quatArray, vecArray, warnings, THREE } from './lib.mjs';

const args = parseArgs(process.argv.slice(2));
const gltf = await loadFile(args._[0], { animationPointer: true });
const vrm = gltf.userData.vrm;
const loadWarnings = warnings.splice(0);
const want = args.animation ?? 'posebridge';
const clip = gltf.animations.find((a) => a.name === want);
if (!vrm || !clip) {
  console.log(JSON.stringify({
    error: `no VRM or no animation named ${want}`, warnings: loadWarnings, animations: gltf.animations.map((a) => a.name),
  }));
  process.exit(0);
}
vrm.scene.updateMatrixWorld(true);
const names = Object.keys(vrm.humanoid.humanBones);
const rest = {};
for (const n of names) {
  const node = vrm.humanoid.getRawBoneNode(n);
  const P = new THREE.Quaternion();
  node.parent.getWorldQuaternion(P);
  rest[n] = { node, P, R: node.quaternion.clone() };
}
const mixer = new THREE.AnimationMixer(vrm.scene);
// Play once and hold the end: with the default LoopRepeat, t = duration would wrap to the start.
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce);
action.clampWhenFinished = true;
action.play();
const bones = Object.fromEntries(names.map((n) => [n, []]));
const hipsWorld = [];
const morphMeshes = [];
vrm.scene.traverse((o) => { if (o.isMesh && o.morphTargetInfluences) morphMeshes.push(o); });
const morphs = Object.fromEntries(morphMeshes.map((o) => [o.name, []]));
// Material colors by glTF material index (three's linear working space, as the file stores them).
const materials = new Map();
vrm.scene.traverse((o) => {
  for (const m of [o.material].flat()) {
    const i = m && gltf.parser.associations.get(m)?.materials;
    if (i !== undefined && !materials.has(i)) materials.set(i, m);
  }
});
const colors = Object.fromEntries([...materials.keys()].map((i) => [i, { baseColor: [], emissive: [], map: [] }]));
const q = new THREE.Quaternion();
const p = new THREE.Vector3();
for (const t of args.times ?? [0]) {
  mixer.setTime(t);
  vrm.scene.updateMatrixWorld(true);
  for (const n of names) {
    const { node, P, R } = rest[n];
    q.copy(P).multiply(node.quaternion).multiply(R.clone().invert()).multiply(P.clone().invert());
    bones[n].push(quatArray(q));
  }
  rest.hips.node.getWorldPosition(p);
  hipsWorld.push(vecArray(p));
  for (const o of morphMeshes) morphs[o.name].push(Array.from(o.morphTargetInfluences, (v) => Number(v.toFixed(7))));
  for (const [i, m] of materials) {
    colors[i].baseColor.push([m.color.r, m.color.g, m.color.b, m.opacity].map((v) => Number(v.toFixed(7))));
    colors[i].emissive.push(m.emissive ? [m.emissive.r, m.emissive.g, m.emissive.b].map((v) => Number(v.toFixed(7))) : null);
    colors[i].map.push(m.map ? [m.map.repeat.x, m.map.repeat.y, m.map.offset.x, m.map.offset.y].map((v) => Number(v.toFixed(7))) : null);
  }
}
console.log(JSON.stringify({
  metaVersion: vrm.meta.metaVersion,
  warnings: loadWarnings,
  animations: gltf.animations.map((a) => a.name),
  duration: clip.duration,
  bones,
  hipsWorld,
  morphs,
  colors,
}));
