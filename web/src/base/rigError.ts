/** The one error type of the pipeline: `stage` says where, `code` what (a core status name such as
 * "RN_ERR_NON_FINITE", or a pipeline code such as "NO_JOINTS"), and the message is written for users. */
export type RigStage =
  | 'load'
  | 'preprocess'
  | 'joints'
  | 'connectivity'
  | 'skinning'
  | 'export'
  | 'validate'
  | 'eval'
  | 'core';

export class RigError extends Error {
  readonly stage: RigStage;
  readonly code: string;
  constructor(stage: RigStage, code: string, message: string) {
    super(message);
    this.name = 'RigError';
    this.stage = stage;
    this.code = code;
  }
}
