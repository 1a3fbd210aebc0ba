// Every limit on what a user can give Windup, in one place (issue 9; docs/reliability.md).
// Files, share links, the autosave, the JSON editor and CLI flags all read these, so one input is
// held to the same bound wherever it comes from. Each is far above any real toy or run and far
// below what would hang a tab or exhaust memory; the comment says what it protects.

/** Time step, s. Below 1e-6 s a 4-s trial is 4 M steps; 1e-2 s is coarser than any stable step. */
export const MIN_DT = 1e-6;
export const MAX_DT = 1e-2;

/** A pose's duration, s: ≥ MIN_DURATION and ≥ one time step (a state shorter than a step would be
 *  skipped, and a ring of them would spin the controller for ever). ≤ MAX_DURATION. */
export const MIN_DURATION = 1e-4;
export const MAX_DURATION = 60;

/** Simulated time of one trial, s, and its steps: the ceiling of every loop a trial drives
 *  (2e7 steps is several seconds of CPU at ~3 M steps/s). */
export const MAX_TRIAL_SECONDS = 3600;
export const MAX_TRIAL_STEPS = 20_000_000;

/** Controller states entered in one time step: with every duration ≥ one step this is never
 *  reached; it bounds the loop even if a caller bypasses validation. */
export const MAX_STATES_PER_STEP = 1024;

/** Creature size: links (joints are links − 1), contact points per link, poses in a gait. */
export const MAX_LINKS = 256;
export const MAX_CONTACTS_PER_LINK = 32;
export const MAX_POSES = 256;

/** Text: names (links, joints, creatures), descriptions, any other string in a file. */
export const MAX_NAME_LENGTH = 200;
export const MAX_DESCRIPTION_LENGTH = 20_000;
export const MAX_STRING_LENGTH = 100_000;

/** A creature or gait file read from disk, a paste into the JSON editor, an imported file: bytes.
 *  A file is read up to this many bytes and refused beyond, never read whole first. */
export const MAX_FILE_BYTES = 8 * 1024 * 1024;

/** A share link's payload after decompression, bytes (a decompression bomb is refused at this). */
export const MAX_SHARE_BYTES = 2 * 1024 * 1024;

/** JSON nesting depth (objects and arrays); a shipped gait with its provenance is under 10 deep. */
export const MAX_JSON_DEPTH = 64;

/** Problems listed per rejected file: the first ones, most telling first, then "… and K more". */
export const MAX_PROBLEMS_SHOWN = 20;

/** Parallel workers: never more than the machine's cores (CLI) or hardwareConcurrency (app). */
export const MAX_WORKERS = 64;
/** The app's search hands the pool about this many trials per worker at a time, so that Pause
 *  holds a large batch between chunks (src/ui/optimise/search-evaluator.ts). */
export const TRIALS_PER_WORKER_CHUNK = 4;
/** Ensemble members gathered per point in the app's search; raced-out points never complete, so
 *  the oldest are dropped beyond this many. */
export const MAX_PARTIAL_POINTS = 4096;
/** The live view's canvas height in pixels (its width is 960): it follows the height the page
 *  gives it (a taller window, a larger view) within these bounds. */
export const VIEW_MIN_HEIGHT_PX = 200;
export const VIEW_MAX_HEIGHT_PX = 1200;

/** Rows of a trace (`simulate --trace`): written as a stream, one row at a time. */
export const MAX_TRACE_ROWS = 10_000_000;

/** A worker task that has not answered in this long is taken as hung: the worker is killed and
 *  the task reported as failed (a trial at the step ceiling takes well under a minute). */
export const WORKER_TASK_TIMEOUT_MS = 120_000;

/** A worker that has not loaded and built its job ('ready') in this long is taken as hung too
 *  (loading the modules and compiling the creature takes about a second). */
export const WORKER_START_TIMEOUT_MS = 60_000;

/** Undo history of the app: steps, and bytes of the snapshots it keeps. */
export const MAX_UNDO_STEPS = 200;
export const MAX_UNDO_BYTES = 32 * 1024 * 1024;

/** Autosave: sessions kept (the newest first), and bytes of one saved session. */
export const MAX_SAVED_SESSIONS = 5;
export const MAX_SESSION_BYTES = 4 * 1024 * 1024;

/** Autosave: ms after the last change before the session is written (a drag is one write, not
 *  one per frame); the page being hidden writes at once. */
export const AUTOSAVE_DELAY_MS = 300;

/** CLI counts (issue 9): ceilings far above any real run, so a typo cannot ask for a year of work.
 *  Search trials (synth --random/--trials, experiment --trials), runs and restarts, values of a
 *  sweep or bifurcation, control cycles of a Poincaré section, samples between rows, seeds. */
export const MAX_CLI_TRIALS = 1_000_000;
export const MAX_CLI_RUNS = 1000;
export const MAX_SWEEP_VALUES = 10_000;
export const MAX_SECTION_CYCLES = 10_000;
/** Shards of one sweep or bifurcation job (--shard I/N: N at most this; issue 12), one shard file's
 *  bytes (it holds the creature and gait texts and its raw rows), and all shard files of one merge. */
export const MAX_SHARDS = 10_000;
export const MAX_SHARD_BYTES = 64 * 1024 * 1024;
export const MAX_MERGE_BYTES = 512 * 1024 * 1024;
export const MAX_SEED = 0xffff_ffff;
/** Points of one analysis chart and rows of its CSV (phase samples, bifurcation samples): both are
 *  built in memory, so this keeps them far below a string's maximum length. */
export const MAX_CHART_POINTS = 1_000_000;

/** The pose editor's bounds on a state's duration, tighter than a file's (MIN_DURATION…MAX_DURATION):
 *  at least EDITOR_MIN_DURATION_STEPS time steps and EDITOR_MIN_DURATION s (a state of a few steps
 *  is the shortest whose pose the PD servos can act on), at most EDITOR_MAX_DURATION s. */
export const EDITOR_MIN_DURATION_STEPS = 10;
export const EDITOR_MIN_DURATION = 1e-3;
export const EDITOR_MAX_DURATION = 10;
/** What a person edits and reads: angles in steps of 10^-EDITOR_ANGLE_DECIMALS deg, durations in
 *  steps of 10^-EDITOR_MS_DECIMALS ms. A search's gaits keep full precision (exact replay). */
export const EDITOR_ANGLE_DECIMALS = 2;
export const EDITOR_MS_DECIMALS = 2;

/** Build mode (issue 10): a drag shorter than this (m) is a click, not a link; links at most
 *  BUILD_MAX_LINK long (m), far beyond any toy on the canvas. */
export const BUILD_MIN_LINK = 0.005;
export const BUILD_MAX_LINK = 10;

/** Export (issue 11): frames of one export, numbers in its frame table (frames × (5 per link + 5
 *  per joint)), and the frame rate. 36 000 frames is 20 min at 30 fps; 1e7 numbers keep a BVH or
 *  JSON text near 200 MB, under a string's maximum length. A frame rate above 1/dt would repeat steps. */
export const MAX_EXPORT_FRAMES = 36_000;
export const MAX_EXPORT_VALUES = 10_000_000;
export const MAX_EXPORT_FPS = 1000;
/** Control cycles a seamless loop may span (n periods chosen so n·period is a whole number of frames). */
export const MAX_LOOP_CYCLES = 64;
/** Starts a loop that no whole number of frames closes may be tried at, across one control cycle
 *  (cycle.ts): every time step of a cycle up to 4096 steps (0.41 s at dt 1e-4 s), else evenly
 *  spaced whole steps; each costs 2 × 3 numbers per link and one comparison. */
export const MAX_LOOP_PHASES = 4096;
/** Strobe / film strip (issue 11): copies in one picture (the paper's Figs. 9–10 show about a
 *  dozen), and the time between copies, s (at least a few steps; at most a minute). */
export const MAX_STROBE_COPIES = 100;
export const MIN_STROBE_INTERVAL = 0.001;
export const MAX_STROBE_INTERVAL = 60;
/** The Export panel (issue 11): the trial the scrubber covers, s (a found cycle may lengthen it to
 *  its end, up to MAX_TRIAL_SECONDS). */
export const MAX_TIMELINE_SECONDS = 120;
/** Every drawn export (Lottie, SVG, sprites, GIF, the strobe, and the panel's video): the picture's
 *  width and height in whole px, one pair for the CLI and the app (4096 is a 4K frame's width; a
 *  video's size must also be even, for its 4:2:0 colour, and a codec may refuse a size: the panel
 *  asks the browser's WebCodecs); the pixels one raster export may draw in all (frames × width × height: 2.5e8 is
 *  1085 frames of 640 × 360, a few seconds of the software rasteriser); a sprite sheet at most
 *  MAX_SPRITE_SHEET_PX on a side (the texture size most GPUs take) and MAX_SPRITE_SHEET_PIXELS in
 *  all (its RGBA buffer 128 MiB). */
export const MIN_DRAW_PX = 16;
export const MAX_DRAW_PX = 4096;
export const MAX_RASTER_PIXELS = 250_000_000;
export const MAX_SPRITE_SHEET_PX = 16_384;
export const MAX_SPRITE_SHEET_PIXELS = 2 ** 25;
