#!/usr/bin/env node
// Validate glTF/GLB files with the Khronos validator (npm gltf-validator).
// Usage: node tools/validate-gltf.mjs FILE...   Exit 0 when no file has errors; prints a JSON summary.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

let failed = 0;
for (const file of process.argv.slice(2)) {
  const data = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    externalResourceFunction: (uri) =>
      Promise.reject(new Error(`external resource ${uri} not allowed`)),
  });
  const { numErrors, numWarnings } = report.issues;
  console.log(JSON.stringify({ file, numErrors, numWarnings,
    messages: report.issues.messages.filter((m) => m.severity <= 1).slice(0, 10) }));
  if (numErrors > 0) failed++;
}
process.exit(failed ? 1 : 0);
