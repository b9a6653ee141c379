// FMS challenge: the 23 names and (team x random) % 23 (frcture 1.3.2 "Challenge Response").

export const challengeResponses = [
  'Johnny Five',
  'Data',
  'ED-209',
  'Bishop',
  'NXT',
  'Optimus Prime',
  'Roomba',
  'Rosie',
  'The Terminator',
  'HAL 9000',
  'Sojourner',
  'R2-D2',
  'C-3PO',
  'Wall-E',
  'Curiosity',
  'Opportunity',
  'Spirit',
  'Cylons',
  'Stinky',
  'Iron Giant',
  'RCX',
  'EV3',
  'ASIMO',
] as const;

export type ChallengeResponseName = (typeof challengeResponses)[number];

/** The answer to a challenge question's random value for a team. */
export function challengeResponse(teamNumber: number, randomValue: number): ChallengeResponseName {
  if (!Number.isInteger(teamNumber) || teamNumber < 0)
    throw new RangeError(`teamNumber: ${teamNumber}`);
  if (!Number.isInteger(randomValue) || randomValue < 0)
    throw new RangeError(`randomValue: ${randomValue}`);
  return challengeResponses[(teamNumber * randomValue) % challengeResponses.length];
}
