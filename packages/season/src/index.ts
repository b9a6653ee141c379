// @frc-sim/season: a season of Driver Station logs in one DuckDB database (issue 21).
export * from './database.js';
export * from './indexer.js';
export * from './query.js';
export * from './read-log.js';
export * from './scan.js';
export * from './summary.js';
