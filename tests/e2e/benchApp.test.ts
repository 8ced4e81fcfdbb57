// The app path of `rignet bench --browser` (browserBenchRunner.ts runApp): a bench input written as
// a .glb is given to the app's file picker from disk, rigged with the real networks in the app's
// worker (its networks loaded as the page opened) and drawn, and the renderer's sampled peak memory
// is reported for each step. Small input
// (1K vertices): this checks the measurement works with the app as it is, not the figures.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { meshGlb, meshOfSize } from '../../web/src/bench/benchMeshes.ts';
import { runApp } from '../../web/src/cli/browserBenchRunner.ts';
import { openModelFiles } from '../../web/src/cli/modelFiles.ts';
import { loadCore } from '../../web/src/core/loadCore.ts';
import { REPO_ROOT, startDevServer } from './harness.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f)) && existsSync(SAMPLE);
const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/{joint,bone,root,skin}.onnx or the sample are missing)';

describe('bench: the app on a dropped file', () => {
  let server: Awaited<ReturnType<typeof startDevServer>> | undefined;

  afterAll(async () => {
    await server?.close();
  });

  it.skipIf(!HAVE_NETWORKS)(`opens, rigs and draws a 1K-vertex .glb, with the peak memory of each step${reason}`, async () => {
    const mesh = meshOfSize(await loadCore(), (await openModelFiles([SAMPLE])).mesh, 1000);
    const glb = Buffer.from(meshGlb(mesh, 'bench-1000'));
    server = await startDevServer();
    const app = await runApp(server.url, 'bench-1000.glb', glb, 170_000);
    expect(app).toMatchObject({ fileName: 'bench-1000.glb', fileBytes: glb.byteLength, viewport: '1280 x 800', vertices: 1000, triangles: mesh.faces.length / 3 });
    expect(app.joints).toBeGreaterThan(1);
    expect(app.openMs).toBeGreaterThan(0);
    expect(app.rigMs).toBeGreaterThan(0);
    // Peaks so far: they only grow. The first is the page with its worker, which loaded the core and
    // the networks as the page opened (runApp waits for that): a hundred MiB at least.
    expect(app.startedMiB).toBeGreaterThan(100);
    expect(app.openedMiB).toBeGreaterThanOrEqual(app.startedMiB);
    expect(app.peakMiB).toBeGreaterThanOrEqual(app.openedMiB);
  }, 200_000);
});
