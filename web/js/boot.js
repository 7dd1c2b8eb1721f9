// Start-up work that does not need the modules: a classic script in <head> that runs while the
// browser still fetches and compiles three.js (~2 MB of modules). It starts the first API requests
// so their answers are waiting when main.js asks (api.js takes them): the collection and its first
// page of shapes, and a stored session's state and mesh — or, on a first visit, it creates the
// session and selects the collection's first shape (what main.js would do next, three round trips
// later; SessionClient awaits `session`). (Creating the WebGL context here as well was measured:
// no gain, the GPU process start-up only moved from main.js to here.)
(() => {
  // The access token (docs/API.md "Trust model"): `partsynth serve` announces the page as
  // /?token=TOKEN. Taken from the address once, kept in this tab's sessionStorage (a reload still
  // has it), removed from the address bar (history, bookmarks and screen shares never show it),
  // and sent with every fetch of the page to /api/ — boot.js runs before any other script, so
  // api.js and everything else get it through the fetch wrapper below.
  const TOKEN_KEY = 'partsynth.token';
  let token = null;
  try {
    const url = new URL(location.href);
    const given = url.searchParams.get('token');
    if (given) {
      sessionStorage.setItem(TOKEN_KEY, given);
      url.searchParams.delete('token');
      history.replaceState(history.state, '', url.pathname + url.search + url.hash);
    }
    token = sessionStorage.getItem(TOKEN_KEY) || given;
  } catch { /* storage disabled: the API answers 401 and the page says so */ }
  const nativeFetch = window.fetch.bind(window);
  window.fetch = (input, init = {}) => {
    const target = new URL(typeof input === 'string' || input instanceof URL ? input : input.url, location.href);
    if (!token || target.origin !== location.origin || !target.pathname.startsWith('/api/'))
      return nativeFetch(input, init);
    const headers = new Headers(init.headers || (input instanceof Request ? input.headers : undefined));
    headers.set('X-Partsynth-Token', token);
    return nativeFetch(input, { ...init, headers });
  };

  const KEY = 'partsynth.session';
  const fetches = new Map(); // "GET /path" -> Promise<Response>
  const prefetch = (path) => {
    const p = fetch(path);
    p.catch(() => {}); // a failed prefetch is retried by the page's own request
    fetches.set(`GET ${path}`, p);
    return p;
  };
  // The collection without its shapes, and their first page (shape_index.js: PAGE_SIZE).
  const collection = prefetch('/api/collection?shapes=none');
  const firstPage = prefetch('/api/shapes?offset=0&limit=500');
  // Copies for the first visit below, cloned before main.js can read the bodies.
  const collectionCopy = collection.then((r) => r.clone());
  collectionCopy.catch(() => {});
  const firstPageCopy = firstPage.then((r) => r.clone());
  firstPageCopy.catch(() => {});
  let stored = null;
  try { stored = localStorage.getItem(KEY); } catch { /* storage disabled */ }
  let session = null;
  if (stored && /^[0-9a-f]{1,64}$/.test(stored)) {
    prefetch(`/api/sessions/${stored}`);
    prefetch(`/api/sessions/${stored}/mesh`);
  } else {
    // Resolves with the id of the session it created, or null (e.g. 409 before the collection is
    // analyzed: main.js then asks itself and shows the server's message).
    session = (async () => {
      const r = await fetch('/api/sessions', { method: 'POST' });
      if (!r.ok) return null;
      const id = (await r.json()).session;
      if (!/^[0-9a-f]{1,64}$/.test(id || '')) return null;
      localStorage.setItem(KEY, id);
      const c = await (await collectionCopy).json();
      const shapes = c.analyzed ? (await (await firstPageCopy).json()).shapes : null;
      const first = shapes?.length ? shapes[0].name : null;
      if (first) {
        await fetch(`/api/sessions/${id}/steps`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
          body: JSON.stringify({ steps: [{ op: 'select_shape', shape: first }] }) });
        prefetch(`/api/sessions/${id}/mesh`);
      }
      prefetch(`/api/sessions/${id}`);
      return id;
    })().catch(() => null);
  }
  window.partsynthBoot = {
    /** The prefetched response of `GET path` (once), or null. */
    take(key) {
      const p = fetches.get(key);
      fetches.delete(key);
      return p || null;
    },
    /** Promise of the session id boot.js created (first visit), or null when it created none. */
    session,
  };
  performance.mark('partsynth:boot');
})();
