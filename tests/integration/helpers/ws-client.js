/**
 * A test client over a real WebSocket: sends protocol messages and waits for the ones it
 * expects, with a timeout that names what it was waiting for.
 */
import WebSocket from 'ws';

/**
 * @param {string} url  http://host:port of the server
 * @param {{ autoPong?: boolean, origin?: string }} [options]
 */
export async function connect(url, options = {}) {
  const ws = new WebSocket(`${url.replace(/^http/, 'ws')}/ws`, {
    autoPong: options.autoPong ?? true,
    ...(options.origin ? { origin: options.origin } : {}),
  });
  /** @type {any[]} */
  const messages = [];
  /** @type {Array<{ test: (m: any) => boolean, resolve: (m: any) => void }>} */
  const waiters = [];
  let cursor = 0;
  const closed = new Promise((resolve) =>
    ws.once('close', (code, reason) => resolve({ code, reason: reason.toString() })),
  );
  ws.on('message', (data) => {
    const msg = JSON.parse(data.toString());
    messages.push(msg);
    for (const w of [...waiters]) {
      if (w.test(msg)) {
        waiters.splice(waiters.indexOf(w), 1);
        w.resolve(msg);
      }
    }
  });
  await new Promise((resolve, reject) => {
    ws.once('open', resolve);
    ws.once('error', reject);
  });

  const client = {
    ws,
    messages,
    closed,
    /** @param {Record<string, unknown>} msg */
    send(msg) {
      ws.send(JSON.stringify({ v: 1, ...msg }));
    },
    /** @param {string | Buffer} raw */
    sendRaw(raw) {
      ws.send(raw);
    },
    /**
     * The next message (after the ones already taken by `next`) of this type (or one of
     * these types) that matches.
     * @param {string | string[]} type
     * @param {(m: any) => boolean} [match]
     * @param {number} [timeoutMs]
     */
    next(type, match = () => true, timeoutMs = 5000) {
      const types = Array.isArray(type) ? type : [type];
      const test = (m) => types.includes(m.type) && match(m);
      for (let i = cursor; i < messages.length; i += 1) {
        if (test(messages[i])) {
          cursor = i + 1;
          return Promise.resolve(messages[i]);
        }
      }
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => {
          waiters.splice(waiters.indexOf(waiter), 1);
          reject(
            new Error(
              `timed out waiting for ${type}; got ${messages
                .slice(cursor)
                .map((m) => m.type + (m.code ? `:${m.code}` : ''))
                .join(', ')}`,
            ),
          );
        }, timeoutMs);
        const waiter = {
          test,
          resolve: (m) => {
            clearTimeout(timer);
            cursor = messages.indexOf(m) + 1;
            resolve(m);
          },
        };
        waiters.push(waiter);
      });
    },
    /** All messages of a type received so far. */
    all(type) {
      return messages.filter((m) => m.type === type);
    },
    close() {
      ws.close();
      return closed;
    },
  };
  return client;
}

/**
 * Waits for the next message of `type` or an `error`, whichever comes first.
 * @param {Awaited<ReturnType<typeof connect>>} client
 * @param {Record<string, unknown>} msg
 * @param {string} type
 */
export async function ask(client, msg, type) {
  const ref = `r${Math.floor(Math.random() * 1e9)}`;
  const before = client.messages.length;
  client.send({ ...msg, ref });
  const deadline = Date.now() + 5000;
  for (;;) {
    const found = client.messages
      .slice(before)
      .find(
        (m) =>
          (m.type === type && (m.ref === undefined || m.ref === ref)) ||
          (m.type === 'error' && m.ref === ref),
      );
    if (found) return found;
    if (Date.now() > deadline)
      throw new Error(`no ${type} or error answered ${JSON.stringify(msg)}`);
    await new Promise((r) => setTimeout(r, 5));
  }
}
