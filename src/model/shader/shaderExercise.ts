/**
 * The shader exercise's text handling (docs/shader.md), pure: what a student may type as the body of
 * `vec4 basis(float t, mat4 M)`, how it goes into the template vertex shader (src/gl/
 * shaderExercise.vert), and how the compiler's "ERROR: 0:12: …" lines map back to the student's
 * own line numbers.
 *
 * What is refused, and why: the program runs in the page's WebGL context on SwiftShader, where an
 * endless loop freezes the tab, so loops (`for`, `while`, `do`) are refused; so is the
 * preprocessor (`#define` can expand without bound, `#line` would break the line mapping, `#version`
 * and `#extension` belong to the template); text is bounded in length, lines and nesting. The
 * basis needs none of these: [t³ t² t 1] · M is one line.
 */
import { type GlslToken, tokenizeGlsl } from './glsl';

/** Most characters the exercise accepts. */
export const EXERCISE_MAX_CHARS = 4000;
/** Most lines it accepts. */
export const EXERCISE_MAX_LINES = 120;
/** Deepest nesting of ( [ { it accepts (a compiler's parser recurses on it). */
export const EXERCISE_MAX_DEPTH = 32;

/** One problem with the student's text: its line (1-based, in the student's text) or null, and a sentence. */
export interface BodyProblem {
  readonly line: number | null;
  readonly message: string;
}

/** The body ready to compile (comments blanked, line breaks kept), or why it is refused. */
export type BodyCheck =
  | { readonly ok: true; readonly body: string; readonly lines: number }
  | { readonly ok: false; readonly problems: readonly BodyProblem[] };

const LOOPS = new Set(['for', 'while', 'do']);
/** At most this many problems are listed: one is enough to act on, a few show a pattern. */
const MAX_PROBLEMS = 5;

const describeChar = (c: string): string => {
  const code = c.codePointAt(0) ?? 0;
  const hex = `U+${code.toString(16).toUpperCase().padStart(4, '0')}`;
  return code < 32 || code === 127 ? `an invisible control character (${hex})` : `“${c}” (${hex})`;
};

/** Check the student's text and prepare it for the template; every refusal is a sentence naming the line. */
export function validateBody(raw: string): BodyCheck {
  const text = raw.replace(/\r\n?/g, '\n');
  if (text.length > EXERCISE_MAX_CHARS)
    return fail(
      null,
      `The text is ${text.length} characters long; the exercise takes at most ${EXERCISE_MAX_CHARS} (the basis needs one line).`,
    );
  const lines = text.split('\n').length;
  if (lines > EXERCISE_MAX_LINES)
    return fail(null, `The text has ${lines} lines; the exercise takes at most ${EXERCISE_MAX_LINES}.`);
  if (text.trim() === '')
    return fail(null, 'The body is empty: write the statements of basis(t, M), ending in return.');
  const tokens = tokenizeGlsl(text);
  const problems: BodyProblem[] = [];
  const add = (line: number, message: string) => {
    if (problems.length < MAX_PROBLEMS && !problems.some((p) => p.line === line && p.message === message))
      problems.push({ line, message });
  };
  let depth = 0;
  let deepest = 0;
  for (const t of tokens) {
    if (t.kind === 'comment') {
      // "/*/" ends in "*/" but closes nothing
      if (t.text.startsWith('/*') && (t.text.length < 4 || !t.text.endsWith('*/')))
        add(t.line, 'This /* comment is never closed with */ (comments do not nest in GLSL).');
      continue;
    }
    if (t.kind === 'preprocessor' || t.text === '#') {
      add(
        t.line,
        'Lines starting with # (preprocessor directives such as #define) are not allowed here: write plain GLSL statements.',
      );
      continue;
    }
    if (t.kind === 'keyword' && LOOPS.has(t.text)) {
      add(
        t.line,
        `Loops (${t.text}) are not allowed in this exercise: a loop that never ends would freeze the page. The basis needs none: t³ is t * t * t.`,
      );
      continue;
    }
    if (t.kind === 'punctuation') {
      const c = t.text;
      if (c === '(' || c === '[' || c === '{') deepest = Math.max(deepest, ++depth);
      else if (c === ')' || c === ']' || c === '}') depth--;
      else if (c === '\\') add(t.line, 'A backslash has no use in a GLSL function body; remove it.');
      else if ((c.codePointAt(0) ?? 0) > 126 || (c.codePointAt(0) ?? 0) < 32)
        add(
          t.line,
          `${describeChar(c)} cannot be used in GLSL code (only ASCII letters, digits and symbols; anything goes in comments).`,
        );
      if (deepest > EXERCISE_MAX_DEPTH) {
        add(t.line, `Brackets nest more than ${EXERCISE_MAX_DEPTH} deep here; write it in steps.`);
        deepest = Number.NEGATIVE_INFINITY;
      }
    }
  }
  if (problems.length > 0) return { ok: false, problems };
  return { ok: true, body: blankComments(tokens), lines };
}

const fail = (line: number | null, message: string): BodyCheck => ({ ok: false, problems: [{ line, message }] });

/**
 * The text with every comment replaced by spaces (its line breaks kept, so line numbers stay):
 * comments may hold anything a student writes — accents, a stray backslash — and never reach the
 * compiler.
 */
function blankComments(tokens: readonly GlslToken[]): string {
  return tokens.map((t) => (t.kind === 'comment' ? t.text.replace(/[^\n]/g, ' ') : t.text)).join('');
}

/** The markers around the student's body in the template shader, each alone on its line. */
export const BODY_BEGIN = '// <student>';
export const BODY_END = '// </student>';

/** The template split around the student's body. */
export interface ExerciseTemplate {
  /** The template's lines before the body (up to and including the begin marker). */
  readonly before: string;
  /** The template's lines after the body (from the end marker). */
  readonly after: string;
  /** The starting body: the template's own lines between the markers, de-indented. */
  readonly starter: string;
}

/** Split the template source at its markers; throws if they are missing (a broken build, not user input). */
export function parseTemplate(source: string): ExerciseTemplate {
  const lines = source.split('\n');
  const b = lines.findIndex((l) => l.trim() === BODY_BEGIN);
  const e = lines.findIndex((l) => l.trim() === BODY_END);
  if (b < 0 || e <= b) throw new Error(`Hermite Lab: the exercise template has no ${BODY_BEGIN} … ${BODY_END} region`);
  const body = lines.slice(b + 1, e);
  const indent = Math.min(...body.filter((l) => l.trim() !== '').map((l) => /^ */.exec(l)?.[0].length ?? 0));
  return {
    before: lines.slice(0, b + 1).join('\n'),
    after: lines.slice(e).join('\n'),
    starter: body.map((l) => l.slice(Number.isFinite(indent) ? indent : 0)).join('\n'),
  };
}

/** An assembled shader and where the student's body sits in it. */
export interface AssembledShader {
  readonly source: string;
  /** The shader line (1-based; `#version` is 1) of the body's first line. */
  readonly firstLine: number;
  /** How many lines the body has. */
  readonly lines: number;
}

/** The template with `body` (a validated body) in place of the starting one. */
export function assembleShader(template: ExerciseTemplate, body: string): AssembledShader {
  const firstLine = template.before.split('\n').length + 1;
  return {
    source: `${template.before}\n${body}\n${template.after}`,
    firstLine,
    lines: body.split('\n').length,
  };
}

/** A compiler message mapped to the student's text. */
export interface CompileProblem {
  /** The student's line (1-based), or null when the message is about the template or has no line. */
  readonly line: number | null;
  /** The compiler's message without its "ERROR: 0:12:" prefix. */
  readonly message: string;
  readonly severity: 'error' | 'warning';
}

const LOG_LINE = /^\s*(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/;

/**
 * Read a compiler log (ANGLE: "ERROR: 0:12: 'x' : undeclared identifier") into messages on the
 * student's lines. A message on a template line after the body (a missing brace, a missing return
 * found at the closing brace) is put on the body's last line, saying so; one before it, on none.
 */
export function mapCompileLog(log: string, shader: Pick<AssembledShader, 'firstLine' | 'lines'>): CompileProblem[] {
  const out: CompileProblem[] = [];
  for (const raw of log.replace(/\0/g, '').split('\n')) {
    const entry = raw.trim();
    if (entry === '') continue;
    const m = LOG_LINE.exec(entry);
    if (!m) {
      if (!/compilation errors?\.|no code generated/i.test(entry))
        out.push({ line: null, message: entry, severity: 'error' });
      continue;
    }
    const severity = m[1] === 'WARNING' ? 'warning' : 'error';
    const message = (m[3] ?? '').trim();
    if (/compilation terminated/i.test(message)) continue;
    const n = Number(m[2]) - shader.firstLine + 1;
    if (n >= 1 && n <= shader.lines) out.push({ line: n, message, severity });
    else if (n > shader.lines) out.push({ line: shader.lines, message: `after your last line: ${message}`, severity });
    else out.push({ line: null, message: `in the template: ${message}`, severity });
  }
  return out;
}
