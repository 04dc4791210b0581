// Bundles src/main.js (three.js, urdf-loader and the viewer) into one classic script,
// dist/bundle.js, that the C++ `placecover report` command inlines into report.html.
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const here = path.dirname(fileURLToPath(import.meta.url));
const started = Date.now();
await build({
  entryPoints: [path.join(here, 'src/main.js')],
  outfile: path.join(here, 'dist/bundle.js'),
  bundle: true,
  format: 'iife',
  minify: true,
  target: ['es2020'],
  loader: { '.css': 'text' },
  legalComments: 'eof',
  logLevel: 'warning',
});
console.log(`viewer: built dist/bundle.js in ${Date.now() - started} ms`);
