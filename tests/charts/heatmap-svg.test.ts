// The heat map of two-parameter sweeps: one cell per grid point at the right place, the extremes at
// the ends of the viridis scale, marked and value-less cells drawn and named in the legend.
import { interpolateViridis } from 'd3';
import { describe, expect, it } from 'vitest';
import { heatmapSvg } from '../../src/charts/heatmap-svg.ts';

const cells = (svg: string) => [...svg.matchAll(/<g class="cells"[^>]*>\n([\s\S]*?)\n<\/g>/g)][0][1].split('\n')
  .map((l) => Object.fromEntries([...l.matchAll(/(\w+)="([^"]*)"/g)].map((m) => [m[1], m[2]])));

describe('heatmapSvg', () => {
  const base = { title: 'T <&>', xLabel: 'kp', yLabel: 'kd', colourLabel: 'speed', x: [1, 2, 3], y: [10, 20] };

  it('colours cells by value on viridis, lowest and highest at its ends, x left to right and y bottom to top', () => {
    const svg = heatmapSvg({ ...base, z: [0, 1, 2, 3, 4, 5] });
    const c = cells(svg);
    expect(c).toHaveLength(6);
    expect(c[0].fill).toBe(interpolateViridis(0));
    expect(c[5].fill).toBe(interpolateViridis(1));
    // cell k = i * 2 + j: x[i] grows to the right, y[j] grows upwards (smaller SVG y).
    expect(Number(c[2].x)).toBeGreaterThan(Number(c[0].x));
    expect(Number(c[1].y)).toBeLessThan(Number(c[0].y));
    expect(Number(c[0].width)).toBeCloseTo(Number(c[4].width), 1);
    expect(svg).toContain('T &lt;&amp;&gt;');
    expect(svg).not.toContain('NaN');
    expect(heatmapSvg({ ...base, z: [0, 1, 2, 3, 4, 5] })).toBe(svg);
  });

  it('marks cells (grey with a cross) whatever their value, hatches cells without a value, and names both', () => {
    const svg = heatmapSvg({ ...base, z: [0, NaN, 2, 3, 100, 5], marks: [null, null, null, null, 'fell', null] });
    const c = cells(svg);
    expect(c[4].fill).toBe('#d0d0d0');
    expect(c[1].fill).toBe('url(#hm-hatch)');
    // The marked cell's 100 is not on the scale: 5 is its top.
    expect(c[5].fill).toBe(interpolateViridis(1));
    expect(svg).toMatch(/<path class="marks" d="M[^"]+"/);
    expect(svg).toContain('>fell</text>');
    expect(svg).toContain('>no value</text>');
    expect(svg).not.toContain('NaN');
  });

  it('a single cell and a constant field still draw (no division by zero)', () => {
    const svg = heatmapSvg({ ...base, x: [0], y: [5], z: [7] });
    expect(cells(svg)).toHaveLength(1);
    expect(svg).not.toContain('NaN');
    expect(heatmapSvg({ ...base, z: [1, 1, 1, 1, 1, 1] })).not.toContain('NaN');
  });
});
