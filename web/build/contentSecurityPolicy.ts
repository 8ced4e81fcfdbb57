/**
 * "No file leaves the page", enforced by the browser: the Content-Security-Policy of the built
 * pages (index.html, embed.html) lets them load and fetch from their own origin, blob: and data:
 * only, so neither a dropped file nor a dependency can reach another host. docs/API.md quotes the
 * same text as the header to serve (tests/e2e/noEgress.test.ts checks both).
 */
import type { Plugin } from 'vite';

// Fonts, media and frames fall back to default-src. docs/API.md says what each part is for.
const DIRECTIVES: Record<string, string[]> = {
  'default-src': ["'self'"],
  // WebAssembly compilation: the core and onnxruntime (worker), three's meshopt decoder (page).
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  // The rigging worker and onnxruntime's thread workers are module scripts of the site.
  'worker-src': ["'self'"],
  // Dropped files reach the loaders as blob: URLs; a name not dropped as an empty data: URL.
  'connect-src': ["'self'", 'blob:', 'data:'],
  'img-src': ["'self'", 'blob:', 'data:'],
  // The embedding element's shadow-DOM <style> and embed.html's own. A style reaches another host
  // only through url() and @import, which img-src, default-src and 'self' still confine.
  'style-src': ["'self'", "'unsafe-inline'"],
  'object-src': ["'none'"],
  'base-uri': ["'none'"],
  // A form post elsewhere would be egress too (the About dialog's form is method="dialog").
  'form-action': ["'none'"],
};

/** The policy as one header / meta value. */
export const CONTENT_SECURITY_POLICY = Object.entries(DIRECTIVES)
  .map(([name, sources]) => `${name} ${sources.join(' ')}`)
  .join('; ');

/**
 * Puts the policy into every built page as <meta http-equiv>, first in <head> (a meta policy only
 * governs what comes after it). Build only: the policy guards what ships, and the dev server's
 * injected client opens its HMR WebSocket wherever server.hmr points (another port, a proxy's
 * host), which connect-src 'self' would refuse. A host that can send headers should send it as a
 * header too (docs/API.md): only the header reaches the workers, whose policy is that of their own
 * script's response, and only the header may add frame-ancestors.
 */
export function contentSecurityPolicyMeta(): Plugin {
  return {
    name: 'rignet-content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [
      { tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' },
    ],
  };
}
