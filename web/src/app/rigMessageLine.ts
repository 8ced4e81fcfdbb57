/**
 * The rig panel's message line (#rig-message, under the Rig button and the stages): what a request
 * is doing, what it made, or what went wrong. A failure stays until it is dismissed or the next
 * message replaces it (a new request's), with its actions under it: Retry with less detail where
 * that may help, and Dismiss. The actions are the line's own, made and shown with it here.
 */
export type MessageKind = 'info' | 'warning' | 'error';

/** A failed request's retry: what it will do (the button's tooltip), and doing it. */
export interface Retry {
  title: string;
  run(): void;
}

export class RigMessageLine {
  private readonly actions = document.createElement('div');
  private readonly retryButton = actionButton('rig-retry', 'Retry with less detail', 'button button-primary');
  private readonly dismissButton = actionButton('rig-dismiss', 'Dismiss', 'button');
  private retry: Retry | null = null;

  constructor(private readonly line: HTMLElement) {
    this.actions.id = 'rig-failure-actions';
    this.actions.className = 'panel-row';
    this.actions.hidden = true;
    this.actions.append(this.retryButton, this.dismissButton);
    line.after(this.actions);
    this.retryButton.addEventListener('click', () => {
      const retry = this.retry;
      this.show(null);
      retry?.run();
    });
    this.dismissButton.addEventListener('click', () => this.show(null));
  }

  show(text: string | null, kind: MessageKind = 'info'): void {
    this.line.hidden = !text;
    this.line.textContent = text ?? '';
    this.line.classList.toggle('is-error', kind === 'error');
    this.line.classList.toggle('is-warning', kind === 'warning');
    this.line.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    this.actions.hidden = true;
    this.retry = null;
  }

  /** A failed request's message, kept until dismissed; `retry` offers running it again with less detail. */
  fail(text: string, retry: Retry | null): void {
    this.show(text, 'error');
    this.retry = retry;
    this.retryButton.hidden = !retry;
    this.retryButton.title = retry?.title ?? '';
    this.actions.hidden = false;
  }
}

function actionButton(id: string, label: string, className: string): HTMLButtonElement {
  const button = document.createElement('button');
  button.type = 'button';
  button.id = id;
  button.className = className;
  button.textContent = label;
  return button;
}
