/**
 * What every browser test needs: a vite server (dev, or a built dist/ served statically under a
 * sub-path), headless Chromium from /usr/bin/chromium (never downloaded), and pixel counts of
 * screenshots. Each test file starts its own, on a free port, and closes them in afterAll.
 */
import { execFileSync } from 'node:child_process';
import { createServer as createHttpServer, type Server } from 'node:http';
import { mkdtemp, readFile, rm, stat } from 'node:fs/promises';
import { createServer as createNetServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { createServer, type ViteDevServer } from 'vite';

export const REPO_ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const ISOLATION_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const CHROMIUM_ARGS = [
  '--headless=new', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

export async function freePort(): Promise<number> {
  const server = createNetServer();
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  await new Promise((resolve) => server.close(resolve));
  return port;
}

/** The app's vite dev server (the repo's vite.config.ts), on 127.0.0.1 and a free port. */
export async function startDevServer(): Promise<{ url: string; close(): Promise<void> }> {
  const port = await freePort();
  const server: ViteDevServer = await createServer({
    configFile: join(REPO_ROOT, 'vite.config.ts'),
    root: join(REPO_ROOT, 'web'),
    logLevel: 'warn',
    clearScreen: false,
    server: { host: '127.0.0.1', port, strictPort: true, open: false, hmr: false },
  });
  await server.listen();
  return { url: `http://127.0.0.1:${port}/`, close: () => server.close() };
}

/** The production build (vite build, as `npm run build`) in a fresh temporary folder; remove() deletes it. */
export async function buildSite(): Promise<{ dir: string; remove(): Promise<void> }> {
  const dir = await mkdtemp(join(tmpdir(), 'rignet-dist-'));
  execFileSync(process.execPath, [join(REPO_ROOT, 'node_modules/vite/bin/vite.js'), 'build', '--outDir', dir, '--logLevel', 'warn'], {
    cwd: REPO_ROOT,
    stdio: 'pipe',
  });
  return { dir, remove: () => rm(dir, { recursive: true, force: true }) };
}

const MIME: Record<string, string> = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.glb': 'model/gltf-binary', '.json': 'application/json', '.onnx': 'application/octet-stream',
};

/**
 * Serves a built site from `dir` under `base` (e.g. "/some/sub/path/") with the isolation
 * headers (and any `headers` more), as a plain static host would: proves the build needs no
 * server logic and no fixed root.
 */
export async function startStaticServer(dir: string, base: string, headers: Record<string, string> = {}): Promise<{ url: string; close(): Promise<void> }> {
  const port = await freePort();
  const server: Server = createHttpServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (!path.startsWith(base)) {
      res.writeHead(404).end();
      return;
    }
    let file = normalize(join(dir, path.slice(base.length) || 'index.html'));
    if (!file.startsWith(normalize(dir))) {
      res.writeHead(403).end();
      return;
    }
    try {
      if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res.writeHead(200, { 'Content-Type': MIME[extname(file)] ?? 'application/octet-stream', ...ISOLATION_HEADERS, ...headers });
      res.end(body);
    } catch {
      res.writeHead(404, ISOLATION_HEADERS).end();
    }
  });
  await new Promise<void>((resolve) => server.listen(port, '127.0.0.1', resolve));
  return {
    url: `http://127.0.0.1:${port}${base}`,
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}

/**
 * Headless Chromium with a fresh profile; close() also removes the profile. hasTouch: a touch
 * screen is emulated (touchscreen() then drives it; mouse and keyboard still work).
 */
export async function launchBrowser(viewport = { width: 1000, height: 700 }, options: { hasTouch?: boolean } = {}): Promise<{ context: BrowserContext; page: Page; close(): Promise<void> }> {
  const profile = await mkdtemp(join(tmpdir(), 'rignet-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    args: CHROMIUM_ARGS,
    viewport,
    hasTouch: options.hasTouch ?? false,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  return {
    context,
    page,
    close: async () => {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

export interface Point {
  x: number;
  y: number;
}

/** Fingers on an emulated touch screen (launchBrowser with hasTouch), page pixels. */
export interface Touchscreen {
  tap(at: Point): Promise<void>;
  /**
   * Puts one finger per path down at the path's first point, moves them all together through
   * the path's points (each leg in `steps` moves), and lifts them.
   */
  gesture(paths: Point[][], steps?: number): Promise<void>;
}

/**
 * Real touch input through the DevTools protocol (Input.dispatchTouchEvent): Chromium makes the
 * pointer events itself (pointerType 'touch', implicit capture, touch-action honoured, pointercancel
 * if the page lets the browser take the gesture), as a phone's screen would.
 */
export async function touchscreen(context: BrowserContext, page: Page): Promise<Touchscreen> {
  const cdp = await context.newCDPSession(page);
  const send = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: Point[]) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: points.map((p, id) => ({ x: p.x, y: p.y, id, radiusX: 5, radiusY: 5, force: 1 })),
    });
  const gesture = async (paths: Point[][], steps = 5): Promise<void> => {
    await send('touchStart', paths.map((path) => path[0]!));
    const legs = Math.max(...paths.map((path) => path.length)) - 1;
    for (let leg = 0; leg < legs; leg++) {
      for (let s = 1; s <= steps; s++) {
        const t = s / steps;
        await send('touchMove', paths.map((path) => {
          const a = path[Math.min(leg, path.length - 1)]!, b = path[Math.min(leg + 1, path.length - 1)]!;
          return { x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t };
        }));
      }
    }
    // Hold still a moment before lifting, as a finger does: lifting at speed would be a fling.
    if (legs > 0) {
      await new Promise((resolve) => setTimeout(resolve, 120));
      await send('touchMove', paths.map((path) => path.at(-1)!));
    }
    await send('touchEnd', []);
  };
  return { tap: (at) => gesture([[at]], 0), gesture };
}

/** A pen (stylus) drag through `path` (page pixels), as Chromium reports one: pointerType 'pen'. */
export async function penDrag(context: BrowserContext, page: Page, path: Point[], steps = 5): Promise<void> {
  const cdp = await context.newCDPSession(page);
  const send = (type: 'mousePressed' | 'mouseMoved' | 'mouseReleased', p: Point, buttons: number) =>
    cdp.send('Input.dispatchMouseEvent', { type, x: p.x, y: p.y, button: 'left', buttons, clickCount: 1, pointerType: 'pen' });
  await send('mousePressed', path[0]!, 1);
  for (let leg = 0; leg + 1 < path.length; leg++) {
    const a = path[leg]!, b = path[leg + 1]!;
    for (let s = 1; s <= steps; s++) await send('mouseMoved', { x: a.x + ((b.x - a.x) * s) / steps, y: a.y + ((b.y - a.y) * s) / steps }, 1);
  }
  await send('mouseReleased', path.at(-1)!, 0);
  await cdp.detach();
}

export function decodePng(png: Buffer): PNG {
  return PNG.sync.read(png);
}

/**
 * Pixels inside the centred window (fraction `frac` of width and height) that differ from
 * `rgb` by more than `tolerance` (sum of channel differences).
 */
export function countUnlike(image: PNG, rgb: [number, number, number], tolerance: number, frac = 0.5): number {
  const x0 = Math.floor((image.width * (1 - frac)) / 2);
  const y0 = Math.floor((image.height * (1 - frac)) / 2);
  let count = 0;
  for (let y = y0; y < image.height - y0; y++) {
    for (let x = x0; x < image.width - x0; x++) {
      const i = (y * image.width + x) * 4;
      const d = Math.abs(image.data[i]! - rgb[0]) + Math.abs(image.data[i + 1]! - rgb[1]) + Math.abs(image.data[i + 2]! - rgb[2]);
      if (d > tolerance) count++;
    }
  }
  return count;
}

/** Pixels inside the centred window that are clearly red (the test box's colour). */
export function countReddish(image: PNG, frac = 0.5): number {
  const x0 = Math.floor((image.width * (1 - frac)) / 2);
  const y0 = Math.floor((image.height * (1 - frac)) / 2);
  let count = 0;
  for (let y = y0; y < image.height - y0; y++) {
    for (let x = x0; x < image.width - x0; x++) {
      const i = (y * image.width + x) * 4;
      const [r, g, b] = [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
      if (r > 90 && r > 2 * g && r > 2 * b) count++;
    }
  }
  return count;
}

/** Pixels that differ between two same-sized images by more than `tolerance`. */
export function countChanged(a: PNG, b: PNG, tolerance = 60): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images differ in size');
  let count = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!) + Math.abs(a.data[i + 2]! - b.data[i + 2]!);
    if (d > tolerance) count++;
  }
  return count;
}

/** Waits until the app reports `state` on <body data-state>, and returns the status line text. */
export async function waitForState(page: Page, state: 'ready' | 'error', timeout = 60_000): Promise<string> {
  await page.waitForFunction((s) => document.body.dataset.state === s, state, { timeout });
  return (await page.textContent('#status')) ?? '';
}
