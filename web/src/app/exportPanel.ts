/**
 * The "Export" section: Download GLB (the rigged model with its top-4 influences per vertex,
 * optionally with the motion test clip baked in, checked by the Khronos validator before it is
 * offered; the verdict is shown) and Download rig_info (RigNet's text format, on the rig's mesh).
 *
 * The file is always written from the rig's rest pose and the model's own materials, whatever
 * the view shows at the moment (a pose, a heat map). The exporter and the validator are loaded on
 * first use: the validator alone is larger than the rest of the page.
 */
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import { motionTestClip } from '../export/motionTest.ts';
import { formatRigInfo } from '../export/rigInfo.ts';
import { offerDownload } from './offerDownload.ts';

export interface ExportSource {
  rigged: RiggedObject;
  result: RigResult;
  /** e.g. "humanoid" for humanoid.glb: files are named after it. */
  baseName: string;
  /** Runs fn with the rig at rest and in its own materials. */
  asIs<T>(fn: () => Promise<T>): Promise<T>;
}

export interface ExportOutcome {
  errors: number;
  warnings: number;
  bytes: number;
}

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

export class ExportPanel {
  private readonly section = byId<HTMLElement>('export-section');
  private readonly clip = byId<HTMLInputElement>('export-clip');
  private readonly glb = byId<HTMLButtonElement>('export-glb');
  private readonly rigInfo = byId<HTMLButtonElement>('export-riginfo');
  private readonly report = byId<HTMLParagraphElement>('export-report');
  private busy = false;

  constructor(private readonly source: () => ExportSource | null, private readonly onError: (message: string) => void) {
    this.glb.addEventListener('click', () => void this.downloadGlb());
    this.rigInfo.addEventListener('click', () => this.downloadRigInfo());
  }

  hide(): void {
    this.section.hidden = true;
    this.showReport(null);
  }

  /** stale: the skeleton was edited since the rig, so the files would not hold the edits. */
  show(enabled: boolean, stale: boolean): void {
    this.section.hidden = false;
    this.glb.disabled = !enabled || this.busy;
    this.rigInfo.disabled = !enabled || this.busy;
    if (stale) this.showReport('The files hold the last computed rig: update it to include your edits.', 'stale');
    else if (this.report.dataset.kind === 'stale') this.showReport(null);
  }

  /** Writes, validates and offers the GLB; resolves with the validator's counts (null if nothing to export). */
  async downloadGlb(): Promise<ExportOutcome | null> {
    const s = this.source();
    if (!s || this.busy) return null;
    this.busy = true;
    this.glb.disabled = true;
    this.glb.textContent = 'Exporting…';
    try {
      const [{ exportGlb }, { validateGlb }] = await Promise.all([import('../export/exportGlb.ts'), import('../export/validateGlb.ts')]);
      const warnings: string[] = [];
      const animation = this.clip.checked ? motionTestClip(s.result.skeleton) : undefined;
      const glb = await s.asIs(() => exportGlb(s.rigged.group, { influences: 4, animation, warnings }));
      const verdict = await validateGlb(glb);
      offerDownload(new Blob([glb], { type: 'model/gltf-binary' }), `${s.baseName}_rigged.glb`);
      const size = glb.byteLength < 1e6 ? `${Math.round(glb.byteLength / 1e3)} kB` : `${(glb.byteLength / 1e6).toFixed(1)} MB`;
      const plural = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;
      const notes = warnings.length ? ` ${warnings.join('; ')}.` : '';
      this.showReport(`${s.baseName}_rigged.glb, ${size}. glTF validator: ${plural(verdict.errors, 'error')}, ${plural(verdict.warnings, 'warning')}.${notes}`,
        verdict.errors > 0 ? 'error' : verdict.warnings > 0 || warnings.length ? 'warning' : 'ok');
      document.body.dataset.exported = JSON.stringify({ errors: verdict.errors, warnings: verdict.warnings, bytes: glb.byteLength });
      return { errors: verdict.errors, warnings: verdict.warnings, bytes: glb.byteLength };
    } catch (error) {
      this.onError((error as Error).message ?? String(error));
      return null;
    } finally {
      this.busy = false;
      this.glb.disabled = false;
      this.glb.textContent = 'Download GLB';
    }
  }

  downloadRigInfo(): void {
    const s = this.source();
    if (!s) return;
    try {
      const text = formatRigInfo(s.result.skeleton, s.result.influences);
      offerDownload(new Blob([text], { type: 'text/plain' }), `${s.baseName}_rig.txt`);
    } catch (error) {
      this.onError((error as Error).message ?? String(error));
    }
  }

  private showReport(text: string | null, kind: 'ok' | 'warning' | 'error' | 'stale' = 'ok'): void {
    this.report.hidden = !text;
    this.report.textContent = text ?? '';
    this.report.dataset.kind = kind;
  }
}

