// Progress on stderr with rate and ETA, redrawn at most a few times a second. The label is made
// terminal-safe (it may name a creature); the CR and erase-line codes are ours.
import { terminalSafe } from './terminal.ts';

export function progressLine(stream: NodeJS.WriteStream) {
  const t0 = performance.now();
  let last = 0;
  let phase = '';
  let phaseStart = t0;
  const tty = stream.isTTY;
  const fn = (label: string, done: number, total: number) => {
    const now = performance.now();
    if (label !== phase) {
      phase = label;
      phaseStart = now;
    }
    if (now - last < (tty ? 250 : 2000) && done < total) return;
    last = now;
    const rate = done / Math.max(1e-3, (now - phaseStart) / 1000);
    const eta = rate > 0 ? (total - done) / rate : Infinity;
    const line = `${terminalSafe(label)}: ${done}/${total}  ${rate.toFixed(0)} trials/s  ETA ${Number.isFinite(eta) ? eta.toFixed(0) + ' s' : '?'}`;
    stream.write(tty ? `\r${line}\x1b[K` : `${line}\n`);
  };
  fn.end = () => {
    if (tty) stream.write('\n');
    void t0;
  };
  return fn;
}
