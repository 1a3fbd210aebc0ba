import { defineConfig, type Plugin } from 'vite';

/**
 * The app's Content-Security-Policy (docs/reliability.md). Everything the app loads is its own:
 * its modules, its workers (separate files, never blob: or data: URLs), its stylesheet and the
 * shipped creatures it fetches. No inline script, no eval, no other origin.
 */
export const CSP: Record<string, string[]> = {
  'default-src': ["'self'"], // anything not named below: only this origin
  'script-src': ["'self'"], // the bundled modules; no inline script, no eval / new Function
  'worker-src': ["'self'"], // the search, analysis, phase and score workers are files of the build
  'style-src': ["'self'"], // the one stylesheet; no <style> or style="" (the app sets styles through CSSOM only)
  'img-src': ["'self'", 'data:', 'blob:'], // data: the empty favicon in index.html; blob: the chart's SVG drawn into a PNG
  'connect-src': ["'self'"], // fetch of public/creatures and gaits; nothing else is contacted
  'object-src': ["'none'"], // no plugins
  'base-uri': ["'none'"], // a <base> injected into the page cannot redirect relative URLs
  'form-action': ["'none'"], // the app has no form that submits anywhere
  'frame-ancestors': ["'none'"], // nobody may frame the app (clickjacking); works only as a header
};

/** Directives a <meta> cannot carry (the browser ignores them there and logs an error). */
const HEADER_ONLY = new Set(['frame-ancestors', 'report-uri', 'sandbox']);

export function cspText(policy: Record<string, string[]>, meta = false): string {
  return Object.entries(policy).filter(([k]) => !meta || !HEADER_ONLY.has(k)).map(([k, v]) => `${k} ${v.join(' ')}`).join('; ');
}

/** What the dev server (npm run dev) needs on top: its error overlay brings its own <style>, and a
 *  CSS file imported from a module would be injected as one. Its client is a file (/@vite/client),
 *  and HMR's WebSocket to the same host is allowed by connect-src 'self' (checked: no violation). */
export const DEV_CSP: Record<string, string[]> = { ...CSP, 'style-src': ["'self'", "'unsafe-inline'"] };

const META = /<meta http-equiv="Content-Security-Policy" content="([^"]*)"\s*\/?>/;

/** index.html declares the policy in a <meta>: the build checks that it is exactly CSP (so the page
 *  and the header never drift apart); the dev server swaps in DEV_CSP. */
function cspMeta(): Plugin {
  return {
    name: 'windup-csp',
    transformIndexHtml(html, ctx) {
      const m = META.exec(html);
      if (!m) throw new Error('index.html: the Content-Security-Policy <meta> is missing');
      if (ctx.server) return html.replace(m[1], cspText(DEV_CSP, true));
      if (m[1] !== cspText(CSP, true)) throw new Error(`index.html: the Content-Security-Policy <meta> differs from vite.config.ts; it should be\n${cspText(CSP, true)}`);
      return html;
    },
  };
}

/**
 * Cross-origin isolation: with these two the page may share memory with its workers
 * (SharedArrayBuffer), which is how a search cancels a worker's running trial once it is discarded
 * speculation (src/search/protocol.ts, cancelFlag; 1 → 2 workers 1.73 → 1.81× on the bounder's
 * virtual clock, docs/benchmarks.md). Everything the app loads is its own origin, so nothing needs
 * a CORP header. A host that does not send them serves a working app whose discarded trials run
 * to their end (same results, less speed-up).
 */
export const ISOLATION_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

/** Headers of `vite preview` (the production build as served). */
export const PREVIEW_HEADERS = {
  ...ISOLATION_HEADERS,
  'Content-Security-Policy': cspText(CSP),
  'X-Content-Type-Options': 'nosniff', // a JSON file is never run as a script
  'Referrer-Policy': 'no-referrer',
};

export default defineConfig({
  plugins: [cspMeta()],
  // Source maps only when asked: WINDUP_SOURCEMAP=1 npm run build (or vite build --sourcemap).
  build: { target: 'es2022', sourcemap: process.env.WINDUP_SOURCEMAP === '1' },
  worker: { format: 'es' },
  server: { headers: ISOLATION_HEADERS },
  preview: { headers: PREVIEW_HEADERS },
});
