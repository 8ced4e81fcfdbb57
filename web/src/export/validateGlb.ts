/**
 * validateGlb: the Khronos glTF validator's verdict on a GLB, in a small shape.
 * errors / warnings count the issues of those severities; messages lists every issue the
 * validator reported (infos and hints too), most severe first.
 */
import { validateBytes } from 'gltf-validator';

export type IssueSeverity = 'error' | 'warning' | 'info' | 'hint';

export interface ValidationIssue {
  severity: IssueSeverity;
  code: string;
  message: string;
  /** JSON pointer to where in the asset, e.g. "/meshes/0/primitives/0/attributes/WEIGHTS_0". */
  pointer?: string;
}

export interface GlbValidation {
  errors: number;
  warnings: number;
  messages: ValidationIssue[];
}

const SEVERITIES: IssueSeverity[] = ['error', 'warning', 'info', 'hint'];

export async function validateGlb(glb: ArrayBuffer | Uint8Array, options: { maxIssues?: number } = {}): Promise<GlbValidation> {
  const bytes = glb instanceof Uint8Array ? glb : new Uint8Array(glb);
  const report = await validateBytes(bytes, { maxIssues: options.maxIssues ?? 100 });
  const messages = report.issues.messages
    .map((m) => ({
      severity: SEVERITIES[m.severity] ?? 'hint',
      code: m.code,
      message: m.message,
      ...(m.pointer ? { pointer: m.pointer } : {}),
    }))
    .sort((a, b) => SEVERITIES.indexOf(a.severity) - SEVERITIES.indexOf(b.severity));
  return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages };
}

/** One line per issue, for logs and the CLI: "error ACCESSOR_... at /pointer: message". */
export function formatIssues(messages: ValidationIssue[]): string {
  return messages.map((m) => `${m.severity} ${m.code}${m.pointer ? ` at ${m.pointer}` : ''}: ${m.message}`).join('\n');
}
