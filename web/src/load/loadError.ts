/**
 * The one error a model load throws. Its message names the file and the problem, ready to show
 * as is: "model.obj: no faces found".
 */
export class LoadError extends Error {
  override readonly name = 'LoadError';

  constructor(
    /** The file the problem is in (its name as dropped, without folders). */
    readonly fileName: string,
    /** The problem alone, without the file name. */
    readonly problem: string,
    options?: { cause?: unknown },
  ) {
    super(`${fileName}: ${problem}`, options);
  }
}

/** A three loader's error message without its "THREE.XLoader: " prefix or final full stop. */
export function loaderMessage(error: unknown): string {
  const message = error instanceof Error ? error.message : String(error);
  return message.replace(/^THREE\.\w+:\s*/, '').replace(/\.$/, '');
}
