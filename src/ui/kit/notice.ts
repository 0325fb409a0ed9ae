/** One line of status for the user (link rejected, file imported, link copied…). Text only. */

/** Show messages in a live region. */
export interface Notice {
  show(message: string, kind?: 'info' | 'error'): void;
  clear(): void;
}

/** Bind to the #notice element. */
export function createNotice(el: HTMLElement): Notice {
  let timer = 0;
  return {
    show(message, kind = 'info') {
      el.textContent = message;
      el.dataset.kind = kind;
      el.hidden = false;
      clearTimeout(timer);
      if (kind === 'info') timer = window.setTimeout(() => (el.hidden = true), 6000);
    },
    clear() {
      el.textContent = '';
      el.hidden = true;
    },
  };
}
