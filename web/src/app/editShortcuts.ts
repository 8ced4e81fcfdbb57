/**
 * The keyboard of skeleton editing: Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo (Cmd on a Mac),
 * Delete or Backspace removes the selected joint, Escape cancels "set parent" or the selection.
 * Keys typed into text fields stay theirs; sliders, buttons and the joint list have no use for these.
 */
export interface EditShortcuts {
  /** False: the keys are left alone (no rig shown). */
  active(): boolean;
  undo(): void;
  redo(): void;
  /** Returns false when there was nothing to delete (the key then does what it would). */
  remove(): boolean;
  escape(): void;
}

export function installEditShortcuts(target: Document, on: EditShortcuts): void {
  target.addEventListener('keydown', (e) => {
    const t = e.target as HTMLElement | null;
    const typing = t && (t.isContentEditable || t.tagName === 'TEXTAREA' || (t.tagName === 'INPUT' && /^(text|search|number)$/.test((t as HTMLInputElement).type)));
    if (typing || !on.active()) return;
    const ctrl = e.ctrlKey || e.metaKey;
    const key = e.key.toLowerCase();
    if (ctrl && key === 'z') on[e.shiftKey ? 'redo' : 'undo']();
    else if (ctrl && key === 'y') on.redo();
    else if (e.key === 'Delete' || e.key === 'Backspace') {
      if (!on.remove()) return;
    } else if (e.key === 'Escape') on.escape();
    else return;
    e.preventDefault();
  });
}
