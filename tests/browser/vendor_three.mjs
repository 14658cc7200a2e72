// Writes the three.js files the replay page embeds (docs/replay.md §2) into a directory (default
// master/assets/three/): the pinned npm package's three.core.js, three.module.js and OrbitControls.js minified
// by the pinned esbuild (the package ships no minified build), its LICENSE, and VERSION.
// tests/python/test_replay.py runs it into a temporary directory and compares the files byte for byte.
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { transformSync } from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const three = join(here, 'node_modules', 'three');
const out = process.argv[2] ?? join(here, '..', '..', 'master', 'assets', 'three');
const minified = {
  'three.core.min.js': 'build/three.core.js',
  'three.module.min.js': 'build/three.module.js',
  'OrbitControls.min.js': 'examples/jsm/controls/OrbitControls.js',
};

mkdirSync(out, { recursive: true });
for (const [name, source] of Object.entries(minified)) {
  // legal comments (three's @license header) are kept at the file's end
  const { code } = transformSync(readFileSync(join(three, source), 'utf8'), { minify: true, format: 'esm', legalComments: 'eof' });
  writeFileSync(join(out, name), code);
}
writeFileSync(join(out, 'LICENSE'), readFileSync(join(three, 'LICENSE')));
writeFileSync(join(out, 'VERSION'), JSON.parse(readFileSync(join(three, 'package.json'), 'utf8')).version + '\n');
