/**
 * What the structural check found wrong with the skeleton, at the top of the "Skeleton" section:
 * always one line saying how many problems there are (a wrong skeleton must not go unnoticed), and
 * in the Problems look the list, one line per finding in plain words, each with the button of its
 * fix where it has one. Hovering a finding, or picking it (a click on its words, again to let go),
 * narrows the highlight in the view to its joints and bones. It only shows state and reports clicks;
 * the workspace applies the fixes.
 */
import type { Finding, FindingFix } from '../base/finding.ts';
import type { Skeleton } from '../base/types.ts';
import { fixLabel } from './findingFix.ts';
import type { ShownFinding } from './findingsOnSkeleton.ts';
import { capitalise } from './rigMessages.ts';

export interface FindingsPanelEvents {
  /** "Show" was clicked: switch to the Problems look. */
  showProblems(): void;
  /** The finding hovered or picked changed: draw its highlight. */
  focus(): void;
  fix(fix: FindingFix): void;
}

export interface FindingsPanelState {
  /** The rig's findings, as the check gave them: a new array means a new rig. */
  findings: readonly Finding[];
  /** Those findings on the skeleton as edited. */
  shown: readonly ShownFinding[];
  /** The skeleton as edited: its joint names go on the buttons. */
  skeleton: Skeleton;
  /** The Problems look is on: the whole list shows, else one line. */
  open: boolean;
  /** The skeleton was edited since the rig was checked. */
  edited: boolean;
  /** Why a fix cannot run now (a request is running, no joint field to re-detect from, ...); null when it can. */
  unavailable(fix: FindingFix): string | null;
}

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

interface Row {
  shown: ShownFinding;
  item: HTMLLIElement;
  words: HTMLButtonElement;
  fix: HTMLButtonElement | null;
}

export class FindingsPanel {
  private readonly box = byId<HTMLElement>('findings');
  private readonly summary = byId<HTMLElement>('findings-summary');
  private readonly showButton = byId<HTMLButtonElement>('findings-show');
  private readonly note = byId<HTMLParagraphElement>('findings-note');
  private readonly list = byId<HTMLUListElement>('findings-list');
  private rows: Row[] = [];
  private rowsKey = '';
  private shownFor: readonly Finding[] | null = null;
  private hovered: number | null = null;
  private picked: number | null = null;

  constructor(private readonly events: FindingsPanelEvents) {
    this.showButton.addEventListener('click', () => events.showProblems());
  }

  /** The finding whose joints and bones alone are highlighted (hovered, else picked), or null for all. */
  get focus(): number | null {
    return this.hovered ?? this.picked;
  }

  hide(): void {
    this.box.hidden = true;
    this.shownFor = null;
    this.setRows([], null);
  }

  show(state: FindingsPanelState): void {
    const { shown, open } = state;
    if (state.findings !== this.shownFor) {
      // Another rig: its findings are numbered afresh.
      this.shownFor = state.findings;
      this.hovered = this.picked = null;
    }
    this.box.hidden = shown.length === 0;
    const count = shown.length;
    this.summary.textContent = `${count} problem${count === 1 ? '' : 's'} with the skeleton`;
    this.showButton.hidden = open;
    this.note.hidden = !open || !state.edited;
    this.note.textContent = 'The skeleton was edited since it was checked: update the rig to check it again.';
    this.list.hidden = !open;
    this.setRows(open ? shown : [], state.skeleton);
    for (const row of this.rows) {
      const picked = row.shown.index === this.picked;
      row.item.classList.toggle('is-picked', picked);
      row.words.setAttribute('aria-pressed', String(picked));
      if (!row.fix || !row.shown.fix) continue;
      const reason = row.shown.done ? 'Done: update the rig to check it again.' : state.unavailable(row.shown.fix);
      row.fix.disabled = reason !== null;
      row.fix.classList.toggle('is-done', row.shown.done);
      row.fix.title = reason ?? row.fix.dataset.label!;
    }
  }

  /** Rebuilds the list only when its findings or their buttons' words changed (keeps hover and keyboard focus). */
  private setRows(shown: readonly ShownFinding[], skeleton: Skeleton | null): void {
    const labels = shown.map((s) => (s.fix && skeleton ? fixLabel(s.fix, skeleton) : ''));
    const key = shown.map((s, i) => `${s.index}\u0000${s.finding.message}\u0000${labels[i]}`).join('\u0001');
    if (key === this.rowsKey) {
      this.rows.forEach((row, i) => (row.shown = shown[i]!));
      return;
    }
    this.rowsKey = key;
    this.rows = shown.map((s, i) => this.row(s, labels[i]!));
    this.list.replaceChildren(...this.rows.map((r) => r.item));
    if (this.hovered !== null && !shown.some((s) => s.index === this.hovered)) this.hovered = null;
  }

  private row(shown: ShownFinding, label: string): Row {
    const index = shown.index;
    const item = document.createElement('li');
    item.className = 'finding';
    item.dataset.finding = String(index);
    item.dataset.kind = shown.finding.kind;
    const words = document.createElement('button');
    words.type = 'button';
    words.className = 'finding-words';
    words.textContent = sentence(shown.finding.message);
    words.title = 'Highlight only its joints and bones (click again for all)';
    words.addEventListener('click', () => {
      this.picked = this.picked === index ? null : index;
      this.events.focus();
    });
    item.append(words);
    let fix: HTMLButtonElement | null = null;
    if (label) {
      fix = document.createElement('button');
      fix.type = 'button';
      fix.className = 'button finding-fix';
      fix.textContent = label;
      fix.dataset.label = label;
      fix.addEventListener('click', () => {
        const current = this.rows.find((r) => r.shown.index === index)?.shown.fix;
        if (current) this.events.fix(current);
      });
      item.append(fix);
    }
    const hover = (on: boolean) => {
      const next = on ? index : this.hovered === index ? null : this.hovered;
      if (next === this.hovered) return;
      this.hovered = next;
      this.events.focus();
    };
    item.addEventListener('pointerenter', () => hover(true));
    item.addEventListener('pointerleave', () => hover(false));
    return { shown, item, words, fix };
  }
}

/** "the bone a -> b runs outside ..." -> "The bone a -> b runs outside ...." as a sentence. */
function sentence(message: string): string {
  const text = capitalise(message.trim());
  return /[.!?]$/.test(text) ? text : `${text}.`;
}
