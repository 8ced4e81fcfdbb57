/**
 * The package's Node entry (`import ... from 'rignet-web'` under Node): the browser entry's API
 * (index.ts), and the environment the CLI rigs in, the wasm core and the networks on onnxruntime
 * (the native onnxruntime-node when installed, else onnxruntime-web's Node build). One call rigs a file:
 *
 *   const { bytes, result } = await rigModelFile([{ name, data }], networkRigger(nodeEnvironment));
 *
 * Importing it installs the few browser globals three's loaders and exporters need in Node
 * (export/nodeExportPolyfills.ts). The element class is exported but unusable (Node has no DOM).
 */
import { installNodeExportPolyfills } from '../export/nodeExportPolyfills.ts';

export * from './index.ts';
export { nodeEnvironment, nodeMemoryBudget, nodeRuntime, type NodeRuntime } from '../pipeline/nodeEnvironment.ts';

installNodeExportPolyfills();
