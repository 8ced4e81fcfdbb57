/**
 * The times a finished request shows: in the rig panel, each stage it ran as the worker timed it,
 * and the wait for the networks as a line of its own when it had to wait; in the status line, the
 * total as the page's clock saw it, from the click to the rig shown (the worker's start, the wait,
 * the transfers and building the rigged model included), so the figure is the one a user timed.
 */
import type { StageName } from '../base/types.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';

/** Seconds per line of the panel's stage list; 'load' is "Loading networks". */
export type StageTimes = Partial<Record<StageName | 'load', number>>;

/** The seconds of the stages a request ran, and its wait for the networks when there was one. */
export function stageTimes(seconds: WorkerRigResult['seconds'], stages: StageName[]): StageTimes {
  const times: StageTimes = Object.fromEntries(stages.map((s) => [s, seconds[s]]));
  if (seconds.load !== undefined) times.load = seconds.load;
  return times;
}

/** Seconds on the page's clock (performance.now()) from `startedMs` to `endedMs`. */
export function secondsBetween(startedMs: number, endedMs: number): number {
  return Math.max(0, endedMs - startedMs) / 1000;
}

/** "0.4 s", "3.2 s", "12 s". */
export function formatSeconds(s: number): string {
  return s < 10 ? `${s.toFixed(1)} s` : `${Math.round(s)} s`;
}
