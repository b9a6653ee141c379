// Prints "N passed, N failed" from vitest's JSON report; a missing report or zero tests is a failure.
// Under FRC_SIM_REQUIRE_ALL=1 (.ci/run) a skipped test counts as failed too: CI runs everything.
import { readFileSync } from 'node:fs';

let report;
try {
  report = JSON.parse(readFileSync(process.argv[2], 'utf8'));
} catch {
  console.log('no test report was written');
  console.log('0 passed, 1 failed');
  process.exit(1);
}
const passed = report.numPassedTests ?? 0;
// A file that failed to load ran no tests: count it as one failure.
const brokenFiles = (report.testResults ?? []).filter(
  (file) => file.status === 'failed' && (file.assertionResults ?? []).length === 0,
).length;
// Errors outside any test (an uncaught exception in a socket handler) fail the run too.
const unhandled =
  report.success === false && (report.numFailedTests ?? 0) + brokenFiles === 0 ? 1 : 0;
const skipped = (report.numPendingTests ?? 0) + (report.numTodoTests ?? 0);
const strictSkips = process.env.FRC_SIM_REQUIRE_ALL === '1' ? skipped : 0;
if (strictSkips > 0)
  console.log(`${strictSkips} skipped tests count as failed (FRC_SIM_REQUIRE_ALL=1)`);
const failed =
  (report.numFailedTests ?? 0) + brokenFiles + unhandled + strictSkips + (passed === 0 ? 1 : 0);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
