/**
 * The shader exercise's editor around its textarea: a gutter of line numbers that follows the
 * field's lines and scroll, the lines with messages marked in it, and the messages listed beside
 * the code, each with a button that selects its line. Text only through textContent.
 */
import type { BodyProblem, CompileProblem } from '../../model/shader/shaderExercise';
import { h } from '../kit/dom';

/** The editor's parts the panel drives. */
export interface ShaderEditor {
  /** Match the gutter to the field's line count (after every edit). */
  syncGutter(): void;
  /** List `problems` beside the code and mark their lines ([] clears). */
  showProblems(problems: readonly (BodyProblem | CompileProblem)[]): void;
}

/** Bind the editor to its field, gutter and message list. */
export function createShaderEditor(field: HTMLTextAreaElement, gutter: HTMLElement, errors: HTMLElement): ShaderEditor {
  // The gutter: one span per line of the field, so a line with a message can be marked.
  const gutterSpans: HTMLElement[] = [];
  let marked = new Set<number>();
  const syncGutter = () => {
    const n = Math.max(1, field.value.split('\n').length);
    if (n === gutterSpans.length) return;
    while (gutterSpans.length < n) {
      const i = gutterSpans.length + 1;
      const span = h('span', { class: marked.has(i) ? 'is-error' : '' }, String(i));
      if (gutterSpans.length > 0) gutter.append('\n');
      gutter.append(span);
      gutterSpans.push(span);
    }
    while (gutterSpans.length > n) {
      gutterSpans.pop()?.remove();
      gutter.lastChild?.remove(); // its line break
    }
  };
  gutter.replaceChildren();
  field.addEventListener('scroll', () => {
    gutter.scrollTop = field.scrollTop;
  });

  const markLines = (lines: readonly (number | null)[]) => {
    marked = new Set(lines.filter((l): l is number => l !== null));
    gutterSpans.forEach((span, i) => {
      span.classList.toggle('is-error', marked.has(i + 1));
    });
    field.setAttribute('aria-invalid', lines.length > 0 ? 'true' : 'false');
  };

  const goToLine = (line: number) => {
    const lines = field.value.split('\n');
    let at = 0;
    for (let i = 0; i < line - 1 && i < lines.length; i++) at += (lines[i]?.length ?? 0) + 1;
    field.focus();
    field.setSelectionRange(at, at + (lines[line - 1]?.length ?? 0));
  };

  const showProblems = (problems: readonly (BodyProblem | CompileProblem)[]) => {
    errors.replaceChildren(
      ...problems.map((p) => {
        const li = h('li', { class: 'shader-ex__error' });
        if (p.line !== null) {
          const line = p.line;
          const go = h('button', { type: 'button', class: 'button button--link' }, `Line ${line}`);
          go.addEventListener('click', () => goToLine(line));
          li.append(go, ': ');
        }
        const warning = 'severity' in p && p.severity === 'warning' ? 'warning: ' : '';
        li.append(`${warning}${p.message}`);
        return li;
      }),
    );
    errors.hidden = problems.length === 0;
    markLines(problems.map((p) => p.line));
  };

  return { syncGutter, showProblems };
}
