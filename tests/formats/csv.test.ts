import { describe, expect, it } from 'vitest';
import { csvField, csvTable } from '../../src/formats/csv.ts';

// A minimal RFC 4180 reader, to check that what we write reads back field for field.
function readCsv(text: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [], field = '', quoted = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') { field += '"'; i++; }
      else if (ch === '"') quoted = false;
      else field += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') { row.push(field); field = ''; }
    else if (ch === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else field += ch;
  }
  return rows;
}

describe('csv', () => {
  it('quotes commas, quotes and line breaks, and nothing else', () => {
    expect(csvField('knee')).toBe('knee');
    expect(csvField('knee, left')).toBe('"knee, left"');
    expect(csvField('say "hi"')).toBe('"say ""hi"""');
    expect(csvField('a\nb')).toBe('"a\nb"');
    expect(csvField(1.5)).toBe('1.5');
    expect(csvField(null)).toBe('');
  });
  it('a table with hostile names reads back with the same columns', () => {
    const header = ['value', 'work:knee, left', 'work:"q"', 'work:__proto__'];
    const text = csvTable(header, [[1, 2, 3, 4], [5, 'x,y', '"', '\r\n']]);
    const back = readCsv(text);
    expect(back[0]).toEqual(header);
    expect(back[1]).toEqual(['1', '2', '3', '4']);
    expect(back[2]).toEqual(['5', 'x,y', '"', '\r\n']);
  });
});
