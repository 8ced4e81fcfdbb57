/**
 * The "Avatar" section of the side panel: the shown rig made an avatar (avatar/avatarRig.ts), its
 * humanoid labels listed with a select per joint so the user can fix any of them, clips to preview
 * (idle, walk, chain swing built in; BVH / GLB / VRMA / FBX from a file, retargeted), and the
 * Mixamo-named GLB and VRM 1.0 downloads with the clip baked in if asked.
 *
 * The preview shows the avatar object (in its own frame: metres, Y up, facing +Z) placed back
 * where the model stands, in place of the rig, and plays the clip through its own mixer; the
 * workspace hides its rig and skeleton overlay meanwhile (previewing callback). The section builds
 * its own controls inside #avatar-section.
 */
import { AnimationMixer, Matrix4, type AnimationAction, type AnimationClip, type Object3D } from 'three';
import { avatarClip, writeAvatarProfile, type AvatarProfile } from '../avatar/avatarExport.ts';
import { buildAvatarObject } from '../avatar/avatarObject.ts';
import { fittedBodyBones } from '../avatar/fitJoints.ts';
import { prepareAvatar, relabel, type AvatarRig } from '../avatar/avatarRig.ts';
import { HUMAN_BONES, missingBones, type HumanBoneName } from '../avatar/humanoidLabels.ts';
import { motionFromFile } from '../avatar/modelClip.ts';
import { BUILT_IN_CLIPS, clipsFor, type BuiltInClip } from '../avatar/proceduralClips.ts';
import type { SourceMotion } from '../avatar/sourceMotion.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import type { ExtractedMesh } from '../load/extractMesh.ts';
import type { Viewer } from '../view/viewer.ts';
import { offerDownload } from './offerDownload.ts';
import type { StatusKind } from './statusLine.ts';

export interface AvatarSource {
  object: Object3D;
  result: RigResult;
  extracted: ExtractedMesh;
  /** Files are named after it. */
  baseName: string;
}

export interface AvatarPanelEvents {
  source(): AvatarSource | null;
  status(message: string, kind?: StatusKind): void;
  /** The preview starts (true) or stops: the workspace hides or shows its own rig. */
  previewing(on: boolean): void;
  /** The user says the character is a biped: fit the humanoid body in place of the shown skeleton;
   * `done` runs once its rig is shown. */
  fitHumanoid(done: () => void): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
}

export class AvatarPanel {
  private readonly section: HTMLElement;
  private readonly summary = el('span', { className: 'panel-aside' });
  private readonly make = el('button', { type: 'button', className: 'button button-primary', textContent: 'Make avatar' });
  private readonly fit = el('button', {
    type: 'button', id: 'avatar-fit', className: 'button', hidden: true, textContent: 'It is a biped: fit a humanoid body',
    title: 'Replace the skeleton with the standard humanoid body (the 22 Mixamo body joints) fitted to the mesh',
  });
  private readonly height = el('input', { type: 'number', min: '0.1', max: '100', step: '0.01', placeholder: 'auto', title: 'Height in metres (humanoids: 1.7)' });
  private readonly tPose = el('input', { type: 'checkbox' });
  private readonly body = el('div');
  private readonly notes = el('p', { className: 'panel-note' });
  private readonly labels = el('div');
  private readonly clipSelect = el('select');
  private readonly clipFile = el('input', { type: 'file', accept: '.bvh,.glb,.gltf,.vrma,.fbx', hidden: true });
  private readonly play = el('button', { type: 'button', className: 'button', textContent: 'Play' });
  private readonly bake = el('input', { type: 'checkbox' });
  private readonly vrmName = el('input', { type: 'text', placeholder: 'model name' });
  private readonly vrmAuthor = el('input', { type: 'text', placeholder: 'author' });
  private readonly vrmLicense = el('input', { type: 'url', placeholder: 'licence URL (optional)' });
  private readonly mixamo = el('button', { type: 'button', className: 'button', textContent: 'Mixamo GLB' });
  private readonly vrm = el('button', { type: 'button', className: 'button', textContent: 'VRM' });
  private readonly named = el('button', { type: 'button', className: 'button', textContent: 'Named GLB' });
  private readonly report = el('p', { className: 'panel-note avatar-report', hidden: true });

  private result: RigResult | null = null;
  private avatar: AvatarRig | null = null;
  private rigged: RiggedObject | null = null;
  private motion: SourceMotion | null = null;
  private mixer: AnimationMixer | null = null;
  private action: AnimationAction | null = null;
  private frame = 0;
  private lastTime = 0;
  private shownLabels = '';

  constructor(private readonly viewer: Viewer, private readonly events: AvatarPanelEvents) {
    const found = document.getElementById('avatar-section');
    if (!found) throw new Error('page is missing #avatar-section');
    this.section = found;
    this.labels.style.cssText = 'max-height: 14rem; overflow: auto; display: grid; gap: 0.25rem;';
    this.showBody(false);
    const field = (label: string, input: HTMLElement) => el('label', { className: 'field' }, el('span', { textContent: label }), input);
    const check = (input: HTMLInputElement, label: string) => el('label', { className: 'check' }, input, label);
    this.section.replaceChildren(
      el('h2', { id: 'avatar-title', className: 'panel-title' }, 'Avatar ', this.summary),
      el('p', { className: 'panel-note', textContent: 'Metres, Y up, facing +Z, humanoid bones labelled, for VRM and Mixamo tools.' }),
      field('Height (m)', this.height),
      check(this.tPose, ' Straighten the arms to a T-pose'),
      el('div', { className: 'panel-row' }, this.make),
      this.body,
    );
    this.body.append(
      this.notes,
      el('div', { className: 'panel-row' }, this.fit),
      this.labels,
      field('Clip', this.clipSelect),
      this.clipFile,
      el('div', { className: 'panel-row' }, this.play),
      check(this.bake, ' Include the clip in the files'),
      field('VRM name', this.vrmName),
      field('VRM author', this.vrmAuthor),
      field('VRM licence', this.vrmLicense),
      el('div', { className: 'panel-row' }, this.mixamo, this.vrm, this.named),
      this.report,
    );
    this.make.addEventListener('click', () => this.makeAvatar());
    // The fitted rig comes back as a new shown rig (show()); the avatar is then made from it.
    this.fit.addEventListener('click', () => this.events.fitHumanoid(() => this.makeAvatar()));
    this.clipSelect.addEventListener('change', () => {
      if (this.clipSelect.value === 'file') this.clipFile.click();
      this.stop();
    });
    this.clipFile.addEventListener('change', () => void this.loadClipFile());
    this.play.addEventListener('click', () => (this.action ? this.stop() : this.playClip()));
    this.mixamo.addEventListener('click', () => void this.download('mixamo'));
    this.vrm.addEventListener('click', () => void this.download('vrm'));
    this.named.addEventListener('click', () => void this.download('avatar'));
    this.vrmAuthor.addEventListener('input', () => this.vrmAuthor.removeAttribute('aria-invalid'));
  }

  hide(): void {
    this.stop();
    this.section.hidden = true;
  }

  /** The shown rig; enabled is false while it is being edited or recomputed. */
  show(result: RigResult, enabled: boolean): void {
    this.section.hidden = false;
    if (result !== this.result) {
      this.stop();
      this.result = result;
      this.avatar = null;
      this.rigged = null;
      this.showBody(false);
      this.summary.textContent = '';
      this.shownLabels = '';
    }
    for (const control of [this.make, this.play, this.named, this.fit]) control.disabled = !enabled;
    this.mixamo.disabled = this.vrm.disabled = !enabled || !this.avatar?.humanoid;
    if (!enabled) this.stop();
  }

  // ---------------------------------------------------------------- the avatar and its labels

  private makeAvatar(): void {
    const source = this.events.source();
    if (!source) return;
    this.stop();
    try {
      const height = Number(this.height.value);
      this.avatar = prepareAvatar(source.result, { tPose: this.tPose.checked, height: this.height.value && height > 0 ? height : undefined });
      this.rigged = null;
      this.vrmName.value ||= source.baseName;
      this.showAvatar();
      this.events.status(`Avatar: ${this.avatar.humanoid ? 'humanoid' : 'not a humanoid, joints named by shape'}.${this.avatar.notes.length ? ` ${this.avatar.notes.join('; ')}.` : ''}`);
    } catch (error) {
      this.events.status((error as Error).message ?? String(error), 'error');
    }
  }

  private showAvatar(): void {
    const avatar = this.avatar!;
    this.showBody(true);
    const missing = missingBones(avatar.labels);
    this.summary.textContent = avatar.humanoid ? `humanoid · ${avatar.labels.filter(Boolean).length} bones` : `not humanoid${missing.length < 15 ? ` · missing ${missing.length}` : ''}`;
    this.notes.textContent = avatar.notes.length ? avatar.notes.join('; ') + '.' : 'Nothing needed fixing.';
    // The fit is offered unless the rig shown is a fitted body already: to a character not read as
    // a humanoid (the user knows it is a biped), and to one that is, for the full standard body.
    this.fit.hidden = this.result !== null && fittedBodyBones(this.result.skeleton.names) !== null;
    this.fit.textContent = avatar.humanoid ? 'Fit the standard humanoid body' : 'It is a biped: fit a humanoid body';
    const key = avatar.labels.join(',') + avatar.result.skeleton.names.join(',');
    if (key !== this.shownLabels) {
      this.shownLabels = key;
      this.labels.replaceChildren(...avatar.labels.map((bone, j) => this.labelRow(j, bone)));
    }
    const kinds = clipsFor(avatar.humanoid);
    const chosen = this.clipSelect.value;
    this.clipSelect.replaceChildren(
      ...kinds.map((k) => new Option(BUILT_IN_CLIPS[k], k)),
      ...(avatar.humanoid ? [new Option(this.motion ? `File: ${this.motion.name}` : 'From a file…', 'file')] : []),
    );
    if ([...this.clipSelect.options].some((o) => o.value === chosen)) this.clipSelect.value = chosen;
    this.mixamo.disabled = this.vrm.disabled = !avatar.humanoid;
  }

  private labelRow(joint: number, bone: HumanBoneName | null): HTMLElement {
    const avatar = this.avatar!;
    const select = el('select', { title: 'Humanoid bone of this joint' });
    select.append(new Option('—', ''), ...HUMAN_BONES.map((b) => new Option(b, b)));
    select.value = bone ?? '';
    select.addEventListener('change', () => {
      this.stop();
      this.avatar = relabel(this.avatar!, joint, (select.value || null) as HumanBoneName | null);
      this.rigged = null;
      this.showAvatar();
    });
    const was = avatar.inputNames[joint] || '(added)';
    return el('label', { className: 'field' }, el('span', { textContent: was, title: avatar.result.skeleton.names[joint]! }), select);
  }

  /** The controls below "Make avatar", spaced like the panel's own rows (inline style: no CSS file of ours). */
  private showBody(on: boolean): void {
    this.body.style.cssText = on ? 'display: grid; gap: 0.6rem;' : 'display: none;';
  }

  // ---------------------------------------------------------------- clips and the preview

  private async loadClipFile(): Promise<void> {
    const file = this.clipFile.files?.[0];
    this.clipFile.value = '';
    if (!file) return;
    try {
      this.motion = await motionFromFile({ name: file.name, data: await file.arrayBuffer() });
      this.events.status(`${file.name}: ${this.motion.labels.filter(Boolean).length} humanoid bones (by ${this.motion.labelledBy}).`);
      if (this.avatar) this.showAvatar();
      this.clipSelect.value = 'file';
    } catch (error) {
      this.events.status((error as Error).message ?? String(error), 'error');
    }
  }

  /** The avatar object, built once per avatar (labels rename its bones, so a relabel rebuilds it). */
  private avatarObject(): RiggedObject | null {
    const source = this.events.source();
    if (!source || !this.avatar) return null;
    this.rigged ??= buildAvatarObject(source.object, source.result, this.avatar, { extracted: source.extracted });
    return this.rigged;
  }

  private currentClip(rigged: RiggedObject): AnimationClip | null {
    const kind = this.clipSelect.value;
    if (kind === 'file') return this.motion ? avatarClip(this.motion, this.avatar!, rigged) : null;
    return avatarClip(kind as BuiltInClip, this.avatar!, rigged);
  }

  private playClip(): void {
    try {
      const rigged = this.avatarObject();
      if (!rigged) return;
      const clip = this.currentClip(rigged);
      if (!clip) return;
      // Shown where the model stands: the avatar frame mapped back by the hips' (or root's) transform.
      const avatar = this.avatar!;
      const anchor = Math.max(0, avatar.labels.indexOf('hips'));
      rigged.group.matrixAutoUpdate = false;
      rigged.group.userData.avatarPreview = true;
      rigged.group.matrix.copy(new Matrix4().copy(avatar.bindTransforms[anchor] ?? avatar.bindTransforms[avatar.result.skeleton.root]!).invert());
      this.viewer.overlay.add(rigged.group);
      this.events.previewing(true);
      this.mixer = new AnimationMixer(rigged.group);
      this.action = this.mixer.clipAction(clip);
      this.action.play();
      this.play.textContent = 'Stop';
      this.lastTime = performance.now();
      const tick = (time: number) => {
        if (!this.mixer) return;
        this.mixer.update(Math.min(0.1, Math.max(0, (time - this.lastTime) / 1000)));
        this.lastTime = time;
        this.viewer.renderNow();
        this.frame = requestAnimationFrame(tick);
      };
      this.frame = requestAnimationFrame(tick);
    } catch (error) {
      this.stop();
      this.events.status((error as Error).message ?? String(error), 'error');
    }
  }

  private stop(): void {
    if (!this.mixer) return;
    cancelAnimationFrame(this.frame);
    this.mixer.stopAllAction();
    // The clip moved the bones; the next preview builds the object afresh.
    if (this.rigged) this.mixer.uncacheRoot(this.rigged.group);
    this.rigged = null;
    for (const child of [...this.viewer.overlay.children]) if (child.userData.avatarPreview) this.viewer.overlay.remove(child);
    this.mixer = null;
    this.action = null;
    this.play.textContent = 'Play';
    this.events.previewing(false);
    this.viewer.requestRender();
  }

  // ---------------------------------------------------------------- downloads

  /** What the last download said, next to its buttons, until the next one. */
  private showReport(text: string, kind: 'info' | 'error'): void {
    this.report.hidden = false;
    this.report.textContent = text;
    this.report.dataset.kind = kind;
  }

  private async download(profile: AvatarProfile): Promise<void> {
    const source = this.events.source();
    if (!source || !this.avatar) return;
    // VRM 1.0 requires meta.authors: ask for it here, where the user pressed, not after a silent no-op.
    if (profile === 'vrm' && !this.vrmAuthor.value.trim()) {
      this.vrmAuthor.setAttribute('aria-invalid', 'true');
      this.vrmAuthor.focus();
      this.showReport('A VRM file must name its author: type it under "VRM author", then press VRM again.', 'error');
      return;
    }
    this.stop();
    const button = profile === 'vrm' ? this.vrm : profile === 'mixamo' ? this.mixamo : this.named;
    button.disabled = true;
    try {
      // A fresh object: the preview's is placed and posed in the view.
      const rigged = buildAvatarObject(source.object, source.result, this.avatar, { extracted: source.extracted });
      const animation = this.bake.checked ? this.currentClip(rigged) ?? undefined : undefined;
      const meta = { name: this.vrmName.value || source.baseName, authors: [this.vrmAuthor.value], licenseUrl: this.vrmLicense.value || undefined };
      const warnings: string[] = [];
      const { bytes, validation } = await writeAvatarProfile(profile, this.avatar, rigged, { meta, animation, warnings });
      const name = `${source.baseName}_${profile === 'avatar' ? 'named' : profile}.${profile === 'vrm' ? 'vrm' : 'glb'}`;
      offerDownload(new Blob([bytes], { type: 'model/gltf-binary' }), name);
      this.showReport(`${name}, ${Math.round(bytes.byteLength / 1e3)} kB. glTF validator: ${validation.errors} errors, ${validation.warnings} warnings.${warnings.length ? ` ${warnings.join('; ')}.` : ''}`, 'info');
      document.body.dataset.avatarExported = JSON.stringify({ profile, errors: validation.errors, bytes: bytes.byteLength });
    } catch (error) {
      const message = (error as Error).message ?? String(error);
      this.showReport(message, 'error');
      this.events.status(message, 'error');
    } finally {
      button.disabled = false;
    }
  }
}

