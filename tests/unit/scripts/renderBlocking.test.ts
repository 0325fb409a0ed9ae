import { describe, expect, it } from 'vitest';
import { markRenderBlocking } from '../../../scripts/renderBlocking';

describe('markRenderBlocking (the built index.html)', () => {
  const built = '<head><script type="module" crossorigin src="./assets/index-x.js"></script></head>';

  it('marks the entry module render-blocking, keeping its other attributes', () => {
    expect(markRenderBlocking(built)).toBe(
      '<head><script type="module" blocking="render" crossorigin src="./assets/index-x.js"></script></head>',
    );
  });

  it('marks one module script per call, never the same one twice', () => {
    const two = `${built}<script type="module" src="./b.js"></script>`;
    const once = markRenderBlocking(two);
    expect(once.match(/blocking="render"/g)?.length).toBe(1);
    expect(() => markRenderBlocking(once)).not.toThrow();
    expect(markRenderBlocking(once).match(/blocking="render"/g)?.length).toBe(2);
  });

  it('fails the build when there is no module script to mark', () => {
    expect(() => markRenderBlocking('<head><script src="classic.js"></script></head>')).toThrow(/no module script/);
  });
});
