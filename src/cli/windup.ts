// `windup`: the command line over the same modules as the app (DESIGN §6); the commands are in main.ts.
// A closed stdout (`windup … | head`) ends the process quietly instead of as an unhandled EPIPE.
import { main } from './main.ts';

for (const stream of [process.stdout, process.stderr]) {
  stream.on('error', (err: NodeJS.ErrnoException) => {
    if (err.code === 'EPIPE') process.exit(process.exitCode ?? 0);
    throw err;
  });
}

try {
  process.exitCode = await main(process.argv.slice(2), {
    out: (line) => process.stdout.write(line + '\n'),
    err: (line) => process.stderr.write(line + '\n'),
  });
} catch (err) {
  process.stderr.write(`windup: internal error\n${err instanceof Error ? err.stack ?? err.message : String(err)}\n`);
  process.exitCode = 1;
}
