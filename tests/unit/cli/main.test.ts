// The `rignet` CLI skeleton, run as a user runs it: node bin/rignet.mjs, a real child process.
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));

function rignet(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 60_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('rignet CLI', () => {
  it('--help lists every command and exits 0', () => {
    const r = rignet('--help');
    expect(r.code).toBe(0);
    expect(r.stderr).toBe('');
    for (const name of ['rig', 'skin', 'eval', 'bench']) expect(r.stdout).toMatch(new RegExp(`^  ${name} +\\S`, 'm'));
  });

  it('<command> --help shows that command', () => {
    const r = rignet('rig', '--help');
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^usage: rignet rig /);
    expect(r.stdout).toContain('--out');
  });

  it.each([
    [[], 'error: no command given (try rignet --help)'],
    [['frob'], 'error: unknown command "frob"; commands are rig, skin, eval, bench'],
    [['--frob'], 'error: unknown option --frob (try rignet --help)'],
    [['rig', '--bogus'], "error: rig: unknown option '--bogus'"],
  ])('bad usage %j: one error line on stderr, exit 2', (args, line) => {
    const r = rignet(...args);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toBe(`${line}\n`);
  });

  it('--version prints the package version', () => {
    const r = rignet('--version');
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^\d+\.\d+\.\d+\n$/);
  });
});
