// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator, which
// tools/jz installs into .gl/node). Usage: node tools/gltf_validate.mjs FILE.glb FILE.gltf ...
// Prints one line per file: "<file>: <errors> errors, <warnings> warnings, <infos> infos",
// then every error and warning message. Exit status 1 if any file has an error or a warning,
// 2 if the validator is not installed (JZ_GLTF_VALIDATOR may name its folder).
import { createRequire } from 'module';
import { readFileSync } from 'fs';
import path from 'path';
import { fileURLToPath } from 'url';

const here = path.dirname(fileURLToPath(import.meta.url));
const moduleDir = process.env.JZ_GLTF_VALIDATOR ||
  path.join(here, '..', '.gl', 'node', 'node_modules', 'gltf-validator');
let validator;
try {
  validator = createRequire(import.meta.url)(moduleDir);
} catch (e) {
  console.error(`gltf_validate: gltf-validator not found at ${moduleDir} (tools/jz installs it)`);
  process.exit(2);
}

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    uri: path.basename(file),
    // Files are self-contained: no external resources may be needed.
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
  for (const m of i.messages)
    if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  if (i.numErrors > 0 || i.numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
