/**
 * Joint names as they can live in a glTF file, a three.js scene and a rig_info text alike.
 *
 * three's GLTFLoader renames nodes on load (PropertyBinding.sanitizeNodeName: whitespace -> '_',
 * the reserved characters [ ] . : / removed; repeats get "_1", "_2"), and animation track names
 * ("bone.quaternion") break on those characters too. Naming bones that way before export makes the
 * names survive a round trip unchanged; rig_info is whitespace-separated, so it needs the same.
 */
import { PropertyBinding } from 'three';

/** #J joint names -> #J names that are non-empty, sanitised and unique (also against `taken`). */
export function boneNames(names: readonly string[], taken: Iterable<string> = []): string[] {
  const used = new Set<string>(taken);
  return names.map((raw, j) => {
    const base = PropertyBinding.sanitizeNodeName(raw ?? '') || `joint_${j}`;
    let name = base;
    for (let n = 1; used.has(name); n++) name = `${base}_${n}`;
    used.add(name);
    return name;
  });
}
