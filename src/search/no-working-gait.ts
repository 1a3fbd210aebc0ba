// A search that has nothing to start from: every random gait of its first phase failed (a creature
// whose gains blow up at this dt, a body that cannot stand). Not a bug but a property of the input,
// so the CLI reports it as one line, exit 2, and the app as a message; thrown instead of indexing
// an empty list.
export class NoWorkingGaitError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'NoWorkingGaitError';
  }
}
