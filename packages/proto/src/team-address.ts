// The robot address a team's radio network gives the roboRIO: 10.TE.AM.2. For users naming their
// robot; nothing in this project sends there unless a user passes it.

/** 10.TE.AM.2 for a team number 1-25599 (e.g. 254 -> 10.2.54.2, 6443 -> 10.64.43.2). */
export function teamToRobotAddress(teamNumber: number): string {
  if (!Number.isInteger(teamNumber) || teamNumber < 1 || teamNumber > 25599) {
    throw new RangeError(`teamNumber: ${teamNumber} is not 1-25599`);
  }
  return `10.${Math.floor(teamNumber / 100)}.${teamNumber % 100}.2`;
}

/** 10.TE.AM.1, the team's radio, for the same team numbers. */
export function teamToRadioAddress(teamNumber: number): string {
  return teamToRobotAddress(teamNumber).replace(/\.2$/, '.1');
}
