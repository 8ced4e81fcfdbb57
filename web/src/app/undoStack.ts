/**
 * Undo / redo over snapshots of a value (here: the whole rig state, rigState.ts). Snapshots are
 * cheap (a skeleton is a few hundred numbers; a rig is kept by reference) and make every action
 * undoable the same way, whatever it did.
 * The caller owns the current value; the stack only keeps what came before and after it.
 */
export class UndoStack<T> {
  private readonly past: { value: T; label: string }[] = [];
  private readonly future: { value: T; label: string }[] = [];

  /** limit: the oldest snapshots are forgotten beyond this many. */
  constructor(private readonly limit = 200) {}

  /** Call before changing the value: `before` is what undo brings back; `label` names the edit. */
  push(before: T, label: string): void {
    this.past.push({ value: before, label });
    if (this.past.length > this.limit) this.past.shift();
    this.future.length = 0;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** The name of the edit undo would revert, or null. */
  get undoLabel(): string | null {
    return this.past.at(-1)?.label ?? null;
  }

  get redoLabel(): string | null {
    return this.future.at(-1)?.label ?? null;
  }

  /** Reverts the last edit: takes the current value, returns the one before it (or null). */
  undo(current: T): { value: T; label: string } | null {
    const entry = this.past.pop();
    if (!entry) return null;
    this.future.push({ value: current, label: entry.label });
    return entry;
  }

  /** Repeats the last undone edit: takes the current value, returns the one after it (or null). */
  redo(current: T): { value: T; label: string } | null {
    const entry = this.future.pop();
    if (!entry) return null;
    this.past.push({ value: current, label: entry.label });
    return entry;
  }

  clear(): void {
    this.past.length = 0;
    this.future.length = 0;
  }
}
