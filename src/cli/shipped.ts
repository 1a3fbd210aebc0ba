// The creatures shipped with Windup (public/creatures/NAME.json), found from this file's place in
// the project (or the bundle's), so `experiment` works from any folder now that its outputs go to the current one.
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// Set to true by the bundler (src/cli/bundle.ts), which copies the creatures next to windup.mjs.
declare const __WINDUP_BUNDLE__: boolean | undefined;
const CREATURES = fileURLToPath(new URL(typeof __WINDUP_BUNDLE__ !== 'undefined' && __WINDUP_BUNDLE__ ? './creatures/' : '../../public/creatures/', import.meta.url));

/** The path of a shipped creature file; the name must be a plain file name (no folders). */
export function shippedCreaturePath(name: string): string | null {
  if (!/^[A-Za-z0-9_-]{1,64}$/.test(name)) return null;
  return path.join(CREATURES, `${name}.json`);
}
