/**
 * The "Skeleton" section of the side panel: which joint is selected (also choosable by name), how
 * the surface is coloured (shaded, the selected joint's weights, weight problems), the edit buttons
 * with undo / redo, and the "update the rig" choice once the skeleton was edited: keep the edited
 * bones and compute new weights, or re-connect the joints into bones first. It only shows state
 * and reports clicks; the workspace makes the edits.
 */
import type { Skeleton } from '../base/types.ts';
import type { HeatmapMode } from '../view/weightHeatmap.ts';

export interface SkeletonPanelEvents {
  select(joint: number | null): void;
  look(mode: HeatmapMode): void;
  split(): void;
  remove(): void;
  pickParent(): void;
  makeRoot(): void;
  undo(): void;
  redo(): void;
  updateWeights(): void;
  reconnect(): void;
}

export interface SkeletonPanelState {
  skeleton: Skeleton;
  selected: number | null;
  /** The skeleton differs from the last rig's. */
  edited: boolean;
  /** A request is running: edits wait. */
  busy: boolean;
  undoLabel: string | null;
  redoLabel: string | null;
  /** Waiting for the click on the new parent. */
  pickingParent: boolean;
}

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

export class SkeletonPanel {
  private readonly section = byId<HTMLElement>('skeleton-section');
  private readonly summary = byId<HTMLElement>('skeleton-summary');
  private readonly jointSelect = byId<HTMLSelectElement>('joint-select');
  private readonly lookNote = byId<HTMLParagraphElement>('look-note');
  private readonly outsideNote = byId<HTMLParagraphElement>('joint-outside');
  private readonly split = byId<HTMLButtonElement>('joint-split');
  private readonly remove = byId<HTMLButtonElement>('joint-delete');
  private readonly parent = byId<HTMLButtonElement>('joint-parent');
  private readonly root = byId<HTMLButtonElement>('joint-root');
  private readonly undo = byId<HTMLButtonElement>('edit-undo');
  private readonly redo = byId<HTMLButtonElement>('edit-redo');
  private readonly pending = byId<HTMLElement>('edit-pending');
  private readonly updateWeights = byId<HTMLButtonElement>('update-weights');
  private readonly reconnect = byId<HTMLButtonElement>('update-reconnect');
  private readonly lookInputs = [...document.querySelectorAll<HTMLInputElement>('input[name="look"]')];
  private shownNames = '';

  constructor(events: SkeletonPanelEvents) {
    this.jointSelect.addEventListener('change', () => events.select(this.jointSelect.value === '' ? null : Number(this.jointSelect.value)));
    for (const input of this.lookInputs) input.addEventListener('change', () => input.checked && events.look(input.value as HeatmapMode));
    this.split.addEventListener('click', () => events.split());
    this.remove.addEventListener('click', () => events.remove());
    this.parent.addEventListener('click', () => events.pickParent());
    this.root.addEventListener('click', () => events.makeRoot());
    this.undo.addEventListener('click', () => events.undo());
    this.redo.addEventListener('click', () => events.redo());
    this.updateWeights.addEventListener('click', () => events.updateWeights());
    this.reconnect.addEventListener('click', () => events.reconnect());
  }

  hide(): void {
    this.section.hidden = true;
    this.shownNames = '';
  }

  show(state: SkeletonPanelState): void {
    const { skeleton, selected, edited, busy } = state;
    this.section.hidden = false;
    const count = skeleton.parents.length;
    this.summary.textContent = `${count} joint${count === 1 ? '' : 's'} · root ${skeleton.names[skeleton.root]}`;

    // Rebuild the joint list only when the names changed (keeps the open dropdown stable).
    const names = skeleton.names.join('\n');
    if (names !== this.shownNames) {
      this.shownNames = names;
      this.jointSelect.replaceChildren(new Option('None', ''), ...skeleton.names.map((name, j) => new Option(j === skeleton.root ? `${name} (root)` : name, String(j))));
    }
    this.jointSelect.value = selected === null ? '' : String(selected);

    const none = selected === null || busy;
    this.split.disabled = none || skeleton.parents[selected!]! < 0;
    this.remove.disabled = none || count <= 1;
    this.parent.disabled = none || selected === skeleton.root;
    this.parent.classList.toggle('is-active', state.pickingParent);
    this.parent.textContent = state.pickingParent ? 'Click the parent…' : 'Set parent…';
    this.root.disabled = none || selected === skeleton.root;
    this.undo.disabled = busy || state.undoLabel === null;
    this.undo.title = state.undoLabel ? `Undo ${state.undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
    this.redo.disabled = busy || state.redoLabel === null;
    this.redo.title = state.redoLabel ? `Redo ${state.redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z)';
    this.pending.hidden = !edited;
    this.updateWeights.disabled = busy;
    this.reconnect.disabled = busy;
  }

  get look(): HeatmapMode {
    return (this.lookInputs.find((i) => i.checked)?.value as HeatmapMode | undefined) ?? 'shaded';
  }

  setLook(mode: HeatmapMode): void {
    for (const input of this.lookInputs) input.checked = input.value === mode;
  }

  /** A warning beside the editor: which moved joints are outside the body (jointsOutside.ts), or null. */
  setOutsideNote(text: string | null): void {
    this.outsideNote.hidden = !text;
    this.outsideNote.textContent = text ?? '';
  }

  /** A line under the colour choice: the problem count, or why no weights are shown. */
  setLookNote(text: string | null): void {
    this.lookNote.hidden = !text;
    this.lookNote.textContent = text ?? '';
  }
}
