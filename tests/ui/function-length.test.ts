// No function in src/ui is longer than FUNCTION_LINES: a long panel set-up is split by what each
// part does (its form, its run, its chart), so that a newcomer can read one responsibility at a time.
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { read, rel, uiFiles } from './ui-source.ts';

const FUNCTION_LINES = 80;

/** Functions allowed to be longer, each with the reason. Keep this short. */
const ALLOWED: Record<string, string> = {};

/** Every function-like node with a body longer than `max` lines, as "file:name" → lines. */
export function longFunctions(file: string, text: string, max: number): Map<string, number> {
  const sf = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true);
  const out = new Map<string, number>();
  const line = (pos: number) => sf.getLineAndCharacterOfPosition(pos).line;
  const nameOf = (n: ts.Node): string => {
    const named = (n as { name?: ts.Node }).name;
    if (named) return named.getText(sf);
    const p = n.parent;
    if (p && (ts.isVariableDeclaration(p) || ts.isPropertyAssignment(p) || ts.isPropertyDeclaration(p))) return p.name.getText(sf);
    return `(anonymous, line ${line(n.getStart(sf)) + 1})`;
  };
  const visit = (n: ts.Node) => {
    if ((ts.isFunctionDeclaration(n) || ts.isFunctionExpression(n) || ts.isArrowFunction(n) || ts.isMethodDeclaration(n) || ts.isConstructorDeclaration(n)
      || ts.isGetAccessorDeclaration(n) || ts.isSetAccessorDeclaration(n)) && n.body) {
      const lines = line(n.body.end) - line(n.body.getStart(sf)) + 1;
      if (lines > max) out.set(`${file}:${nameOf(n)}`, lines);
    }
    ts.forEachChild(n, visit);
  };
  visit(sf);
  return out;
}

describe('function length in src/ui', () => {
  it('measures a body by its lines (the check can fail)', () => {
    const body = Array.from({ length: 5 }, (_, i) => `  const a${i} = ${i};`).join('\n');
    const text = `function f() {\n${body}\n}\nconst g = () => {\n  return 1;\n};\nclass C { m() {\n${body}\n} }`;
    expect([...longFunctions('x.ts', text, 4)]).toEqual([['x.ts:f', 7], ['x.ts:m', 7]]);
  });

  it(`has no function longer than ${FUNCTION_LINES} lines but the allowed ones`, () => {
    const long: string[] = [];
    for (const f of uiFiles()) {
      for (const [name, n] of longFunctions(rel(f), read(f), FUNCTION_LINES)) if (!(name in ALLOWED)) long.push(`${name} (${n} lines)`);
    }
    expect(long).toEqual([]);
  });
});
