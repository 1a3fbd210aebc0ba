// Names are data (issue 9): a joint or link may be called "__proto__", "constructor" or "toString".
// Plain `obj[name]` reads Object.prototype for such names and `obj[name] = v` with "__proto__" sets
// the prototype instead of a key; these two never do.

/** obj[key] if it is obj's own property, else undefined. */
export const getOwn = <T>(obj: Readonly<Record<string, T>>, key: string): T | undefined => (Object.hasOwn(obj, key) ? obj[key] : undefined);

/** Sets obj[key] as an own, enumerable data property, whatever the key. */
export function setOwn<T>(obj: Record<string, T>, key: string, value: T): void {
  Object.defineProperty(obj, key, { value, enumerable: true, writable: true, configurable: true });
}
