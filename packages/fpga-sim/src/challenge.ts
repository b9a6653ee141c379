// The system watchdog's challenge-response (frcture 2.2.1 steps 3-4, 2.2.2 response table).

/** responses[challenge] is the answer the FPGA expects (2019 bitfile, frcture 2.2.2). */
export const watchdogResponses: readonly number[] = [
  118, 154, 243, 85, 81, 32, 153, 216, 137, 123, 26, 45, 165, 28, 100, 2, 168, 234, 61, 231, 155,
  250, 248, 74, 58, 230, 246, 69, 77, 163, 7, 52, 106, 239, 240, 64, 188, 147, 254, 5, 126, 138,
  121, 113, 229, 179, 49, 161, 109, 57, 27, 18, 86, 148, 195, 55, 222, 211, 117, 210, 104, 3, 226,
  67, 209, 217, 177, 12, 219, 101, 73, 145, 99, 164, 215, 214, 94, 78, 17, 0, 169, 225, 245, 119,
  53, 157, 224, 107, 212, 51, 218, 63, 8, 174, 252, 96, 184, 223, 105, 38, 129, 82, 92, 134, 194,
  80, 102, 48, 146, 36, 204, 242, 238, 253, 130, 40, 152, 182, 70, 178, 247, 84, 187, 235, 208, 42,
  202, 71, 23, 54, 141, 175, 180, 20, 89, 29, 97, 108, 221, 156, 206, 236, 189, 143, 9, 30, 125, 35,
  87, 144, 159, 90, 114, 191, 139, 6, 201, 171, 228, 213, 15, 65, 232, 50, 79, 150, 220, 133, 116,
  181, 185, 16, 190, 91, 200, 47, 197, 203, 68, 21, 43, 167, 199, 241, 142, 255, 183, 158, 122, 251,
  59, 176, 39, 1, 192, 83, 124, 37, 115, 132, 128, 22, 244, 249, 93, 46, 227, 11, 149, 172, 196,
  136, 193, 207, 76, 13, 162, 19, 170, 10, 66, 131, 44, 110, 75, 31, 103, 33, 56, 198, 140, 120,
  166, 72, 98, 95, 127, 112, 160, 25, 34, 186, 173, 135, 88, 14, 4, 237, 62, 24, 233, 60, 111, 205,
  151, 41,
];

/** Watchdog commands written to SysWatchdog.Command (frcture 2.2.1). */
export const watchdogCommands = { challenge: 0xb007, feed: 0xfeed, kill: 0xdead } as const;

/**
 * The challenge byte hidden in the 32-bit obfuscated challenge: reverse the bits of each byte
 * (swap bits, pairs, nibbles), then XOR the outer bytes of that with the inner bytes of the
 * original (frcture 2.2.1 step 3).
 */
export function deobfuscateChallenge(obfuscated: number): number {
  let swapped = obfuscated >>> 0;
  swapped = ((swapped >>> 1) & 0x55555555) | ((swapped & 0x55555555) << 1);
  swapped = ((swapped >>> 2) & 0x33333333) | ((swapped & 0x33333333) << 2);
  swapped = ((swapped >>> 4) & 0x0f0f0f0f) | ((swapped & 0x0f0f0f0f) << 4);
  return ((swapped >>> 24) ^ (obfuscated >>> 16) ^ (obfuscated >>> 8) ^ swapped) & 0xff;
}

/**
 * The HAL's response word: the answer mixed with an obfuscation byte so that the low two bytes
 * XOR to it: `mask | ((mask ^ answer) << 8)` (frcture 2.2.1 step 4). A mask of 0 with an answer
 * of 0 gives the word 0 that the 2019 FPGA mistook for "no response".
 */
export function watchdogResponse(obfuscatedChallenge: number, mask = 0xcc): number {
  if (!Number.isInteger(mask) || mask < 0 || mask > 0xff)
    throw new RangeError(`mask: ${mask} is not a byte`);
  const answer = watchdogResponses[deobfuscateChallenge(obfuscatedChallenge)];
  return mask | ((mask ^ answer) << 8);
}

/** The FPGA's check: the lower two bytes of the response XOR to the expected answer. */
export function isCorrectResponse(obfuscatedChallenge: number, response: number): boolean {
  const answer = watchdogResponses[deobfuscateChallenge(obfuscatedChallenge)];
  return ((response & 0xff) ^ ((response >>> 8) & 0xff)) === answer;
}
