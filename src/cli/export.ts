// `windup export`: a gait's motion at an exact frame rate, for an animator's tools (issue 11):
// BVH (Blender), keyframe CSV (the trace's columns) or JSON (the whole frame table), or drawn:
// Lottie, animated SVG, GIF, a sprite sheet (PNG + JSON atlas), a strobe picture (SVG); one span or one seamless cycle,
// walking off or in place. Frames and formats come from src/export (the registry the app uses);
// the files are written whole or not at all (safe-write; the sprite sheet's two together).
import { MAX_DRAW_PX, MAX_DT, MAX_EXPORT_FPS, MAX_EXPORT_FRAMES, MAX_LOOP_CYCLES, MAX_STROBE_COPIES, MAX_STROBE_INTERVAL, MAX_TRIAL_SECONDS, MIN_DRAW_PX, MIN_DT, MIN_STROBE_INTERVAL } from '../limits.ts';
import { compile, compileGait } from '../sim/index.ts';
import { findCycle, loopError, removeTravel, type CycleResult } from '../export/cycle.ts';
import { ExportError, sampleFrames, type FrameSpan } from '../export/frames.ts';
import { parseHexColour, type DrawOptions } from '../export/draw-style.ts';
import { BROWSER_ONLY_FORMATS, DEFAULT_DRAW, EXPORT_FORMATS, type ExportInput } from '../export/registry.ts';
import { strobeSpan } from '../export/strobe.ts';
import { dtFlag, integerIn, numberIn, parseFlags, positiveNumber, type FlagSpecs } from './args.ts';
import { UserError } from './errors.ts';
import { loadCreature, loadGait } from './simulate.ts';
import { probeWritable, writeFilesSafe, type OutputFile } from './safe-write.ts';
import { terminalSafe } from './terminal.ts';

const FORMATS = [...EXPORT_FORMATS.keys()];
type Format = string;
const DEFAULT_FPS = 30;
const DEFAULT_FROM = 0;
const DEFAULT_TO = 4; // s: the whole default trial
const SWITCHES = ['cycle', 'in-place'] as const;
const DEFAULT_STROBE_COUNT = 8;

export const EXPORT_USAGE = `usage: windup export --creature FILE --gait FILE --format ${FORMATS.join('|')} --out FILE
         [--fps N] [--cycle | --from S --to S] [--in-place] [--dt S] [--width PX --height PX --background C]
         [--strobe-count N --strobe-interval S]

  --format F     bvh (a BVH skeleton for Blender), csv (the columns of simulate --trace, one row per
                 frame), json (the whole frame table, units in its header); drawn: lottie (Lottie
                 JSON), svg (animated SVG), gif (animated GIF, at most 50 fps), sprites (a PNG sheet
                 and its JSON atlas: --out sheet.png writes sheet.png and sheet.json); webm, mp4:
                 video, in the app's Export panel only; strobe-svg (copies of
                 the creature along its path, the paper's Figs. 9–10)
  --fps N        frames per second, > 0 and ≤ ${MAX_EXPORT_FPS}, at most 1/dt (default ${DEFAULT_FPS})
  --from S       first frame's time, s (default ${DEFAULT_FROM}); --to S: last frame's time at most, s (default ${DEFAULT_TO});
                 both in [0, ${MAX_TRIAL_SECONDS}], at most ${MAX_EXPORT_FRAMES} frames
  --cycle        one seamless loop: the steady cycle found by period detection, n cycles lasting a whole
                 number of frames (the last frame is the first again); a gait with no period exports
                 --from/--to instead and says so
  --in-place     remove the root's horizontal travel, linearly over the frames (a loop on the spot)
  --strobe-count N, --strobe-interval S   strobe-svg only: N copies (default ${DEFAULT_STROBE_COUNT}, at most ${MAX_STROBE_COPIES})
                 S seconds apart (in [${MIN_STROBE_INTERVAL}, ${MAX_STROBE_INTERVAL}]; default: spread over --from/--to or the cycle),
                 starting at --from (or the cycle's start); strobe-svg takes no --fps
  --dt S         time step, s, in [${MIN_DT}, ${MAX_DT}] (default the creature's simulation.dt)
  --width PX, --height PX   the drawn formats' picture, whole px in [${MIN_DRAW_PX}, ${MAX_DRAW_PX}] (default ${DEFAULT_DRAW.width} × ${DEFAULT_DRAW.height})
  --background C #rrggbb or #rgb, or none for transparent (default ${DEFAULT_DRAW.background})
  --out FILE     the file written (whole or not at all)

Frame k is the simulated state at the step nearest from + k/fps; its t is that step's exact time
(docs/export.md). Prints {format, out, frames, fps, from, to, dt, inPlace, cycle, loopError} as JSON.`;

const FLAGS: FlagSpecs = {
  creature: { required: true, value: 'FILE' },
  gait: { required: true, value: 'FILE' },
  format: { required: true, value: FORMATS.join('|') },
  out: { required: true, value: 'FILE' },
  fps: { value: 'N' },
  from: { value: 'S' },
  to: { value: 'S' },
  dt: { value: 'S' },
  'strobe-count': { value: 'N' },
  'strobe-interval': { value: 'S' },
  width: { value: 'PX' },
  height: { value: 'PX' },
  background: { value: 'C' },
};

function drawFlags(f: Record<string, string | undefined>): DrawOptions {
  const width = f.width !== undefined ? integerIn('width', f.width, MIN_DRAW_PX, MAX_DRAW_PX) : DEFAULT_DRAW.width;
  const height = f.height !== undefined ? integerIn('height', f.height, MIN_DRAW_PX, MAX_DRAW_PX) : DEFAULT_DRAW.height;
  let background = DEFAULT_DRAW.background;
  if (f.background !== undefined) {
    const b = f.background.trim();
    if (b === 'none') background = null;
    else if (parseHexColour(b)) background = b;
    else throw new UserError(`--background: must be a colour #rrggbb or #rgb, or none (got "${f.background}")`);
  }
  return { width, height, background };
}

/** The files of one export: the sprite sheet's PNG and atlas (named after --out without its
 *  .png/.json), or the one file at --out. */
function outputFiles(format: Format, input: ExportInput, out: string): OutputFile[] {
  const fmt = EXPORT_FORMATS.get(format)!;
  if (!fmt.parts) return [{ path: out, data: fmt.encode(input) }];
  const base = out.replace(/\.(png|json)$/i, '');
  return fmt.parts(input, base).map((p) => ({ path: base + p.suffix, data: p.data }));
}

/** The bare switches (--cycle, --in-place) taken out of argv; the rest are --flag value pairs. */
function takeSwitches(argv: readonly string[]): { rest: string[]; on: Set<string> } {
  const on = new Set<string>(), rest: string[] = [];
  for (const a of argv) {
    const name = a.startsWith('--') ? a.slice(2).split('=')[0] : '';
    if ((SWITCHES as readonly string[]).includes(name)) {
      if (a.includes('=')) throw new UserError(`--${name}: takes no value (write --${name} alone)`);
      if (on.has(name)) throw new UserError(`--${name}: given more than once`);
      on.add(name);
    } else rest.push(a);
  }
  return { rest, on };
}

function formatFlag(text: string): Format {
  if ((FORMATS as readonly string[]).includes(text)) return text as Format;
  if ((BROWSER_ONLY_FORMATS as readonly string[]).includes(text)) throw new UserError(`--format: ${text} is video, encoded by the browser's WebCodecs: use the app's Export panel (available here: ${FORMATS.join(', ')})`);
  throw new UserError(`--format: must be one of ${FORMATS.join(', ')} (got "${text}")`);
}

export interface ExportSummary {
  format: Format;
  out: string;
  frames: number;
  fps: number;
  from: number;
  to: number;
  dt: number;
  inPlace: boolean;
  cycle: CycleResult | null;
  loopError: { position: number; angleDeg: number; travel: number };
  files?: string[]; // a several-file format: every file written
  note?: string;
}

export function exportCommand(argv: readonly string[]): string {
  const { rest, on } = takeSwitches(argv);
  const f = parseFlags(rest, FLAGS);
  const format = formatFlag(f.format);
  const strobe = format === 'strobe-svg';
  if (strobe && f.fps !== undefined) throw new UserError('--fps: strobe-svg takes --strobe-interval (the time between copies), not --fps');
  for (const k of ['strobe-count', 'strobe-interval'] as const) if (!strobe && f[k] !== undefined) throw new UserError(`--${k}: only for --format strobe-svg`);
  const strobeCount = f['strobe-count'] !== undefined ? integerIn('strobe-count', f['strobe-count'], 1, MAX_STROBE_COPIES) : DEFAULT_STROBE_COUNT;
  const strobeInterval = f['strobe-interval'] !== undefined ? numberIn('strobe-interval', f['strobe-interval'], MIN_STROBE_INTERVAL, MAX_STROBE_INTERVAL) : null;
  const fps = f.fps !== undefined ? positiveNumber('fps', f.fps, MAX_EXPORT_FPS) : DEFAULT_FPS;
  const from = f.from !== undefined ? numberIn('from', f.from, 0, MAX_TRIAL_SECONDS) : DEFAULT_FROM;
  const to = f.to !== undefined ? numberIn('to', f.to, 0, MAX_TRIAL_SECONDS) : Math.max(DEFAULT_TO, from);
  if (to < from) throw new UserError(`--to: must be ≥ --from (got --from ${from} --to ${to})`);
  const creature = loadCreature(f.creature, '--creature');
  const gait = loadGait(f.gait, creature, '--gait');
  const dt = f.dt !== undefined ? dtFlag(f.dt) : creature.simulation.dt;
  const draw = drawFlags(f);
  if (1 / fps < dt * (1 - 1e-12)) throw new UserError(`--fps: ${fps} fps is more than one frame per time step (dt ${dt} s); at most ${1 / dt}`);
  probeWritable(f.out);

  const model = compile(creature);
  const ctrl = compileGait(model, gait);
  let span: FrameSpan = { fps, from, to };
  let cycle: CycleResult | null = null, note: string | undefined;
  if (on.has('cycle')) {
    cycle = findCycle(model, ctrl, fps, { dt });
    if (cycle.found) {
      span = { fps, from: cycle.from, to: cycle.to };
      if (cycle.closingFps !== null) {
        note = `no whole number of frames at ${fps} fps in up to ${MAX_LOOP_CYCLES} cycles: the last frame is ${(cycle.mismatch * 1e3).toFixed(2)} ms off the loop's end (see loopError); --fps ${+cycle.closingFps.toFixed(4)} closes this loop of ${cycle.frames} frames`;
        process.stderr.write(`${terminalSafe(`export: ${note}`)}\n`);
      }
    } else {
      note = `no seamless cycle: ${cycle.reason}; exported ${from}–${to} s instead`;
      process.stderr.write(`${terminalSafe(`export: ${note}`)}\n`);
    }
  }
  if (strobe) {
    // The copies are the frames: count of them, interval apart, over the span (or the cycle) by default.
    const interval = strobeInterval ?? Math.max(MIN_STROBE_INTERVAL, (span.to - span.from) / Math.max(1, strobeCount - 1));
    try {
      span = strobeSpan(span.from, { count: strobeCount, interval });
    } catch (e) {
      throw e instanceof ExportError ? new UserError(`--${e.field}: ${e.message.replace(/^[a-z-]+: /, '')}`) : e;
    }
  }
  let table;
  try {
    table = sampleFrames(creature, model, ctrl, span, dt);
  } catch (e) {
    if (e instanceof ExportError) {
      // In a loop the span is the cycle's, not --from/--to: a loop too long for the limits names --cycle.
      if (strobe && (e.field === 'fps' || e.field === 'to')) throw new UserError(`--strobe-interval: ${strobeCount} copies ${1 / span.fps} s apart: ${e.message}`);
      const prefix = !e.field ? `${f.gait}: ` : cycle?.found && e.field !== 'fps' ? '--cycle: ' : '--';
      throw new UserError(prefix + e.message);
    }
    throw e;
  }
  if (on.has('in-place')) removeTravel(table);
  const meta = { creature: creature.name, gait: f.gait, inPlace: on.has('in-place'), cycle };
  let files: OutputFile[];
  try {
    files = outputFiles(format, { creature, table, meta, draw, loop: cycle?.found === true }, f.out);
  } catch (e) {
    // A drawn format's own limits (a GIF's fps, a sheet's size) name the flag to change.
    if (e instanceof ExportError) throw new UserError((e.field ? '--' : '') + e.message);
    throw e;
  }
  for (const file of files) if (file.path !== f.out) probeWritable(file.path);
  writeFilesSafe(files);
  const summary: ExportSummary = { format, out: f.out, frames: table.count, fps: span.fps, from: span.from, to: span.to, dt, inPlace: on.has('in-place'), cycle, loopError: loopError(table) };
  if (files.length > 1) summary.files = files.map((x) => x.path);
  if (note) summary.note = note;
  return JSON.stringify(summary);
}
