/**
 * The "Rig" section of the side panel: the Rig and Cancel buttons, a progress bar per pipeline
 * stage (after one for loading the networks, when a request waits for them), the message line
 * (rigMessageLine.ts: errors name the stage and the problem, a failure stays with its retry until
 * dismissed), the "file's own rig" button, and
 * the joint detection controls that re-cluster without re-running the networks: level of detail
 * (mean-shift bandwidth h, normalised units, starting at the network's learnt h), density threshold
 * (a log slider, 1e-6 .. 1e-2) and left/right symmetry; and the model's up axis, which changes what
 * the networks see, so changing it after a rig rigs again. A finding's re-detect fix moves the
 * level of detail one step (and may turn symmetry on) as a user would. Each rig shown comes with
 * the controls as they stood for it (controlsFor), and showing a rig again (undo / redo) sets them
 * back (setDetail). It only shows state and reports clicks.
 */
import type { StageName } from '../base/types.ts';
import { DEFAULT_THRESHOLD } from '../rig/clusteringDefaults.ts';
import type { ClusterOptions } from '../rig/clusterJoints.ts';
import type { UpAxis } from '../rig/orientation.ts';
import type { RigOptions } from '../rig/rig.ts';
import { steppedBandwidth } from './findingFix.ts';
import { RigMessageLine, type MessageKind, type Retry } from './rigMessageLine.ts';
import { formatSeconds, type StageTimes } from './rigTimes.ts';
import type { RigControls } from './rigState.ts';

export interface RigPanelEvents {
  rig(options: RigOptions): void;
  cancel(): void;
  showFileRig(): void;
  /** A detection control was released: re-cluster with these options. */
  recluster(options: ClusterOptions): void;
}

const STAGES: StageName[] = ['preprocess', 'joints', 'connectivity', 'skinning'];
/** The slider starts at the pipeline's default threshold (chosen on val). While it is there the
 * default itself is asked for, not the slider's rounding of it, so a fresh rig from the app is the
 * CLI's and the eval's, fallback included (clusterJoints lowers or raises only the default). */
const DEFAULT_THRESHOLD_LOG10 = Math.log10(DEFAULT_THRESHOLD);

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

export class RigPanel {
  private readonly run = byId<HTMLButtonElement>('rig-run');
  private readonly cancelButton = byId<HTMLButtonElement>('rig-cancel');
  private readonly fileRig = byId<HTMLButtonElement>('rig-file');
  private readonly message = new RigMessageLine(byId<HTMLParagraphElement>('rig-message'));
  private readonly detail = byId<HTMLFieldSetElement>('rig-detail');
  private readonly bandwidth = byId<HTMLInputElement>('bandwidth');
  private readonly bandwidthValue = byId<HTMLOutputElement>('bandwidth-value');
  private readonly threshold = byId<HTMLInputElement>('threshold');
  private readonly thresholdValue = byId<HTMLOutputElement>('threshold-value');
  private readonly symmetry = byId<HTMLInputElement>('symmetry');
  private readonly up = byId<HTMLSelectElement>('up-axis');
  private readonly stageList = byId<HTMLOListElement>('rig-stages');
  private readonly stageRows = new Map<StageName, HTMLElement>();
  /** "Loading networks": shown only for a request that waits for the worker to load them. */
  private readonly loadRow = document.querySelector<HTMLElement>('#rig-stages [data-stage="load"]')!;
  /** The learnt bandwidth of the current network rig, if any: the detail slider starts there. */
  private learnt: number | undefined;

  constructor(private readonly events: RigPanelEvents) {
    for (const stage of STAGES) this.stageRows.set(stage, document.querySelector<HTMLElement>(`#rig-stages [data-stage="${stage}"]`)!);
    this.run.addEventListener('click', () => events.rig(this.rigOptions()));
    // A network rig on show was made for the old up axis: make it again. Otherwise the next Rig uses it.
    this.up.addEventListener('change', () => { if (this.learnt !== undefined && !this.run.disabled) events.rig(this.rigOptions()); });
    this.cancelButton.addEventListener('click', () => events.cancel());
    this.fileRig.addEventListener('click', () => events.showFileRig());
    for (const input of [this.bandwidth, this.threshold]) {
      input.addEventListener('input', () => this.showValues());
      // 'change' fires when the thumb is let go: one re-cluster per adjustment, not per pixel.
      input.addEventListener('change', () => events.recluster(this.clusterOptions(true)));
    }
    this.symmetry.addEventListener('change', () => events.recluster(this.clusterOptions(true)));
    this.threshold.value = String(DEFAULT_THRESHOLD_LOG10);
    this.showValues();
  }

  /** A model is loaded (or not); `skinned`: it has a rig of its own to show. */
  setModel(loaded: boolean, skinned: boolean): void {
    this.run.disabled = !loaded;
    this.fileRig.hidden = !skinned;
    this.resetStages();
    this.setDetail(undefined);
    this.showMessage(null);
    // The up axis was set for the last model: a new one starts at +y again, and is told so.
    const was = this.up.value;
    if (loaded && was !== '+y') {
      this.up.value = '+y';
      this.showMessage(`The up axis is back to +y for this model (it was ${was} for the last one).`);
    }
  }

  /** While a request runs: Cancel instead of Rig, controls locked. */
  setBusy(busy: boolean): void {
    this.run.hidden = busy;
    this.cancelButton.hidden = !busy;
    this.fileRig.disabled = busy;
    this.detail.disabled = busy || this.learnt === undefined;
  }

  /** Starts showing a request's progress; `stages`: those it will run (the others stay blank).
   * loading: the worker may still be loading the networks: "Loading networks" is busy first. */
  startStages(stages: StageName[], loading: boolean): void {
    this.resetStages();
    this.stageList.hidden = false;
    for (const stage of STAGES) this.stageRows.get(stage)!.classList.toggle('is-skipped', !stages.includes(stage));
    this.loadRow.hidden = !loading;
    if (loading) this.loadRow.classList.add('is-active');
    else this.progress(stages[0]!);
  }

  /** A progress message: `stage` has started; the stages before it are done (and so is the load:
   * the worker reports a stage once it has its networks). */
  progress(stage: StageName): void {
    this.loadRow.classList.replace('is-active', 'is-done');
    const at = STAGES.indexOf(stage);
    STAGES.forEach((s, i) => {
      const row = this.stageRows.get(s)!;
      if (row.classList.contains('is-skipped')) return;
      row.classList.toggle('is-done', i < at);
      row.classList.toggle('is-active', i === at);
    });
  }

  /** The request finished: every stage it ran is done, with its time, after the wait for the
   * networks when it waited (stageTimes). */
  finishStages(seconds: StageTimes): void {
    this.loadRow.hidden = seconds.load === undefined;
    this.loadRow.classList.remove('is-active');
    this.loadRow.classList.toggle('is-done', seconds.load !== undefined);
    this.loadRow.querySelector('.stage-time')!.textContent = seconds.load === undefined ? '' : formatSeconds(seconds.load);
    for (const stage of STAGES) {
      const row = this.stageRows.get(stage)!;
      row.classList.remove('is-active');
      if (row.classList.contains('is-skipped')) continue;
      row.classList.add('is-done');
      const s = seconds[stage];
      row.querySelector('.stage-time')!.textContent = s !== undefined && s > 0 ? formatSeconds(s) : '';
    }
  }

  /** A failed or cancelled request: the active stage stops where it was. */
  stopStages(): void {
    for (const row of [this.loadRow, ...this.stageRows.values()]) row.classList.remove('is-active');
  }

  /** Blank bars, hidden until the next request. */
  resetStages(): void {
    this.stageList.hidden = true;
    this.loadRow.hidden = true;
    for (const row of [this.loadRow, ...this.stageRows.values()]) {
      row.classList.remove('is-active', 'is-done', 'is-skipped');
      row.querySelector('.stage-time')!.textContent = '';
    }
  }

  /**
   * The controls a new rig comes with. learntBandwidth: the network's, for a network rig (undefined
   * otherwise); used: the bandwidth its joints came from (a coarser one than learnt when the check
   * chose it). A fresh network rig (keepSlider false, or none before it) starts the level of detail
   * at `used` and the threshold at the default; an update keeps the controls as they are.
   */
  controlsFor(learntBandwidth: number | undefined, keepSlider: boolean, used = learntBandwidth): RigControls {
    const reset = learntBandwidth !== undefined && (this.learnt === undefined || !keepSlider);
    return {
      bandwidth: reset ? used ?? learntBandwidth : Number(this.bandwidth.value),
      thresholdLog10: reset ? DEFAULT_THRESHOLD_LOG10 : Number(this.threshold.value),
      symmetry: this.symmetry.checked,
      up: this.up.value as UpAxis,
    };
  }

  /** The detection controls work on a network rig only (they re-cluster its joint field):
   * learntBandwidth undefined hides them. `controls`: the rig's, set on them. */
  setDetail(learntBandwidth: number | undefined, controls?: RigControls): void {
    this.learnt = learntBandwidth;
    this.detail.disabled = learntBandwidth === undefined;
    this.detail.hidden = learntBandwidth === undefined;
    if (controls) {
      this.bandwidth.value = String(controls.bandwidth);
      this.threshold.value = String(controls.thresholdLog10);
      this.symmetry.checked = controls.symmetry;
      this.up.value = controls.up;
    }
    this.showValues();
  }

  /** Whether the level of detail can go one step `detail` from where it is (a network rig, no request running). */
  canRedetect(detail: 'lower' | 'higher'): boolean {
    return !this.detail.disabled && this.steppedBandwidth(detail) !== Number(this.bandwidth.value);
  }

  /** A finding's re-detect fix: the level of detail one step lower or higher (symmetry on if asked),
   * then re-clustered as if the controls were moved. */
  redetect(detail: 'lower' | 'higher', symmetry: boolean): void {
    if (!this.canRedetect(detail)) return;
    this.bandwidth.value = String(this.steppedBandwidth(detail));
    if (symmetry) this.symmetry.checked = true;
    this.showValues();
    this.events.recluster(this.clusterOptions(true));
  }

  showMessage(text: string | null, kind: MessageKind = 'info'): void {
    this.message.show(text, kind);
  }

  /** A failed request: its message stays, with Dismiss and, when given, the retry. */
  showFailure(text: string, retry: Retry | null): void {
    this.message.fail(text, retry);
  }

  /** The up axis chosen: how a request that prepares the mesh afresh (not a fresh rig) prepares it. */
  get upAxis(): UpAxis {
    return this.up.value as UpAxis;
  }

  /** A fresh rig: h left to the network, the chosen up axis. */
  private rigOptions(): RigOptions {
    return { ...this.clusterOptions(false), up: this.upAxis };
  }

  /** The options of the controls; `withBandwidth` false leaves h to the network (a fresh rig). */
  private clusterOptions(withBandwidth: boolean): ClusterOptions {
    return {
      ...(withBandwidth ? { bandwidth: Number(this.bandwidth.value) } : {}),
      ...(this.thresholdAtDefault() ? {} : { threshold: 10 ** Number(this.threshold.value) }),
      symmetry: this.symmetry.checked,
    };
  }

  /** The slider's value one level of detail away, on the slider's step as the slider would hold it. */
  private steppedBandwidth(detail: 'lower' | 'higher'): number {
    const [min, max, step] = [Number(this.bandwidth.min), Number(this.bandwidth.max), Number(this.bandwidth.step)];
    const h = steppedBandwidth(Number(this.bandwidth.value), detail, min, max);
    return Number((min + Math.round((h - min) / step) * step).toFixed(6));
  }

  /** Within half a slider step of the default. */
  private thresholdAtDefault(): boolean {
    return Math.abs(Number(this.threshold.value) - DEFAULT_THRESHOLD_LOG10) <= Number(this.threshold.step) / 2 + 1e-9;
  }

  private showValues(): void {
    const h = Number(this.bandwidth.value);
    const learnt = this.learnt !== undefined && Math.abs(h - this.learnt) < 5e-4 ? ' (learnt)' : '';
    this.bandwidthValue.textContent = `h = ${h.toFixed(3)}${learnt}`;
    this.thresholdValue.textContent = this.thresholdAtDefault() ? `${scientific(DEFAULT_THRESHOLD)} (default)` : scientific(10 ** Number(this.threshold.value));
  }
}

const SUPERSCRIPT: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/** 3.2e-5 -> "3.2 × 10⁻⁵". */
function scientific(x: number): string {
  const [mantissa, exponent] = x.toExponential(1).split('e') as [string, string];
  return `${mantissa} × 10${[...exponent.replace('+', '')].map((c) => SUPERSCRIPT[c] ?? c).join('')}`;
}
