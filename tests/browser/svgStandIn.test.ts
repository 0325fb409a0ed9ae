/** The SVG stand-in renderer on its own: it draws the list, and rebuilds only for a new state or view. */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../src/math/space';
import { createDisplayList, fillDisplayList } from '../../src/model/display/display';
import { defaultScene } from '../../src/model/state/scene';
import { initialState, reduce } from '../../src/model/state/store';
import { createSvgStandIn } from '../../src/ui/canvas/svgStandIn';

describe('the SVG stand-in', () => {
  it('draws SVG elements (not HTML), follows a new state, and keeps its picture for the same state and view', () => {
    const host = document.createElement('div');
    host.hidden = true;
    document.body.append(host);
    const standIn = createSvgStandIn(host);
    expect(host.hidden).toBe(false);
    const a = initialState(defaultScene());
    const view = fitView(a.frame, 640, 400, 1);
    const list = createDisplayList();
    standIn.draw(fillDisplayList(list, a, view), view);
    const first = host.firstElementChild;
    expect(first?.namespaceURI).toBe('http://www.w3.org/2000/svg');
    expect(host.querySelectorAll('.curves path').length).toBeGreaterThan(0);
    const d = host.querySelector('.curves path')?.getAttribute('d');

    standIn.draw(fillDisplayList(list, a, view), view);
    expect(host.firstElementChild, 'the same state and view: not rebuilt').toBe(first);

    const b = reduce(a, { type: 'setEntry', key: 'p1', value: [1.2, -0.6] });
    standIn.draw(fillDisplayList(list, b, view), view);
    expect(host.firstElementChild, 'a new state: rebuilt').not.toBe(first);
    expect(host.querySelector('.curves path')?.getAttribute('d')).not.toBe(d);

    const wider = fitView(b.frame, 800, 400, 1);
    const before = host.firstElementChild;
    standIn.draw(fillDisplayList(list, b, wider), wider);
    expect(host.firstElementChild, 'a new view: rebuilt').not.toBe(before);
    expect(host.querySelector('svg')?.getAttribute('width')).toBe('800');

    standIn.dispose();
    expect(host.hidden).toBe(true);
    expect(host.childElementCount).toBe(0);
    host.remove();
  });
});
