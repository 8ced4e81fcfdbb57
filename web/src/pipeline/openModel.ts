/**
 * The pipeline's first stage: a model file's bytes (with the files it refers to: .bin, .mtl,
 * textures) -> the parsed model and the one triangle mesh the rig is computed on, every visible
 * mesh merged in world space and welded by position ('all': vertices split along UV or normal
 * seams become one, so the skin cannot tear there).
 */
import { extractMesh, type ExtractedMesh } from '../load/extractMesh.ts';
import { parseModel, type LoadedModel, type ModelFile } from '../load/loadModel.ts';

export interface OpenedModel {
  /** The three.js object to show, with its format, name, load warnings and stats. */
  model: LoadedModel;
  /** The merged, welded mesh: what a Rigger rigs and what the rigged object maps weights through. */
  mesh: ExtractedMesh;
}

/** The files -> a three.js object: parseModel, or the CLI's, which keeps three's console notes as warnings. */
export type ModelParser = (files: ModelFile[]) => Promise<LoadedModel>;

export async function openModel(files: ModelFile[], parse: ModelParser = parseModel): Promise<OpenedModel> {
  const model = await parse(files);
  return { model, mesh: extractMesh(model.object, { weld: 'all' }) };
}
