// Validates .glb files with the Khronos glTF validator (npm gltf-validator, pinned in package.json):
// prints each report's summary and messages as JSON, exits 1 if any file has an error.
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

let failed = false;
for (const path of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), { maxIssues: 100 });
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(JSON.stringify({ path, numErrors, numWarnings, numInfos, messages, info: report.info }));
  failed ||= numErrors > 0;
}
process.exit(failed ? 1 : 0);
