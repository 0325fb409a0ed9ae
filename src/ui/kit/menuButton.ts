/**
 * A menu button (the WAI-ARIA APG menu button pattern): the button opens a `role="menu"` of
 * `role="menuitem"` buttons. Enter, Space or ArrowDown open it on the first item, ArrowUp on the
 * last; in it the arrows, Home/End and type-ahead move, Enter/Space choose, Escape and Tab close.
 * PageDown/PageUp close it without choosing and go on to the lecture's keys (keyboard.ts steps
 * the lecture): a clicker must never leave a menu open to be chosen from by the next click.
 * Items are `menuitem`s (actions) or `menuitemradio`s (a choice: the menu opens on the checked one).
 */

/** What counts as an item of the menu. */
const ITEM = '[role="menuitem"], [role="menuitemradio"]';

/** A bound menu button. */
export interface MenuButton {
  readonly open: boolean;
  /** Close without choosing (focus back on the button when `focusButton`). */
  close(focusButton?: boolean): void;
  dispose(): void;
}

/** Bind `button` to the menu it controls (`aria-controls`); its items keep their own click handlers. */
export function attachMenuButton(button: HTMLButtonElement, menu: HTMLElement): MenuButton {
  const doc = button.ownerDocument;
  const win = doc.defaultView;
  const items = () =>
    Array.from(menu.querySelectorAll<HTMLElement>(ITEM)).filter(
      (el) => !el.hidden && !(el instanceof HTMLButtonElement && el.disabled),
    );
  const isOpen = () => !menu.hidden;
  const focusItem = (i: number) => {
    const list = items();
    if (list.length === 0) return;
    list[((i % list.length) + list.length) % list.length]?.focus();
  };
  const show = (at: 'first' | 'last') => {
    menu.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    const checked = items().findIndex((el) => el.getAttribute('aria-checked') === 'true');
    focusItem(checked >= 0 ? checked : at === 'first' ? 0 : -1);
  };
  const close = (focusButton = true) => {
    if (!isOpen()) return;
    menu.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    if (focusButton) button.focus();
  };

  const onButtonClick = () => (isOpen() ? close() : show('first'));
  const onButtonKey = (e: KeyboardEvent) => {
    if (e.key === 'ArrowDown' || e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      show('first');
    } else if (e.key === 'ArrowUp') {
      e.preventDefault();
      show('last');
    }
  };
  const onMenuKey = (e: KeyboardEvent) => {
    const list = items();
    const at = list.indexOf(doc.activeElement as HTMLElement);
    switch (e.key) {
      case 'ArrowDown':
        focusItem(at + 1);
        break;
      case 'ArrowUp':
        focusItem(at - 1);
        break;
      case 'Home':
        focusItem(0);
        break;
      case 'End':
        focusItem(-1);
        break;
      case 'Escape':
        close();
        break;
      case 'Tab':
        close(false);
        return; // focus moves on as Tab says
      case 'Enter':
      case ' ':
        list[at]?.click();
        break;
      default: {
        // type-ahead: the next item whose label starts with the letter typed
        if (e.key.length !== 1 || e.ctrlKey || e.metaKey || e.altKey) return;
        const k = e.key.toLowerCase();
        const n = list.length;
        for (let j = 1; j <= n; j++) {
          const item = list[(at + j) % n];
          if (item?.textContent?.trim().toLowerCase().startsWith(k)) {
            item.focus();
            break;
          }
        }
      }
    }
    e.preventDefault();
    e.stopPropagation();
  };
  // Bubbling, so the item's own click handler has run: choosing closes the menu.
  const onMenuClick = (e: MouseEvent) => {
    if (e.target instanceof Element && e.target.closest(ITEM)) close();
  };
  // Before the page's capture-phase keys (which take PageDown/PageUp for the lecture).
  const onPageKey = (e: KeyboardEvent) => {
    if ((e.key === 'PageDown' || e.key === 'PageUp') && isOpen())
      close(doc.activeElement !== null && menu.contains(doc.activeElement));
  };
  const onOutside = (e: PointerEvent) => {
    if (isOpen() && e.target instanceof Node && !menu.contains(e.target) && !button.contains(e.target)) close(false);
  };
  const onFocusOut = (e: FocusEvent) => {
    const to = e.relatedTarget;
    if (isOpen() && to instanceof Node && !menu.contains(to) && to !== button) close(false);
  };
  // One table for binding and unbinding, so dispose() removes exactly what was added.
  const listeners: readonly [EventTarget | null, string, (e: never) => void, boolean][] = [
    [button, 'click', onButtonClick, false],
    [button, 'keydown', onButtonKey, false],
    [menu, 'keydown', onMenuKey, false],
    [menu, 'click', onMenuClick, false],
    [menu, 'focusout', onFocusOut, false],
    [win, 'keydown', onPageKey, true],
    [doc, 'pointerdown', onOutside, true],
  ];
  for (const [target, type, f, capture] of listeners) target?.addEventListener(type, f as EventListener, capture);
  return {
    get open() {
      return isOpen();
    },
    close,
    dispose() {
      for (const [target, type, f, capture] of listeners)
        target?.removeEventListener(type, f as EventListener, capture);
    },
  };
}
