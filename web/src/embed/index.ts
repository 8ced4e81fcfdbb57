/**
 * The public ES-module API of RigNet Web (docs/API.md), the package's browser entry: load a model,
 * rig it (in the page, or in a Web Worker through RigClient), build the rigged three.js object,
 * write and check a GLB. Importing this module also registers the <rignet-viewer> element (in a
 * browser). The package's Node entry (node.ts) adds the Node environment to the same API.
 */
import { RignetViewerElement } from './rignetViewer.ts';

// Loading and meshes
export { parseModel, LoadError, MAX_MODEL_BYTES, type LoadedModel, type ModelFile, type ModelFormat } from '../load/loadModel.ts';
export { extractMesh, type ExtractedMesh, type ExtractOptions, type MeshPart } from '../load/extractMesh.ts';

// Rigging: in this thread (the caller brings the core and the networks) or in a worker
export { rig, skin, RigSession, type RigEnvironment, type RigOptions, type ProgressCallback } from '../rig/rig.ts';
export type { ClusterOptions } from '../rig/clusterJoints.ts';
export type { RigResult, Skeleton, SkinInfluences, StageName, TriangleMesh } from '../base/types.ts';
export { RigError, type RigStage } from '../base/rigError.ts';
export { RigClient } from '../rig/rigClient.ts';
// The environment rig()/skin()/RigSession need, without a worker: the wasm core, and the networks
// on an onnxruntime module the caller imports ('onnxruntime-web/wasm' in a page).
export { loadCore } from '../core/loadCore.ts';
export { loadNets } from '../nets/loadNets.ts';
export type { Nets, OrtModule } from '../nets/netSession.ts';

// The whole pipeline in one call: a model file's bytes -> rig -> the rigged object and its GLB
export { rigModelFile, glbWriter, type RiggedFile, type RigFileOptions, type RigWriter, type WrittenRig } from '../pipeline/rigModelFile.ts';
export { networkRigger, workerRigger, type Rigger } from '../pipeline/rigger.ts';
export { openModel, type OpenedModel } from '../pipeline/openModel.ts';

// Export
export { buildSkinnedObject, type BuildOptions } from '../export/buildSkinnedObject.ts';
export type { RiggedObject } from '../base/riggedObject.ts';
export { exportGlb, type ExportGlbOptions } from '../export/exportGlb.ts';
export { validateGlb, type GlbValidation, type IssueSeverity, type ValidationIssue } from '../export/validateGlb.ts';

// The element
export {
  RignetViewerElement, createRigWorker,
  type ModelSource, type RignetErrorDetail, type RignetProgressDetail, type RignetRiggedDetail, type RignetViewerEventMap,
} from './rignetViewer.ts';

if (typeof customElements !== 'undefined' && !customElements.get('rignet-viewer')) {
  customElements.define('rignet-viewer', RignetViewerElement);
}
