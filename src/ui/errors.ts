// The one error box (`data-testid="errors"`, role="alert"). Each source (the JSON editor, an
// import, a share link) owns its lines, so that fixing one problem does not hide another; each
// can also be dismissed by the user (the × beside it), until that source reports again.
export class ErrorBox {
  private readonly lines = new Map<string, string[]>();

  constructor(private readonly el: HTMLElement) {}

  show(source: string, lines: string[] | string): void {
    this.lines.set(source, typeof lines === 'string' ? [lines] : lines);
    this.render();
  }

  clear(source: string): void {
    if (this.lines.delete(source)) this.render();
  }

  private render(): void {
    const blocks: HTMLElement[] = [];
    for (const [source, lines] of this.lines) {
      if (!lines.length) continue;
      const block = document.createElement('div');
      block.className = 'error';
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
      blocks.push(block);
    }
    this.el.replaceChildren(...blocks);
  }
}
