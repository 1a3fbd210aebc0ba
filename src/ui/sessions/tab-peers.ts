// Other open Windup tabs of this origin, and the session each one saves into. A tab says "hello"
// when it starts, the others answer "here"; "moved" when a tab's session changes, "bye" when it
// closes. Carried by a BroadcastChannel, or — where there is none — by storage events (a write
// to one key reaches every other tab). DOM-free apart from what the transport is given.

export interface PeerMessage {
  t: 'hello' | 'here' | 'moved' | 'bye';
  tab: string;
  session: string;
}

export interface Transport {
  post(msg: PeerMessage): void;
  listen(fn: (msg: PeerMessage) => void): void;
  close(): void;
}

export const CHANNEL = 'windup.tabs';
const STORAGE_KEY = 'windup.tabs.message';

/** The best transport this page has: BroadcastChannel, else storage events, else none (one tab). */
export function defaultTransport(): Transport | null {
  if (typeof BroadcastChannel === 'function') {
    const ch = new BroadcastChannel(CHANNEL);
    return {
      post: (m) => ch.postMessage(m),
      listen: (fn) => ch.addEventListener('message', (e) => { if (isMessage(e.data)) fn(e.data); }),
      close: () => ch.close(),
    };
  }
  if (typeof window !== 'undefined' && typeof localStorage !== 'undefined') {
    let n = 0;
    return {
      // A new value every time, so that a repeated message still fires the event.
      post: (m) => { try { localStorage.setItem(STORAGE_KEY, JSON.stringify({ ...m, n: `${m.tab}:${n++}` })); } catch { /* storage full: no peers */ } },
      listen: (fn) => window.addEventListener('storage', (e) => {
        if (e.key !== STORAGE_KEY || !e.newValue) return;
        try {
          const m: unknown = JSON.parse(e.newValue);
          if (isMessage(m)) fn(m);
        } catch { /* not ours */ }
      }),
      close: () => {},
    };
  }
  return null;
}

export class TabPeers {
  /** Other tabs: tab id → the session it saves into. */
  readonly peers = new Map<string, string>();
  /** A tab seen for the first time. */
  onPeer: (tab: string) => void = () => {};
  /** Another tab claims this tab's session: this tab must move to a new one (the one with the larger id yields). */
  onConflict: () => void = () => {};
  onChange: () => void = () => {};

  constructor(readonly tab: string, private session: () => string, private readonly transport: Transport | null) {
    transport?.listen((m) => this.receive(m));
  }

  /** Says hello and resolves after `waitMs` with the sessions other tabs hold. */
  async start(waitMs: number): Promise<Set<string>> {
    this.send('hello');
    if (this.transport) await new Promise((r) => setTimeout(r, waitMs));
    return this.taken();
  }

  taken(): Set<string> {
    return new Set(this.peers.values());
  }

  /** This tab's session changed: tell the others. */
  moved(): void {
    this.send('moved');
  }

  /** Leaving (the page is hidden for good, or put in the back-forward cache): the others forget this tab. */
  leave(): void {
    this.send('bye');
  }

  /** Back from the back-forward cache: say hello again. */
  rejoin(): void {
    this.send('hello');
  }

  close(): void {
    this.send('bye');
    this.transport?.close();
  }

  private send(t: PeerMessage['t']): void {
    try {
      this.transport?.post({ t, tab: this.tab, session: this.session() });
    } catch {
      // A closed channel: nothing to tell.
    }
  }

  private receive(m: PeerMessage): void {
    if (m.tab === this.tab) return;
    if (m.t === 'bye') {
      if (this.peers.delete(m.tab)) this.onChange();
      return;
    }
    const fresh = !this.peers.has(m.tab);
    this.peers.set(m.tab, m.session);
    if (m.t === 'hello') this.send('here');
    if (fresh) this.onPeer(m.tab);
    if (m.session === this.session() && this.tab > m.tab) this.onConflict();
    this.onChange();
  }
}

function isMessage(x: unknown): x is PeerMessage {
  if (typeof x !== 'object' || x === null) return false;
  const m = x as Record<string, unknown>;
  return ['hello', 'here', 'moved', 'bye'].includes(m.t as string) && typeof m.tab === 'string' && typeof m.session === 'string'
    && m.tab.length < 100 && m.session.length < 100;
}
