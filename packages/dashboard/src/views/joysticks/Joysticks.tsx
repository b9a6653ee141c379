// The DS's joysticks as its control packets carry them: live axes, buttons and POVs per slot.
import { useStore } from '../../react/use-store.js';

export function Joysticks() {
  const joysticks = useStore((s) => s.joysticks);
  const descriptors = useStore((s) => s.descriptors)?.descriptors ?? [];
  if (!joysticks || joysticks.sticks.length === 0) return <p>No joysticks in the DS's packets.</p>;
  return (
    <div className="joysticks">
      {joysticks.sticks.map((j, slot) => (
        // biome-ignore lint/suspicious/noArrayIndexKey: the index is the joystick slot, its identity
        <div key={`slot${slot}`} className="joystick">
          {/* Counts are of what is listed (a descriptor may say 0 axes of a stick that sends 6). */}
          <strong>slot {slot}</strong> {descriptorText(descriptors[slot])} {j.axes.length} axes{' '}
          {j.axes.map((a) => (a / 128).toFixed(2)).join(' ')} | {j.buttons.length} buttons, pressed{' '}
          {j.buttons
            .map((b, i) => (b ? i + 1 : null))
            .filter(Boolean)
            .join(' ') || 'none'}{' '}
          | {j.povs.length} POV {j.povs.join(' ') || '-'}
        </div>
      ))}
    </div>
  );
}

/** 'Controller (Xbox One For Windows), Xbox |', when the DS sent a descriptor with a name. */
function descriptorText(d: { name: string; isXbox: boolean } | undefined): string {
  if (!d || d.name === '') return '';
  return `${d.name}${d.isXbox ? ', Xbox' : ''} |`;
}
