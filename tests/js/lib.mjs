// Shared Node harness for posebridge's interop tests: load VRM / VRMA files with three.js's
// GLTFLoader and pixiv's three-vrm plugins, with no DOM. Everything the tests compare comes out as
// JSON on stdout; warnings printed by the libraries are captured and reported, never hidden.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';
import { VRMAnimationLoaderPlugin } from '@pixiv/three-vrm-animation';
import { GLTFAnimationPointerExtension } from '@needle-tools/three-animation-pointer';

// GLTFLoader reads `self.URL` for embedded images; Node has URL on globalThis.
globalThis.self ??= globalThis;

/** console.warn / console.error calls made by three, three-vrm and three-vrm-animation. */
export const warnings = [];
for (const level of ['warn', 'error']) {
  console[level] = (...args) => warnings.push(`${level}: ${args.map(String).join(' ')}`);
}

// Textures need an image decoder (createImageBitmap / <img>), which Node lacks. The geometry and
// the skeleton are what the tests read, so every texture becomes an empty one.
class NoTextures {
  constructor(parser) { this.parser = parser; this.name = 'posebridge_no_textures'; }
  loadTexture() { return Promise.resolve(new THREE.Texture()); }
}

// animationPointer: also play KHR_animation_pointer channels (material colors), with Needle's
// GLTFLoader plugin that three.js's docs name for it (it takes over loadAnimation, so only the
// baked-.vrm reader asks for it).
function loader({ animationPointer = false } = {}) {
  const l = new GLTFLoader();
  l.register((parser) => new NoTextures(parser));
  if (animationPointer) l.register((parser) => new GLTFAnimationPointerExtension(parser));
  l.register((parser) => new VRMLoaderPlugin(parser, { autoUpdateHumanBones: true }));
  l.register((parser) => new VRMAnimationLoaderPlugin(parser));
  return l;
}

/** Parse a .glb/.vrm/.vrma file → three's gltf result (with userData.vrm / vrmAnimations);
 * options.animationPointer: see loader(). */
export async function loadFile(path, options = {}) {
  const buf = readFileSync(path);
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
  return new Promise((resolve, reject) => loader(options).parse(ab, '', resolve, reject));
}

export const round = (v, n = 7) => Number(v.toFixed(n));
export const quatArray = (q) => [q.x, q.y, q.z, q.w].map((v) => round(v));
export const vecArray = (p) => [p.x, p.y, p.z].map((v) => round(v));

/** Parse `--key value` pairs; values that look like JSON are parsed. */
export function parseArgs(argv) {
  const out = { _: [] };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i].startsWith('--')) {
      const v = argv[++i];
      try { out[argv[i - 1].slice(2)] = JSON.parse(v); } catch { out[argv[i - 1].slice(2)] = v; }
    } else out._.push(argv[i]);
  }
  return out;
}

export { THREE };
