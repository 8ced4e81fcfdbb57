/** The status line under the view: progress, what is loaded, warnings and errors, one at a time. */

export type StatusKind = 'info' | 'warning' | 'error';

export class StatusLine {
  constructor(private readonly element: HTMLElement) {}

  show(text: string, kind: StatusKind = 'info'): void {
    this.element.textContent = text;
    this.element.classList.toggle('is-error', kind === 'error');
    this.element.classList.toggle('is-warning', kind === 'warning');
    // Errors interrupt a screen reader; progress and info wait their turn.
    this.element.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    this.element.title = text;
  }
}
