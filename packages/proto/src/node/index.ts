// @frc-sim/proto/node: what the CLIs and servers share that only runs in Node.
export * from './flags.js';
export * from './sockets.js';
