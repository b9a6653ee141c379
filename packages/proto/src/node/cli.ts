#!/usr/bin/env node
// The frc-proto bin; all the work is in main.ts so tests can call it in-process.
import { main } from './main.js';

// `frc-proto dslog x | head` closes the pipe early: that is not an error.
process.stdout.on('error', (error: NodeJS.ErrnoException) => {
  if (error.code === 'EPIPE') process.exit(0);
  throw error;
});

main(process.argv.slice(2)).then((code) => {
  process.exitCode = code;
});
