import { csvParseRows } from 'd3';
import { describe, expect, it } from 'vitest';
import { csvField, csvTable } from '../../src/formats/csv.ts';

// Read back by a real RFC 4180 reader: d3-dsv's (part of d3, which the app ships).
const readCsv = (text: string) => csvParseRows(text);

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
