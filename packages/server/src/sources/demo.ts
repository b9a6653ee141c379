// Source 'demo' (--demo): a simulated robot (rio-sim) and a DS (ds-sim) in-process, with a demo
// driver that cycles disabled -> autonomous -> teleop, so a new user sees live data at once.
// Only the simulated robot is ever enabled, and only because --demo asked for it.
import { type Robot, startRobot } from '@frc-sim/rio-sim';
import type { Hub } from '../hub/hub.js';
import { RobotSource } from './robot.js';
import type { Source } from './source.js';

const CYCLE_S = 30; // 5 s disabled, 10 s autonomous, 15 s teleop

export class DemoSource implements Source {
  readonly name = 'demo';
  private robot: Robot | null = null;
  private driver: RobotSource | null = null;

  get observer() {
    return this.driver?.observer;
  }
  private timer: NodeJS.Timeout | null = null;

  async start(hub: Hub): Promise<void> {
    const driver = new RobotSource(
      { robot: '127.0.0.1', replyPort: 0, versionRequestEveryMs: 0 },
      'demo',
    );
    await driver.ds.bindReplies();
    this.robot = await startRobot({
      udpPort: 0,
      fmsUdpPort: false,
      tcpPort: 0,
      replyPort: driver.ds.replyPort,
      codeStartMs: 1500,
      seed: 7,
    });
    driver.ds.setRobot('127.0.0.1', this.robot.ports.udp, this.robot.ports.tcp);
    await driver.start(hub);
    this.driver = driver;
    const started = Date.now();
    this.timer = setInterval(() => {
      const ds = driver.ds;
      const t = ((Date.now() - started) / 1000) % CYCLE_S;
      // A gentle figure-eight on joystick 0 while in teleop.
      const phase = (Date.now() - started) / 1000;
      ds.setJoystick(
        0,
        {
          axes: [
            0,
            Math.round(-90 * Math.sin(phase / 2)),
            0,
            0,
            Math.round(60 * Math.sin(phase)),
            0,
          ],
          buttons: new Array(10).fill(false),
          povs: [-1],
        },
        { name: 'demo driver', isXbox: true, joystickType: 1 },
      );
      if (t < 5) {
        if (ds.state.enabled) ds.disable();
      } else if (t < 15) {
        if (!ds.state.enabled || ds.state.mode !== 'autonomous') ds.enable('autonomous');
      } else if (!ds.state.enabled || ds.state.mode !== 'teleop') {
        ds.enable('teleop');
      }
    }, 100);
  }

  async stop(): Promise<void> {
    if (this.timer) clearInterval(this.timer);
    await this.driver?.stop();
    await this.robot?.close();
  }
}
