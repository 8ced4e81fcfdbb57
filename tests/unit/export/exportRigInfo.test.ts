// rig_info text: formatting, parsing, and errors that name the line.
import { describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import { formatRigInfo, parseRigInfo } from '../../../web/src/export/rigInfo.ts';

const SMALL = `joints hips 0 1 0
joints spine 0 1.5 0.1
joints head 0 2 0
root hips
skin 0 hips 0.75 spine 0.25
skin 1 spine 1
skin 2 head 0.2 spine 0.6 hips 0.2
hier hips spine
hier spine head
`;

function errorOf(text: string): RigError {
  try {
    parseRigInfo(text);
  } catch (error) {
    if (error instanceof RigError) return error;
    throw error;
  }
  throw new Error('parsed without error');
}

describe('parseRigInfo', () => {
  it('reads joints, root, bones and weights sorted by weight', () => {
    const { skeleton, influences } = parseRigInfo(SMALL);
    expect(skeleton.names).toEqual(['hips', 'spine', 'head']);
    expect([...skeleton.joints]).toEqual([0, 1, 0, 0, 1.5, expect.closeTo(0.1, 7), 0, 2, 0]);
    expect([...skeleton.parents]).toEqual([-1, 0, 1]);
    expect(skeleton.root).toBe(0);
    expect(influences.k).toBe(3);
    expect([...influences.joints]).toEqual([0, 1, 0, 1, 0, 0, 1, 0, 2]);
    expect([...influences.weights].map((w) => +w.toFixed(6))).toEqual([0.75, 0.25, 0, 1, 0, 0, 0.6, 0.2, 0.2]);
  });

  it('round-trips through formatRigInfo', () => {
    const first = parseRigInfo(SMALL);
    const text = formatRigInfo(first.skeleton, first.influences);
    expect(text.split('\n')[0]).toBe('joints hips 0 1 0');
    expect(text).toContain('\nroot hips\n');
    expect(text).toContain('\nskin 0 hips 0.750000 spine 0.250000\n');
    expect(text.endsWith('hier hips spine\nhier spine head\n')).toBe(true);
    const again = parseRigInfo(text);
    expect(again.skeleton).toEqual(first.skeleton);
    expect(again.influences.joints).toEqual(first.influences.joints);
    for (let i = 0; i < first.influences.weights.length; i++) expect(again.influences.weights[i]).toBeCloseTo(first.influences.weights[i]!, 6);
  });

  it('writes names that could not be read back as valid ones', () => {
    const { skeleton, influences } = parseRigInfo(SMALL);
    const text = formatRigInfo({ ...skeleton, names: ['left hip', 'spine.1', ''] }, influences);
    expect(parseRigInfo(text).skeleton.names).toEqual(['left_hip', 'spine1', 'joint_2']);
  });

  it.each([
    ['joints hips 0 1\nroot hips\n', 1, /joints line is/],
    ['joints hips 0 1 x\nroot hips\n', 1, /not three numbers/],
    ['joints hips 0 1 0\njoints hips 0 2 0\nroot hips\n', 2, /already defined on line 1/],
    ['joints hips 0 1 0\nroot hips\nroot hips\n', 3, /root is already given on line 2/],
    ['joints hips 0 1 0\nroot knee\n', 2, /root knee is not a joint/],
    ['joints hips 0 1 0\nroot hips\nbones hips\n', 3, /unknown record "bones"/],
    ['joints hips 0 1 0\nroot hips\nskin 0 hips\n', 3, /skin line is/],
    ['joints hips 0 1 0\nroot hips\nskin -1 hips 1\n', 3, /not a vertex index/],
    ['joints hips 0 1 0\nroot hips\nskin 0 hips -0.5\n', 3, /not a number >= 0/],
    ['joints hips 0 1 0\nroot hips\nskin 0 knee 1\n', 3, /unknown joint knee/],
    ['joints hips 0 1 0\nroot hips\nskin 0 hips 0\n', 3, /summing to 0/],
    ['joints hips 0 1 0\nroot hips\nskin 0 hips 1\nskin 0 hips 1\n', 4, /already has a skin line \(line 3\)/],
    ['joints hips 0 1 0\njoints a 0 2 0\nroot hips\n', 2, /joint a has no parent/],
    ['joints hips 0 1 0\njoints a 0 2 0\nroot hips\nhier a hips\n', 4, /root hips cannot have a parent/],
    ['joints hips 0 1 0\njoints a 0 2 0\nroot hips\nhier hips a\nhier hips a\n', 5, /already has parent on line 4/],
    ['joints r 0 0 0\njoints a 0 1 0\njoints b 0 2 0\nroot r\nhier a b\nhier b a\n', 6, /loop/],
    ['joints hips 0 1 0\nroot hips\nhier hips knee\n', 3, /unknown joint knee/],
  ])('rejects %j at line %i', (text, line, pattern) => {
    const error = errorOf(text);
    expect(error.code).toBe('BAD_RIG_INFO');
    expect(error.message).toMatch(new RegExp(`^rig_info line ${line}: `));
    expect(error.message).toMatch(pattern);
  });

  it('rejects files without joints, root or with gaps in the skin lines', () => {
    expect(errorOf('').message).toBe('rig_info: no joints lines.');
    expect(errorOf('joints a 0 0 0\n').message).toBe('rig_info: no root line.');
    expect(errorOf('joints a 0 0 0\nroot a\nskin 1 a 1\n').message).toMatch(/vertex 0 has no skin line/);
  });
});
