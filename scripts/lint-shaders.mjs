// Validate every shader file with glslangValidator (the same files the app imports with ?raw).
// ANGLE in the browser tests is the final judge; this catches errors before a browser starts.
import { execFileSync } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';

function shaderFiles(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return shaderFiles(p);
    return /\.(vert|frag)$/.test(e.name) ? [p] : [];
  });
}

try {
  execFileSync('glslangValidator', ['--version'], { stdio: 'ignore' });
} catch {
  console.error('glslangValidator not found: install it (Debian: apt-get install glslang-tools).');
  process.exit(1);
}

const files = shaderFiles('src');
let failed = 0;
for (const f of files) {
  try {
    execFileSync('glslangValidator', [f], { stdio: 'pipe' });
  } catch (e) {
    failed++;
    console.error(`${f}:\n${e.stdout?.toString() ?? ''}${e.stderr?.toString() ?? ''}`);
  }
}
if (files.length === 0) {
  console.error('no shader files found under src/');
  process.exit(1);
}
console.log(`glslangValidator: ${files.length - failed}/${files.length} shaders OK`);
process.exit(failed ? 1 : 0);
