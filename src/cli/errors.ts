// A mistake in what the user typed or pointed us at: reported as one line on stderr, exit code 2,
// never with a stack trace. Anything else that escapes a command is a bug (stack, exit code 1).
import { terminalSafe } from './terminal.ts';

export class UserError extends Error {
  /** Further problems, one line each, printed after the message (a file's other problems). */
  readonly more: readonly string[];
  constructor(message: string, more: readonly string[] = []) {
    // One line whatever the source of the text, and safe for a terminal: a file or joint name can
    // carry newlines, CRs or escape sequences; they are shown as `\n`, `\r`, `\x1b`.
    super(terminalSafe(message.trim()));
    this.name = 'UserError';
    this.more = more.map((l) => terminalSafe(l.trim()));
  }
}

const REASONS: Record<string, string> = {
  ENOENT: 'no such file or directory', EISDIR: 'is a directory', EACCES: 'permission denied', EPERM: 'operation not permitted',
  ENOTDIR: 'a parent is not a directory', ENOSPC: 'no space left on device', EDQUOT: 'disk quota exceeded',
  EROFS: 'read-only file system', EIO: 'input/output error', EMFILE: 'too many open files', ENAMETOOLONG: 'file name too long',
  ELOOP: 'too many symbolic links', EEXIST: 'file already exists', EXDEV: 'not on the same file system', EFBIG: 'file too large',
};

/** `ENOSPC: no space left on device` for a Node file-system error; its message otherwise. */
export function fsReason(err: unknown): string {
  const code = (err as NodeJS.ErrnoException | null)?.code;
  if (code && Object.hasOwn(REASONS, code)) return `${code}: ${REASONS[code]}`;
  if (err instanceof UserError) return err.message;
  // Node's own message names the syscall and the temporary path ("…, open '/x/.a.tmp'"): drop that.
  const text = err instanceof Error ? err.message : String(err);
  return text.replace(/, \w+ '.*'$/, '');
}
