// The app's error messages. Each source (the JSON editor, an import, a share link, the live view,
// the optimiser's form, an analysis view)
// owns its lines, so that fixing one problem does not hide another; each can be dismissed by the
// user (the × beside it) and stays away until that source reports again (`show` is called only
// when its cause happens). A source may name the element that caused it: its message is then
// shown right after that element instead of in the one box at the top (`data-testid="errors"`).
// Every panel has it as `ctx.errors`; what has no element of its own (start-up, a share link
// opened, the autosave) uses the box at the top.
export class ErrorBox {
  private readonly lines = new Map<string, string[]>();
  private readonly near = new Map<string, { anchor: Element; block: HTMLElement }>();

  constructor(private readonly el: HTMLElement) {}

  /** Shows a source's lines, in the top box or (with `anchor`) just after the element that caused them. */
  show(source: string, lines: string[] | string, anchor?: Element): void {
    const list = typeof lines === 'string' ? [lines] : lines;
    this.removeNear(source);
    if (anchor && list.length) {
      this.lines.delete(source);
      const block = this.block(source, list);
      block.classList.add('error-near');
      block.setAttribute('role', 'alert');
      block.dataset.testid = 'error-near';
      anchor.after(block);
      this.near.set(source, { anchor, block });
    } else this.lines.set(source, list);
    this.render();
  }

  clear(source: string): void {
    const had = this.removeNear(source);
    if (this.lines.delete(source) || had) this.render();
  }

  /** The sources shown now (top box and beside their causes). */
  get sources(): string[] {
    return [...this.lines.keys(), ...this.near.keys()];
  }

  private removeNear(source: string): boolean {
    const n = this.near.get(source);
    if (!n) return false;
    n.block.remove();
    this.near.delete(source);
    return true;
  }

  private block(source: string, lines: string[]): HTMLElement {
    const block = document.createElement('div');
    block.className = 'error';
    block.dataset.source = source;
    const text = document.createElement('span');
    text.textContent = `${source}:\n${lines.map((l) => `  ${l}`).join('\n')}`;
    const dismiss = document.createElement('button');
    dismiss.type = 'button';
    dismiss.className = 'dismiss';
    dismiss.textContent = '×';
    dismiss.setAttribute('aria-label', `Dismiss the ${source} message`);
    dismiss.title = 'Dismiss';
    dismiss.addEventListener('click', () => this.clear(source));
    block.append(dismiss, text);
    return block;
  }

  private render(): void {
    const blocks: HTMLElement[] = [];
    for (const [source, lines] of this.lines) if (lines.length) blocks.push(this.block(source, lines));
    this.el.replaceChildren(...blocks);
  }
}
