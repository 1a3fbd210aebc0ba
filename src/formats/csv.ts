// CSV as RFC 4180 reads it: a field with a comma, a double quote, CR or LF is quoted and its
// quotes doubled; rows end in CRLF-free '\n' (every CSV reader we target accepts LF). Names are
// data (a joint may be called "knee, left"), so every header and text cell goes through here.

/** One field. Numbers are written as JavaScript prints them (shortest round-trip form). */
export function csvField(value: string | number | boolean | null | undefined): string {
  if (value === null || value === undefined) return '';
  const s = String(value);
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export const csvRow = (cells: readonly (string | number | boolean | null | undefined)[]): string => cells.map(csvField).join(',');

/** A whole table: header, then rows, each line ending in '\n'. */
export function csvTable(header: readonly string[], rows: readonly (readonly (string | number | boolean | null | undefined)[])[]): string {
  let out = csvRow(header) + '\n';
  for (const r of rows) out += csvRow(r) + '\n';
  return out;
}
