/**
 * The pipeline's environment in Node: the wasm core and the networks on onnxruntime-web's Node
 * build (the same runtime and models as the browser, so CLI results match the app's).
 */
import * as ort from 'onnxruntime-web';
import { loadCore } from '../core/loadCore.ts';
import { loadNets } from '../nets/loadNets.ts';
import type { OrtModule } from '../nets/netSession.ts';
import type { RigEnvironment } from '../rig/rig.ts';

let env: Promise<RigEnvironment> | undefined;

export function nodeEnvironment(): Promise<RigEnvironment> {
  ort.env.logLevel = 'error';
  env ??= Promise.all([loadCore(), loadNets(ort as unknown as OrtModule)]).then(([core, nets]) => ({ core, nets }));
  return env;
}
