/**
 * A small GLSL ES 3.00 tokenizer, for the shader panel's highlighting, for finding a shader's
 * uniform declarations by parsing (never by line number: the shader files change), and for the
 * shader exercise's validation. Not a compiler: ANGLE is the judge of what compiles.
 *
 * Allocation convention: every function returns fresh arrays (called once per source, not per frame).
 */

/** What a token is, for colouring and checks. */
export type GlslTokenKind =
  | 'space'
  | 'comment'
  | 'preprocessor'
  | 'keyword'
  | 'type'
  | 'builtin'
  | 'number'
  | 'identifier'
  | 'punctuation';

/** One token: its kind, its exact text, and the 1-based line it starts on. */
export interface GlslToken {
  readonly kind: GlslTokenKind;
  readonly text: string;
  readonly line: number;
}

const KEYWORDS = new Set(
  (
    'attribute const uniform buffer shared in out inout layout centroid flat smooth invariant precision ' +
    'highp mediump lowp if else switch case default for while do break continue return discard struct ' +
    'true false'
  ).split(' '),
);

const TYPES = new Set(
  (
    'void bool int uint float vec2 vec3 vec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 ' +
    'mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 ' +
    'sampler2D sampler3D samplerCube sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow ' +
    'isampler2D isampler3D isamplerCube isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray'
  ).split(' '),
);

const BUILTINS = new Set(
  (
    'gl_VertexID gl_InstanceID gl_Position gl_PointSize gl_FragCoord gl_FrontFacing gl_PointCoord ' +
    'radians degrees sin cos tan asin acos atan pow exp log exp2 log2 sqrt inversesqrt abs sign floor ' +
    'trunc round roundEven ceil fract mod modf min max clamp mix step smoothstep isnan isinf length ' +
    'distance dot cross normalize faceforward reflect refract matrixCompMult outerProduct transpose ' +
    'determinant inverse lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not ' +
    'texture textureSize texelFetch textureLod dFdx dFdy fwidth floatBitsToInt intBitsToFloat'
  ).split(' '),
);

// Sticky patterns, tried in this order at each position.
const SPACE = /\s+/y;
const LINE_COMMENT = /\/\/[^\n]*/y;
const BLOCK_COMMENT = /\/\*[\s\S]*?(?:\*\/|$)/y;
const PREPROCESSOR = /#[^\n]*/y;
const NUMBER = /(?:0[xX][0-9a-fA-F]+|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)[uUfF]?/y;
const WORD = /[A-Za-z_][A-Za-z0-9_]*/y;

const countLines = (s: string): number => {
  let n = 0;
  for (let i = s.indexOf('\n'); i >= 0; i = s.indexOf('\n', i + 1)) n++;
  return n;
};

/** Split GLSL source into tokens; every character belongs to exactly one token (their texts concatenate to `src`). */
export function tokenizeGlsl(src: string): GlslToken[] {
  const out: GlslToken[] = [];
  let i = 0;
  let line = 1;
  // A '#' starts a directive only as the first non-blank character of a line.
  let lineStart = true;
  const take = (re: RegExp): string | null => {
    re.lastIndex = i;
    const m = re.exec(src);
    return m && m[0].length > 0 ? m[0] : null;
  };
  const classify = (): { kind: GlslTokenKind; text: string } => {
    const space = take(SPACE);
    if (space !== null) return { kind: 'space', text: space };
    const comment = take(LINE_COMMENT) ?? take(BLOCK_COMMENT);
    if (comment !== null) return { kind: 'comment', text: comment };
    const directive = lineStart ? take(PREPROCESSOR) : null;
    if (directive !== null) return { kind: 'preprocessor', text: directive };
    const number = take(NUMBER);
    if (number !== null) return { kind: 'number', text: number };
    const word = take(WORD);
    if (word !== null)
      return {
        kind: KEYWORDS.has(word) ? 'keyword' : TYPES.has(word) ? 'type' : BUILTINS.has(word) ? 'builtin' : 'identifier',
        text: word,
      };
    return { kind: 'punctuation', text: String.fromCodePoint(src.codePointAt(i) ?? 0) };
  };
  while (i < src.length) {
    const { kind, text } = classify();
    out.push({ kind, text, line });
    i += text.length;
    const nl = countLines(text);
    line += nl;
    if (nl > 0) lineStart = true;
    else if (kind !== 'space' && kind !== 'comment') lineStart = false;
  }
  return out;
}

/** A uniform declaration found in a shader. */
export interface UniformDeclaration {
  readonly name: string;
  /** Its GLSL type (`mat4`, `sampler2D`, …), or `block` for a uniform block. */
  readonly type: string;
  /** The line of its name (1-based, `#version` is line 1). */
  readonly line: number;
  /** The `//` comment at the end of the declaration's line, without the slashes ('' if none). */
  readonly comment: string;
}

const isCode = (t: GlslToken) => t.kind !== 'space' && t.kind !== 'comment';

/** Every `uniform` declaration, in source order (`uniform highp float a, b;` gives two). */
export function uniformDeclarations(tokens: readonly GlslToken[]): UniformDeclaration[] {
  const out: UniformDeclaration[] = [];
  const code = tokens.filter(isCode);
  // the trailing // comment of each line
  const comments = new Map<number, string>();
  for (const t of tokens)
    if (t.kind === 'comment' && t.text.startsWith('//')) comments.set(t.line, t.text.slice(2).trim());
  for (let i = 0; i < code.length; i++) {
    if (code[i]?.text !== 'uniform') continue;
    let j = i + 1;
    while (code[j] && /^(?:highp|mediump|lowp)$/.test(code[j]?.text ?? '')) j++;
    const typeTok = code[j];
    if (!typeTok) break;
    if (code[j + 1]?.text === '{') {
      // uniform Block { … } [instance];
      let depth = 0;
      let k = j + 1;
      for (; k < code.length; k++) {
        const s = code[k]?.text;
        if (s === '{') depth++;
        else if (s === '}' && --depth === 0) break;
      }
      out.push({ name: typeTok.text, type: 'block', line: typeTok.line, comment: comments.get(typeTok.line) ?? '' });
      i = k;
      continue;
    }
    let k = j + 1;
    let depth = 0;
    for (; k < code.length; k++) {
      const t = code[k];
      if (!t || (t.text === ';' && depth === 0)) break;
      if (t.text === '[') depth++;
      else if (t.text === ']') depth--;
      else if (depth === 0 && t.kind === 'identifier') {
        const end = code.slice(k).find((x) => x.text === ';');
        out.push({ name: t.text, type: typeTok.text, line: t.line, comment: comments.get(end?.line ?? t.line) ?? '' });
      }
    }
    i = k;
  }
  return out;
}
