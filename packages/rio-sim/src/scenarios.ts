// The faults users debug, as one table: each scenario is a set of changes to the robot model
// and the robot's behaviour (issue: rio-sim "Scenarios").

export interface Scenario {
  description: string;
  /** Battery internal resistance, ohms (a healthy battery is about 0.015-0.02). */
  internalResistance?: number;
  /** Amps each drive motor draws at full command. */
  stallCurrent?: number;
  /** Drive all motors on a cycle while enabled, whatever the joysticks say (seconds on, off). */
  forcedDrive?: { onSeconds: number; offSeconds: number; speed: number };
  /** Robot code dies this long after it starts (and restarts `restartSeconds` later). */
  crashAfterSeconds?: number;
  restartSeconds?: number;
  /** Share of replies dropped, and of the rest delayed by 20-80 ms. */
  dropShare?: number;
  delayShare?: number;
  /** CAN faults: bus-off and TX-full climb, RX/TX error counters high, utilization near 100 %. */
  canFaults?: boolean;
  /** Robot code never starts. */
  noCode?: boolean;
}

export const scenarios = {
  normal: { description: 'a healthy robot' },
  brownout: {
    description: 'a tired battery: hard driving sags it below 6.8 V and the roboRIO browns out',
    internalResistance: 0.09,
    stallCurrent: 60,
    forcedDrive: { onSeconds: 2, offSeconds: 3, speed: 1 },
  },
  'code-crash': {
    description:
      'robot code throws 8 s after it starts: error with call stack, code trace drops, restart',
    crashAfterSeconds: 8,
    restartSeconds: 4,
  },
  'flaky-link': {
    description: 'a bad radio: 10 % of replies lost, 10 % late',
    dropShare: 0.1,
    delayShare: 0.1,
  },
  'can-faults': {
    description: 'a CAN bus with a loose wire: bus-off and TX-full counts climb',
    canFaults: true,
  },
  'no-code': { description: 'a roboRIO with no robot program deployed', noCode: true },
} as const satisfies Record<string, Scenario>;

export type ScenarioName = keyof typeof scenarios;
export const scenarioNames = Object.keys(scenarios) as ScenarioName[];
export function isScenarioName(name: string): name is ScenarioName {
  return name in scenarios;
}
