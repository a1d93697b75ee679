// Run the Khronos glTF validator (npm gltf-validator, Node API validateBytes) on files.
//
//   node tests/js/validate.mjs FILE...
//
// Prints one JSON object: {FILE: {errors, warnings, infos, hints, messages: [{code, severity,
// message, pointer}]}}. Severity 0 = error, 1 = warning, 2 = info, 3 = hint.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import validator from 'gltf-validator';

const out = {};
for (const path of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), {
    uri: basename(path),
    maxIssues: 200,
  });
  const i = report.issues;
  out[path] = {
    errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, hints: i.numHints,
    messages: i.messages.map(({ code, severity, message, pointer }) => ({ code, severity, message, pointer })),
  };
}
console.log(JSON.stringify(out));
