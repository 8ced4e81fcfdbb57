// UndoStack: snapshots back and forth, labels, a new edit dropping the redo branch, the limit.
import { describe, expect, it } from 'vitest';
import { UndoStack } from '../../../web/src/app/undoStack.ts';

describe('UndoStack', () => {
  it('undoes and redoes snapshots in order, with their labels', () => {
    const stack = new UndoStack<number>();
    let value = 0;
    for (const [next, label] of [[1, 'one'], [2, 'two']] as const) {
      stack.push(value, label);
      value = next;
    }
    expect(stack.undoLabel).toBe('two');
    value = stack.undo(value)!.value;
    expect(value).toBe(1);
    expect(stack.redoLabel).toBe('two');
    value = stack.undo(value)!.value;
    expect(value).toBe(0);
    expect(stack.canUndo).toBe(false);
    expect(stack.undo(value)).toBeNull();
    value = stack.redo(value)!.value;
    value = stack.redo(value)!.value;
    expect(value).toBe(2);
    expect(stack.canRedo).toBe(false);
  });

  it('forgets the redo branch on a new edit, and the oldest beyond its limit', () => {
    const stack = new UndoStack<number>(2);
    stack.push(0, 'a');
    stack.push(1, 'b');
    stack.push(2, 'c');
    expect(stack.undo(3)!.value).toBe(2);
    stack.push(2, 'd');
    expect(stack.canRedo).toBe(false);
    expect(stack.undo(3)!.label).toBe('d');
    expect(stack.undo(2)!.label).toBe('b');
    expect(stack.canUndo).toBe(false); // 'a' fell off
  });
});
