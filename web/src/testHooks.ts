// `window.hdnfTest`: the hooks tests/browser/run.mjs drives the page with (screen positions, the
// scenario, the re-plan timings and session log, the outage marks).

import type { Editor } from './editor';
import type { MapView } from './map2d';
import type { PlanView } from './planView';
import type { PlaybackPanel } from './playback';
import { benchDrag, replaySession, type ReplanSession, type SessionMove } from './replanSession';

export function testHooks(map: MapView, editor: Editor, view: PlanView, replan: ReplanSession, playback: PlaybackPanel) {
  return {
    /** The playback's last state: the time and each UAV's position and SINR. */
    playback: () => structuredClone(playback.shown),
    /** The outlines the map draws, in metres. */
    outlines: () => structuredClone(map.outlines),
    /** The scenario of the plan shown. */
    planned: () => structuredClone(view.planned),
    /** The plan shown (the server's result). */
    result: () => structuredClone(view.result),
    stationScreenPos: (i: number) => map.stationClientPos(i),
    /** Client coordinates of the map point (x, y) in metres. */
    mapClientPos: (x: number, y: number) => {
      const r = map.canvas.getBoundingClientRect();
      const [sx, sy] = map.toScreen(x, y);
      return { x: r.left + sx, y: r.top + sy };
    },
    replanTimes: () => replan.replanTimes(),
    /** Each re-plan: its kind (drag step, move, end of drag), time and the module's stats. */
    replanLog: () => replan.replanLog(),
    /** The altitude of the heatmap slice, m. */
    sliceAlt: () => view.sliceAlt,
    scenario: () => structuredClone(editor.scenario),
    setScenario: (obj: unknown) => editor.setScenario(obj),
    /** Outage slots in the result, and the segments marked for them. */
    outageCheck: () => view.outageCheck(),
    outageSegments: () => view.outageSegments(),
    stationCount: () => view.stationCount(),
    prunedCheck: () => view.prunedCheck(),
    /**
     * Times a drag of station `i` out by `steps` steps of (dx, dy) m and back, on a fresh
     * re-planner of the current plan, with nothing drawn in between: the WASM cost alone, for
     * comparison with the times measured while the page redraws.
     */
    benchDrag: (i: number, steps: number, dx: number, dy: number) =>
      view.planned && view.result ? benchDrag(view.planned, view.result, i, steps, dx, dy) : [],
    /**
     * Replays a recorded session's moves on fresh re-planners of the current plan, `rounds`
     * times: each step's fastest time (move and heatmap slice) and legs re-planned.
     */
    replaySession: (moves: SessionMove[], altM: number, rounds: number) =>
      view.planned && view.result ? replaySession(view.planned, view.result, moves, altM, rounds) : [],
  };
}

export type TestHooks = ReturnType<typeof testHooks>;

export function installTestHooks(hooks: TestHooks): void {
  (window as unknown as { hdnfTest: TestHooks }).hdnfTest = hooks;
}
