// Served first in the page by tests/engines/serve.mjs (a same-origin file, so the app's CSP allows
// it): WebKitWebDriver has no log channel, so every engine's errors are kept here and read back
// with a script. Records uncaught errors, failed resource loads, unhandled rejections, CSP
// violations and console.error, as text.
(() => {
  const seen = [];
  const text = (x) => (x instanceof Error ? `${x.name}: ${x.message}` : String(x));
  window.addEventListener(
    'error',
    (e) => {
      const target = e.target;
      if (target && target !== window && 'tagName' in target)
        seen.push(`resource failed: <${target.tagName.toLowerCase()}> ${target.src || target.href || ''}`);
      else seen.push(`uncaught: ${text(e.error ?? e.message)}`);
    },
    true,
  );
  window.addEventListener('unhandledrejection', (e) => seen.push(`unhandled rejection: ${text(e.reason)}`));
  document.addEventListener('securitypolicyviolation', (e) =>
    seen.push(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`),
  );
  const error = console.error.bind(console);
  console.error = (...args) => {
    seen.push(`console.error: ${args.map(text).join(' ')}`);
    error(...args);
  };
  Object.defineProperty(window, '__engineErrors', { value: seen });
})();
