/**
 * Vite plugin: the app's GLSL sources (`*.vert?raw`, `*.frag?raw` under src/render/gl) without
 * their comments, so the shipped strings carry code only (~12 kB of the single file, which has a
 * 1 MB budget: docs/performance.md). Line breaks stay where they were, so a compiler's line
 * numbers still point into the file. The shaders a student reads keep theirs: curve.vert (the
 * Shader workspace shows it) and the shader exercise's template and fragment shader.
 */
import { readFileSync } from 'node:fs';
import type { Plugin } from 'vite';

/** Sources shown to students, kept as written. */
const SHOWN = /\/(curve\.vert|shaderExercise\.(vert|frag))\?raw$/;
const GLSL_RAW = /\/src\/render\/gl\/[\w-]+\.(vert|frag)\?raw$/;

/** GLSL without its comments: each line comment gone, each block comment's lines kept as empty lines; indentation and trailing space dropped. */
export function stripGlslComments(source: string): string {
  const noBlocks = source.replace(/\/\*[\s\S]*?\*\//g, (block) => '\n'.repeat(block.split('\n').length - 1));
  return noBlocks
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').trim())
    .join('\n');
}

/** The plugin. */
export function glslCommentsPlugin(): Plugin {
  return {
    name: 'hermite-lab-glsl-comments',
    enforce: 'pre',
    load(id) {
      if (!GLSL_RAW.test(id) || SHOWN.test(id)) return null;
      const file = id.slice(0, -'?raw'.length);
      this.addWatchFile(file);
      return `export default ${JSON.stringify(stripGlslComments(readFileSync(file, 'utf8')))};`;
    },
  };
}
