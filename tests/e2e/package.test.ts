// The npm package as a site outside this repository gets it: `npm pack` (which builds lib/), the
// tarball unpacked into a fresh project's node_modules beside the packages it depends on, and
// then, with no network:
// - a vite app that imports 'rignet-web' and uses <rignet-viewer>, built by vite with no config
//   of its own, served statically, rigs the sample in Chromium and exports a GLB;
// - a plain HTML page (an import map for three, the package's module by path) does the same, with
//   and without cross-origin isolation;
// - Node runs the package's `rignet` command (on the native onnxruntime, the optional peer) and
//   its API (the 'node' export; on onnxruntime-web's wasm build);
// - TypeScript type-checks a consumer's use of the API from the package's declarations.
// Every request the pages make stays on their own server; every bare import the package's code
// makes is a dependency it declares, so the assembled node_modules hides no missing one.
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { builtinModules } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, startStaticServer } from './harness.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f)) && existsSync(SAMPLE);
const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/*.onnx or the sample are missing)';
const GLTF_MAGIC = 0x46546c67;

/** The packages a consumer's `npm install rignet-web` (and its vite, its TypeScript) would bring,
 * taken from this repository's node_modules: the package's dependencies and peers (onnxruntime-node,
 * the optional one, too), their types. */
const CONSUMER_PACKAGES = ['three', 'onnxruntime-web', 'onnxruntime-node', 'gltf-validator', 'vite', 'typescript', '@types/three'];

/** The same script for both pages: rig with the element, export, report on <body>. */
const PAGE_SCRIPT = (specifier: string) => `
import { RignetViewerElement } from '${specifier}';
const viewer = document.querySelector('rignet-viewer');
document.body.dataset.registered = String(customElements.get('rignet-viewer') === RignetViewerElement);
viewer.addEventListener('rignet-rigged', async (e) => {
  const glb = await viewer.exportGlb();
  document.body.dataset.magic = String(new DataView(glb).getUint32(0, true));
  document.body.dataset.joints = String(e.detail.result.skeleton.parents.length);
});
viewer.addEventListener('rignet-error', (e) => { document.body.dataset.error = e.detail.code + ': ' + e.detail.message; });
`;
const PAGE = (head: string, body: string) => `<!doctype html>
<html><head><meta charset="utf-8"><title>consumer</title>${head}</head>
<body><rignet-viewer src="./humanoid.glb" auto-rig style="width:320px;height:240px"></rignet-viewer>${body}</body></html>
`;

/** The packages imported by the package's JavaScript under `dir`, but not under `skip` (static and dynamic imports). */
function importedPackages(dir: string, skip?: string): Set<string> {
  const found = new Set<string>();
  for (const entry of readdirSync(dir, { withFileTypes: true, recursive: true })) {
    if (!entry.isFile() || !/\.m?js$/.test(entry.name) || (skip && entry.parentPath.startsWith(skip))) continue;
    const { importedFiles } = ts.preProcessFile(readFileSync(join(entry.parentPath, entry.name), 'utf8'), true, true);
    for (const { fileName: spec } of importedFiles) {
      if (spec.startsWith('.') || spec.startsWith('/') || spec.startsWith('node:') || builtinModules.includes(spec)) continue;
      found.add(spec.split('/').slice(0, spec.startsWith('@') ? 2 : 1).join('/'));
    }
  }
  return found;
}

// `rignet bench` measures a checkout of the repository (it builds the app with vite and drives
// Chromium with playwright) and says so elsewhere: the only imports the package does not declare.
const REPOSITORY_ONLY = new Set(['vite', 'playwright-core']);

describe('the npm package, installed outside the repository', () => {
  let project = '';
  let installed = '';

  beforeAll(() => {
    project = mkdtempSync(join(tmpdir(), 'rignet-consumer-'));
    const packs = join(project, 'packs');
    mkdirSync(packs);
    execFileSync('npm', ['pack', '--silent', '--pack-destination', packs], { cwd: REPO_ROOT, stdio: 'pipe' });
    const [tarball] = readdirSync(packs);
    installed = join(project, 'node_modules/rignet-web');
    mkdirSync(installed, { recursive: true });
    execFileSync('tar', ['-xzf', join(packs, tarball!), '-C', installed, '--strip-components=1']);
    for (const name of CONSUMER_PACKAGES) {
      const link = join(project, 'node_modules', name);
      mkdirSync(dirname(link), { recursive: true });
      symlinkSync(join(REPO_ROOT, 'node_modules', name), link, 'dir');
    }
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
    mkdirSync(join(project, 'public'));
    cpSync(SAMPLE, join(project, 'public/humanoid.glb'));
  }, 180_000);

  afterAll(() => {
    if (project) rmSync(project, { recursive: true, force: true });
  });

  it('packs the built library, its assets and the CLI, and nothing of the sources or the lab', () => {
    const files = readdirSync(installed, { recursive: true }).map(String);
    expect(files).toEqual(expect.arrayContaining(['lib/rignet.js', 'lib/node/index.js', 'lib/node/cli.js', 'lib/types/embed/index.d.ts', 'bin/rignet.mjs']));
    for (const kind of [/^lib\/assets\/rignet_core-.*\.wasm$/, /^lib\/assets\/ort-wasm-simd-threaded-.*\.wasm$/, /^lib\/assets\/joint-.*\.onnx$/, /^lib\/assets\/rigWorker-.*\.js$/]) {
      expect(files.some((f) => kind.test(f)), String(kind)).toBe(true);
    }
    // Of the sources, only the core module's declarations (lib/types refers to them).
    const sources = files.filter((f) => /^(web|wasm|models|tests|scripts|docs)\//.test(f) || (f.endsWith('.ts') && !f.endsWith('.d.ts')));
    expect(sources.filter((f) => !/^wasm(\/dist(\/rignet_core\.d\.mts)?)?$/.test(f))).toEqual([]);
    const pkg = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8'));
    expect(pkg.private).toBeUndefined();
    const declared = new Set([...Object.keys(pkg.dependencies ?? {}), ...Object.keys(pkg.peerDependencies ?? {})]);
    expect([...importedPackages(join(installed, 'lib'), join(installed, 'lib/node'))].filter((p) => !declared.has(p))).toEqual([]);
    expect([...importedPackages(join(installed, 'lib/node'))].filter((p) => !declared.has(p) && !REPOSITORY_ONLY.has(p))).toEqual([]);
  });

  it.skipIf(!HAVE_NETWORKS)(`rigs in a vite app built from it, and in a plain HTML page, offline${reason}`, async () => {
    writeFileSync(join(project, 'index.html'), PAGE('', `<script type="module" src="./main.js"></script>`));
    writeFileSync(join(project, 'main.js'), PAGE_SCRIPT('rignet-web'));
    execFileSync(process.execPath, [join(project, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'warn'], { cwd: project, stdio: 'pipe' });
    const app = join(project, 'dist');

    // The plain page: served from the project's root, the package's module by its path.
    const importMap = JSON.stringify({ imports: { three: '/node_modules/three/build/three.module.js', 'three/examples/jsm/': '/node_modules/three/examples/jsm/' } });
    mkdirSync(join(project, 'plain'));
    cpSync(SAMPLE, join(project, 'plain/humanoid.glb'));
    writeFileSync(join(project, 'plain/index.html'), PAGE(`<script type="importmap">${importMap}</script>`,
      `<script type="module">${PAGE_SCRIPT('/node_modules/rignet-web/lib/rignet.js')}</script>`));

    const browser = await launchBrowser({ width: 800, height: 600 });
    // The app as vite builds it by default (base '/'), at a host's root; the plain page with the
    // isolation headers and without them (COEP unsafe-none: no SharedArrayBuffer, one thread).
    const servers = [
      await startStaticServer(app, '/'),
      await startStaticServer(project, '/'),
      await startStaticServer(project, '/', { 'Cross-Origin-Embedder-Policy': 'unsafe-none' }),
    ];
    const pages = [
      { url: servers[0]!.url, isolated: true },
      { url: `${servers[1]!.url}plain/`, isolated: true },
      { url: `${servers[2]!.url}plain/`, isolated: false },
    ];
    try {
      for (const { url, isolated } of pages) {
        const page = await browser.context.newPage();
        const requests: string[] = [];
        const errors: string[] = [];
        page.on('request', (r) => requests.push(r.url()));
        page.on('pageerror', (e) => errors.push(e.message));
        await page.goto(url);
        await page.waitForFunction(() => document.body.dataset.magic || document.body.dataset.error, undefined, { timeout: 170_000 });
        const data = await page.evaluate(() => ({ ...document.body.dataset }));
        expect({ url, error: data.error, errors, registered: data.registered }).toEqual({ url, error: undefined, errors: [], registered: 'true' });
        expect(await page.evaluate(() => crossOriginIsolated)).toBe(isolated);
        expect(Number(data.joints)).toBeGreaterThan(10);
        expect(Number(data.magic)).toBe(GLTF_MAGIC);
        const origin = new URL(url).origin;
        expect(requests.filter((r) => new URL(r).origin !== origin && !r.startsWith('blob:') && !r.startsWith('data:'))).toEqual([]);
        // The networks, the core and onnxruntime's runtime came from the site, as emitted files.
        for (const asset of [/joint-[\w-]+\.onnx$/, /rignet_core-[\w-]+\.wasm$/, /ort-wasm-simd-threaded-[\w-]+\.wasm$/]) {
          expect(requests.some((r) => asset.test(r)), `${url}: ${asset}`).toBe(true);
        }
        await page.close();
      }
    } finally {
      for (const s of servers) await s.close();
      await browser.close();
    }
  });

  it.skipIf(!HAVE_NETWORKS)(`runs under Node: the rignet command and the API${reason}`, () => {
    const out = join(project, 'rigged.glb');
    const summary = join(project, 'summary.json');
    const cli = execFileSync(process.execPath, [join(installed, 'bin/rignet.mjs'), 'rig', join(project, 'public/humanoid.glb'), '-o', out, '--json', summary], { cwd: project, encoding: 'utf8' });
    expect(cli).toMatch(/rigged\.glb: \d+ joints, 4968 vertices/);
    expect(readFileSync(out).readUInt32LE(0)).toBe(GLTF_MAGIC);
    // With the optional peer installed, the networks run on the native onnxruntime.
    expect(JSON.parse(readFileSync(summary, 'utf8')).runtime).toBe('onnxruntime-node');

    const script = `
      import { readFile } from 'node:fs/promises';
      import { networkRigger, nodeEnvironment, nodeRuntime, rigModelFile, validateGlb } from 'rignet-web';
      const data = (await readFile('public/humanoid.glb')).buffer;
      const rigged = await rigModelFile([{ name: 'humanoid.glb', data }], networkRigger(nodeEnvironment));
      const report = await validateGlb(rigged.bytes);
      console.log(JSON.stringify({ joints: rigged.result.skeleton.parents.length, errors: report.errors, runtime: (await nodeRuntime()).name }));
    `;
    // The API on the wasm runtime, the browser's (what runs when onnxruntime-node is absent).
    const api = JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', script], { cwd: project, encoding: 'utf8', env: { ...process.env, RIGNET_ORT: 'web' } }));
    expect(api.errors).toBe(0);
    expect(api.runtime).toBe('onnxruntime-web');
    expect(api.joints).toBeGreaterThan(10);
  });

  it('type-checks a consumer of the API from the package\'s declarations', () => {
    writeFileSync(join(project, 'consumer.ts'), `
      import { RigClient, RignetViewerElement, parseModel, type RigResult } from 'rignet-web';
      export async function jointCount(data: ArrayBuffer, client: RigClient): Promise<number> {
        const model = await parseModel([{ name: 'x.glb', data }]);
        const viewer: RignetViewerElement | null = document.querySelector('rignet-viewer');
        const result: RigResult | undefined = viewer?.result ?? undefined;
        return (result?.skeleton.parents.length ?? 0) + model.fileName.length;
      }
    `);
    writeFileSync(join(project, 'tsconfig.json'), JSON.stringify({
      compilerOptions: { target: 'ES2022', module: 'ESNext', moduleResolution: 'bundler', strict: true, lib: ['ES2023', 'DOM'], types: [], noEmit: true, skipLibCheck: false },
      files: ['consumer.ts'],
    }));
    const tsc = join(project, 'node_modules/typescript/bin/tsc');
    expect(() => execFileSync(process.execPath, [tsc, '-p', project], { cwd: project, encoding: 'utf8', stdio: 'pipe' })).not.toThrow();
  });
});
